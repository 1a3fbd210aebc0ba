// `windup synth`: both phases of synthesis on a creature file, in worker_threads, with progress
// (and an ETA) on stderr and the result as JSON on stdout; the gait is written with provenance.
import { writeFileSync } from 'node:fs';
import type { CreatureFile } from '../formats/types.ts';
import { serialiseGait } from '../formats/index.ts';
import { createInlineEvaluator, type Evaluator } from '../search/evaluator.ts';
import { createNodePool } from '../search/node-pool.ts';
import { trustSummary } from '../analysis/trust.ts';
import { trustReport } from './trust.ts';
import { DEFAULT_ENSEMBLE, MAX_MEMBERS } from '../search/evaluation.ts';
import { defaultSettings, NoRobustGaitError, STRATEGIES, synthesise, type Strategy, type SynthSettings } from '../search/synth.ts';
import { parseFlags, positiveInteger, positiveNumber } from './args.ts';
import { UserError } from './errors.ts';
import { loadCreature } from './simulate.ts';
import { progressLine } from './progress.ts';

export const SYNTH_USAGE = `usage: windup synth --creature FILE [--seed N] [--random N] [--keep K] [--trials N]
         [--strategy ${STRATEGIES.join('|')}] [--changes K] [--delta F] [--t0 T] [--sigma F] [--lambda L]
         [--restarts R] [--poses N] [--duration-per-pose S] [--timing fixed|period|durations] [--interpolation hold|linear]
         [--transitions timed|events]
         [--metric distance|distance-per-effort] [--fall-guard on|off] [--max-turn DEG]
         [--objective ensemble|single] [--ensemble M] [--race on|off] [--robust N (= --ensemble N)]
         [--trial-duration S] [--dt S] [--require robust] [--workers W] [--out GAIT]
Defaults: seed 1, random 100, keep 5, trials 500, strategy random-delta, changes 1, delta 0.5 (of each range),
t0 0.05 (score units), sigma 0.2, lambda 4, restarts 1, poses 4 (Luxo 3), duration-per-pose 0.08 s (Luxo 0.12),
timing fixed, hold, transitions timed (events: each state may also end on a foot's touchdown or lift-off,
the durations being timeouts; docs/events.md), metric distance, fall guard off, objective ensemble (the mean over
M = ${DEFAULT_ENSEMBLE.members} perturbed starts, odd ones at dt/${DEFAULT_ENSEMBLE.dtDivisor}; M ≤ ${MAX_MEMBERS}), race on, trial 4 s, the creature's dt,
one worker per core. --objective single is the paper's one nominal trial. The result carries its trust verdict
(robust, knife-edge, chaotic or fell: docs/analysis.md); --require robust returns the best robust gait among the
best 8 distinct finalists, or exits 2 if none is.`;

const FLAGS = {
  creature: { required: true, value: 'FILE' }, seed: { value: 'N' }, random: { value: 'N' }, keep: { value: 'K' },
  trials: { value: 'N' }, strategy: { value: 'S' }, changes: { value: 'K' }, delta: { value: 'F' }, t0: { value: 'T' },
  sigma: { value: 'F' }, lambda: { value: 'L' }, restarts: { value: 'R' }, poses: { value: 'N' },
  'duration-per-pose': { value: 'S' }, timing: { value: 'fixed|period|durations' }, interpolation: { value: 'hold|linear' },
  transitions: { value: 'timed|events' },
  metric: { value: 'distance|distance-per-effort' }, 'fall-guard': { value: 'on|off' }, 'max-turn': { value: 'DEG' },
  robust: { value: 'N' }, objective: { value: 'ensemble|single' }, ensemble: { value: 'M' }, race: { value: 'on|off' }, 'trial-duration': { value: 'S' }, dt: { value: 'S' }, workers: { value: 'W' }, out: { value: 'GAIT' }, require: { value: 'robust' },
};

function oneOf<T extends string>(flag: string, text: string, options: readonly T[]): T {
  if (!(options as readonly string[]).includes(text)) throw new UserError(`--${flag}: must be one of ${options.join(', ')} (got "${text}")`);
  return text as T;
}

function integer(flag: string, text: string, min: number): number {
  const x = /^[+-]?\d+$/.test(text.trim()) ? Number(text) : NaN;
  if (!(Number.isSafeInteger(x) && x >= min)) throw new UserError(`--${flag}: must be an integer ≥ ${min}`);
  return x;
}

export function parseSynthFlags(argv: readonly string[]): { creature: CreatureFile; settings: SynthSettings; workers: number | null; out: string | null; requireRobust: boolean } {
  const f = parseFlags(argv, FLAGS);
  const creature = loadCreature(f.creature, '--creature');
  const base = defaultSettings(creature, f.poses ? { space: { ...defaultSettings(creature).space, nState: positiveInteger('poses', f.poses) } } : {});
  const s: SynthSettings = structuredClone(base);
  if (f.seed) s.seed = integer('seed', f.seed, 0);
  if (f.random) s.random = positiveInteger('random', f.random);
  if (f.keep) s.keep = positiveInteger('keep', f.keep);
  if (f.trials) s.trials = integer('trials', f.trials, 0);
  if (f.strategy) s.strategy = oneOf<Strategy>('strategy', f.strategy, STRATEGIES);
  if (f.changes) s.changes = positiveInteger('changes', f.changes);
  if (f.delta) s.deltaStart = positiveNumber('delta', f.delta, 1);
  if (f.t0) s.anneal = { ...s.anneal, t0: positiveNumber('t0', f.t0, 1e6), tEnd: positiveNumber('t0', f.t0, 1e6) / 100 };
  if (f.sigma) s.sigma = positiveNumber('sigma', f.sigma, 1);
  if (f.lambda) s.lambda = positiveInteger('lambda', f.lambda);
  if (f.restarts) s.restarts = positiveInteger('restarts', f.restarts);
  if (f['duration-per-pose']) s.space.duration = positiveNumber('duration-per-pose', f['duration-per-pose'], 10);
  if (f.timing) s.space.timing = oneOf('timing', f.timing, ['fixed', 'period', 'durations'] as const);
  if (f.transitions) s.space.transitions = oneOf('transitions', f.transitions, ['timed', 'events'] as const);
  if (f.interpolation) s.space.interpolation = oneOf('interpolation', f.interpolation, ['hold', 'linear'] as const);
  if (f.metric) s.trial.metric = oneOf('metric', f.metric, ['distance', 'distance-per-effort'] as const);
  if (f['fall-guard']) s.trial.fallGuard = oneOf('fall-guard', f['fall-guard'], ['on', 'off'] as const) === 'on';
  if (f['max-turn']) s.trial.maxRootTurnDeg = positiveNumber('max-turn', f['max-turn'], 3600);
  parseObjective(f, s);
  if (f['trial-duration']) s.trial.duration = positiveNumber('trial-duration', f['trial-duration'], 3600);
  if (f.dt) s.trial.dt = positiveNumber('dt', f.dt, 0.01);
  if (s.restarts > s.keep) s.keep = s.restarts;
  const workers = f.workers ? integer('workers', f.workers, 0) : null;
  const requireRobust = f.require ? oneOf('require', f.require, ['robust'] as const) === 'robust' : false;
  return { creature, settings: s, workers, out: f.out ?? null, requireRobust };
}

/** --objective, --ensemble M (or its old name --robust N), --race: the objective, seeded by --seed. */
function parseObjective(f: Record<string, string>, s: SynthSettings): void {
  if (f.robust && f.ensemble) throw new UserError('--robust: is the old name of --ensemble; give one of them');
  const objective = f.objective ? oneOf('objective', f.objective, ['ensemble', 'single'] as const) : 'ensemble';
  const flag = f.ensemble ? 'ensemble' : 'robust';
  const text = f.ensemble ?? f.robust;
  const members = text === undefined ? DEFAULT_ENSEMBLE.members : integer(flag, text, 1);
  if (members > MAX_MEMBERS) throw new UserError(`--${flag}: must be at most ${MAX_MEMBERS} (got ${members})`);
  if (objective === 'single') {
    if (text !== undefined) throw new UserError(`--${flag}: needs --objective ensemble (the single objective has one trial)`);
    if (f.race) throw new UserError('--race: needs --objective ensemble (the single objective has nothing to race)');
    delete s.trial.ensemble;
    return;
  }
  const race = f.race ? oneOf('race', f.race, ['on', 'off'] as const) === 'on' : DEFAULT_ENSEMBLE.race;
  s.trial.ensemble = { ...DEFAULT_ENSEMBLE, members, race, seed: s.seed };
}

export async function synthCommand(argv: readonly string[]): Promise<string> {
  const { creature, settings, workers, out, requireRobust } = parseSynthFlags(argv);
  const job = { creature, space: settings.space, trial: settings.trial };
  // --workers 0 runs in this thread (no workers at all): the fallback, and a check of determinism.
  const ev: Evaluator = workers === 0 ? createInlineEvaluator(job) : createNodePool(job, workers ? { workers } : {});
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
      throw e instanceof NoRobustGaitError ? new UserError(`--require robust: ${e.message}`) : e;
    });
    progress.end();
    const seconds = (performance.now() - t0) / 1000;
    if (out) {
      try {
        writeFileSync(out, serialiseGait(r.gait));
      } catch (e) {
        throw new UserError(`--out: cannot write "${out}" (${(e as NodeJS.ErrnoException).code ?? String(e)})`);
      }
    }
    return JSON.stringify({
      score: r.score, objective: r.objective, objectiveStandardError: r.objectiveStandardError, members: r.members,
      randomBestScore: r.randomBestScore, trials: r.trials, failedTrials: r.failedTrials, fellTrials: r.fellTrials,
      seconds: +seconds.toFixed(3), trialsPerSecond: +(r.trials / seconds).toFixed(1), workers: ev.workers, out,
      trust: trustSummary(r.trust), ...(requireRobust ? { finalists: r.finalists } : {}),
      modes: r.modes.map((m) => m.score),
    });
  } finally {
    await ev.close();
  }
}
