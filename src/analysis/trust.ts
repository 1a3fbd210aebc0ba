// A trust verdict on a gait (issue 8, item 2): is its score something a user can rely on? Four
// checks, each cheap, all deterministic: the period and largest Lyapunov exponent of the long-run
// motion (the `period` command's analysis), the single score at dt, dt/2 and dt/4, and the mean
// and spread over M perturbed starts at each of those steps. Summarised as one word —
// robust, knife-edge, chaotic or fell — with short reasons and every number.
//
// The work is split into independent tasks (the section, the Lyapunov run, each single trial, each
// ensemble member) so a pool of workers can run them in parallel (`trustRunner`, used by the
// analysis workers); `assessTrust` runs them all in this thread. Depends only on src/sim,
// src/analysis, src/search/evaluation.ts and src/formats, so it runs unchanged in a Web Worker.
import type { CreatureFile, GaitFile } from '../formats/types.ts';
import { MAX_DT, MIN_DT } from '../limits.ts';
import { compile, compileGait, runTrial, type Controller, type Model, type State } from '../sim/index.ts';
import { perturbStart, scoreOf, type Metric, type RobustStarts } from '../search/evaluation.ts';
import { sectionTolerance } from './bifurcation.ts';
import { ensembleStats, spreadOf, type EnsembleStats, type Spread } from './ensemble-stats.ts';
import { largestLyapunov } from './lyapunov.ts';
import { detectPeriod } from './periodicity.ts';
import { poincareSection } from './poincare.ts';
import { FAR_OFF_FRACTION, FLIP_DEG, TRUST_SCORE_FLOOR, trustVerdict } from './trust-verdict.ts';

export { TRUST_TOLERANCE, TRUST_SCORE_FLOOR, FAR_OFF_FRACTION, LYAPUNOV_LIMIT, FELL_MAJORITY, FLIP_DEG } from './trust-verdict.ts';

export type Verdict = 'robust' | 'knife-edge' | 'chaotic' | 'fell';
export const VERDICTS: readonly Verdict[] = ['robust', 'knife-edge', 'chaotic', 'fell'];

/** Members of the ensemble by default: the standard error is then a quarter of the spread. */
export const DEFAULT_MEMBERS = 16;
/** Control cycles of the Poincaré section by default (half dropped as transient); `period` uses 200. */
export const DEFAULT_CYCLES = 120;
/** Cycles of the Lyapunov estimate after the transient, at most; `period` uses 100. */
export const LYAPUNOV_CYCLES = 40;
/** Simulated seconds the section may take: a slow gait gets fewer cycles, so the cost stays bounded. */
export const MAX_SECTION_SECONDS = 60;
/** Fewer kept cycles than this and the period is not checked (the gait's cycle is too long). */
export const MIN_KEPT_CYCLES = 4;
/** The step factors: the creature's dt, dt/2, dt/4. */
export const DT_DIVISORS = [1, 2, 4] as const;
/** The perturbed starts, as the search's `--robust` and issue 8 specify them. */
export const TRUST_PERTURBATION = { jointDeg: 0.5, rootVelocity: 0.01 };
export const TRUST_SEED = 1;
/** Largest accepted settings (every input has a limit). */
export const MAX_MEMBERS = 256;
export const MAX_CYCLES = 2000;

export interface TrustOptions {
  dt?: number; // s, default the creature's
  duration?: number; // s of each trial, default 4
  metric?: Metric; // default 'distance'
  fallGuard?: boolean;
  maxRootTurnDeg?: number;
  members?: number; // default 16
  cycles?: number; // default 120
  seed?: number; // of the perturbed starts, default 1
}

export interface TrustSettings {
  dt: number; duration: number; metric: Metric; fallGuard: boolean; maxRootTurnDeg: number | null;
  members: number; cycles: number; transient: number; lyapunovCycles: number; seed: number; jointDeg: number; rootVelocity: number;
}

export interface TrialOutcome {
  score: number | null; // null when the trial failed (no score)
  failed: boolean; // blew up, or a guard ended it
  fell: boolean; // a guard ended it, or the root turned past FLIP_DEG (flipped over)
  reason: string | null;
  steps: number;
}

/** One task's result: the section (period), the Lyapunov run, or one trial. */
export type TrustPart =
  | { kind: 'period'; period: number | null; cycles: number; kept: number; failed: boolean; reason: string | null; steps: number }
  | { kind: 'lyapunov'; perSecond: number | null; perCycle: number | null; cycles: number; steps: number }
  | { kind: 'trial'; divisor: number; member: number | null; outcome: TrialOutcome };

export interface TrustReport {
  verdict: Verdict;
  reasons: string[];
  settings: TrustSettings;
  period: number | null;
  lyapunov: { perSecond: number | null; perCycle: number | null; cycles: number };
  section: { cycles: number; kept: number; failed: boolean; reason: string | null };
  /** Per step (dt, dt/2, dt/4): the single nominal trial and the ensemble. */
  steps: { dt: number; single: TrialOutcome; ensemble: EnsembleStats; down: number; farOff: number }[];
  /** How far the single scores, and the ensemble means, at dt, dt/2, dt/4 are apart. */
  agreement: { single: Spread; ensemble: Spread };
  /** Every duration a whole number of steps at dt (hence at dt/2, dt/4); else the controller carries the remainder over. */
  durationsWhole: boolean;
  cost: { steps: number; tasks: number };
}

/** The settings after defaults and limits; throws (naming the option) on an out-of-range value. */
export function trustSettings(creature: CreatureFile, gait: GaitFile, o: TrustOptions = {}): TrustSettings {
  const dt = o.dt ?? creature.simulation.dt;
  const members = o.members ?? DEFAULT_MEMBERS;
  const wanted = o.cycles ?? DEFAULT_CYCLES;
  const duration = o.duration ?? 4;
  // The limits of src/limits.ts, at dt/4 too (the verdict compares dt, dt/2 and dt/4).
  if (!(dt >= 4 * MIN_DT && dt <= MAX_DT)) throw new RangeError(`dt: must be ≥ ${(4 * MIN_DT).toExponential()} and ≤ ${MAX_DT} s (got ${dt})`);
  if (!(Number.isInteger(members) && members >= 1 && members <= MAX_MEMBERS)) throw new RangeError(`members: must be an integer in 1–${MAX_MEMBERS}`);
  if (!(Number.isInteger(wanted) && wanted >= 2 && wanted <= MAX_CYCLES)) throw new RangeError(`cycles: must be an integer in 2–${MAX_CYCLES}`);
  if (!(duration > 0 && duration <= 60)) throw new RangeError(`duration: must be > 0 and ≤ 60 s`);
  const T = gait.durations.reduce((a, b) => a + b, 0);
  const cycles = Math.max(0, Math.min(wanted, Math.floor(MAX_SECTION_SECONDS / T)));
  const transient = Math.floor(cycles / 2);
  return {
    dt, duration, metric: o.metric ?? 'distance', fallGuard: o.fallGuard ?? false, maxRootTurnDeg: o.maxRootTurnDeg ?? null,
    members, cycles, transient, lyapunovCycles: cycles - transient < MIN_KEPT_CYCLES ? 0 : Math.min(LYAPUNOV_CYCLES, cycles - transient), seed: o.seed ?? TRUST_SEED, ...TRUST_PERTURBATION,
  };
}

/** Tasks: 0 the section, 1 the Lyapunov run, then per divisor the nominal trial and the M members. */
export function trustTaskCount(s: TrustSettings): number {
  return 2 + DT_DIVISORS.length * (1 + s.members);
}

/** The runner of one job: compiles once, then runs tasks by index (in a worker or in this thread). */
export function trustRunner(creature: CreatureFile, gait: GaitFile, options: TrustOptions = {}): (task: number) => TrustPart {
  const s = trustSettings(creature, gait, options);
  const m = compile(creature);
  const ctrl = compileGait(m, gait);
  const period = gait.durations.reduce((a, b) => a + b, 0);
  const starts: RobustStarts = { starts: s.members, jointDeg: s.jointDeg, rootVelocity: s.rootVelocity, seed: s.seed };
  return (task) => {
    if (task === 0) return sectionPart(m, ctrl, s, period);
    if (task === 1) {
      if (s.lyapunovCycles < 1) return { kind: 'lyapunov', perSecond: null, perCycle: null, cycles: 0, steps: 0 };
      const l = largestLyapunov(m, ctrl, s.lyapunovCycles, s.transient, { dt: s.dt });
      const fin = (x: number) => (Number.isFinite(x) ? x : null);
      return { kind: 'lyapunov', perSecond: fin(l.perSecond), perCycle: fin(l.perCycle), cycles: l.cycles,
        steps: Math.round(((s.transient + 2 * l.cycles) * period) / s.dt) };
    }
    const { divisor, member } = trialTask(s, task);
    return { kind: 'trial', divisor, member, outcome: trial(m, ctrl, s, s.dt / divisor, member === null ? null : (st) => perturbStart(m, st, starts, member)) };
  };
}

/** Which trial task `task` (≥ 2) is: its step divisor, and the member (null: the nominal start). */
function trialTask(s: TrustSettings, task: number): { divisor: number; member: number | null } {
  const k = task - 2, per = 1 + s.members;
  const divisor = DT_DIVISORS[Math.floor(k / per)];
  if (divisor === undefined || !Number.isInteger(task)) throw new RangeError(`trust: no task ${task}`);
  return { divisor, member: k % per === 0 ? null : (k % per) - 1 };
}

/** What a task that could not be computed (a worker that died twice) reports: a failure, never a pass. */
export function failedTrustPart(creature: CreatureFile, gait: GaitFile, options: TrustOptions, task: number, reason: string): TrustPart {
  const s = trustSettings(creature, gait, options);
  if (task === 0) return { kind: 'period', period: null, cycles: s.cycles, kept: s.cycles - s.transient, failed: true, reason, steps: 0 };
  if (task === 1) return { kind: 'lyapunov', perSecond: null, perCycle: null, cycles: 0, steps: 0 };
  return { kind: 'trial', ...trialTask(s, task), outcome: { score: null, failed: true, fell: false, reason, steps: 0 } };
}

function sectionPart(m: Model, ctrl: Controller, s: TrustSettings, period: number): TrustPart {
  const kept = s.cycles - s.transient;
  if (kept < MIN_KEPT_CYCLES) return { kind: 'period', period: null, cycles: 0, kept: 0, failed: false, reason: null, steps: 0 };
  const sec = poincareSection(m, ctrl, s.cycles, [], { dt: s.dt });
  const states = sec.states.slice(s.transient);
  // A period must repeat at least three times in the kept cycles to count (two is a coincidence too easily).
  const maxPeriod = Math.max(1, Math.min(16, Math.floor(states.length / 3)));
  const p = sec.failed ? null : detectPeriod(states, { maxPeriod, tail: states.length, absTol: sectionTolerance(m.nDof) }).period;
  const last = sec.times.length ? sec.times[sec.times.length - 1] : 0;
  return { kind: 'period', period: p, cycles: s.cycles, kept: states.length, failed: sec.failed, reason: sec.reason,
    steps: Math.round((sec.failed ? last : s.cycles * period) / s.dt) };
}

function trial(m: Model, ctrl: Controller, s: TrustSettings, dt: number, onStart: ((st: State) => void) | null): TrialOutcome {
  // Flipping over ends no trial (the score stays what `windup simulate` reports) but counts as a fall.
  // Sampled every 50 steps (5 ms at 1e-4 s): a flip takes far longer than that.
  let theta0 = 0, flipped = false;
  const r = runTrial(m, ctrl, {
    duration: s.duration, dt, fallGuard: s.fallGuard, maxRootTurnDeg: s.maxRootTurnDeg ?? undefined, traceEvery: 50,
    onStart: (st) => {
      onStart?.(st);
      theta0 = st.q[2];
    },
    onSample: (st) => {
      if (st.q[2] - theta0 > FLIP_RAD || theta0 - st.q[2] > FLIP_RAD) flipped = true;
    },
  });
  const score = scoreOf(r, s.metric);
  const fell = r.fell || flipped;
  const reason = r.reason ?? (flipped ? `flipped: the root turned past ${FLIP_DEG}°` : null);
  return { score: Number.isFinite(score) ? score : null, failed: r.failed, fell, reason, steps: r.steps };
}

const FLIP_RAD = (FLIP_DEG * Math.PI) / 180;

/** Folds the tasks' results (any order) into the report. */
export function combineTrust(creature: CreatureFile, gait: GaitFile, options: TrustOptions, parts: readonly TrustPart[]): TrustReport {
  const s = trustSettings(creature, gait, options);
  let sec: Extract<TrustPart, { kind: 'period' }> | undefined, lyap: Extract<TrustPart, { kind: 'lyapunov' }> | undefined;
  const singles = new Map<number, TrialOutcome>();
  const members = new Map<number, TrialOutcome[]>(DT_DIVISORS.map((d) => [d, new Array<TrialOutcome>(s.members)]));
  let steps = 0;
  for (const p of parts) {
    if (p.kind === 'period') { sec = p; steps += p.steps; }
    else if (p.kind === 'lyapunov') { lyap = p; steps += p.steps; }
    else {
      steps += p.outcome.steps;
      if (p.member === null) singles.set(p.divisor, p.outcome);
      else members.get(p.divisor)![p.member] = p.outcome;
    }
  }
  // (Array.prototype.some skips holes, so count the members present instead.)
  if (!sec || !lyap || singles.size !== DT_DIVISORS.length || [...members.values()].some((a) => a.filter((x) => x !== undefined).length !== s.members))
    throw new Error('combineTrust: some tasks are missing');
  const perStep = DT_DIVISORS.map((d) => {
    const ms = members.get(d)!;
    const scores = ms.map((o) => (o.score === null ? -Infinity : o.score));
    const ensemble = ensembleStats(scores);
    const down = ms.filter((o) => o.failed || o.fell).length;
    const median = ensemble.median;
    const farOff = ms.filter((o) => o.score === null || median === null || farFrom(o.score, median)).length;
    return { dt: s.dt / d, single: singles.get(d)!, ensemble, down, farOff };
  });
  const agreement = { single: spreadOf(perStep.map((p) => p.single.score)), ensemble: spreadOf(perStep.map((p) => p.ensemble.mean)) };
  const report: Omit<TrustReport, 'verdict' | 'reasons'> = {
    settings: s, period: sec.period, lyapunov: { perSecond: lyap.perSecond, perCycle: lyap.perCycle, cycles: lyap.cycles },
    section: { cycles: sec.cycles, kept: sec.kept, failed: sec.failed, reason: sec.reason }, steps: perStep, agreement,
    durationsWhole: gait.durations.every((d) => Math.abs(d / s.dt - Math.round(d / s.dt)) < 1e-6),
    cost: { steps, tasks: parts.length },
  };
  const { verdict, reasons } = trustVerdict(report);
  return { verdict, reasons, ...report };
}

function farFrom(x: number, median: number): boolean {
  return Math.abs(x - median) > Math.max(FAR_OFF_FRACTION * Math.abs(median), TRUST_SCORE_FLOOR);
}

/** The whole assessment in this thread. Deterministic: the same files and options give the same report. */
export function assessTrust(creature: CreatureFile, gait: GaitFile, options: TrustOptions = {}): TrustReport {
  const run = trustRunner(creature, gait, options);
  const n = trustTaskCount(trustSettings(creature, gait, options));
  const parts: TrustPart[] = [];
  for (let k = 0; k < n; k++) parts.push(run(k));
  return combineTrust(creature, gait, options, parts);
}

/** The verdict with its key numbers, small enough for a gait file's provenance or a tooltip. */
export interface TrustSummary {
  verdict: Verdict;
  reasons: string[];
  period: number | null;
  lyapunov: number | null; // 1/s
  dt: number[]; // s: dt, dt/2, dt/4
  single: (number | null)[]; // the nominal score at each
  ensemble: { mean: number | null; se: number | null; sd: number | null; min: number | null; max: number | null; failed: number }[];
  settings: { members: number; cycles: number; duration: number; metric: Metric; seed: number };
}

export function trustSummary(r: TrustReport): TrustSummary {
  return {
    verdict: r.verdict, reasons: r.reasons, period: r.period, lyapunov: r.lyapunov.perSecond,
    dt: r.steps.map((p) => p.dt), single: r.steps.map((p) => p.single.score),
    ensemble: r.steps.map(({ ensemble: e }) => ({ mean: e.mean, se: e.se, sd: e.sd, min: e.min, max: e.max, failed: e.members - e.counted })),
    settings: { members: r.settings.members, cycles: r.settings.cycles, duration: r.settings.duration, metric: r.settings.metric, seed: r.settings.seed },
  };
}

/**
 * The assessment with the tasks run elsewhere: `run` gets the task indices and returns their parts
 * (in any order), e.g. an analysis pool on the job `{ kind: 'trust', files, options }` — Web Workers
 * in the app (createWebAnalysisPool), worker_threads in the CLI. Same report as assessTrust.
 */
export async function assessTrustWith(creature: CreatureFile, gait: GaitFile, options: TrustOptions,
  run: (tasks: number[]) => Promise<readonly TrustPart[]>): Promise<TrustReport> {
  const n = trustTaskCount(trustSettings(creature, gait, options));
  return combineTrust(creature, gait, options, await run(Array.from({ length: n }, (_, k) => k)));
}
