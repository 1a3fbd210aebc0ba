// Synthesis, both phases (paper §3): generate-and-test, then modify-and-test (or a stronger
// optimiser) from the best distinct random modes, then the trust verdict of the result (with
// `requireRobust`: of the best finalists until one is robust), then a gait file with provenance.
// Every setting, default and unit is here; the CLI and the app only fill them in.
import { NoWorkingGaitError } from './no-working-gait.ts';
import type { CreatureFile, GaitFile } from '../formats/types.ts';
import { APP_VERSION } from '../version.ts';
import { cmaesSearch } from './cmaes-search.ts';
import { DEFAULT_ENSEMBLE, memberCount, type EvalJob, type Metric, type TrialSettings } from './evaluation.ts';
import type { Evaluator } from './evaluator.ts';
import { generateAndTest, type RandomPhase } from './generate-and-test.ts';
import { modifyAndTest, type SearchRun, type TrialRecord } from './modify-and-test.ts';
import { onePlusLambda } from './one-plus-lambda.ts';
import { trustSummary, type TrustOptions, type TrustReport } from '../analysis/trust.ts';
import { DEFAULT_FINALISTS, finalists, recheckFinalists, recordingEvaluator, trustOptionsFor, type Assess, type Assessed, type Seen } from './robustness.ts';
import { makeSpace, toGaitFile, type SpaceSpec } from './space.ts';
import type { AnnealSchedule, StepRule } from './step-rules.ts';
import { compile } from '../sim/model.ts';

export type Strategy = StepRule | 'anneal' | 'cmaes' | 'one-plus-lambda';
export const STRATEGIES: readonly Strategy[] = ['fixed-range', 'fixed-delta', 'random-delta', 'anneal', 'cmaes', 'one-plus-lambda'];

export interface SynthSettings {
  seed: number;
  random: number; // phase-1 random gaits, default 100
  keep: number; // distinct modes kept from phase 1, default 5
  trials: number; // phase-2 trials per run, default 500
  strategy: Strategy; // default random-delta (the paper's best)
  changes: number; // parameters changed per trial, default 1
  deltaStart: number; // fraction of each range at trial 0, default 0.5
  anneal: AnnealSchedule; // used by strategy 'anneal'
  sigma: number; // CMA-ES initial step, fraction of range, default 0.2
  lambda: number; // (1+λ) batch size, default 4 (a setting, not the worker count, so results never depend on it)
  restarts: number; // independent phase-2 runs from the best `restarts` modes, default 1
  lookahead?: number; // modify-and-test trials scored at once (speculation), default the evaluator's workers; never changes a result
  space: SpaceSpec;
  trial: TrialSettings; // the objective: trial.ensemble (default 4 members, racing on) or, without it, the single trial
}

export function defaultSettings(creature: CreatureFile, over: Partial<SynthSettings> = {}): SynthSettings {
  const nState = over.space?.nState ?? (creature.name === 'Luxo' ? 3 : 4);
  return {
    seed: 1, random: 100, keep: 5, trials: 500, strategy: 'random-delta', changes: 1, deltaStart: 0.5,
    anneal: { t0: 0.05, schedule: 'linear', tEnd: 0.0005 }, sigma: 0.2, lambda: 4, restarts: 1,
    space: { nState, interpolation: 'hold', duration: creature.name === 'Luxo' ? 0.12 : 0.08, timing: 'fixed' },
    trial: { duration: 4, metric: 'distance' as Metric, fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, seed: over.seed ?? 1 } },
    ...over,
  };
}

export interface SynthResult {
  gait: GaitFile;
  score: number; // the nominal score from the nominal start: what `windup simulate` reproduces
  objective: number; // what the search maximised: the score, or the ensemble mean (or with legacy robust starts their mean)
  objectiveStandardError: number; // of the ensemble mean (0 for the single trial)
  members: number; // in the objective (1: the single trial)
  randomBestScore: number;
  modes: { score: number; gait: GaitFile }[];
  runs: SearchRun[];
  trials: number; // all trials, both phases
  failedTrials: number;
  fellTrials: number;
  trust: TrustReport; // the verdict of the gait returned
  finalists: Assessed[]; // the finalists assessed, best objective first
}

/** With `requireRobust`, no finalist was robust: the best finalist and its verdict. */
export class NoRobustGaitError extends Error {
  constructor(readonly best: { objective: number; trust: TrustReport }, readonly assessed: Assessed[]) {
    const t = best.trust;
    super(`no robust gait among the ${assessed.length} finalists; the best (objective ${+best.objective.toPrecision(4)}) is ${t.verdict}: ${t.reasons[0] ?? ''}`);
    this.name = 'NoRobustGaitError';
  }
}

export interface RecheckOptions {
  requireRobust?: boolean; // return the best robust finalist, or throw NoRobustGaitError
  finalists?: number; // assessed at most with requireRobust, default 8
  trust?: TrustOptions; // scale the verdict down (members, cycles); trial settings come from the search
  assess?: Assess; // where verdicts are computed, default this thread
}

export interface SynthProgress { phase: 'random' | 'modify' | 'trust'; done: number; total: number }

export async function synthesise(ev: Evaluator, creature: CreatureFile, s: SynthSettings,
  options: { signal?: AbortSignal; onProgress?: (p: SynthProgress) => void; onTrial?: (run: number, t: number, rec: TrialRecord) => void } & RecheckOptions = {}): Promise<SynthResult> {
  const model = compile(creature);
  const space = makeSpace(model, s.space);
  const job: EvalJob = { creature, space: s.space, trial: s.trial };
  const { signal, onProgress } = options;
  const seen: Seen[] = []; // every scored point, for the finalists of a robust re-check
  if (options.requireRobust) ev = recordingEvaluator(ev, seen);

  const phase1 = await generateAndTest(ev, space, s.random, Math.max(s.keep, s.restarts), s.seed,
    { signal, onProgress: (done, total) => onProgress?.({ phase: 'random', done, total }) });
  if (phase1.modes.length === 0) throw new NoWorkingGaitError(`synth: all ${s.random} random gaits failed; nothing to improve`);

  const runs = s.restarts;
  let done = 0;
  const total = runs * s.trials;
  const onTrial = (run: number) => (t: number, rec: TrialRecord) => {
    done++;
    onProgress?.({ phase: 'modify', done, total });
    options.onTrial?.(run, t, rec);
  };
  const phase2 = await Promise.all(Array.from({ length: runs }, (_, r) => {
    const start = phase1.modes[Math.min(r, phase1.modes.length - 1)];
    return runStrategy(ev, space, { x: start.x, score: start.score }, s, r, onTrial(r), signal);
  }));
  return finishSynthesis(ev, creature, s, phase1, phase2, seen, options);
}

/** Phase 1's part of a result: its distinct modes (best first) and counts. */
export type Phase1 = Pick<RandomPhase, 'modes' | 'failedTrials' | 'fellTrials'>;

/**
 * After phase 2: the finalists, their trust verdicts, the final score and the gait with its
 * provenance. A merge of sharded restarts (issue 12) ends here too, from the same phase 1 and runs.
 */
export async function finishSynthesis(ev: Evaluator, creature: CreatureFile, s: SynthSettings, phase1: Phase1, phase2: SearchRun[], seen: Seen[],
  options: { signal?: AbortSignal; onProgress?: (p: SynthProgress) => void } & RecheckOptions = {}): Promise<SynthResult> {
  const { signal, onProgress } = options;
  const space = makeSpace(compile(creature), s.space);
  const randomBestScore = phase1.modes[0].score;
  const total = phase2.length * s.trials;
  // The finalists, best objective first; without requireRobust only the first is assessed.
  const finals = finalists(space, phase2.map((r) => r.best), seen, options.requireRobust ? options.finalists ?? DEFAULT_FINALISTS : 1);
  const check = await recheckFinalists(creature, finals.map((f) => toGaitFile(space, creature.name, f.x)), finals.map((f) => f.score),
    trustOptionsFor(s.trial, options.trust), options.requireRobust ?? false,
    { assess: options.assess, onProgress: (done, total) => onProgress?.({ phase: 'trust', done, total }) });
  if (options.requireRobust && !check.robustFound) throw new NoRobustGaitError({ objective: finals[0].score, trust: check.report }, check.assessed);
  const chosen = finals[check.chosen];
  const members = memberCount(s.trial);
  // The chosen gait scored once more, in full: the same mean (every evaluation is deterministic) and its standard error.
  const final = members > 1 ? (await ev.evaluate([chosen.x], { signal }))[0] : null;
  const objectiveStandardError = final?.standardError ?? 0;
  const score = check.report.steps[0].single.score ?? -Infinity; // the nominal score, what `windup simulate` reproduces
  const provenance = {
    metric: s.trial.metric, score, seed: s.seed, appVersion: APP_VERSION, createdBy: 'windup synth',
    objective: chosen.score, objectiveStandardError, randomBestScore, settings: settingsRecord(s), trust: trustSummary(check.report),
    ...(options.requireRobust ? { requireRobust: true, finalists: check.assessed } : {}),
  };
  const gait = toGaitFile(space, creature.name, chosen.x, { provenance });
  return {
    gait, score, objective: chosen.score, objectiveStandardError, members, randomBestScore,
    modes: phase1.modes.map((m) => ({ score: m.score, gait: toGaitFile(space, creature.name, m.x) })),
    runs: phase2, trials: s.random + total,
    failedTrials: phase1.failedTrials + phase2.reduce((a, r) => a + r.failedTrials, 0),
    fellTrials: phase1.fellTrials + phase2.reduce((a, r) => a + r.fellTrials, 0),
    trust: check.report, finalists: check.assessed,
  };
}

export function runStrategy(ev: Evaluator, space: ReturnType<typeof makeSpace>, start: { x: Float64Array; score: number }, s: SynthSettings,
  run: number, onTrial?: (t: number, rec: TrialRecord) => void, signal?: AbortSignal): Promise<SearchRun> {
  const step = { changes: s.changes, deltaStart: s.deltaStart };
  const objective = { members: memberCount(s.trial), race: s.trial.ensemble?.race ?? false, raceRule: s.trial.ensemble?.raceRule };
  const modify = { ...step, trials: s.trials, objective, lookahead: s.lookahead, signal };
  switch (s.strategy) {
    case 'cmaes':
      return cmaesSearch(ev, space, start, { trials: s.trials, sigma: s.sigma, signal }, s.seed, run, onTrial);
    case 'one-plus-lambda':
      return onePlusLambda(ev, space, start, { ...step, rule: 'random-delta', trials: s.trials, lambda: Math.max(1, s.lambda), signal }, s.seed, run, onTrial);
    case 'anneal':
      return modifyAndTest(ev, space, start, { ...modify, rule: 'random-delta', anneal: s.anneal }, s.seed, run, onTrial);
    default:
      return modifyAndTest(ev, space, start, { ...modify, rule: s.strategy }, s.seed, run, onTrial);
  }
}

/** The settings as recorded in provenance: everything needed to run the search again. */
function settingsRecord(s: SynthSettings): Record<string, unknown> {
  const { seed: _seed, ...rest } = s;
  return JSON.parse(JSON.stringify(rest));
}
