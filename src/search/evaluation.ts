// Scoring one point of a search: compile once per job, then run a trial per point. This is the
// code every evaluator backend runs (in-thread, Web Worker, worker_thread), so all three give
// bit-identical numbers.
import type { CreatureFile } from '../formats/types.ts';
import { compile, controllerFromDegrees, createState, runTrial, type Model, type State, type TrialResult } from '../sim/index.ts';
import type { RaceRule } from './race.ts';
import { CycleTail, FLIP_DEG, periodicScore } from './periodic-objective.ts';
import { stream, uniform } from './rng.ts';
import { decode, makeSpace, type Space, type SpaceSpec } from './space.ts';

export type Metric = 'distance' | 'distance-per-effort';

export interface RobustStarts {
  starts: number; // perturbed starts averaged per evaluation
  jointDeg: number; // each joint's initial angle moves by up to ± this, deg
  rootVelocity: number; // the root's initial forward velocity moves by up to ± this, m/s
  seed: number; // perturbation k draws from stream(seed, 'start', k): the same starts for every point
}

/**
 * The ensemble objective: a candidate's score is the mean over `members` perturbed starts, member k
 * starting from perturbation k (common random numbers: the same starts for every candidate of a
 * run) and running at the trial's dt when k is even and at dt / `dtDivisor` when k is odd, so that
 * knife-edge events decided by the O(dt) error are averaged too. Plain data (the app fills it in).
 */
export interface EnsembleSettings {
  members: number; // M, default 5: the smallest M whose standard error is under 1 % for every shipped gait (docs/synthesis.md); CLI --ensemble M, at most 256
  jointDeg: number; // each joint's initial angle moves by up to ± this, deg; default 0.5
  rootVelocity: number; // the initial forward velocity moves by up to ± this, m/s; default 0.01
  seed: number; // member k's perturbation draws from stream(seed, 'start', k)
  dtDivisor: number; // odd members run at dt / dtDivisor; default 2.5
  race: boolean; // modify-and-test stops scoring a candidate once it cannot beat the incumbent; default true
  raceRule?: RaceRule; // the bound racing uses (race.ts); default 'pooled'; absent (settings recorded before it): 'paired'
}

export const DEFAULT_ENSEMBLE: Omit<EnsembleSettings, 'seed'> = { members: 5, jointDeg: 0.5, rootVelocity: 0.01, dtDivisor: 2.5, race: true, raceRule: 'pooled' };
export const MAX_MEMBERS = 256;

export interface TrialSettings {
  duration: number; // s, default in the CLI 4
  dt?: number; // s, default the creature's
  metric: Metric;
  fallGuard: boolean; // fail when a fragile link touches the ground
  maxRootTurnDeg?: number; // fail when the root turns further than this
  ensemble?: EnsembleSettings; // the ensemble objective; absent: the paper's single nominal trial
  periodic?: boolean; // the periodic objective: each trial's score weighted by how well its last cycles repeat (periodic-objective.ts); default off
  robust?: RobustStarts; // legacy (`--robust N`): the mean over N perturbed starts, all at dt; ignored with `ensemble`
}

export interface EvalJob {
  creature: CreatureFile;
  space: SpaceSpec;
  trial: TrialSettings;
}

/** One member of a point's objective: evaluators take these as tasks beside whole points. */
export interface MemberTask {
  x: Float64Array;
  member: number; // 0 ≤ member < memberCount(job.trial)
}

export interface EvalResult {
  score: number; // higher is better; −Infinity when the trial failed
  distance: number; // m
  effort: number; // N²·m²·s
  failed: boolean;
  fell: boolean;
  reason: string | null;
  steps: number;
  members?: number; // members the score averages (absent: one trial)
  standardError?: number; // of the mean over members, score units
  memberScores?: number[]; // each member's score (a failed one as 0), in member order
  raced?: boolean; // modify-and-test stopped early: `score` is the mean over the `members` evaluated
}

/** Effort below which distance-per-effort is not meaningful (a gait that barely moves a joint). */
const EFFORT_FLOOR = 1e-9;

export function scoreOf(r: TrialResult, metric: Metric): number {
  if (r.failed) return -Infinity;
  return metric === 'distance' ? r.distance : r.distance / Math.max(r.effort, EFFORT_FLOOR);
}

export class Evaluation {
  readonly model: Model;
  readonly space: Space;
  private readonly state: State;
  private readonly tail: CycleTail | null; // the periodic objective's section samples

  constructor(readonly job: EvalJob) {
    this.model = compile(job.creature);
    this.space = makeSpace(this.model, job.space);
    this.state = createState(this.model);
    this.tail = job.trial.periodic ? new CycleTail(this.model) : null;
  }

  /** The trial of x from the nominal start, or from perturbed start `start` (0-based). */
  trial(x: ArrayLike<number>, start: number | null = null, dt?: number): TrialResult {
    const robust = this.job.trial.robust;
    return this.run(x, dt ?? this.job.trial.dt, start === null || !robust ? undefined : (s) => perturbStart(this.model, s, robust, start));
  }

  private run(x: ArrayLike<number>, dt: number | undefined, onStart: ((s: State) => void) | undefined, stop?: () => boolean): TrialResult {
    const { posesDeg, durations, events } = decode(this.space, x); // events too: an event-driven member is not its timed twin
    const ctrl = controllerFromDegrees(this.model, posesDeg, durations, this.job.space.interpolation === 'linear', events);
    const t = this.job.trial;
    this.tail?.reset();
    // The periodic objective fails a flip (a creature lying on its back repeats too), as --max-turn 90 would.
    const maxRootTurnDeg = this.tail ? Math.min(t.maxRootTurnDeg ?? FLIP_DEG, FLIP_DEG) : t.maxRootTurnDeg;
    return runTrial(this.model, ctrl, {
      duration: t.duration, dt, state: this.state, fallGuard: t.fallGuard, maxRootTurnDeg, onStart, onCycle: this.tail?.record, stop,
    });
  }

  private result(r: TrialResult): EvalResult {
    const out = toResult(r, this.job.trial.metric);
    if (this.tail) out.score = periodicScore(out.score, this.tail.mismatch());
    return out;
  }

  /** Member k of the objective, one trial (see EnsembleSettings); `stop` may abandon it (runTrial). */
  member(x: ArrayLike<number>, k: number, stop?: () => boolean): EvalResult {
    const t = this.job.trial;
    const dt = t.dt ?? this.model.dt;
    if (t.ensemble) {
      const e = t.ensemble;
      return this.result(this.run(x, k % 2 === 0 ? dt : dt / e.dtDivisor, (s) => perturbStart(this.model, s, e, k), stop));
    }
    const robust = t.robust && t.robust.starts > 1 ? t.robust : undefined;
    return this.result(this.run(x, dt, robust ? (s) => perturbStart(this.model, s, robust, k) : undefined, stop));
  }

  evaluate(x: ArrayLike<number>): EvalResult {
    const n = memberCount(this.job.trial);
    const rs: EvalResult[] = [];
    for (let k = 0; k < n; k++) rs.push(this.member(x, k));
    return combineMembers(rs, n);
  }
}

/** Members in a point's objective: 1 for the single nominal trial. */
export function memberCount(t: TrialSettings): number {
  if (t.ensemble) return t.ensemble.members;
  return t.robust && t.robust.starts > 1 ? t.robust.starts : 1;
}

/** A member's contribution to the mean: a member that failed counts as 0. */
export function memberValue(r: EvalResult): number {
  return r.failed ? 0 : r.score;
}

/**
 * The mean over the first `rs.length` of `total` members (all of them for a full evaluation), with
 * its standard error. A member that fails counts as a score of 0 and the point is marked failed
 * only if every member failed, so that one unlucky start does not hide a gait. Every backend calls
 * this, in member order, so sums round identically everywhere.
 */
export function combineMembers(rs: readonly EvalResult[], total: number): EvalResult {
  if (total === 1 && rs.length === 1) return rs[0]; // the paper's single trial, unchanged
  const n = rs.length;
  let sum = 0, distance = 0, effort = 0, steps = 0, failures = 0, falls = 0;
  let reason: string | null = null;
  const memberScores: number[] = [];
  for (const r of rs) {
    steps += r.steps;
    memberScores.push(memberValue(r));
    if (r.failed) {
      failures++;
      if (r.fell) falls++;
      reason ??= r.reason;
      continue;
    }
    sum += r.score;
    distance += r.distance;
    effort += r.effort;
  }
  const mean = sum / n;
  let ss = 0;
  for (const v of memberScores) ss += (v - mean) * (v - mean);
  const standardError = n > 1 ? Math.sqrt(ss / (n - 1) / n) : 0;
  const allFailed = failures === n;
  return { score: allFailed ? -Infinity : mean, distance: distance / n, effort: effort / n,
    failed: allFailed, fell: allFailed && falls === n, reason, steps, members: n, standardError, memberScores,
    ...(n < total ? { raced: true } : {}) };
}

function toResult(r: TrialResult, metric: Metric): EvalResult {
  return { score: scoreOf(r, metric), distance: r.distance, effort: r.effort, failed: r.failed, fell: r.fell, reason: r.reason, steps: r.steps };
}

/** Nudges the initial joint angles and forward velocity, deterministically for start k. */
export function perturbStart(model: Model, s: State, p: Omit<RobustStarts, 'starts'>, k: number): void {
  const rng = stream(p.seed, 'start', k);
  const a = (p.jointDeg * Math.PI) / 180;
  for (let b = 1; b < model.nBody; b++) s.q[2 + b] += uniform(rng, -a, a);
  s.qd[0] += uniform(rng, -p.rootVelocity, p.rootVelocity);
}
