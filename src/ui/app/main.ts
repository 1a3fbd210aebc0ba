// The app: one store (creature + gait, undoable), the live view, the pose-graph editor and the
// side panels (optimise, creature, files), wired together. Start-up: the autosaved session this tab
// takes (else the first shipped creature), then a share link in the URL opened over it, undoably.
import type { EvalJob, EvalResult } from '../../search/evaluation.ts';
import type { PoolOptions } from '../../search/pool.ts';
import { createWebPool } from '../../search/web-pool.ts';
import { modifyAndTest, type ModifySettings } from '../../search/modify-and-test.ts';
import { makeSpace } from '../../search/space.ts';
import { compile } from '../../sim/index.ts';
import { byId } from './dom.ts';
import { ErrorBox } from './errors.ts';
import { GaitMenu } from './gait-menu.ts';
import { LiveView } from '../view/live-view.ts';
import { PoseEditor } from '../editor/pose-editor.ts';
import { entryLabel, loadEntry, loadManifest, loadShippedGait, type Entry } from '../files/shipped.ts';
import { Store, type Doc } from './store.ts';
import { bindTabs } from './tabs.ts';
import { makeEditorVerdict } from '../score/editor-verdict.ts';
import { makeScorer } from '../score/trial-score.ts';
import { applyUi } from './ui-state.ts';
import { initPanels, startupDoc } from './panels.ts';
import { SessionManager } from '../sessions/session-manager.ts';
import { memoryStorage, type StorageLike } from '../sessions/autosave.ts';
import { defaultTransport } from '../sessions/tab-peers.ts';
import { Verdicts } from '../score/verdicts.ts';
import type { TrustOptions, TrustReport } from '../../analysis/trust.ts';
import type { CreatureFile, GaitFile } from '../../formats/types.ts';

const errors = new ErrorBox(byId('errors'));
const playButton = byId<HTMLButtonElement>('play');
const select = byId<HTMLSelectElement>('creature-select');
const gaitSelect = byId<HTMLSelectElement>('gait-select');
const undoButton = byId<HTMLButtonElement>('undo');
const redoButton = byId<HTMLButtonElement>('redo');
const scoreOut = byId<HTMLOutputElement>('score');
const distanceOut = byId<HTMLOutputElement>('distance');
const timeOut = byId<HTMLOutputElement>('time');
const verdicts = new Verdicts();
// The verdict sits beside the score: "score 0.291 m · robust".
const verdictSlot = document.createElement('span');
verdictSlot.className = 'verdict-slot';
verdictSlot.dataset.testid = 'score-verdict';
scoreOut.parentElement!.append(' · ', verdictSlot);
const editorVerdict = makeEditorVerdict(verdictSlot, verdicts);

const live = new LiveView(byId<HTMLCanvasElement>('view'), (info) => {
  distanceOut.value = info.distance.toFixed(3);
  timeOut.value = info.t.toFixed(2);
});

// The page's hint names the keys of the focused view (live-view.ts bindKeys).
const viewHint = document.querySelector('.view-hint');
if (viewHint) viewHint.textContent += ' · Tab here for keys';

live.onBlowUp = (t) => {
  setPlaying(false);
  errors.show('live view', `the simulation blew up at t = ${t.toFixed(3)} s; undo the last change or restart`, live.canvas.parentElement ?? undefined);
};

function setPlaying(on: boolean): void {
  live.setPlaying(on);
  playButton.textContent = on ? 'Pause' : 'Play';
  playButton.setAttribute('aria-pressed', String(on));
}

function bindPlayback(store: Store): void {
  playButton.addEventListener('click', () => setPlaying(!live.playing));
  byId('restart').addEventListener('click', () => { errors.clear('live view'); live.restart(false); });
  byId('step').addEventListener('click', () => { setPlaying(false); live.stepOnce(); });
  const speed = byId<HTMLInputElement>('speed'), speedOut = byId<HTMLOutputElement>('speed-out');
  speed.addEventListener('input', () => {
    live.speed = Number(speed.value);
    speedOut.value = `${live.speed.toFixed(1)}×`;
  });
  byId<HTMLInputElement>('strobe').addEventListener('change', (e) => { live.strobe = (e.target as HTMLInputElement).checked; live.restart(false); });
  byId<HTMLInputElement>('forces').addEventListener('change', (e) => { live.forces = (e.target as HTMLInputElement).checked; live.render(); });
  undoButton.addEventListener('click', () => store.undo());
  redoButton.addEventListener('click', () => store.redo());
  document.addEventListener('keydown', (e) => {
    const t = e.target;
    const typing = t instanceof HTMLTextAreaElement || (t instanceof HTMLInputElement && ['text', 'number', 'search', 'url'].includes(t.type));
    // Space plays and pauses only where it has no job of its own: a focused button, checkbox,
    // select, link or tab keeps it (a focused Play button toggles by its own click).
    const ownsSpace = t instanceof Element && t.closest('button, input:not([type="range"]), select, textarea, a[href], summary, [contenteditable], [role="tab"], [role="button"]');
    if (e.code === 'Space' && !ownsSpace) {
      e.preventDefault();
      if (!e.repeat) setPlaying(!live.playing);
    } else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z' && !typing) {
      e.preventDefault();
      if (e.shiftKey) store.redo();
      else store.undo();
    } else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'y' && !typing) {
      e.preventDefault();
      store.redo();
    }
  });
}

/** The header's Creature and Gait menus: each loads a shipped file; its error is shown beside it. */
function bindMenus(store: Store, entries: Entry[], editor: PoseEditor, gaitMenu: GaitMenu, showCreatureName: (doc: Doc) => void): void {
  // A menu's error is shown right after the menu, in its label (style.css hangs it over the page under
  // the menu, so the header keeps its height), not in the box at the top. A click on its text is no
  // click on the label (that would open the menu).
  for (const menu of [select, gaitSelect]) menu.closest('label')?.addEventListener('click', (e) => { if ((e.target as Element).closest('.error-near')) e.preventDefault(); });
  gaitSelect.addEventListener('change', async () => {
    const file = gaitSelect.value;
    if (!file.endsWith('.json')) { gaitMenu.show(store.doc); return; }
    try {
      const gait = await loadShippedGait(file, store.doc.creature);
      errors.clear('gait');
      editor.select(0);
      store.edit(`load gait ${file}`, (d) => (d.gait = structuredClone(gait)));
    } catch (e) {
      errors.show('gait', e instanceof Error ? e.message : String(e), gaitSelect);
      gaitMenu.show(store.doc);
    }
  });
  select.addEventListener('change', async () => {
    try {
      const doc = await loadEntry(entries[Number(select.value)]);
      errors.clear('creature');
      setPlaying(false);
      editor.select(0);
      store.replace(doc, `load ${doc.creature.name}`);
    } catch (e) {
      errors.show('creature', e instanceof Error ? e.message : String(e), select);
      showCreatureName(store.doc); // the menu shows the creature still loaded
    }
  });
}

async function main(): Promise<void> {
  const entries: Entry[] = await loadManifest();
  for (const [i, entry] of entries.entries()) select.append(new Option(entryLabel(entry), String(i)));
  const sessions = new SessionManager(localStorageOrMemory(errors), sessionStorageOrNull(), defaultTransport());
  const first = await startupDoc(entries, errors, sessions);
  const store = new Store(first.doc);
  // A creature that is not one of the shipped ones (a file, a link) shows as its own entry.
  const custom = new Option('', 'custom');
  custom.disabled = true;
  const showCreatureName = (doc: Doc) => {
    const i = entries.findIndex((e) => entryLabel(e) === doc.creature.name.toLowerCase());
    custom.textContent = `${doc.creature.name} (loaded)`;
    if (i < 0 && !custom.isConnected) select.append(custom);
    if (i >= 0) custom.remove();
    select.value = i >= 0 ? String(i) : 'custom';
  };
  showCreatureName(first.doc);
  const gaitMenu = new GaitMenu(gaitSelect, entries);
  void gaitMenu.setCreature(first.doc);
  const scorer = makeScorer((r) => {
    scoreOut.value = r === null ? '…' : r.failed ? 'failed' : r.distance.toFixed(3);
    scoreOut.title = r?.reason ?? 'Distance of a full 4-s trial of the current gait';
  });
  const editor = new PoseEditor(byId('pose-editor'), store, (k) => { live.ghostState = k; live.render(); });
  live.ghostState = editor.selected;
  live.onPoseDrag = (joint, deg) => {
    const k = editor.selected;
    if (store.doc.gait.poses[k]?.[joint] !== deg) store.edit(`${joint} angle`, (d) => (d.gait.poses[k][joint] = deg), `angle:${k}:${joint}`);
  };
  const show = (doc: Doc, refit: boolean) => {
    errors.clear('live view');
    live.setDoc(doc.creature, doc.gait, !refit);
    scorer(doc.creature, doc.gait);
    editorVerdict(doc.creature, doc.gait);
    undoButton.disabled = !store.canUndo;
    redoButton.disabled = !store.canRedo;
  };
  let shownCreature = store.doc.creature;
  store.subscribe((doc, change, label) => {
    // A new creature gets a fresh camera; a gait edit keeps the view steady.
    const refit = doc.creature.name !== shownCreature.name;
    shownCreature = doc.creature;
    show(doc, refit);
    showCreatureName(doc);
    if (refit) { errors.clear('gait'); void gaitMenu.setCreature(doc); } // another creature's menu: its error is gone
    else gaitMenu.show(doc, change === 'edit' && /^(optimised gait|random gait|import )/.test(label)); // not "modified": another gait
  });
  bindMenus(store, entries, editor, gaitMenu, showCreatureName);
  bindPlayback(store);
  const showTab = bindTabs(document.querySelector('.tabs')!);
  if (first.ui) applyUi(first.ui, showTab);
  initPanels({ store, live, errors, entries, editor, verdicts }, first, sessions);
  show(store.doc, true);
  window.windupApp = { doc: () => store.doc, store, live };
}

/** localStorage, or (storage blocked) a map for this page's life, with a note that nothing is kept. */
function localStorageOrMemory(box: ErrorBox): StorageLike {
  try {
    const s = window.localStorage;
    s.getItem('windup.probe');
    return s;
  } catch (e) {
    box.show('autosave', `this browser refuses storage (${e instanceof Error ? e.message : String(e)}); work is not kept after this tab closes`);
    return memoryStorage();
  }
}

/** sessionStorage, or null where reading it throws (storage blocked). */
function sessionStorageOrNull(): Storage | null {
  try {
    return window.sessionStorage;
  } catch {
    return null;
  }
}

main().catch((e) => errors.show('start-up', e instanceof Error ? e.message : String(e)));

// Hooks for the browser tests: the current document, and scoring points in Web Workers exactly as
// the optimiser does (compared bit for bit with Node's worker_threads and in-thread results).
declare global {
  interface Window {
    windupTest?: {
      evaluateInWorkers(job: EvalJob, points: number[][], workers?: number, options?: PoolOptions): Promise<EvalResult[]>;
      assessTrust(creature: CreatureFile, gait: GaitFile, options: TrustOptions): Promise<TrustReport>; // in the app's analysis workers
      climbInWorkers(job: EvalJob, start: number[], settings: Omit<ModifySettings, 'signal'>, seed: number, workers: number): Promise<ClimbDigest>;
    };
    windupApp?: { doc(): Doc; store: Store; live: LiveView };
  }
}
/** A modify-and-test climb's result as the browser tests compare it, and its wall time in the page. */
export interface ClimbDigest {
  seconds: number;
  best: number;
  steps: number;
  history: [number, boolean, number][]; // per trial: score, accepted, steps
  tasks: number; // member trials the workers ran (discarded speculation included)
  stepsRun: number; // steps the workers simulated (discarded speculation and abandoned trials included)
  cancelled: number; // of those, abandoned while running (only on a cross-origin-isolated page)
  isolated: boolean; // the page may share memory with its workers (crossOriginIsolated)
}

window.windupTest = {
  async climbInWorkers(job, start, settings, seed, workers) {
    const pool = createWebPool(job, workers);
    try {
      const x = Float64Array.from(start);
      for (let i = 0; i < 3; i++) await pool.evaluate([x]); // every worker loaded and warm
      const before = pool.completed, stepsBefore = pool.stepsRun, t0 = performance.now();
      const run = await modifyAndTest(pool, makeSpace(compile(job.creature), job.space), { x, score: -Infinity }, settings, seed, 0);
      return { seconds: (performance.now() - t0) / 1000, best: run.best.score, steps: run.steps,
        history: run.history.map((h) => [h.score, h.accepted, h.steps]), tasks: pool.completed - before, stepsRun: pool.stepsRun - stepsBefore, cancelled: pool.cancelled,
        isolated: globalThis.crossOriginIsolated === true };
    } finally {
      await pool.close();
    }
  },
  assessTrust: (creature, gait, options) => verdicts.check(creature, gait, options),
  async evaluateInWorkers(job, points, workers = 2, options = {}) {
    const pool = createWebPool(job, workers, options);
    try {
      return await pool.evaluate(points.map((p) => Float64Array.from(p)));
    } finally {
      await pool.close();
    }
  },
};
