// The Build tab (issue 10 items 1 and 3): while it is open the live view is paused and covered by
// the build canvas, showing the creature at its initial pose. Every edit is one undo step through
// the store (the gait is refitted to the new joints with fitGait); an edit the schema refuses
// changes nothing and names, and highlights, the link or joint at fault. After each edit the stand
// test runs (debounced). "New" starts a blank page: it holds no creature until the first link is
// drawn, so the store's document stays the last valid creature meanwhile. "Wind it up" opens the
// Optimise tab and starts a short random phase for the creature.
import { serialiseCreature } from '../../formats/index.ts';
import type { CreatureFile, GaitFile, Vec2 } from '../../formats/types.ts';
import { download, h } from '../app/dom.ts';
import { fitGait } from '../files/fit-gait.ts';
import type { OptimiseSettings } from '../optimise/optimise-panel.ts';
import { entryLabel } from '../files/shipped.ts';
import type { AppContext } from '../app/context.ts';
import { BuildCanvas, type CanvasRequests, type Selection } from './build-canvas.ts';
import { selectionForm, worldForm, type Apply, type DensityMode } from './build-form.ts';
import { addChild, deleteContact, deleteLink, densityOf, jointDeg, moveEnd, moveStart, newCreature, putContact, setJoint, type Edit } from './designer.ts';
import { makeStandTester } from './stand-test.ts';

const STAND_DEBOUNCE_MS = 150;
/** "Wind it up": a short random phase, the gallery its result (the Optimise panel's fields). */
export const WIND_UP_SETTINGS = { random: 24, keep: 6, from: 'random', trials: 0, runs: 1 };
const NEW_NAME = 'my toy';
const slug = (s: string) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'creature';

/** The gait's first pose takes each joint's angle where the drawing changed it (a new joint, a moved
 *  end), so that the stand test holds what is drawn. Other poses are the gait's own. */
function holdDrawn(before: CreatureFile, after: CreatureFile, gait: GaitFile): GaitFile {
  const pose = gait.poses[0];
  if (!pose) return gait;
  for (const j of after.joints) {
    if (!j.actuator) continue;
    const old = before.joints.find((x) => x.name === j.name);
    const deg = jointDeg(after, j);
    if (old && jointDeg(before, old) === deg) continue;
    pose[j.name] = Math.min(j.actuator.maxDeg, Math.max(j.actuator.minDeg, deg));
  }
  return gait;
}

/** The panel's elements (the data-testids are the tests' hooks). */
function panelDom(root: HTMLElement) {
  const el = {
    newButton: h('button', { type: 'button', 'data-testid': 'build-new', text: 'New' }),
    exportButton: h('button', { type: 'button', 'data-testid': 'export-creature', text: 'Export' }),
    windUp: h('button', { type: 'button', class: 'primary', 'data-testid': 'wind-up', text: 'Wind it up' }),
    stand: h('output', { class: 'status stand-test', 'data-testid': 'stand-test', 'data-status': '' }),
    error: h('p', { class: 'build-error', 'data-testid': 'build-error', role: 'alert' }),
    form: h('div', { class: 'build-form' }),
    world: h('div', {}),
  };
  root.append(
    h('h2', { text: 'Build' }),
    h('div', { class: 'row' }, el.newButton, el.exportButton, el.windUp),
    h('p', { class: 'hint', text: 'Drag on empty ground to draw the first link; drag from any point of a link to draw a child (its joint gets a motor). Snaps to 1 cm and 15°; hold Alt to draw freely.' }),
    h('p', { class: 'stand-line' }, 'Stand test: ', el.stand), el.error,
    el.form, h('h3', { text: 'World' }), el.world);
  return el;
}

/** The Build tab's state and wiring; each part (canvas gestures, forms, stand test, the tab, the
 *  actions) is one method. */
class BuildPanel {
  private blank = false;
  private shownName: string; // the creature the build canvas shows (a new one refits)
  private selection: Selection = null;
  private readonly densityLinks = new Set<string>(); // links whose mass follows their density (UI state)
  private readonly el: ReturnType<typeof panelDom>;
  private readonly canvas: BuildCanvas;
  private readonly runStand: ReturnType<typeof makeStandTester>;

  constructor(private readonly root: HTMLElement, private readonly ctx: AppContext, private readonly settings: OptimiseSettings) {
    this.shownName = ctx.store.doc.creature.name;
    this.canvas = new BuildCanvas(ctx.live.canvas, this.canvasRequests());
    this.canvas.el.hidden = true;
    ctx.live.canvas.after(this.canvas.el);
    this.el = panelDom(root);
    this.runStand = this.standTester();
    this.bindDocument();
    this.bindTab();
    this.bindActions();
  }

  private get store() { return this.ctx.store; }
  private isOpen(): boolean { return !this.root.hidden; }

  /** What a gesture on the canvas asks for: each a designer edit (one undo step) or a selection. */
  private canvasRequests(): CanvasRequests {
    const apply = this.apply.bind(this);
    return {
      drawRoot: (a, b) => this.drawRoot(a, b),
      drawChild: (parent, a, b) => apply('add link', (c) => addChild(c, parent, a, b), 'new-child'),
      // In density mode the mass follows the new length at the link's density.
      moveEnd: (link, b: Vec2) => apply(`move ${link}`, (c) => { const l = c.links.find((x) => x.name === link); return moveEnd(c, link, b, l && this.densityLinks.has(link) ? densityOf(l) : undefined); }),
      moveStart: (link, w: Vec2) => apply(`move start of ${link}`, (c) => moveStart(c, link, w)),
      moveContact: (link, i, w) => apply(`move contact of ${link}`, (c) => putContact(c, link, i, w)),
      addContact: (link, w) => apply(`add contact to ${link}`, (c) => putContact(c, link, -1, w), { kind: 'link', name: link }),
      setRange: (joint, end, deg) => apply(`${joint} range`, (c) => setJoint(c, joint, { [end]: deg })),
      deleteSelected: () => {
        const s = this.selection;
        if (s?.kind === 'contact') apply(`delete contact of ${s.link}`, (c) => deleteContact(c, s.link, s.index), { kind: 'link', name: s.link });
        else if (s?.kind === 'link') apply(`delete ${s.name}`, (c) => deleteLink(c, s.name), null);
      },
      select: (s) => { this.selection = s; this.refresh(); },
    };
  }

  /** The first link of a blank page: a new creature. */
  private drawRoot(a: Vec2, b: Vec2): void {
    if (!this.blank) return;
    // A name of its own, so that it never passes for the creature it replaces (or a shipped one).
    const taken = new Set([this.store.doc.creature.name.toLowerCase(), ...this.ctx.entries.map((e) => entryLabel(e))]);
    let name = NEW_NAME;
    for (let i = 2; taken.has(name); i++) name = `${NEW_NAME} ${i}`;
    const r = newCreature(name, a, b);
    if (!r.ok) return this.showError(r);
    this.blank = false;
    this.shownName = r.creature.name; // drawn here: the view stays where it was drawn
    this.selection = null; // nothing selected: a drag from the new link's tip draws the next one
    this.store.edit('new creature', (d) => { d.creature = r.creature; d.gait = fitGait(r.creature, null); });
  }

  private showError(e: Extract<Edit, { ok: false }>): void {
    this.el.error.textContent = e.error;
    this.canvas.fault = e.link ?? null;
    this.canvas.faultJoint = e.joint ?? null;
    this.canvas.render();
  }

  private clearError(): void {
    this.el.error.textContent = '';
    this.canvas.fault = null;
    this.canvas.faultJoint = null;
  }

  /** One undo step, or (refused) the error and nothing changed. `after`: the selection it leaves. */
  private apply(label: string, op: (c: CreatureFile) => Edit, after?: Selection | 'new-child', gaitFor?: (before: CreatureFile, g: GaitFile) => GaitFile): void {
    if (this.blank) return;
    const r = op(this.store.doc.creature);
    // Refused: the forms go back to the document's values, so a field never shows a number that
    // is not the creature's; the error line says what was refused.
    if (!r.ok) { this.refresh(); return this.showError({ ...r, error: `${r.error} — not applied` }); }
    this.clearError();
    if (after === 'new-child') this.selection = null; // as after the root: the next drag can start at its tip
    else if (after !== undefined) this.selection = after;
    const before = this.store.doc.creature;
    this.store.edit(label, (d) => { d.creature = r.creature; d.gait = gaitFor ? fitGait(r.creature, gaitFor(before, d.gait)) : holdDrawn(before, r.creature, fitGait(r.creature, d.gait)); });
  }

  /** The stand test's status line, and the link or joint it blames outlined on the canvas. */
  private standTester(): ReturnType<typeof makeStandTester> {
    const { stand, error } = this.el;
    return makeStandTester((r, ms) => {
      if (this.blank) return;
      stand.value = r.message;
      stand.dataset.status = r.stands ? 'stands' : 'falls';
      stand.dataset.ms = ms.toFixed(1);
      stand.title = `2-s trial with the gait's first pose held (${ms.toFixed(0)} ms, in a worker)`;
      if (!error.textContent) { this.canvas.fault = r.stands ? null : r.link ?? null; this.canvas.faultJoint = r.stands ? null : r.joint ?? null; this.canvas.render(); }
    }, STAND_DEBOUNCE_MS);
  }

  private scheduleStand(): void {
    this.el.stand.value = 'testing…';
    this.el.stand.dataset.status = '';
    this.runStand(this.store.doc.creature, this.store.doc.gait);
  }

  /** Redraws the canvas and the forms from the document (a blank page: neither). */
  private refresh(refit = false): void {
    if (!this.isOpen()) return;
    const c = this.store.doc.creature, { form, world, stand } = this.el;
    if (this.blank) {
      this.canvas.show(null);
      form.replaceChildren(h('p', { class: 'hint', text: 'A blank page: drag on the ground to draw the first link (the root). Until then the previous creature stays the document.' }));
      world.replaceChildren();
      stand.value = '';
      stand.dataset.status = '';
      return;
    }
    // A selection the document no longer has (undo, another creature) is dropped.
    const s = this.selection;
    if (s && (s.kind === 'joint' ? !c.joints.some((j) => j.name === s.name) : !c.links.some((l) => l.name === (s.kind === 'link' ? s.name : s.link)))) this.selection = null;
    if (s?.kind === 'contact' && !c.links.find((l) => l.name === s.link)?.contacts?.[s.index]) this.selection = { kind: 'link', name: s.link };
    for (const l of this.densityLinks) if (!c.links.some((x) => x.name === l)) this.densityLinks.delete(l); // a later link of that name starts by mass
    this.canvas.selection = this.selection;
    this.canvas.show(c, refit);
    const applyForm: Apply = (label, op, after, gaitFor) => this.apply(label, op, after, gaitFor);
    const density: DensityMode = { has: (l) => this.densityLinks.has(l), set: (l, on) => { if (on) this.densityLinks.add(l); else this.densityLinks.delete(l); this.refresh(); } };
    form.replaceChildren(...selectionForm(c, this.selection, applyForm, density));
    world.replaceChildren(worldForm(c, applyForm));
  }

  /** A new document (an edit, undo, another creature) redraws and re-runs the stand test. */
  private bindDocument(): void {
    this.store.subscribe((doc, change) => {
      if (change !== 'edit') this.clearError();
      // Another creature (the menu, a file, a link) gets a fresh view, as the live view does.
      const other = doc.creature.name !== this.shownName;
      this.shownName = doc.creature.name;
      if (!this.isOpen()) return;
      this.blank = false; // any new document (a creature picked, an undo) ends a blank page
      this.refresh(other || change === 'load');
      this.scheduleStand();
    });
  }

  /** Opening and closing the tab (bindTabs sets `hidden`): pause the live view and cover it. */
  private bindTab(): void {
    const { live } = this.ctx;
    let wasOpen = false;
    const sync = () => {
      const open = this.isOpen();
      if (open === wasOpen) return;
      wasOpen = open;
      this.canvas.el.hidden = !open;
      if (open) {
        const play = document.getElementById('play');
        if (live.playing) play?.click();
        live.restart(false);
        this.refresh(true);
        this.scheduleStand();
      } else this.blank = false;
    };
    new MutationObserver(sync).observe(this.root, { attributes: true, attributeFilter: ['hidden'] });
    sync(); // the autosave may have opened the tab before this panel was built
  }

  /** New (a blank page), Export (the creature's JSON) and Wind it up. */
  private bindActions(): void {
    const { newButton, exportButton, windUp } = this.el;
    newButton.addEventListener('click', () => {
      this.blank = true;
      this.selection = null;
      this.clearError();
      this.refresh();
    });
    exportButton.addEventListener('click', () => download(`${slug(this.store.doc.creature.name)}.json`, serialiseCreature(this.store.doc.creature)));
    windUp.addEventListener('click', () => void this.windItUp());
  }

  /** Opens Optimise and starts a short random phase for the creature (stopping a running search first). */
  private async windItUp(): Promise<void> {
    if (this.blank) { this.el.error.textContent = 'draw a creature first'; return; }
    document.getElementById('tab-optimise')?.click();
    const stop = document.querySelector<HTMLButtonElement>('[data-testid="optimise-stop"]');
    const start = document.querySelector<HTMLButtonElement>('[data-testid="optimise-start"]');
    if (stop && !stop.disabled) stop.click();
    // The search ends asynchronously; Start comes back when it has.
    for (let i = 0; i < 100 && start?.disabled; i++) await new Promise((r) => setTimeout(r, 50));
    this.settings.set(WIND_UP_SETTINGS);
    start?.click();
  }
}

export function initBuildPanel(root: HTMLElement, ctx: AppContext, settings: OptimiseSettings): void {
  new BuildPanel(root, ctx, settings);
}
