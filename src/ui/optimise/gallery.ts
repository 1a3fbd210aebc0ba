// The phase-1 gallery: the best distinct random gaits, each as a small live animation (its trial
// looped every 4 s) with its score; click one to load it into the editor. One animation loop for
// all cards; it stops when the gallery is emptied or the tab is hidden. The gallery belongs to
// the creature it was made for: its caption names it, and its cards are disabled while the
// editor holds another creature (they would not fit it).
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { centreOfMass, compile, compileGait, createState, forward, integrate, resetState, type Controller, type Model, type State } from '../../sim/index.ts';
import { h } from '../app/dom.ts';
import { scoreBadge, type ScoreVerdict } from '../score/score-badge.ts';
import { drawScene, fitCamera, type Camera } from '../view/render-creature.ts';
import { TRIAL_SECONDS } from '../score/trial-score.ts';

const CARDS_PER_FRAME = 2;

interface Card { ctx: CanvasRenderingContext2D; ctrl: Controller; state: State; camera: Camera; pending: number }

export class Gallery {
  private cards: Card[] = [];
  private model: Model | null = null;
  private running = false;
  private last = 0;
  private readonly com = new Float64Array(2);

  private creatureName = '';

  constructor(private readonly root: HTMLElement, private readonly caption: HTMLElement,
    private readonly onPick: (gait: GaitFile, index: number) => void) {}

  show(creature: CreatureFile, items: { gait: GaitFile; score: number; verdict?: ScoreVerdict | null }[], unit = ' m'): void {
    const model = compile(creature);
    this.model = model;
    this.cards = [];
    this.creatureName = creature.name;
    const els = items.map((item, i) => {
      const canvas = h('canvas', { width: 150, height: 96, 'aria-hidden': 'true' });
      const button = h('button', { type: 'button', class: 'card', 'data-testid': 'gallery-item',
        'aria-label': `${creature.name} random gait ${i + 1}, score ${item.score.toFixed(3)}${unit}: load into the editor` },
      canvas, h('span', { text: `#${i + 1} · ${item.score.toFixed(3)}${unit}` }), h('span', { class: 'verdict-slot' }, scoreBadge(item.verdict)));
      button.addEventListener('click', () => {
        if (button.disabled) return;
        for (const b of this.root.querySelectorAll('.card')) b.setAttribute('aria-pressed', String(b === button));
        this.onPick(item.gait, i);
      });
      const state = createState(model);
      forward(model, state, null, model.dt);
      this.cards.push({ ctx: canvas.getContext('2d')!, ctrl: compileGait(model, item.gait), state, camera: fitCamera(model, state, canvas.width, canvas.height), pending: 0 });
      return button;
    });
    this.root.replaceChildren(...els);
    this.setApplicable(true);
    if (!this.running && this.cards.length) {
      this.running = true;
      this.last = performance.now();
      requestAnimationFrame((t) => this.frame(t));
    }
  }

  /** Puts card i's trust verdict in place (it arrives after the cards are shown). */
  setVerdict(i: number, v: ScoreVerdict): void {
    const slot = this.root.querySelectorAll('.card .verdict-slot')[i];
    slot?.replaceChildren(scoreBadge(v));
  }

  clear(): void {
    this.cards = [];
    this.root.replaceChildren();
    this.caption.textContent = '';
  }

  /** Enables the cards, or disables them with a caption saying whose gaits they are. */
  setApplicable(on: boolean, editorCreature = ''): void {
    if (!this.cards.length) return;
    for (const b of this.root.querySelectorAll<HTMLButtonElement>('.card')) b.disabled = !on;
    this.caption.textContent = on ? `Best random gaits of ${this.creatureName}:`
      : `Best random gaits of ${this.creatureName}: they do not fit ${editorCreature === this.creatureName ? 'the changed creature' : editorCreature || 'the creature'} in the editor`;
    this.caption.classList.toggle('stale', !on);
  }

  private tick = 0;
  private onScreen = true;
  private observer: IntersectionObserver | null = null;

  // At most CARDS_PER_FRAME cards are drawn per frame, in turn (6 cards: each about 20 fps), and
  // none while the gallery is hidden or scrolled away: in a trace of a search, the cards' canvases
  // were a large part of the page's main-thread work (animation frames, layer updates, commits).
  private frame(now: number): void {
    const m = this.model;
    if (!m || this.cards.length === 0) { this.running = false; return; }
    if (!this.observer && typeof IntersectionObserver !== 'undefined') {
      this.observer = new IntersectionObserver((es) => { this.onScreen = es.some((e) => e.isIntersecting); });
      this.observer.observe(this.root);
    }
    const elapsed = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    const visible = !document.hidden && this.onScreen && this.root.offsetParent !== null;
    if (visible) {
      const n = this.cards.length;
      const first = this.tick++ * CARDS_PER_FRAME;
      this.cards.forEach((card, i) => {
        card.pending = Math.min(0.25, card.pending + elapsed); // after a long hide, resume rather than catch up
        if (((i - first) % n + n) % n >= CARDS_PER_FRAME) return;
        const s = card.state;
        if (s.t >= TRIAL_SECONDS) {
          resetState(m, s);
          forward(m, s, card.ctrl, m.dt);
          card.camera = fitCamera(m, s, card.ctx.canvas.width, card.ctx.canvas.height);
        }
        const steps = Math.round(card.pending / m.dt);
        card.pending = 0;
        for (let k = 0; k < steps; k++) {
          forward(m, s, card.ctrl, m.dt);
          integrate(m, s, card.ctrl, m.dt);
        }
        forward(m, s, card.ctrl, m.dt);
        centreOfMass(m, s, this.com);
        const half = card.ctx.canvas.width / 2 / card.camera.scale;
        if (Math.abs(this.com[0] - card.camera.centreX) > half * 0.5) card.camera.centreX = this.com[0];
        drawScene(card.ctx, m, s, card.camera);
      });
    }
    requestAnimationFrame((t) => this.frame(t));
  }
}
