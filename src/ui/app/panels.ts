// Start-up (the saved session, else the first shipped creature; a share link opened over it) and the side panels.
import { decodeShare } from '../../formats/share-link.ts';
import { titleOf } from '../sessions/autosave.ts';
import { initAnalysisPanel } from '../analysis/analysis-panel.ts';
import { initBuildPanel } from '../build/build-panel.ts';
import { initExportPanel } from '../export/export-panel.ts';
import { initCreaturePanel } from '../creature/creature-panel.ts';
import { initFilesPanel } from '../files/files-panel.ts';
import { initOptimisePanel, type OptimiseSettings } from '../optimise/optimise-panel.ts';
import { loadEntry, type Entry } from '../files/shipped.ts';
import type { Doc } from './store.ts';
import { onUiChange, readUi } from './ui-state.ts';
import type { SessionManager, Started } from '../sessions/session-manager.ts';
import { docOf, initSessionsList, Notices, reportKept, restoreInto } from '../sessions/sessions-ui.ts';
import { AUTOSAVE_DELAY_MS } from '../../limits.ts';
import type { AppContext } from './context.ts';
import type { ErrorBox } from './errors.ts';

export interface Startup {
  doc: Doc;
  from: 'autosave' | 'shipped';
  settings?: Record<string, unknown>; // optimiser settings kept by the autosave
  ui?: Record<string, unknown>; // view settings kept by the autosave
  /** A valid share link in the URL: opened over `doc` as one undoable step, into a new session. */
  link?: { doc: Doc; settings?: Record<string, unknown> };
  kept: Started['kept']; // saved entries kept aside, to report
  title?: string; // the restored session's title
}

/**
 * Start-up: the saved session this tab takes (see SessionManager), else the first shipped
 * creature; a share link in the URL is decoded here and opened over it by `openLink`, so that
 * the saved session survives the link. A bad link is reported and taken off the URL; it changes
 * nothing stored.
 */
export async function startupDoc(entries: Entry[], errors: ErrorBox, sessions: SessionManager): Promise<Startup> {
  let link: Startup['link'];
  if (location.hash.length > 1) {
    const shared = await decodeShare(location.hash);
    if (shared.ok) link = { doc: { creature: shared.value.creature, gait: shared.value.gait }, settings: shared.value.settings };
    else errors.show('share link (not opened; your previous work is kept)', shared.errors);
    // The link has done its job (or been reported): a reload must not meet it again.
    history.replaceState(null, '', location.pathname + location.search);
  }
  const started = await sessions.start();
  const r = started.restored;
  if (r) return { doc: docOf(r), from: 'autosave', settings: r.state.settings, ui: r.ui, link, kept: started.kept, title: r.title };
  return { doc: await loadEntry(entries[0]), from: 'shipped', link, kept: started.kept };
}

/**
 * The session's title: "Luxo · hop (edited)", from the creature and the Gait menu's label. Where
 * the menu cannot name the gait (after a reload it may only know "custom"), the previous title of
 * the same creature stays.
 */
function sessionTitle(doc: Doc, previous: string | undefined): string {
  const menu = document.getElementById('gait-select') as HTMLSelectElement | null;
  const label = menu?.selectedOptions[0]?.textContent?.trim() || 'gait';
  if (/^(custom|other gait|shipped gaits…|\(none shipped\)|gait)$/.test(label) && previous?.startsWith(`${doc.creature.name} · `)) return previous;
  const prefix = doc.creature.name.toLowerCase() + '-';
  const gait = (label.startsWith(prefix) ? label.slice(prefix.length) : label).replace(/ \(modified\)$/, ' (edited)');
  return titleOf({ creature: doc.creature, gait: doc.gait }, gait);
}

/**
 * Saves the session shortly after every change (coalesced, so that dragging a slider does not
 * serialise the document per frame) and at once when the page is hidden. A failure is shown once,
 * never thrown.
 */
function bindAutosave(ctx: AppContext, settings: OptimiseSettings, sessions: SessionManager, title: string | undefined, onSaved: () => void): { save(): void; retitle(t: string): void } {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let shown = '';
  const save = () => {
    if (timer) clearTimeout(timer);
    timer = null;
    const doc = ctx.store.doc;
    title = sessionTitle(doc, title);
    const r = sessions.save(title, { creature: doc.creature, gait: doc.gait, settings: settings.get() }, readUi());
    if (r.ok) {
      if (shown) ctx.errors.clear('autosave');
      shown = '';
      onSaved();
    } else if (r.error !== shown) {
      shown = r.error;
      ctx.errors.show('autosave', r.error);
    }
  };
  const later = () => {
    if (timer) clearTimeout(timer);
    timer = setTimeout(save, AUTOSAVE_DELAY_MS);
  };
  ctx.store.subscribe(later);
  settings.onChange(later);
  onUiChange(later);
  const flush = () => { if (timer) save(); };
  addEventListener('pagehide', () => { flush(); sessions.peers.leave(); });
  addEventListener('pageshow', (e) => { if (e.persisted) sessions.peers.rejoin(); });
  document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
  return { save, retitle: (t) => (title = t) };
}

export function initPanels(ctx: AppContext, start: Startup, sessions: SessionManager): void {
  const settings = initOptimisePanel(document.getElementById('panel-optimise')!, ctx);
  if (start.settings) settings.set(start.settings);
  initCreaturePanel(document.getElementById('panel-creature')!, ctx);
  const files = document.getElementById('panel-files')!;
  initFilesPanel(files, ctx, settings);
  initAnalysisPanel(document.getElementById('panel-analysis')!, ctx);
  initBuildPanel(document.getElementById('panel-build')!, ctx, settings);
  initExportPanel(document.getElementById('panel-export')!, ctx);

  // The autosave's notices sit under the error box (index.html is not ours to change).
  const notices = new Notices();
  document.getElementById('errors')!.after(notices.el);
  const list = initSessionsList(files, sessions, (s) => {
    autosave.retitle(s.title);
    restoreInto(ctx.store, s);
    if (s.state.settings) settings.set(s.state.settings);
  });
  sessions.onListChange = () => list.render();
  const tellOtherTab = () => notices.show('tabs', 'Another Windup tab is open; this tab saves as a separate session.');
  sessions.onPeer = tellOtherTab;
  if (sessions.peers.peers.size > 0) tellOtherTab();
  reportKept(notices, sessions, start.kept);
  addEventListener('storage', (e) => { if (e.key === null || e.key.startsWith('windup.session.')) list.render(); });

  const autosave = bindAutosave(ctx, settings, sessions, start.title, () => list.render());
  if (start.link) {
    // The link is a new session; the one restored stays as it was, and Undo goes back to it.
    sessions.moveToNew();
    autosave.retitle(`${start.link.doc.creature.name} · from a share link`);
    ctx.store.replace(start.link.doc, 'open share link');
    if (start.link.settings) settings.set(start.link.settings);
    autosave.save();
  }
}
