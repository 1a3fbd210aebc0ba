// The paper's synthesis experiments on the bounder (§3):
//  fig6 — three step-size strategies, 6 runs of 500 trials each, total improvement of the metric
//         against trials; fig7 — single against multiple changes per trial, 12 runs of 500 trials.
// Each run starts from its own random gait (the best of `startRandom` random gaits drawn for that
// run), the same start for every line, so lines differ only by the optimiser. The optimisers beyond
// the paper (annealing, CMA-ES, (1+λ)) run as extra lines on the same starts.
import { NoWorkingGaitError } from './no-working-gait.ts';
import type { CreatureFile } from '../formats/types.ts';
import { compile } from '../sim/model.ts';
import { DEFAULT_ENSEMBLE, Evaluation, type EvalJob } from './evaluation.ts';
import type { Evaluator } from './evaluator.ts';
import { generateAndTest } from './generate-and-test.ts';
import type { SearchRun } from './modify-and-test.ts';
import { makeSpace } from './space.ts';
import { defaultSettings, runStrategy, type Strategy, type SynthSettings } from './synth.ts';

export interface Line {
  label: string;
  strategy: Strategy;
  changes: number;
  paper: boolean; // one of the paper's own lines
}

export interface Agreement { median: number; max: number; withinFivePercent: number; total: number }

function agreement(diffs: number[]): Agreement {
  const d = [...diffs].sort((a, b) => a - b);
  return { median: d[d.length >> 1], max: d[d.length - 1], withinFivePercent: d.filter((v) => v <= 0.05).length, total: d.length };
}

export interface ExperimentSpec {
  name: 'fig6' | 'fig7';
  runs: number;
  trials: number;
  lines: Line[];
}

export function experimentSpec(name: 'fig6' | 'fig7', extras: boolean, multipleChanges = 3): ExperimentSpec {
  const extra: Line[] = extras ? [
    { label: 'simulated annealing (random delta)', strategy: 'anneal', changes: 1, paper: false },
    { label: 'CMA-ES', strategy: 'cmaes', changes: 1, paper: false },
    { label: '(1+4) random delta', strategy: 'one-plus-lambda', changes: 1, paper: false },
  ] : [];
  if (name === 'fig6') {
    return { name, runs: 6, trials: 500, lines: [
      { label: 'random amount within fixed range', strategy: 'fixed-range', changes: 1, paper: true },
      { label: 'fixed delta, linearly decreasing', strategy: 'fixed-delta', changes: 1, paper: true },
      { label: 'random delta, linearly decreasing range', strategy: 'random-delta', changes: 1, paper: true },
      ...extra,
    ] };
  }
  return { name, runs: 12, trials: 500, lines: [
    { label: 'single change per trial', strategy: 'random-delta', changes: 1, paper: true },
    { label: `multiple changes per trial (${multipleChanges})`, strategy: 'random-delta', changes: multipleChanges, paper: true },
    ...extra,
  ] };
}

export interface ExperimentResult {
  spec: ExperimentSpec;
  starts: number[]; // start score of each run
  runs: { line: Line; run: number; result: SearchRun }[];
  /**
   * Scores re-run at a quarter of the step, as relative differences: each run's final best
   * (optimised gaits, which an optimiser may have tuned to numerical accidents) and each run's
   * random starting gait (what the integrator's accuracy alone gives).
   */
  dtCheck: { dt: number; quarterDt: number; finals: Agreement; starts: Agreement };
  trials: number;
  steps: number; // simulated steps of every run (phase 2; with the ensemble, every member scored)
  objective: 'single' | 'ensemble';
  seconds: number;
}

/** One run's share of an experiment (issue 12: a shard computes some runs, a merge assembles them). */
export interface RunPart {
  run: number;
  start: number; // the run's start score
  startDiff: number; // its start's relative difference at dt/4
  lines: { result: SearchRun; finalDiff: number }[]; // in spec.lines order
}

export const DEFAULT_START_RANDOM = 20;

/** The runs `only` (default all) of an experiment, each independent of the others: a run's
 *  start, searches and dt/4 checks depend on the settings and its index alone. */
export async function experimentRuns(ev: Evaluator, creature: CreatureFile, spec: ExperimentSpec, base: SynthSettings,
  options: { only?: readonly number[]; startRandom?: number; onProgress?: (done: number, total: number) => void; signal?: AbortSignal } = {}): Promise<RunPart[]> {
  const model = compile(creature);
  const space = makeSpace(model, base.space);
  const startRandom = options.startRandom ?? DEFAULT_START_RANDOM;
  const only = options.only ?? Array.from({ length: spec.runs }, (_, r) => r);
  // One random phase per run, seeded by the run, so every line of run r starts from the same gait.
  const starts = await Promise.all(only.map((r) => generateAndTest(ev, space, startRandom, 1, base.seed * 1000 + r, { signal: options.signal })));
  starts.forEach((st, k) => {
    if (st.modes.length === 0) throw new NoWorkingGaitError(`run ${only[k] + 1}: all ${startRandom} random starting gaits failed; nothing to improve (try another --seed)`);
  });
  const total = only.length * spec.lines.length * spec.trials;
  let done = 0;
  const jobs = spec.lines.flatMap((line) => only.map((r, k) => ({ line, r, k })));
  const runs = await Promise.all(jobs.map(async ({ line, r, k }) => {
    const start = starts[k].modes[0];
    // Many runs at once keep every worker busy: no speculation (it would only be discarded work).
    const s: SynthSettings = { ...base, strategy: line.strategy, changes: line.changes, trials: spec.trials, lookahead: 1 };
    return runStrategy(ev, space, { x: start.x, score: start.score }, s, r, () => options.onProgress?.(++done, total), options.signal);
  }));

  const job: EvalJob = { creature, space: base.space, trial: base.trial };
  const dt = base.trial.dt ?? creature.simulation.dt;
  const fine = new Evaluation({ ...job, trial: { ...job.trial, dt: dt / 4 } });
  const relDiff = (x: Float64Array, score: number) => {
    const fineScore = fine.evaluate(x).score; // the same objective (single trial or ensemble) at a quarter of the step
    return Math.abs(score - fineScore) / Math.max(Math.abs(fineScore), 1e-9);
  };
  return only.map((r, k) => ({
    run: r, start: starts[k].modes[0].score, startDiff: relDiff(starts[k].modes[0].x, starts[k].modes[0].score),
    lines: spec.lines.map((_, l) => {
      const result = runs[l * only.length + k];
      return { result, finalDiff: relDiff(result.best.x, result.best.score) };
    }),
  }));
}

/** The experiment from all its runs' parts (in run order), as one run of runExperiment gives it. */
export function assembleExperiment(creature: CreatureFile, spec: ExperimentSpec, base: SynthSettings, parts: readonly RunPart[], seconds: number,
  startRandom = DEFAULT_START_RANDOM): ExperimentResult {
  const dt = base.trial.dt ?? creature.simulation.dt;
  const runs = spec.lines.flatMap((line, l) => parts.map((p) => ({ line, run: p.run, result: p.lines[l].result })));
  const finals = spec.lines.flatMap((_, l) => parts.map((p) => p.lines[l].finalDiff));
  return {
    spec, starts: parts.map((p) => p.start), runs,
    dtCheck: { dt, quarterDt: dt / 4, finals: agreement(finals), starts: agreement(parts.map((p) => p.startDiff)) },
    trials: parts.length * spec.lines.length * spec.trials + parts.length * startRandom, steps: runs.reduce((a, r) => a + r.result.steps, 0),
    objective: base.trial.ensemble ? 'ensemble' : 'single', seconds,
  };
}

export async function runExperiment(ev: Evaluator, creature: CreatureFile, spec: ExperimentSpec, base: SynthSettings,
  options: { startRandom?: number; onProgress?: (done: number, total: number) => void; signal?: AbortSignal } = {}): Promise<ExperimentResult> {
  const t0 = performance.now();
  const parts = await experimentRuns(ev, creature, spec, base, options);
  return assembleExperiment(creature, spec, base, parts, (performance.now() - t0) / 1000, options.startRandom);
}

/**
 * The experiments' settings: the paper's single nominal trial by default ("as in the paper"), or
 * the ensemble objective with `members` members (racing on, as in synthesis).
 */
export function experimentSettings(creature: CreatureFile, seed: number, dt: number, objective: 'single' | 'ensemble' = 'single',
  members = DEFAULT_ENSEMBLE.members): SynthSettings {
  const s = defaultSettings(creature, { seed });
  const { ensemble, ...trial } = s.trial;
  s.trial = objective === 'ensemble' ? { ...trial, dt, ensemble: { ...ensemble!, members } } : { ...trial, dt };
  return s;
}
