// The current gait's score: the distance of a full 4-s trial from rest. A trial takes 15–30 ms,
// too long for every edit on the main thread of a busy machine, so it runs in a worker
// (score.worker.ts); where workers are unavailable it runs inline after edits settle.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { compile, compileGait, runTrial, type TrialResult } from '../../sim/index.ts';
import { scoreOf, type TrialSettings } from '../../search/evaluation.ts';
import { WORKER_TASK_TIMEOUT_MS } from '../../limits.ts';

export const TRIAL_SECONDS = 4;

export function scoreGait(creature: CreatureFile, gait: GaitFile): TrialResult {
  const model = compile(creature);
  return runTrial(model, compileGait(model, gait), { duration: TRIAL_SECONDS });
}

/** The gait's nominal score under a search's trial settings: one trial from the unperturbed start,
 *  what `windup simulate` reproduces and what the CLI records as provenance `score` (the ensemble
 *  objective is recorded beside it as `objective`). */
export function nominalScore(creature: CreatureFile, gait: GaitFile, t: TrialSettings): number {
  const model = compile(creature);
  const r = runTrial(model, compileGait(model, gait), { duration: t.duration, dt: t.dt, fallGuard: t.fallGuard, maxRootTurnDeg: t.maxRootTurnDeg });
  return scoreOf(r, t.metric);
}

export interface Score { distance: number; failed: boolean; reason: string | null }

/** Calls `show(null)` at once and `show(score)` for the latest doc; stale answers are dropped. */
export function makeScorer(show: (r: Score | null) => void, delayMs = 60): (c: CreatureFile, g: GaitFile) => void {
  let worker: Worker | null = null;
  try {
    worker = new Worker(new URL('./score.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  let latest = 0;
  let last: [CreatureFile, GaitFile] | null = null;
  // Watchdog: a worker that never answers (hung, or closed without an event) is dropped for the
  // inline fallback after WORKER_TASK_TIMEOUT_MS, as the pools do; the request in flight is redone.
  let watchdog: ReturnType<typeof setTimeout> | null = null;
  const giveUp = () => {
    watchdog = null;
    worker?.terminate();
    worker = null; // fall back to scoring inline from now on, starting with the request in flight
    if (last) show(scoreGait(...last));
  };
  worker?.addEventListener('message', (e: MessageEvent<Score & { id: number }>) => {
    if (e.data.id !== latest) return;
    if (watchdog) { clearTimeout(watchdog); watchdog = null; }
    show(e.data);
  });
  worker?.addEventListener('error', (e) => {
    e.preventDefault();
    if (watchdog) clearTimeout(watchdog);
    giveUp();
  });
  let timer: ReturnType<typeof setTimeout> | null = null;
  return (c, g) => {
    const id = ++latest;
    last = [c, g];
    show(null);
    if (timer) clearTimeout(timer);
    // A short quiet period first: a slider drag sends many edits, only the last one matters.
    timer = setTimeout(() => {
      timer = null;
      if (worker) {
        worker.postMessage({ id, creature: c, gait: g });
        if (watchdog) clearTimeout(watchdog);
        watchdog = setTimeout(giveUp, WORKER_TASK_TIMEOUT_MS);
      }
      else if (id === latest) show(scoreGait(c, g));
    }, delayMs);
  };
}
