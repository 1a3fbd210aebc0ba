// `windup synth`: both phases of synthesis on a creature file, in worker_threads, with progress
// (and an ETA) on stderr and the result as JSON on stdout; the gait is written with provenance.
import type { CreatureFile } from '../formats/types.ts';
import { serialiseGait } from '../formats/index.ts';
import { createInlineEvaluator, type Evaluator } from '../search/evaluator.ts';
import { createNodePool } from '../search/node-pool.ts';
import { trustSummary } from '../analysis/trust.ts';
import { trustReport } from './trust.ts';
import { DEFAULT_ENSEMBLE, MAX_MEMBERS } from '../search/evaluation.ts';
import { defaultSettings, NoRobustGaitError, STRATEGIES, synthesise, type Strategy, type SynthResult, type SynthSettings } from '../search/synth.ts';
import { MAX_CLI_RUNS, MAX_CLI_TRIALS, MAX_DT, MAX_DURATION, MAX_POSES, MAX_SEED, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS, MIN_DT, MIN_DURATION } from '../limits.ts';
import { MAX_SECTION_SECONDS } from '../analysis/trust.ts';
import { checkTrialSteps, dtFlag, integerIn, oneOf, parseFlags, poseDurationFlag, positiveNumber, trialSecondsFlag, workersFlag } from './args.ts';
import { UserError } from './errors.ts';
import { allFailedError, tallied } from './failure-count.ts';
import { probeWritable, writeFileSafe } from './safe-write.ts';
import { unwrap } from './simulate.ts';
import { parseCreatureText } from '../formats/index.ts';
import { readInputText } from './read-input.ts';
import { shardOf, withShardFormat, SHARD_USAGE, type Shard } from './shard.ts';
import { synthShard } from './synth-shard.ts';
import { progressLine } from './progress.ts';

export const SYNTH_USAGE = `usage: windup synth --creature FILE [--seed N] [--random N] [--keep K] [--trials N]
         [--strategy ${STRATEGIES.join('|')}] [--changes K] [--delta F] [--t0 T] [--sigma F] [--lambda L]
         [--restarts R] [--poses N] [--duration-per-pose S] [--timing fixed|period|durations] [--interpolation hold|linear]
         [--transitions timed|events]
         [--metric distance|distance-per-effort] [--fall-guard on|off] [--max-turn DEG]
         [--objective ensemble|periodic|single] [--ensemble M] [--race on|off] [--robust N (= --ensemble N)]
         [--trial-duration S] [--dt S] [--require robust] [--workers W] [--out GAIT]
Defaults: seed 1, random 100, keep 5, trials 500, strategy random-delta, changes 1, delta 0.5 (of each range),
t0 0.05 (score units), sigma 0.2, lambda 4, restarts 1, poses 4 (Luxo 3), duration-per-pose 0.08 s (Luxo 0.12),
timing fixed, hold, transitions timed (events: each state may also end on a foot's touchdown or lift-off,
the durations being timeouts; docs/events.md), metric distance, fall guard off, objective ensemble (the mean over
M = ${DEFAULT_ENSEMBLE.members} perturbed starts, odd ones at dt/${DEFAULT_ENSEMBLE.dtDivisor}; M ≤ ${MAX_MEMBERS}), race on, trial 4 s, the creature's dt,
one worker per core. --objective single is the paper's one nominal trial; --objective periodic is the ensemble with each
member's distance weighted by how well its last three control cycles repeat (docs/synthesis.md). The result carries its
trust verdict (robust, knife-edge, chaotic or fell: docs/analysis.md); --require robust returns the best robust gait among the
best 8 distinct finalists, or exits 2 if none is. The gait is written only with --out (checked before the search).
Limits: --dt in [${MIN_DT}, ${MAX_DT}] s, --duration-per-pose in [${MIN_DURATION}, ${MAX_DURATION}] s and ≥ dt, --trial-duration ≤ ${MAX_TRIAL_SECONDS} s
and ≤ ${MAX_TRIAL_STEPS} steps at dt/4 (the verdict's finest step), --random and --trials ≤ ${MAX_CLI_TRIALS}, --poses ≤ ${MAX_POSES},
--workers 0 (this thread) to the machine's cores.
--shard I/N: run phase 1 (every shard runs the same, deterministic) and the restarts r with r mod N = I, and write
shard-I-of-N.json next to --out GAIT (or in the current directory); windup merge runs the trust verdict of the best and
writes GAIT and the summary the unsharded command gives. Not with --require robust.
${SHARD_USAGE}`;

const FLAGS = {
  creature: { required: true, value: 'FILE' }, seed: { value: 'N' }, random: { value: 'N' }, keep: { value: 'K' },
  trials: { value: 'N' }, strategy: { value: 'S' }, changes: { value: 'K' }, delta: { value: 'F' }, t0: { value: 'T' },
  sigma: { value: 'F' }, lambda: { value: 'L' }, restarts: { value: 'R' }, poses: { value: 'N' },
  'duration-per-pose': { value: 'S' }, timing: { value: 'fixed|period|durations' }, interpolation: { value: 'hold|linear' },
  transitions: { value: 'timed|events' },
  metric: { value: 'distance|distance-per-effort' }, 'fall-guard': { value: 'on|off' }, 'max-turn': { value: 'DEG' },
  shard: { value: 'I/N' }, shards: { value: 'N' }, 'shard-format': { value: 'json|json.gz' },
  robust: { value: 'N' }, objective: { value: 'ensemble|periodic|single' }, ensemble: { value: 'M' }, race: { value: 'on|off' }, 'trial-duration': { value: 'S' }, dt: { value: 'S' }, workers: { value: 'W' }, out: { value: 'GAIT' }, require: { value: 'robust' },
};

function integer(flag: string, text: string, min: number, max: number): number {
  const x = /^[+-]?\d+$/.test(text.trim()) ? Number(text) : NaN;
  if (!(Number.isSafeInteger(x) && x >= min)) throw new UserError(`--${flag}: must be an integer ≥ ${min}`);
  if (x > max) throw new UserError(`--${flag}: must be at most ${max} (got ${x})`);
  return x;
}

const count = (flag: string, text: string, max: number) => integer(flag, text, 1, max);

export function parseSynthFlags(argv: readonly string[]): { creature: CreatureFile; creatureText: string; settings: SynthSettings; workers: number | null;
  out: string | null; requireRobust: boolean; shard: Shard | undefined } {
  const f = parseFlags(argv, FLAGS);
  const shard = withShardFormat(shardOf(f.shard, f.shards), f['shard-format']);
  const workers = f.workers ? workersFlag(f.workers) : null;
  const poses = f.poses ? count('poses', f.poses, MAX_POSES) : undefined;
  const creatureText = readInputText(f.creature, '--creature');
  const creature = unwrap(f.creature, parseCreatureText(creatureText));
  const base = defaultSettings(creature, poses ? { space: { ...defaultSettings(creature).space, nState: poses } } : {});
  const s: SynthSettings = structuredClone(base);
  if (f.seed) s.seed = integer('seed', f.seed, 0, MAX_SEED);
  if (f.random) s.random = count('random', f.random, MAX_CLI_TRIALS);
  if (f.keep) s.keep = count('keep', f.keep, MAX_CLI_RUNS);
  if (f.trials) s.trials = integer('trials', f.trials, 0, MAX_CLI_TRIALS);
  if (f.strategy) s.strategy = oneOf<Strategy>('strategy', f.strategy, STRATEGIES);
  if (f.changes) s.changes = count('changes', f.changes, MAX_CLI_RUNS);
  if (f.delta) s.deltaStart = positiveNumber('delta', f.delta, 1);
  if (f.t0) s.anneal = { ...s.anneal, t0: positiveNumber('t0', f.t0, 1e6), tEnd: positiveNumber('t0', f.t0, 1e6) / 100 };
  if (f.sigma) s.sigma = positiveNumber('sigma', f.sigma, 1);
  if (f.lambda) s.lambda = count('lambda', f.lambda, MAX_CLI_RUNS);
  if (f.restarts) s.restarts = count('restarts', f.restarts, MAX_CLI_RUNS);
  if (f['duration-per-pose']) s.space.duration = poseDurationFlag('duration-per-pose', f['duration-per-pose']);
  if (f.timing) s.space.timing = oneOf('timing', f.timing, ['fixed', 'period', 'durations'] as const);
  if (f.transitions) s.space.transitions = oneOf('transitions', f.transitions, ['timed', 'events'] as const);
  if (f.interpolation) s.space.interpolation = oneOf('interpolation', f.interpolation, ['hold', 'linear'] as const);
  if (f.metric) s.trial.metric = oneOf('metric', f.metric, ['distance', 'distance-per-effort'] as const);
  if (f['fall-guard']) s.trial.fallGuard = oneOf('fall-guard', f['fall-guard'], ['on', 'off'] as const) === 'on';
  if (f['max-turn']) s.trial.maxRootTurnDeg = positiveNumber('max-turn', f['max-turn'], 3600);
  parseObjective(f, s);
  if (f['trial-duration']) s.trial.duration = trialSecondsFlag('trial-duration', f['trial-duration']);
  if (f.dt) s.trial.dt = dtFlag(f.dt);
  if (s.restarts > s.keep) s.keep = s.restarts;
  checkSynthSteps(s, creature.simulation.dt, f.dt !== undefined);
  const requireRobust = f.require ? oneOf('require', f.require, ['robust'] as const) === 'robust' : false;
  // Its finalists come from every point any run scored, which no shard sees whole.
  if (requireRobust && shard) throw new UserError('--require robust: not with --shard (the finalists come from every point all restarts scored); run it unsharded');
  return { creature, creatureText, settings: s, workers, out: f.out ?? null, requireRobust, shard };
}

/** --objective, --ensemble M (or its old name --robust N), --race: the objective, seeded by --seed. */
function parseObjective(f: Record<string, string>, s: SynthSettings): void {
  if (f.robust && f.ensemble) throw new UserError('--robust: is the old name of --ensemble; give one of them');
  const objective = f.objective ? oneOf('objective', f.objective, ['ensemble', 'periodic', 'single'] as const) : 'ensemble';
  const flag = f.ensemble ? 'ensemble' : 'robust';
  const text = f.ensemble ?? f.robust;
  const members = text === undefined ? DEFAULT_ENSEMBLE.members : integer(flag, text, 1, MAX_MEMBERS);
  if (objective === 'single') {
    if (text !== undefined) throw new UserError(`--${flag}: needs --objective ensemble (the single objective has one trial)`);
    if (f.race) throw new UserError('--race: needs --objective ensemble (the single objective has nothing to race)');
    delete s.trial.ensemble;
    return;
  }
  const race = f.race ? oneOf('race', f.race, ['on', 'off'] as const) === 'on' : DEFAULT_ENSEMBLE.race;
  s.trial.ensemble = { ...DEFAULT_ENSEMBLE, members, race, seed: s.seed };
  if (objective === 'periodic') s.trial.periodic = true;
}

/** Before any work: a pose longer than one step, and the longest runs within MAX_TRIAL_STEPS: the
 *  finalists' trust verdict re-runs each trial at dt/4 and takes a section of up to
 *  MAX_SECTION_SECONDS at dt. */
function checkSynthSteps(s: SynthSettings, creatureDt: number, dtGiven: boolean): void {
  const dt = s.trial.dt ?? creatureDt;
  const dtName = dtGiven ? '--dt' : "the creature's dt";
  if (s.space.duration < dt) throw new UserError(`--duration-per-pose: ${s.space.duration} s is shorter than one time step (${dtName} ${dt} s)`);
  checkTrialSteps(s.trial.duration ?? 4, dt, `--trial-duration with ${dtName}`, 4);
  checkTrialSteps(MAX_SECTION_SECONDS, dt, `${dtName} (the trust verdict's ${MAX_SECTION_SECONDS}-s section)`);
}

export async function synthCommand(argv: readonly string[]): Promise<string> {
  const parsed = parseSynthFlags(argv);
  if (parsed.shard) return synthShard(parsed, parsed.shard);
  const { creature, settings, workers, out, requireRobust } = parsed;
  if (out) probeWritable(out);
  const job = { creature, space: settings.space, trial: settings.trial };
  // --workers 0 runs in this thread (no workers at all): the fallback, and a check of determinism.
  const { ev, tally } = tallied(workers === 0 ? createInlineEvaluator(job) : createNodePool(job, workers ? { workers } : {}));
  const t0 = performance.now();
  const progress = progressLine(process.stderr);
  try {
    const r = await synthesise(ev, creature, settings, {
      onProgress: (p) => progress(p.phase === 'random' ? 'phase 1 (random)' : p.phase === 'trust' ? 'trust verdict (finalists)' : `phase 2 (${settings.strategy})`, p.done, p.total),
      requireRobust,
      // The verdicts' tasks in worker_threads too (after the search, so the pools never compete).
      assess: (c, g, o) => trustReport({ creature: c, gait: g }, o, workers),
    }).catch((e: unknown) => {
      progress.end();
      throw e instanceof NoRobustGaitError ? new UserError(`--require robust: ${e.message}`) : allFailedError('synth', tally, e);
    });
    progress.end();
    const seconds = (performance.now() - t0) / 1000;
    if (out) writeFileSafe(out, serialiseGait(r.gait)); // the previous gait stays whole if this fails
    return synthSummary(r, seconds, ev.workers, out, requireRobust);
  } finally {
    await ev.close();
  }
}

/** The JSON summary of a synthesis (one run's or a merge's). */
export function synthSummary(r: SynthResult, seconds: number, workers: number, out: string | null, requireRobust: boolean): string {
  return JSON.stringify({
    score: r.score, objective: r.objective, objectiveStandardError: r.objectiveStandardError, members: r.members,
    randomBestScore: r.randomBestScore, trials: r.trials, failedTrials: r.failedTrials, fellTrials: r.fellTrials,
    seconds: +seconds.toFixed(3), trialsPerSecond: +(r.trials / seconds).toFixed(1), workers, out,
    trust: trustSummary(r.trust), ...(requireRobust ? { finalists: r.finalists } : {}),
    modes: r.modes.map((m) => m.score),
  });
}
