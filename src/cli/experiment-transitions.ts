// `windup experiment transitions`: timed against event-driven pose graphs (issue 8 item 3, the
// paper's §5–6 remedy for chaos). For each creature and seed it runs `windup synth` twice with the
// same seed and budget (synth's defaults: the ensemble objective with racing; durations searched;
// the event-driven run also searches which foot event ends each state, the durations then being
// timeouts) and takes each result's trust verdict (src/analysis/trust.ts, computed by synth on the
// gait it returns): period, Lyapunov exponent, single scores and ensemble means at dt, dt/2, dt/4.
// A gait counts as *robust* here as issue 8 item 3 defines it: period 1, λ < 0, and the ensemble
// mean at dt/4 within 5 % of the mean at dt, and not fallen (a creature that flips over and lies
// still is period 1 with λ < 0 too); the verdict's word, stricter, is reported beside it.
// Each gait is kept in the output, so a robust one can be shipped with its provenance.
import type { CreatureFile, GaitFile } from '../formats/types.ts';
import { type TrustReport, type Verdict } from '../analysis/trust.ts';
import { DEFAULT_ENSEMBLE, MAX_MEMBERS } from '../search/evaluation.ts';
import { createInlineEvaluator } from '../search/evaluator.ts';
import { allFailedError, tallied } from './failure-count.ts';
import { createNodePool } from '../search/node-pool.ts';
import { defaultSettings, synthesise, type SynthSettings } from '../search/synth.ts';
import type { Transitions } from '../search/space.ts';
import { csvRow } from '../formats/csv.ts';
import { oneOf, parseFlags, positiveInteger, workersFlag } from './args.ts';
import { UserError } from './errors.ts';
import { probeWritable, writeFileSafe, writeFilesSafe } from './safe-write.ts';
import { shippedCreaturePath } from './shipped.ts';
import { terminalSafeJson } from './terminal.ts';
import { loadCreature } from './simulate.ts';
import { trustReport } from './trust.ts';

export const TRANSITIONS_USAGE = `usage: windup experiment transitions [--creatures luxo,bounder,cheetah] [--seeds N] [--first-seed S]
         [--random N] [--trials N] [--objective ensemble|periodic] [--ensemble M] [--members M] [--cycles N] [--workers W]
         [--out FILE.json] [--csv FILE.csv]
For each creature (public/creatures/NAME.json) and seed S…S+N−1: \`windup synth --timing durations\` with timed and
with event transitions (same seed and budget, synth's ensemble objective over --ensemble M starts), then each
result's trust verdict (--members M perturbed starts, N cycles); --objective periodic weights each member's distance by how well
its last three control cycles repeat (synth's --objective periodic). Per creature and mode: the fraction robust by issue 8 item 3 (period 1, λ < 0,
ensemble mean at dt/4 within 5 % of dt), the period-1 and λ < 0 counts, the verdicts, and the speeds.
Defaults: all three creatures, 10 seeds from 1, random 100, trials 500 (synth's), ensemble ${DEFAULT_ENSEMBLE.members} (synth's), members 16, cycles 120,
one worker per core; nothing is written without --out or --csv. Limits: seeds ≤ 50, random ≤ 2000, trials ≤ 5000,
members ≤ 256, cycles ≤ 2000, workers ≤ the machine's cores.`;

const AGREE = 0.05;

export interface GaitReport {
  creature: string; seed: number; transitions: Transitions;
  score: number | null; // the nominal score at dt (what `windup simulate` reports), m
  objective: number; // the ensemble mean the search maximised
  mean: (number | null)[]; // ensemble means at dt, dt/2, dt/4, m
  se: (number | null)[];
  single: (number | null)[]; // nominal scores at dt, dt/2, dt/4
  speed: number | null; // ensemble mean at dt / trial duration, m/s
  period: number | null; lyapunovPerSecond: number | null; lyapunovPerCycle: number | null;
  events: number; // states that end on an event
  verdict: Verdict;
  robust: boolean; // issue 8 item 3: period 1, λ < 0, mean at dt/4 within 5 % of dt — and not fallen (a creature lying on its back is period 1 too)
  seconds: number; // wall time of this synth + verdict
  gait: GaitFile;
}

export async function transitionsCommand(argv: readonly string[]): Promise<string> {
  const f = parseFlags(argv, {
    creatures: { value: 'A,B' }, seeds: { value: 'N' }, 'first-seed': { value: 'S' }, random: { value: 'N' }, trials: { value: 'N' },
    objective: { value: 'ensemble|periodic' }, ensemble: { value: 'M' }, members: { value: 'M' }, cycles: { value: 'N' }, workers: { value: 'W' }, out: { value: 'FILE' }, csv: { value: 'FILE' },
  });
  const names = (f.creatures ?? 'luxo,bounder,cheetah').split(',').map((s) => s.trim()).filter(Boolean);
  const creatures = names.map((n) => {
    const file = shippedCreaturePath(n);
    if (file === null) throw new UserError(`--creatures: "${n}" is not a shipped creature's name (e.g. luxo, bounder, cheetah)`);
    return loadCreature(file, '--creatures');
  });
  const bounded = (flag: string, text: string | undefined, def: number, max: number) => {
    const v = text ? positiveInteger(flag, text) : def;
    if (v > max) throw new UserError(`--${flag}: must be ≤ ${max} (got ${v})`);
    return v;
  };
  const seeds = bounded('seeds', f.seeds, 10, 50), firstSeed = bounded('first-seed', f['first-seed'], 1, 1000);
  const random = bounded('random', f.random, 100, 2000), trials = bounded('trials', f.trials, 500, 5000);
  const members = bounded('members', f.members, 16, 256), cycles = bounded('cycles', f.cycles, 120, 2000);
  const ensemble = bounded('ensemble', f.ensemble, DEFAULT_ENSEMBLE.members, MAX_MEMBERS);
  if (cycles < 2) throw new UserError('--cycles: must be ≥ 2');
  const periodic = f.objective ? oneOf('objective', f.objective, ['ensemble', 'periodic'] as const) === 'periodic' : false;
  const workers = f.workers ? workersFlag(f.workers) : null;

  for (const file of [f.out, f.csv]) if (file) probeWritable(file);
  const gaits = creatures.length * seeds * 2;
  process.stderr.write(`experiment transitions: ${creatures.length} creatures × ${seeds} seeds × 2 = ${gaits} gaits, `
    + `each synth ${random} random + ${trials} modify-and-test candidates (${periodic ? 'periodic' : 'ensemble'} objective, M = ${ensemble}, racing), `
    + `then a verdict of ${members} members × 3 steps and ${cycles} cycles\n`);

  const t0 = performance.now();
  const reports: GaitReport[] = [];
  for (const creature of creatures) {
    for (let seed = firstSeed; seed < firstSeed + seeds; seed++) {
      for (const transitions of ['timed', 'events'] as const) {
        const rep = await one(creature, seed, transitions, { random, trials, ensemble, periodic, members, cycles, workers });
        reports.push(rep);
        const { gait: _g, ...brief } = rep;
        process.stderr.write(`${terminalSafeJson(JSON.stringify(brief))}\n`);
        // Written after every gait (each time whole, by rename), so a long run's results so far are on disk.
        if (f.out) writeFileSafe(f.out, JSON.stringify({ partial: true, gaits: reports }, null, 2) + '\n');
      }
    }
  }
  const seconds = (performance.now() - t0) / 1000;
  const summary = summarise(reports);
  const budget = { seeds, firstSeed, random, trials, ensemble, members, cycles,
    objective: periodic ? `periodic, ensemble of ${ensemble} (synth's --objective periodic)` : `ensemble of ${ensemble} (synth's objective)` };
  const outputs = [];
  if (f.out) outputs.push({ path: f.out, data: JSON.stringify({ ...budget, seconds: +seconds.toFixed(1), summary, gaits: reports }, null, 2) + '\n' });
  if (f.csv) outputs.push({ path: f.csv, data: toCsv(reports) });
  writeFilesSafe(outputs);
  return JSON.stringify({ experiment: 'transitions', ...budget, seconds: +seconds.toFixed(1), gaits: reports.length, summary, out: f.out ?? null });
}

/** One `windup synth --seed S --timing durations --transitions T` and its verdict. */
async function one(creature: CreatureFile, seed: number, transitions: Transitions,
  o: { random: number; trials: number; ensemble: number; periodic: boolean; members: number; cycles: number; workers: number | null }): Promise<GaitReport> {
  const base = defaultSettings(creature, { seed, random: o.random, trials: o.trials });
  const s: SynthSettings = { ...base, space: { ...base.space, timing: 'durations', transitions },
    trial: { ...base.trial, ensemble: { ...base.trial.ensemble!, members: o.ensemble }, ...(o.periodic ? { periodic: true } : {}) } };
  const job = { creature, space: s.space, trial: s.trial };
  const { ev, tally } = tallied(o.workers === 0 ? createInlineEvaluator(job) : createNodePool(job, o.workers ? { workers: o.workers } : {}));
  const t = performance.now();
  try {
    const r = await synthesise(ev, creature, s, {
      trust: { members: o.members, cycles: o.cycles },
      assess: (c, g, opts) => trustReport({ creature: c, gait: g }, opts, o.workers),
    }).catch((e: unknown) => {
      throw allFailedError(`experiment transitions (${creature.name}, seed ${seed}, ${transitions})`, tally, e);
    });
    return { creature: creature.name, seed, transitions, ...fromReport(r.trust), objective: r.objective,
      events: (r.gait.events ?? []).filter((e) => e).length, seconds: +((performance.now() - t) / 1000).toFixed(1), gait: r.gait };
  } finally {
    await ev.close();
  }
}

/** The numbers of a verdict this experiment reports, and its item-3 robustness. */
export function fromReport(t: TrustReport): Pick<GaitReport, 'score' | 'mean' | 'se' | 'single' | 'speed' | 'period' | 'lyapunovPerSecond' | 'lyapunovPerCycle' | 'verdict' | 'robust'> {
  const mean = t.steps.map((p) => p.ensemble.mean), se = t.steps.map((p) => p.ensemble.se);
  const a = mean[0], b = mean[t.steps.length - 1];
  const agree = a !== null && b !== null && Math.abs(b - a) <= AGREE * Math.abs(a);
  const lam = t.lyapunov.perSecond;
  return {
    score: t.steps[0].single.score, mean, se, single: t.steps.map((p) => p.single.score),
    speed: a === null ? null : a / t.settings.duration, period: t.period, lyapunovPerSecond: lam, lyapunovPerCycle: t.lyapunov.perCycle,
    verdict: t.verdict, robust: t.verdict !== 'fell' && t.period === 1 && lam !== null && lam < 0 && agree,
  };
}

const median = (xs: number[]) => (xs.length === 0 ? null : xs.length % 2 ? xs[(xs.length - 1) / 2] : (xs[xs.length / 2 - 1] + xs[xs.length / 2]) / 2);

export function summarise(reports: readonly GaitReport[]) {
  const out: Record<string, unknown>[] = [];
  for (const creature of [...new Set(reports.map((r) => r.creature))]) {
    for (const transitions of ['timed', 'events'] as const) {
      const rs = reports.filter((r) => r.creature === creature && r.transitions === transitions);
      const speeds = (xs: readonly GaitReport[]) => xs.map((r) => r.speed).filter((v): v is number => v !== null).sort((x, y) => x - y);
      const robust = rs.filter((r) => r.robust), robustSpeeds = speeds(robust), all = speeds(rs);
      const verdicts = Object.fromEntries(['robust', 'knife-edge', 'chaotic', 'fell'].map((v) => [v, rs.filter((r) => r.verdict === v).length]));
      out.push({ creature, transitions, gaits: rs.length, robust: robust.length, robustFraction: rs.length ? robust.length / rs.length : null,
        period1: rs.filter((r) => r.period === 1).length, negativeLyapunov: rs.filter((r) => r.lyapunovPerSecond !== null && r.lyapunovPerSecond < 0).length,
        verdicts, medianSpeedRobust: median(robustSpeeds), maxSpeedRobust: robustSpeeds.length ? robustSpeeds[robustSpeeds.length - 1] : null,
        medianSpeed: median(all), maxSpeed: all.length ? all[all.length - 1] : null });
    }
  }
  return out;
}

export function toCsv(reports: readonly GaitReport[]): string {
  const head = ['creature', 'seed', 'transitions', 'events', 'score', 'objective', 'mean_dt', 'mean_dt2', 'mean_dt4', 'se_dt', 'speed', 'period',
    'lyapunov_per_s', 'verdict', 'robust_item3', 'seconds'];
  const v = (x: number | null | undefined) => (x === null || x === undefined ? '' : String(+x.toPrecision(6)));
  // RFC 4180 fields: a creature's name is data and may hold a comma or a quote.
  return [csvRow(head), ...reports.map((r) => csvRow([r.creature, r.seed, r.transitions, r.events, v(r.score), v(r.objective), v(r.mean[0]), v(r.mean[1]), v(r.mean[2]),
    v(r.se[0]), v(r.speed), r.period ?? '', v(r.lyapunovPerSecond), r.verdict, r.robust, r.seconds]))].join('\n') + '\n';
}

