// Files and sharing: export the gait and the creature as JSON, a share link carrying both in the
// URL fragment (kept up to date with every change), the live view as a PNG or a WebM video.
import { serialiseCreature, serialiseGait } from '../../formats/index.ts';
import { shareUrl } from '../../formats/share-link.ts';
import { download, h } from '../app/dom.ts';
import { withCreature } from './fit-gait.ts';
import type { OptimiseSettings } from '../optimise/optimise-panel.ts';
import type { AppContext } from '../app/context.ts';

const slug = (s: string) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'windup';

export function initFilesPanel(root: HTMLElement, ctx: AppContext, settings: OptimiseSettings): void {
  const { store, live, errors } = ctx;
  const btn = (text: string, fn: () => void, attrs: Record<string, string> = {}) => {
    const b = h('button', { type: 'button', text, ...attrs });
    b.addEventListener('click', fn);
    return b;
  };
  const link = h('a', { 'data-testid': 'share-link', href: '#', class: 'share-link', target: '_blank', rel: 'noopener' }, 'Share link');
  const linkText = h('input', { type: 'text', readonly: true, 'aria-label': 'Share URL', class: 'share-url' });
  const copy = btn('Copy', async () => {
    try {
      await navigator.clipboard.writeText(link.href);
      copy.textContent = 'Copied';
    } catch {
      linkText.select(); // clipboard refused (no permission): leave it selected for ctrl-c
    }
    setTimeout(() => (copy.textContent = 'Copy'), 1500);
  });
  const record = btn('Record WebM', () => toggleRecording(), { 'data-testid': 'record' });
  // Rows that messages are shown beside: a share link that cannot be made, a video that cannot be recorded.
  const shareRow = h('div', { class: 'row' }, link, linkText, copy);
  const liveRow = h('div', { class: 'row' },
    btn('Snapshot PNG', () => live.canvas.toBlob((b) => b && download(`${slug(store.doc.creature.name)}.png`, b))),
    record);
  root.append(
    h('h2', { text: 'Files & sharing' }),
    h('h3', { text: 'Export' }),
    h('div', { class: 'row' },
      btn('Gait JSON', () => download(`${slug(store.doc.creature.name)}-gait.json`, serialiseGait(store.doc.gait))),
      btn('Gait + creature JSON', () => download(`${slug(store.doc.creature.name)}-gait-with-creature.json`, serialiseGait(withCreature(store.doc.gait, store.doc.creature)))),
      btn('Creature JSON', () => download(`${slug(store.doc.creature.name)}.json`, serialiseCreature(store.doc.creature)))),
    h('p', { class: 'hint', text: 'Load files back with “Load a creature or gait file” in the Creature panel.' }),
    h('h3', { text: 'Share' }),
    h('p', { class: 'hint', text: 'The link carries the creature, the gait and the optimiser settings (seed included), compressed in the URL; opening it restores exactly this state.' }),
    shareRow,
    h('h3', { text: 'Live view' }),
    liveRow);

  let version = 0;
  const update = async () => {
    const mine = ++version;
    try {
      const url = await shareUrl(location.href, { creature: store.doc.creature, gait: store.doc.gait, settings: settings.get() });
      if (mine !== version) return;
      link.href = url;
      linkText.value = url;
      errors.clear('share link');
    } catch (e) {
      if (mine === version) errors.show('share link', (e as Error).message, shareRow);
    }
  };
  store.subscribe(() => void update());
  settings.onChange(() => void update());
  void update();

  let recorder: MediaRecorder | null = null;
  function toggleRecording(): void {
    if (recorder) { recorder.stop(); return; }
    if (typeof MediaRecorder === 'undefined' || !live.canvas.captureStream) { errors.show('video', 'this browser cannot record a canvas (no MediaRecorder)', liveRow); return; }
    const type = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((t) => MediaRecorder.isTypeSupported(t));
    if (!type) { errors.show('video', 'this browser cannot record WebM', liveRow); return; }
    const chunks: Blob[] = [];
    const r = new MediaRecorder(live.canvas.captureStream(30), { mimeType: type });
    r.ondataavailable = (e) => e.data.size && chunks.push(e.data);
    r.onstop = () => {
      recorder = null;
      record.textContent = 'Record WebM';
      record.setAttribute('aria-pressed', 'false');
      download(`${slug(store.doc.creature.name)}.webm`, new Blob(chunks, { type: 'video/webm' }));
    };
    r.start(250);
    recorder = r;
    record.textContent = '■ Stop recording';
    record.setAttribute('aria-pressed', 'true');
  }
}
