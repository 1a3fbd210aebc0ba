// The re-check of a synthesis result (issue 8, item 2): the trust verdict (src/analysis/trust.ts)
// of the gait returned, and, when a robust gait is required, of the best few distinct finalists in
// order until one is robust. Replaces the old half-step and perturbed-start re-check, whose
// numbers the verdict contains (the score at dt/2, and the ensemble at dt, dt/2 and dt/4).
import type { CreatureFile, GaitFile } from '../formats/types.ts';
import { assessTrust, type TrustOptions, type TrustReport, type Verdict } from '../analysis/trust.ts';
import type { TrialSettings } from './evaluation.ts';
import type { Evaluator } from './evaluator.ts';
import { distance } from './generate-and-test.ts';
import type { Space } from './space.ts';

/** Finalists assessed at most when a robust gait is required: the cost is bounded by K verdicts. */
export const DEFAULT_FINALISTS = 8;
/** Finalists differ from each other by at least this (RMS fraction of each range; phase-1 modes use 0.15): a nudge of one parameter by 10 % of its range on a 4-pose gait. */
export const FINALIST_MIN_DISTANCE = 0.02;

export interface Seen { x: Float64Array; score: number }

/** Wraps an evaluator so that every point it scores (finite score) is also kept in `seen`. */
export function recordingEvaluator(ev: Evaluator, seen: Seen[]): Evaluator {
  return {
    get workers() { return ev.workers; },
    async evaluate(xs, options) {
      const rs = await ev.evaluate(xs, options);
      // Only whole points: a (point, member) task's score is one member's, not the point's objective
      // (raced candidates are scored member by member; the runs' bests are finalists anyway).
      rs.forEach((r, i) => {
        const t = xs[i];
        if (t instanceof Float64Array && Number.isFinite(r.score)) seen.push({ x: Float64Array.from(t), score: r.score });
      });
      return rs;
    },
    close: () => ev.close(),
  };
}

/** A total order (score, then the point itself): the same list whatever order the points arrived in. */
function better(a: Seen, b: Seen): number {
  if (a.score !== b.score) return b.score - a.score;
  for (let i = 0; i < a.x.length; i++) if (a.x[i] !== b.x[i]) return a.x[i] - b.x[i];
  return 0;
}

/**
 * The finalists, best first: every phase-2 run's best, then the best other points seen, each at
 * least `minDistance` from those already listed, up to `k` in all.
 */
export function finalists(space: Space, runBests: readonly Seen[], seen: readonly Seen[], k = DEFAULT_FINALISTS, minDistance = FINALIST_MIN_DISTANCE): Seen[] {
  const out: Seen[] = [];
  for (const b of [...runBests].filter((b) => Number.isFinite(b.score)).sort(better)) {
    if (out.length < k && out.every((o) => distance(space, o.x, b.x) > 0)) out.push(b);
  }
  for (const p of [...seen].sort(better)) {
    if (out.length >= k) break;
    if (out.every((o) => distance(space, o.x, p.x) >= minDistance)) out.push(p);
  }
  return out.sort(better);
}

/** The trust options that score exactly as the search's trial settings do. */
export function trustOptionsFor(trial: TrialSettings, over: TrustOptions = {}): TrustOptions {
  return { duration: trial.duration, dt: trial.dt, metric: trial.metric, fallGuard: trial.fallGuard, maxRootTurnDeg: trial.maxRootTurnDeg, ...over };
}

export interface Assessed { objective: number; verdict: Verdict; score: number | null }

export interface Recheck {
  chosen: number; // index into the finalists of the gait returned
  report: TrustReport; // its verdict
  assessed: Assessed[]; // the finalists assessed, in order
  robustFound: boolean;
}

/** Computes a verdict: in this thread by default, or in workers (the CLI passes a worker_threads pool). */
export type Assess = (creature: CreatureFile, gait: GaitFile, options: TrustOptions) => TrustReport | Promise<TrustReport>;

/**
 * Assesses the finalists' gaits in order. Not required robust: only the first (the best). Required:
 * until one is robust; if none is, the first is returned with `robustFound: false`.
 */
export async function recheckFinalists(creature: CreatureFile, gaits: readonly GaitFile[], objectives: readonly number[], options: TrustOptions,
  requireRobust: boolean, o: { assess?: Assess; onProgress?: (done: number, total: number) => void } = {}): Promise<Recheck> {
  const assess = o.assess ?? assessTrust;
  const assessed: Assessed[] = [];
  let first: TrustReport | null = null;
  const total = requireRobust ? gaits.length : Math.min(1, gaits.length);
  for (let i = 0; i < gaits.length; i++) {
    const report = await assess(creature, gaits[i], options);
    assessed.push({ objective: objectives[i], verdict: report.verdict, score: report.steps[0].single.score });
    o.onProgress?.(i + 1, total);
    first ??= report;
    if (!requireRobust || report.verdict === 'robust') return { chosen: i, report, assessed, robustFound: report.verdict === 'robust' };
  }
  if (!first) throw new Error('recheckFinalists: no finalists');
  return { chosen: 0, report: first, assessed, robustFound: false };
}
