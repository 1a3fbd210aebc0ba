// The Export panel (issue 11, "In the app"): a scrubber over the sampled trial, in/out marks or one
// seamless cycle, a loop preview, the formats of src/export/registry.ts plus video at an exact frame
// rate, and the strobe / film strip as SVG and PNG. Every frame comes from sampleFrames (the
// deterministic core, in the export worker), never from the screen, so a CSV made here equals the
// CLI's byte for byte. The live view's real-time recording stays in Files & sharing ("record what
// I see"), reachable from here.
import type { CycleResult, LoopError } from '../../export/cycle.ts';
import type { FrameSpan, FrameTable } from '../../export/frames.ts';
import { EXPORT_FORMATS } from '../../export/registry.ts';
import { strobeSpan } from '../../export/strobe.ts';
import { MIN_STROBE_INTERVAL } from '../../limits.ts';
import { download, h } from '../app/dom.ts';
import type { Doc, Store } from '../app/store.ts';
import { ExportClient, JobFailed } from './export-client.ts';
import type { Files } from './export-jobs.ts';
import { SettingsForm, type Settings } from './export-settings.ts';
import { FrameDrawer } from './frame-draw.ts';
import { Scrubber } from './scrubber.ts';
import { svgToPng } from './strobe-image.ts';
import { VIDEO_CHOICES } from './video-choices.ts';
import './export.css';

const PREVIEW = { width: 480, height: 270 }; // px, the preview canvas
const slug = (s: string) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'windup';
const ms = (s: number) => (s * 1e3).toFixed(2);

export function initExportPanel(root: HTMLElement, ctx: { store: Store }): void {
  const client = new ExportClient();
  const form = new SettingsForm();
  const view = h('canvas', { width: PREVIEW.width, height: PREVIEW.height, class: 'export-view', 'data-testid': 'export-view', tabindex: 0,
    'aria-label': 'Export preview: the frame at the scrubber, or the span playing in a loop (←/→ step one frame)' });
  const g = view.getContext('2d')!;
  const button = (text: string, testid: string, fn: () => void, title = '') => {
    const b = h('button', { type: 'button', text, 'data-testid': testid, title: title || undefined });
    b.addEventListener('click', fn);
    return b;
  };
  const spanOut = h('p', { class: 'export-span', 'data-testid': 'export-span' });
  const cycleOut = h('p', { class: 'hint', 'data-testid': 'export-cycle-status' });
  const status = h('p', { class: 'export-status', role: 'status', 'data-testid': 'export-status' });
  const progress = h('progress', { max: 1, value: 0, 'data-testid': 'export-progress', 'aria-label': 'Export progress' });
  const strobeImg = h('img', { class: 'export-strobe-img', alt: 'The last strobe exported', 'data-testid': 'export-strobe-preview', hidden: true });
  const playLoop = button('▶ Play loop', 'export-play-loop', () => setLooping(!looping), 'Play the span over and over in the preview');
  const cancel = button('Cancel', 'export-cancel', () => abort?.abort());
  cancel.disabled = true;
  const scrubber = new Scrubber({
    scrub: (k) => { setLooping(false); drawScrub(k); },
    markIn: (k) => setSpan(k / shownFps(), Math.max(span.to, k / shownFps()), null),
    markOut: (k) => setSpan(Math.min(span.from, k / shownFps()), k / shownFps(), null),
  }, [view]);
  const record = button('Record what I see (real time)', 'export-record-live', () => document.querySelector<HTMLButtonElement>('[data-testid="record"]')?.click(),
    'A WebM of the live view as it plays, pushes and live edits included (Files & sharing → Record WebM); not frame-exact');
  root.append(
    h('h2', { text: 'Export' }),
    h('p', { class: 'hint', text: 'Frames come from the simulation at an exact frame rate, not from the screen: the same bytes as windup export.' }),
    view,
    scrubber.el,
    h('div', { class: 'row' },
      button('Loop one cycle', 'export-cycle', () => void loopCycle(), 'Find the steady cycle (period detection) and span a whole number of frames'),
      button('Whole trial', 'export-span-all', () => setSpan(0, trialEnd(), null)),
      playLoop),
    spanOut, cycleOut,
    form.el,
    h('div', { class: 'row' }, button('Export', 'export-download', () => void exportFile()), cancel, progress),
    status,
    h('h3', { text: 'Strobe / film strip' }),
    h('p', { class: 'hint', text: 'Copies of the creature along its path from the span\'s start, the interval apart (blank: spread over the span), as in the paper\'s Figs. 9–10.' }),
    form.strobeEl,
    h('div', { class: 'row' }, button('Strobe SVG', 'export-strobe-svg', () => void strobe('svg')), button('Strobe PNG', 'export-strobe-png', () => void strobe('png'))),
    strobeImg,
    h('h3', { text: 'Record what I see' }),
    h('div', { class: 'row' }, record));

  let timeline: { table: FrameTable; drawer: FrameDrawer; doc: Doc } | null = null;
  let span = { from: 0, to: 4 };
  let cycle: CycleResult | null = null; // the cycle the span is, if it is one
  let spanCache: { key: string; table: FrameTable; loop: LoopError } | null = null;
  let abort: AbortController | null = null;
  let looping = false;
  let dirty = true;

  /** The timeline's frame rate (the marks are its frames), whatever the fps field says now. */
  const shownFps = () => timeline?.table.fps ?? 30;
  const files = (): Files => ({ creature: ctx.store.doc.creature, gait: ctx.store.doc.gait });
  const settings = (): Settings => {
    const r = form.read();
    if (!r.ok) throw new JobFailed({ message: r.message, field: r.field });
    return r.value;
  };
  const trialEnd = () => (timeline ? (timeline.table.count - 1) / timeline.table.fps : settings().seconds);
  const show = (text: string, error = false) => {
    status.textContent = text;
    status.classList.toggle('error', error);
  };
  const fail = (e: unknown) => {
    const d = e instanceof JobFailed ? e.detail : { message: e instanceof Error ? e.message : String(e), field: null };
    show(d.message === 'cancelled' ? 'Cancelled.' : `${d.field && !d.message.startsWith(d.field) ? `${d.field}: ` : ''}${d.message}`, d.message !== 'cancelled');
  };

  function setSpan(from: number, to: number, c: CycleResult | null): void {
    span = { from, to };
    cycle = c;
    spanCache = null;
    if (!c) cycleOut.textContent = '';
    renderSpan();
  }

  function renderSpan(): void {
    let fps = 30, frames = 0, inPlace = false;
    try {
      const s = settings();
      fps = s.fps;
      inPlace = s.inPlace;
      frames = Math.floor((span.to - span.from) * fps + 1e-9) + 1;
    } catch { /* shown on export */ }
    Object.assign(spanOut.dataset, { from: String(span.from), to: String(span.to), fps: String(fps), frames: String(frames), inPlace: String(inPlace), cycle: String(!!cycle) });
    spanOut.textContent = `in ${span.from.toFixed(3)} s → out ${span.to.toFixed(3)} s · ${frames} frames at ${fps} fps${cycle ? ` (a loop: the last frame is the first again, so a video has ${frames - 1})` : ''}`;
    scrubber.showSpan(span.from, span.to);
  }

  async function refreshTimeline(): Promise<void> {
    dirty = false;
    try {
      const s = settings();
      const doc = ctx.store.doc;
      const { table } = await client.run({ kind: 'timeline', files: files(), fps: s.fps, seconds: s.seconds });
      if (doc !== ctx.store.doc) return;
      timeline = { table, drawer: new FrameDrawer(doc.creature, table, { ...PREVIEW, background: s.draw.background ?? '#ffffff' }, 'follow'), doc };
      scrubber.setTimeline(table.count, s.fps);
      if (span.to > trialEnd() + 1e-9 && !cycle) setSpan(Math.min(span.from, trialEnd()), trialEnd(), null);
      renderSpan();
    } catch (e) {
      fail(e);
    }
  }

  function drawScrub(k: number): void {
    if (!timeline || k >= timeline.table.count) return;
    timeline.drawer.drawFrame(g, k);
  }

  /** The span's table (sampled in the worker once per span and settings). */
  async function spanTable(s: Settings): Promise<{ table: FrameTable; loop: LoopError; frameSpan: FrameSpan }> {
    const frameSpan = { fps: s.fps, from: span.from, to: span.to };
    const key = JSON.stringify([frameSpan, s.inPlace]); // a new document clears the cache (subscribe below)
    if (!spanCache || spanCache.key !== key) {
      const r = await client.run({ kind: 'span', files: files(), span: frameSpan, inPlace: s.inPlace });
      spanCache = { key, table: r.table, loop: r.loop };
    }
    return { ...spanCache, frameSpan };
  }

  /** Frames a looping player shows: a cycle's last frame is its first again. */
  const loopFrames = (t: FrameTable) => (cycle && t.count > 1 ? t.count - 1 : t.count);

  async function loopCycle(): Promise<void> {
    try {
      const s = settings();
      show('Finding the steady cycle…');
      const { cycle: c } = await client.run({ kind: 'cycle', files: files(), fps: s.fps });
      if (!c.found) {
        cycleOut.textContent = `No seamless cycle: ${c.reason}. Exporting the marked span instead.`;
        cycleOut.dataset.found = 'false';
        show('');
        return;
      }
      if (c.to > trialEnd()) {
        // The loop ends after the trial shown: lengthen the timeline to cover it.
        (root.querySelector('[data-testid="export-seconds"]') as HTMLInputElement).value = String(Math.ceil(c.to * 10) / 10);
        await refreshTimeline();
      }
      setSpan(c.from, c.to, c);
      const { loop } = await spanTable(settings());
      cycleOut.dataset.found = 'true';
      cycleOut.dataset.loopMm = String(loop.position * 1e3);
      cycleOut.dataset.loopDeg = String(loop.angleDeg);
      cycleOut.textContent = `Loop: ${c.cycles} control cycles (period ${c.period}), ${c.frames} frames from ${c.from.toFixed(3)} s; `
        + `loop error ${ms(loop.position)} mm, ${loop.angleDeg.toFixed(3)}°; travel ${loop.travel.toFixed(3)} m per loop`
        + (c.closingFps !== null ? `. No whole number of frames fits: the last frame is ${ms(c.mismatch)} ms off; ${+c.closingFps.toFixed(4)} fps closes it.` : '.');
      scrubber.frame = Math.round(c.from * s.fps);
      show('');
    } catch (e) {
      fail(e);
    }
  }

  function setLooping(on: boolean): void {
    looping = on;
    playLoop.textContent = on ? '■ Stop loop' : '▶ Play loop';
    playLoop.setAttribute('aria-pressed', String(on));
    if (on) void runLoop();
    else drawScrub(scrubber.frame);
  }

  async function runLoop(): Promise<void> {
    try {
      const s = settings();
      const { table } = await spanTable(s);
      const drawer = new FrameDrawer(ctx.store.doc.creature, table, { ...PREVIEW, background: s.draw.background ?? '#ffffff' }, s.camera);
      const n = loopFrames(table), t0 = performance.now();
      const tick = (now: number) => {
        if (!looping) return;
        const k = Math.floor(((now - t0) / 1000) * s.fps) % n;
        drawer.drawFrame(g, k);
        view.dataset.loopFrame = String(k);
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    } catch (e) {
      setLooping(false);
      fail(e);
    }
  }

  function begin(): AbortSignal {
    abort?.abort();
    abort = new AbortController();
    abort.signal.addEventListener('abort', () => client.cancel());
    cancel.disabled = false;
    progress.value = 0;
    return abort.signal;
  }
  function end(): void {
    abort = null;
    cancel.disabled = true;
  }
  const name = (ext: string, s: Settings) => `${slug(ctx.store.doc.creature.name)}-${span.from.toFixed(2)}-${span.to.toFixed(2)}s-${s.fps}fps${s.inPlace ? '-in-place' : ''}.${ext}`;

  async function exportFile(): Promise<void> {
    const signal = begin();
    try {
      const s = settings();
      const video = VIDEO_CHOICES.find((v) => v.id === s.format);
      if (video) {
        show('Sampling the span…');
        const { table } = await spanTable(s);
        const draw = { ...s.draw, background: s.draw.background ?? '#ffffff' }; // video has no alpha
        const n = loopFrames(table), started = performance.now(), creature = ctx.store.doc.creature;
        const { encodeVideoOffThread } = await import('./video-client.ts');
        const job = { creature, table, draw, camera: s.camera, frames: n, fps: s.fps, choice: video.id };
        const bytes = await encodeVideoOffThread(job, () => new FrameDrawer(creature, table, draw, s.camera), (p) => {
          progress.value = p.done / p.total;
          status.textContent = `Encoding frame ${p.done} of ${p.total}…`;
        }, signal);
        const took = (performance.now() - started) / 1000;
        root.dataset.lastVideo = JSON.stringify({ frames: n, fps: s.fps, seconds: took, realTime: n / s.fps / took });
        download(name(video.ext, s), new Blob([bytes as BlobPart], { type: video.mime }));
        show(`${video.label}: ${n} frames at ${s.fps} fps (${(n / s.fps).toFixed(3)} s), ${(bytes.length / 1024).toFixed(0)} kB, encoded in ${took.toFixed(2)} s (${(n / s.fps / took).toFixed(1)}× real time)${s.draw.background === null ? '; on white (video has no transparency)' : ''}.`);
      } else {
        const format = EXPORT_FORMATS.get(s.format)!;
        show(`Making ${format.label}…`);
        const r = await client.run({ kind: 'encode', files: files(), span: { fps: s.fps, from: span.from, to: span.to }, inPlace: s.inPlace, format: format.id, draw: s.draw,
          meta: { creature: ctx.store.doc.creature.name, gait: 'windup app', inPlace: s.inPlace, cycle } });
        download(name(format.ext, s), new Blob([r.data as BlobPart], { type: format.mime }));
        show(`${format.label}: ${r.frames} frames; loop error ${ms(r.loop.position)} mm, ${r.loop.angleDeg.toFixed(3)}°.`);
      }
      progress.value = 1;
    } catch (e) {
      fail(e);
    } finally {
      end();
    }
  }

  async function strobe(kind: 'svg' | 'png'): Promise<void> {
    begin();
    try {
      const s = settings();
      const interval = s.strobeInterval ?? Math.max(MIN_STROBE_INTERVAL, (span.to - span.from) / Math.max(1, s.strobeCount - 1));
      const frameSpan = strobeSpan(span.from, { count: s.strobeCount, interval });
      show('Drawing the strobe…');
      const r = await client.run({ kind: 'encode', files: files(), span: frameSpan, inPlace: s.inPlace, format: 'strobe-svg', draw: s.draw, meta: {} });
      const svg = r.data as string;
      const png = await svgToPng(svg, s.draw.width, s.draw.height);
      if (strobeImg.src) URL.revokeObjectURL(strobeImg.src);
      strobeImg.src = URL.createObjectURL(png);
      strobeImg.hidden = false;
      const file = `${slug(ctx.store.doc.creature.name)}-strobe-${s.strobeCount}x${+interval.toFixed(4)}s.${kind}`;
      download(file, kind === 'svg' ? new Blob([svg], { type: 'image/svg+xml' }) : png);
      show(`Strobe: ${r.frames} copies ${+interval.toFixed(4)} s apart from ${span.from.toFixed(3)} s.`);
      progress.value = 1;
    } catch (e) {
      fail(e);
    } finally {
      end();
    }
  }

  form.onChange((key) => {
    spanCache = null;
    if (key === 'fps' || key === 'seconds' || key === 'background') void refreshTimeline();
    else if (key === 'width' || key === 'height') void markVideo();
    if (key === 'fps' && cycle) setSpan(span.from, span.to, null); // a cycle's frame count is for its fps
    renderSpan();
  });
  async function markVideo(): Promise<void> {
    const r = form.read();
    if (!r.ok) return;
    const { videoSupport } = await import('./video.ts');
    form.markVideo(await videoSupport(r.value.draw.width, r.value.draw.height));
  }
  ctx.store.subscribe(() => {
    timeline = null;
    setSpan(0, span.to, null);
    cycleOut.textContent = '';
    dirty = true;
    if (!root.hidden) void refreshTimeline();
  });
  // Sampled when first shown (and after a change while hidden), not at start-up.
  let asked = false;
  const shown = () => {
    if (root.hidden) return;
    if (dirty) void refreshTimeline();
    if (!asked) void markVideo();
    asked = true;
  };
  new MutationObserver(shown).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  shown();
  renderSpan();
}
