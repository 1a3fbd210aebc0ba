// Scoring one point of a search: compile once per job, then run a trial per point. This is the
// code every evaluator backend runs (in-thread, Web Worker, worker_thread), so all three give
// bit-identical numbers.
import type { CreatureFile } from '../formats/types.ts';
import { compile, controllerFromDegrees, createState, runTrial, type Model, type State, type TrialResult } from '../sim/index.ts';
import { stream, uniform } from './rng.ts';
import { decode, makeSpace, type Space, type SpaceSpec } from './space.ts';

export type Metric = 'distance' | 'distance-per-effort';

export interface RobustStarts {
  starts: number; // perturbed starts averaged per evaluation
  jointDeg: number; // each joint's initial angle moves by up to ± this, deg
  rootVelocity: number; // the root's initial forward velocity moves by up to ± this, m/s
  seed: number; // perturbation k draws from stream(seed, 'start', k): the same starts for every point
}

export interface TrialSettings {
  duration: number; // s, default in the CLI 4
  dt?: number; // s, default the creature's
  metric: Metric;
  fallGuard: boolean; // fail when a fragile link touches the ground
  maxRootTurnDeg?: number; // fail when the root turns further than this
  robust?: RobustStarts; // optimise the mean over perturbed starts instead of the nominal start
}

export interface EvalJob {
  creature: CreatureFile;
  space: SpaceSpec;
  trial: TrialSettings;
}

export interface EvalResult {
  score: number; // higher is better; −Infinity when the trial failed
  distance: number; // m
  effort: number; // N²·m²·s
  failed: boolean;
  fell: boolean;
  reason: string | null;
  steps: number;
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

  constructor(readonly job: EvalJob) {
    this.model = compile(job.creature);
    this.space = makeSpace(this.model, job.space);
    this.state = createState(this.model);
  }

  /** The trial of x from the nominal start, or from perturbed start `start` (0-based). */
  trial(x: ArrayLike<number>, start: number | null = null, dt?: number): TrialResult {
    const { posesDeg, durations, events } = decode(this.space, x);
    const ctrl = controllerFromDegrees(this.model, posesDeg, durations, this.job.space.interpolation === 'linear', events);
    const t = this.job.trial;
    const robust = t.robust;
    return runTrial(this.model, ctrl, {
      duration: t.duration, dt: dt ?? t.dt, state: this.state, fallGuard: t.fallGuard, maxRootTurnDeg: t.maxRootTurnDeg,
      onStart: start === null || !robust ? undefined : (s) => perturbStart(this.model, s, robust, start),
    });
  }

  evaluate(x: ArrayLike<number>): EvalResult {
    const t = this.job.trial;
    if (!t.robust || t.robust.starts <= 1) return toResult(this.trial(x), t.metric);
    // The mean over perturbed starts; a start that fails counts as a score of 0 (and the point is
    // marked failed only if every start failed), so that one unlucky start does not hide a gait.
    let sum = 0, distance = 0, effort = 0, steps = 0, failures = 0, falls = 0;
    let reason: string | null = null;
    for (let k = 0; k < t.robust.starts; k++) {
      const r = this.trial(x, k);
      steps += r.steps;
      if (r.failed) {
        failures++;
        if (r.fell) falls++;
        reason ??= r.reason;
        continue;
      }
      sum += scoreOf(r, t.metric);
      distance += r.distance;
      effort += r.effort;
    }
    const n = t.robust.starts;
    const allFailed = failures === n;
    return { score: allFailed ? -Infinity : sum / n, distance: distance / n, effort: effort / n,
      failed: allFailed, fell: allFailed && falls === n, reason, steps };
  }
}

function toResult(r: TrialResult, metric: Metric): EvalResult {
  return { score: scoreOf(r, metric), distance: r.distance, effort: r.effort, failed: r.failed, fell: r.fell, reason: r.reason, steps: r.steps };
}

/** Nudges the initial joint angles and forward velocity, deterministically for start k. */
export function perturbStart(model: Model, s: State, p: RobustStarts, k: number): void {
  const rng = stream(p.seed, 'start', k);
  const a = (p.jointDeg * Math.PI) / 180;
  for (let b = 1; b < model.nBody; b++) s.q[2 + b] += uniform(rng, -a, a);
  s.qd[0] += uniform(rng, -p.rootVelocity, p.rootVelocity);
}
