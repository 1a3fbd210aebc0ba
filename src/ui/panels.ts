// Start-up (share link, else autosave, else the first shipped creature) and the side panels.
import { decodeShare } from '../formats/share-link.ts';
import { loadSession, saveSession } from './autosave.ts';
import { initAnalysisPanel } from './analysis-panel.ts';
import { initCreaturePanel } from './creature-panel.ts';
import type { ErrorBox } from './errors.ts';
import { initFilesPanel } from './files-panel.ts';
import type { LiveView } from './live-view.ts';
import { initOptimisePanel, type OptimiseSettings } from './optimise-panel.ts';
import type { PoseEditor } from './pose-editor.ts';
import { loadEntry, type Entry } from './shipped.ts';
import type { Doc, Store } from './store.ts';
import { onUiChange, readUi } from './ui-state.ts';
import type { Verdicts } from './verdicts.ts';

export interface AppContext {
  store: Store;
  live: LiveView;
  errors: ErrorBox;
  entries: Entry[];
  editor: PoseEditor;
  verdicts: Verdicts; // trust verdicts in Web Workers, shared by the editor and the optimiser
}

export interface Startup {
  doc: Doc;
  from: 'link' | 'autosave' | 'shipped';
  settings?: Record<string, unknown>; // optimiser settings carried by a link or the autosave
  ui?: Record<string, unknown>; // view settings kept by the autosave
}

export async function startupDoc(entries: Entry[], errors: ErrorBox): Promise<Startup> {
  if (location.hash.length > 1) {
    const shared = await decodeShare(location.hash);
    if (shared.ok) {
      // The link has done its job; from now on the autosave holds the work.
      history.replaceState(null, '', location.pathname + location.search);
      return { doc: { creature: shared.value.creature, gait: shared.value.gait }, from: 'link', settings: shared.value.settings };
    }
    errors.show('share link (not opened; your previous work is kept)', shared.errors);
    // Reported once: a reload or the next autosave must not meet the bad fragment again.
    history.replaceState(null, '', location.pathname + location.search);
  }
  const saved = loadSession(localStorage);
  if (saved?.ok) return { doc: { creature: saved.value.state.creature, gait: saved.value.state.gait }, from: 'autosave', settings: saved.value.state.settings, ui: saved.value.ui };
  if (saved && !saved.ok) errors.show('autosave (not restored)', saved.errors);
  return { doc: await loadEntry(entries[0]), from: 'shipped' };
}

/** Saves the session on every change; a failure to save is shown, never thrown. */
function bindAutosave(ctx: AppContext, settings: OptimiseSettings): void {
  const save = () => {
    const doc = ctx.store.doc;
    const r = saveSession(localStorage, { creature: doc.creature, gait: doc.gait, settings: settings.get() }, readUi());
    if (r.ok) {
      ctx.errors.clear('autosave');
      ctx.errors.clear('autosave (not restored)'); // the damaged entry has just been replaced
    }
    else ctx.errors.show('autosave', r.error);
  };
  ctx.store.subscribe(save);
  settings.onChange(save);
  onUiChange(save);
}

export function initPanels(ctx: AppContext, startSettings?: Record<string, unknown>): void {
  const settings = initOptimisePanel(document.getElementById('panel-optimise')!, ctx);
  if (startSettings) settings.set(startSettings);
  bindAutosave(ctx, settings);
  initCreaturePanel(document.getElementById('panel-creature')!, ctx);
  initFilesPanel(document.getElementById('panel-files')!, ctx, settings);
  initAnalysisPanel(document.getElementById('panel-analysis')!, ctx);
}
