// The Export panel (issue 11, "In the app"): a scrubber over the sampled trial, in/out marks or one
// seamless cycle, a loop preview (timeline.ts); the settings and the formats of
// src/export/registry.ts plus video at an exact frame rate (export-settings.ts, exporter.ts); the
// strobe / film strip as SVG and PNG (strobe-section.ts). Every frame comes from sampleFrames (the
// deterministic core, in the export worker), never from the screen, so a file made here equals the
// CLI's byte for byte. The live view's real-time recording stays in Files & sharing ("record what
// I see"), reachable from here. This file only builds the parts and wires them together.
import { h } from '../app/dom.ts';
import type { Store } from '../app/store.ts';
import { ExportClient } from './export-client.ts';
import { SettingsForm } from './export-settings.ts';
import { button, JobStatus } from './export-status.ts';
import { Exporter } from './exporter.ts';
import { StrobeSection } from './strobe-section.ts';
import { ExportTimeline } from './timeline.ts';
import './export.css';

export function initExportPanel(root: HTMLElement, ctx: { store: Store }): void {
  const client = new ExportClient();
  const form = new SettingsForm();
  const status = new JobStatus(client);
  const timeline = new ExportTimeline(ctx.store, client, form, status);
  const exporter = new Exporter(root, ctx.store, client, form, timeline, status);
  const strobe = new StrobeSection(ctx.store, client, form, timeline, status);
  const record = button('Record what I see (real time)', 'export-record-live', () => document.querySelector<HTMLButtonElement>('[data-testid="record"]')?.click(),
    'A WebM of the live view as it plays, pushes and live edits included (Files & sharing → Record WebM); not frame-exact');
  root.append(
    h('h2', { text: 'Export' }),
    h('p', { class: 'hint', text: 'Frames come from the simulation at an exact frame rate, not from the screen: the same bytes as windup export.' }),
    timeline.el,
    form.el,
    h('div', { class: 'row' }, button('Export', 'export-download', () => void exporter.run()), status.cancel, status.progress),
    status.line, status.links,
    strobe.el,
    h('h3', { text: 'Record what I see' }),
    h('div', { class: 'row' }, record));

  // Which video codecs this browser encodes at the picture's size (rounded to even: an odd size is
  // refused on export with its own message, not shown as a codec missing).
  const markVideo = async () => {
    const r = form.read(true);
    if (!r.ok) return;
    const even = (n: number) => Math.max(2, n - (n % 2));
    const { videoSupport } = await import('./video.ts');
    form.markVideo(await videoSupport(even(r.value.draw.width), even(r.value.draw.height)));
  };
  form.onChange((key) => {
    timeline.settingsChanged(key);
    if (key === 'width' || key === 'height') void markVideo();
  });
  ctx.store.subscribe(() => timeline.docChanged(!root.hidden));
  // Sampled when first shown (and after a change while hidden), not at start-up.
  let asked = false;
  const shown = () => {
    if (root.hidden) return;
    if (timeline.dirty) void timeline.refresh();
    if (!asked) void markVideo();
    asked = true;
  };
  new MutationObserver(shown).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  shown();
  timeline.render();
}
