// The Export button: the span (ExportTimeline) in the chosen format. A registry format (data or
// drawn) is sampled and encoded in the export worker, which posts the file back, so the page's
// thread only downloads it (the rasteriser of GIF and sprites is DOM-free TypeScript); a
// several-file format (the sprite sheet) downloads each part. Video is drawn and encoded in the
// video worker (video-client.ts).
import { EXPORT_FORMATS, type ExportFormat } from '../../export/registry.ts';
import { download } from '../app/dom.ts';
import type { Store } from '../app/store.ts';
import { JobFailed, type ExportClient } from './export-client.ts';
import type { Settings, SettingsForm } from './export-settings.ts';
import type { JobStatus } from './export-status.ts';
import { FrameDrawer } from './frame-draw.ts';
import type { ExportTimeline } from './timeline.ts';
import { VIDEO_CHOICES, type VideoChoice } from './video-choices.ts';

export const slug = (s: string) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'windup';
const ms = (s: number) => (s * 1e3).toFixed(2);
const kB = (n: number) => `${(n / 1024).toFixed(0)} kB`;
const size = (d: string | Uint8Array) => (typeof d === 'string' ? new TextEncoder().encode(d).length : d.length);

/** A video's 4:2:0 colour needs an even picture: an odd width or height is refused, naming it. */
export function videoSizeProblem(d: { width: number; height: number }): JobFailed | null {
  for (const field of ['width', 'height'] as const) {
    if (d[field] % 2 !== 0) return new JobFailed({ message: `${field}: a video needs an even number of pixels (4:2:0 colour; got ${d[field]})`, field });
  }
  return null;
}

export class Exporter {
  constructor(private readonly root: HTMLElement, private readonly store: Store, private readonly client: ExportClient,
    private readonly form: SettingsForm, private readonly timeline: ExportTimeline, private readonly status: JobStatus) {}

  /** The file's name without its extension: creature, span, fps, in place. */
  private base(s: Settings): string {
    const { from, to } = this.timeline.span;
    return `${slug(this.store.doc.creature.name)}-${from.toFixed(2)}-${to.toFixed(2)}s-${s.fps}fps${s.inPlace ? '-in-place' : ''}`;
  }

  run(): Promise<void> {
    return this.status.run(async (signal) => {
      const s = this.form.settings();
      const video = VIDEO_CHOICES.find((v) => v.id === s.format);
      if (video) await this.video(s, video, signal);
      else await this.file(s, EXPORT_FORMATS.get(s.format)!);
    });
  }

  private async file(s: Settings, format: ExportFormat): Promise<void> {
    this.status.show(`Making ${format.label}…`);
    const tl = this.timeline, base = this.base(s), loop = tl.cycle !== null;
    const r = await this.client.run({ kind: 'encode', files: tl.files(), span: { fps: s.fps, ...tl.span }, inPlace: s.inPlace, format: format.id, draw: s.draw, loop, base,
      meta: { creature: this.store.doc.creature.name, gait: 'windup app', inPlace: s.inPlace, cycle: tl.cycle } });
    const files = r.parts
      ? r.parts.map((p) => ({ name: base + p.suffix, blob: new Blob([p.data as BlobPart], { type: p.mime }), bytes: size(p.data) }))
      : [{ name: `${base}.${format.ext}`, blob: new Blob([r.data as BlobPart], { type: format.mime }), bytes: size(r.data) }];
    for (const f of files) download(f.name, f.blob);
    if (files.length > 1) this.status.showLinks(files);
    const shown = format.drawn && loop && r.frames > 1 ? r.frames - 1 : r.frames;
    this.status.show(`${format.label}: ${files.map((f) => `${f.name} (${kB(f.bytes)})`).join(' + ')}; ${r.frames} frames`
      + `${shown !== r.frames ? ` (${shown} shown: the loop's last frame is its first)` : ''}; loop error ${ms(r.loop.position)} mm, ${r.loop.angleDeg.toFixed(3)}°.`);
  }

  private async video(s: Settings, video: VideoChoice, signal: AbortSignal): Promise<void> {
    const odd = videoSizeProblem(s.draw);
    if (odd) throw odd;
    this.status.show('Sampling the span…');
    const { table } = await this.timeline.table(s);
    const draw = { ...s.draw, background: s.draw.background ?? '#ffffff' }; // video has no alpha
    const n = this.timeline.loopFrames(table), started = performance.now(), creature = this.store.doc.creature;
    const { encodeVideoOffThread } = await import('./video-client.ts');
    const job = { creature, table, draw, camera: s.camera, frames: n, fps: s.fps, choice: video.id };
    const bytes = await encodeVideoOffThread(job, () => new FrameDrawer(creature, table, draw, s.camera), (p) => {
      this.status.progress.value = p.done / p.total;
      this.status.show(`Encoding frame ${p.done} of ${p.total}…`);
    }, signal);
    const took = (performance.now() - started) / 1000;
    this.root.dataset.lastVideo = JSON.stringify({ frames: n, fps: s.fps, seconds: took, realTime: n / s.fps / took });
    download(`${this.base(s)}.${video.ext}`, new Blob([bytes as BlobPart], { type: video.mime }));
    this.status.show(`${video.label}: ${n} frames at ${s.fps} fps (${(n / s.fps).toFixed(3)} s), ${kB(bytes.length)}, encoded in ${took.toFixed(2)} s `
      + `(${(n / s.fps / took).toFixed(1)}× real time)${s.draw.background === null ? '; on white (video has no transparency)' : ''}.`);
  }
}
