// The Export panel's timeline: the trial sampled for the scrubber (in the export worker), the
// preview canvas, the span (in/out marks, or one seamless cycle found by findCycle) and the loop
// preview. It owns which frames an export takes; the exporters (exporter.ts, strobe-section.ts) ask
// it for the span, its table and whether it is a cycle.
import type { CycleResult, LoopError } from '../../export/cycle.ts';
import type { FrameSpan, FrameTable } from '../../export/frames.ts';
import { h } from '../app/dom.ts';
import type { Doc, Store } from '../app/store.ts';
import type { ExportClient } from './export-client.ts';
import type { Files } from './export-jobs.ts';
import type { Settings, SettingsForm } from './export-settings.ts';
import { button, type JobStatus } from './export-status.ts';
import { FrameDrawer } from './frame-draw.ts';
import { Scrubber } from './scrubber.ts';

const PREVIEW = { width: 480, height: 270 }; // px, the preview canvas
const ms = (s: number) => (s * 1e3).toFixed(2);

export class ExportTimeline {
  readonly el: HTMLElement;
  private readonly view: HTMLCanvasElement;
  private readonly g: CanvasRenderingContext2D;
  private readonly scrubber: Scrubber;
  private readonly spanOut: HTMLElement;
  private readonly cycleOut: HTMLElement;
  private readonly playLoop: HTMLButtonElement;
  private sampled: { table: FrameTable; drawer: FrameDrawer; doc: Doc } | null = null;
  private cached: { key: string; table: FrameTable; loop: LoopError } | null = null;
  private looping = false;
  /** The span (s) an export takes. */
  span = { from: 0, to: 4 };
  /** The cycle the span is, if it is one (then its last frame is its first again). */
  cycle: CycleResult | null = null;
  /** The trial must be sampled again (a new document, or new settings while hidden). */
  dirty = true;

  constructor(private readonly store: Store, private readonly client: ExportClient, private readonly form: SettingsForm, private readonly status: JobStatus) {
    this.view = h('canvas', { width: PREVIEW.width, height: PREVIEW.height, class: 'export-view', 'data-testid': 'export-view', tabindex: 0,
      'aria-label': 'Export preview: the frame at the scrubber, or the span playing in a loop (←/→ step one frame)' });
    this.g = this.view.getContext('2d')!;
    this.spanOut = h('p', { class: 'export-span', 'data-testid': 'export-span' });
    this.cycleOut = h('p', { class: 'hint', 'data-testid': 'export-cycle-status' });
    this.playLoop = button('▶ Play loop', 'export-play-loop', () => this.setLooping(!this.looping), 'Play the span over and over in the preview');
    const at = (k: number) => k / this.shownFps();
    this.scrubber = new Scrubber({
      scrub: (k) => { this.setLooping(false); this.drawScrub(k); },
      markIn: (k) => this.setSpan(at(k), Math.max(this.span.to, at(k)), null),
      markOut: (k) => this.setSpan(Math.min(this.span.from, at(k)), at(k), null),
    }, [this.view]);
    this.el = h('div', { class: 'export-timeline' }, this.view, this.scrubber.el,
      h('div', { class: 'row' },
        button('Loop one cycle', 'export-cycle', () => void this.loopCycle(), 'Find the steady cycle (period detection) and span a whole number of frames'),
        button('Whole trial', 'export-span-all', () => this.setSpan(0, this.trialEnd(), null)),
        this.playLoop),
      this.spanOut, this.cycleOut);
  }

  files(): Files {
    return { creature: this.store.doc.creature, gait: this.store.doc.gait };
  }

  /** The timeline's frame rate (the marks are its frames), whatever the fps field says now. */
  private shownFps(): number {
    return this.sampled?.table.fps ?? 30;
  }

  private trialEnd(): number {
    return this.sampled ? (this.sampled.table.count - 1) / this.sampled.table.fps : this.form.settings(false).seconds;
  }

  setSpan(from: number, to: number, c: CycleResult | null): void {
    this.span = { from, to };
    this.cycle = c;
    this.cached = null;
    if (!c) this.cycleOut.textContent = '';
    this.render();
  }

  /** The settings changed: a sampled span is stale; a cycle's frame count is for its fps. */
  settingsChanged(key: string): void {
    this.cached = null;
    if (key === 'fps' || key === 'seconds' || key === 'background' || key === 'bg-colour') void this.refresh(); // the preview's background
    if (key === 'fps' && this.cycle) this.setSpan(this.span.from, this.span.to, null);
    this.render();
  }

  /** A new document: the trial is sampled again when the panel is shown. */
  docChanged(visible: boolean): void {
    this.sampled = null;
    this.setSpan(0, this.span.to, null);
    this.dirty = true;
    if (visible) void this.refresh();
  }

  render(): void {
    let fps = 30, frames = 0, inPlace = false;
    const r = this.form.read(false);
    if (r.ok) {
      ({ fps, inPlace } = r.value);
      frames = Math.floor((this.span.to - this.span.from) * fps + 1e-9) + 1;
    }
    const { from, to } = this.span;
    Object.assign(this.spanOut.dataset, { from: String(from), to: String(to), fps: String(fps), frames: String(frames), inPlace: String(inPlace), cycle: String(!!this.cycle) });
    this.spanOut.textContent = `in ${from.toFixed(3)} s → out ${to.toFixed(3)} s · ${frames} frames at ${fps} fps${this.cycle ? ` (a loop: the last frame is the first again, so a looping file shows ${frames - 1})` : ''}`;
    this.scrubber.showSpan(from, to);
  }

  async refresh(): Promise<void> {
    this.dirty = false;
    try {
      const s = this.form.settings(false);
      const doc = this.store.doc;
      const { table } = await this.client.run({ kind: 'timeline', files: this.files(), fps: s.fps, seconds: s.seconds });
      if (doc !== this.store.doc) return;
      this.sampled = { table, drawer: new FrameDrawer(doc.creature, table, { ...PREVIEW, background: s.draw.background ?? '#ffffff' }, 'follow'), doc };
      this.scrubber.setTimeline(table.count, s.fps);
      if (this.span.to > this.trialEnd() + 1e-9 && !this.cycle) this.setSpan(Math.min(this.span.from, this.trialEnd()), this.trialEnd(), null);
      this.render();
    } catch (e) {
      this.status.fail(e);
    }
  }

  private drawScrub(k: number): void {
    if (this.sampled && k < this.sampled.table.count) this.sampled.drawer.drawFrame(this.g, k);
  }

  /** The span's table (sampled in the worker once per span and settings). */
  async table(s: Settings): Promise<{ table: FrameTable; loop: LoopError; frameSpan: FrameSpan }> {
    const frameSpan = { fps: s.fps, from: this.span.from, to: this.span.to };
    const key = JSON.stringify([frameSpan, s.inPlace]); // a new document clears the cache (docChanged)
    if (!this.cached || this.cached.key !== key) {
      const r = await this.client.run({ kind: 'span', files: this.files(), span: frameSpan, inPlace: s.inPlace });
      this.cached = { key, table: r.table, loop: r.loop };
    }
    return { ...this.cached, frameSpan };
  }

  /** Frames a looping player shows: a cycle's last frame is its first again. */
  loopFrames(t: FrameTable): number {
    return this.cycle && t.count > 1 ? t.count - 1 : t.count;
  }

  private async loopCycle(): Promise<void> {
    try {
      const s = this.form.settings(false);
      this.status.show('Finding the steady cycle…');
      const { cycle: c } = await this.client.run({ kind: 'cycle', files: this.files(), fps: s.fps });
      if (!c.found) {
        this.cycleOut.textContent = `No seamless cycle: ${c.reason}. Exporting the marked span instead.`;
        this.cycleOut.dataset.found = 'false';
        this.status.show('');
        return;
      }
      if (c.to > this.trialEnd()) {
        this.form.lengthenTrial(c.to); // the loop ends after the trial shown: cover it
        await this.refresh();
      }
      this.setSpan(c.from, c.to, c);
      const { loop } = await this.table(this.form.settings(false));
      Object.assign(this.cycleOut.dataset, { found: 'true', loopMm: String(loop.position * 1e3), loopDeg: String(loop.angleDeg) });
      this.cycleOut.textContent = `Loop: ${c.cycles} control cycles (period ${c.period}), ${c.frames} frames from ${c.from.toFixed(3)} s; `
        + `loop error ${ms(loop.position)} mm, ${loop.angleDeg.toFixed(3)}°; travel ${loop.travel.toFixed(3)} m per loop`
        + (c.closingFps !== null ? `. No whole number of frames fits: the last frame is ${ms(c.mismatch)} ms off; ${+c.closingFps.toFixed(4)} fps closes it.` : '.');
      this.scrubber.frame = Math.round(c.from * s.fps);
      this.status.show('');
    } catch (e) {
      this.status.fail(e);
    }
  }

  private setLooping(on: boolean): void {
    this.looping = on;
    this.playLoop.textContent = on ? '■ Stop loop' : '▶ Play loop';
    this.playLoop.setAttribute('aria-pressed', String(on));
    if (on) void this.runLoop();
    else this.drawScrub(this.scrubber.frame);
  }

  private async runLoop(): Promise<void> {
    try {
      const s = this.form.settings(false);
      const { table } = await this.table(s);
      const drawer = new FrameDrawer(this.store.doc.creature, table, { ...PREVIEW, background: s.draw.background ?? '#ffffff' }, s.camera);
      const n = this.loopFrames(table), t0 = performance.now();
      const tick = (now: number) => {
        if (!this.looping) return;
        const k = Math.floor(((now - t0) / 1000) * s.fps) % n;
        drawer.drawFrame(this.g, k);
        this.view.dataset.loopFrame = String(k);
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    } catch (e) {
      this.setLooping(false);
      this.status.fail(e);
    }
  }
}
