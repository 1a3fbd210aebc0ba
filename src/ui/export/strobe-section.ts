// The strobe / film strip (the paper's Figs. 9–10 as a picture): k copies of the creature from the
// span's start, the interval apart, made by the core's strobe SVG in the export worker. The PNG is
// that SVG drawn by the browser at the picture's size (strobe-image.ts), so the two are one picture.
import { strobeSpan } from '../../export/strobe.ts';
import { MIN_STROBE_INTERVAL } from '../../limits.ts';
import { download, h } from '../app/dom.ts';
import type { Store } from '../app/store.ts';
import type { ExportClient } from './export-client.ts';
import type { SettingsForm } from './export-settings.ts';
import { button, type JobStatus } from './export-status.ts';
import { slug } from './exporter.ts';
import { svgToPng } from './strobe-image.ts';
import type { ExportTimeline } from './timeline.ts';

export class StrobeSection {
  readonly el: HTMLElement;
  private readonly img: HTMLImageElement;

  constructor(private readonly store: Store, private readonly client: ExportClient, private readonly form: SettingsForm,
    private readonly timeline: ExportTimeline, private readonly status: JobStatus) {
    this.img = h('img', { class: 'export-strobe-img', alt: 'The last strobe exported', 'data-testid': 'export-strobe-preview', hidden: true });
    this.el = h('div', { class: 'export-strobe' },
      h('h3', { text: 'Strobe / film strip' }),
      h('p', { class: 'hint', text: 'Copies of the creature along its path from the span\'s start, the interval apart (blank: spread over the span), as in the paper\'s Figs. 9–10. Drawn at the picture\'s size and background.' }),
      form.strobeEl,
      h('div', { class: 'row' }, button('Strobe SVG', 'export-strobe-svg', () => void this.make('svg')), button('Strobe PNG', 'export-strobe-png', () => void this.make('png'))),
      this.img);
  }

  make(kind: 'svg' | 'png'): Promise<void> {
    return this.status.run(async () => {
      const s = this.form.settings(true), { from, to } = this.timeline.span;
      const interval = s.strobeInterval ?? Math.max(MIN_STROBE_INTERVAL, (to - from) / Math.max(1, s.strobeCount - 1));
      const frameSpan = strobeSpan(from, { count: s.strobeCount, interval });
      this.status.show('Drawing the strobe…');
      const r = await this.client.run({ kind: 'encode', files: this.timeline.files(), span: frameSpan, inPlace: s.inPlace, format: 'strobe-svg', draw: s.draw, meta: {}, loop: false, base: 'strobe' });
      const svg = r.data as string;
      const png = await svgToPng(svg, s.draw.width, s.draw.height);
      if (this.img.src) URL.revokeObjectURL(this.img.src);
      this.img.src = URL.createObjectURL(png);
      this.img.hidden = false;
      const file = `${slug(this.store.doc.creature.name)}-strobe-${s.strobeCount}x${+interval.toFixed(4)}s.${kind}`;
      download(file, kind === 'svg' ? new Blob([svg], { type: 'image/svg+xml' }) : png);
      this.status.show(`Strobe: ${r.frames} copies ${+interval.toFixed(4)} s apart from ${from.toFixed(3)} s.`);
    });
  }
}
