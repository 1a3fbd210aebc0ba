// `windup experiment transitions`: timed against event-driven pose graphs (issue 8 item 3, the
// paper's §5–6 remedy for chaos). For each creature and seed it synthesises one timed and one
// event-driven gait with the same budget and the same seed (both search every state's duration;
// the event-driven one also which foot event ends each state, the durations then being
// timeouts), and reports for each gait: the period of its Poincaré section, its largest Lyapunov
// exponent, the single-trial score at dt and at dt/4, and its speed. A gait is counted *robust*
// when it is period 1, λ < 0 and its dt/4 score is within 5 % of its dt score. The cost is
// bounded by the flags (printed before the run) and the wall time is printed after it.
import { writeFileSync } from 'node:fs';
import { detectPeriod } from '../analysis/periodicity.ts';
import { largestLyapunov } from '../analysis/lyapunov.ts';
import { poincareSection } from '../analysis/poincare.ts';
import { sectionTolerance } from '../analysis/bifurcation.ts';
import type { CreatureFile, GaitFile } from '../formats/types.ts';
import { createInlineEvaluator, type Evaluator } from '../search/evaluator.ts';
import { createNodePool } from '../search/node-pool.ts';
import { defaultSettings, synthesise } from '../search/synth.ts';
import type { Transitions } from '../search/space.ts';
import { compile, compileGait, runTrial } from '../sim/index.ts';
import { parseFlags, positiveInteger } from './args.ts';
import { UserError } from './errors.ts';
import { loadCreature } from './simulate.ts';

export const TRANSITIONS_USAGE = `usage: windup experiment transitions [--creatures luxo,bounder,cheetah] [--seeds N] [--random N] [--trials N]
         [--cycles N] [--workers W] [--out FILE.json]
For each creature (public/creatures/NAME.json) and seed 1…N: synthesise a timed and an event-driven gait (same
seed and budget, durations searched), then report period, Lyapunov exponent, score at dt and dt/4, speed, and per
creature the fraction that is robust (period 1, λ < 0, dt/4 within 5 %). Defaults: all three creatures, 10 seeds,
random 60, trials 300, 80 cycles (40 transient), one worker per core. Limits: seeds ≤ 50, random ≤ 2000, trials ≤ 5000.`;

const TRIAL_SECONDS = 4;
const AGREE = 0.05;

export interface GaitReport {
  creature: string; seed: number; transitions: Transitions;
  score: number; scoreQuarterDt: number; speed: number; // m, m, m/s
  period: number | null; lyapunovPerCycle: number; lyapunovPerSecond: number; cycleSeconds: number;
  events: number; // states that end on an event
  robust: boolean;
}

export async function transitionsCommand(argv: readonly string[]): Promise<string> {
  const f = parseFlags(argv, {
    creatures: { value: 'A,B' }, seeds: { value: 'N' }, random: { value: 'N' }, trials: { value: 'N' },
    cycles: { value: 'N' }, workers: { value: 'W' }, out: { value: 'FILE' },
  });
  const names = (f.creatures ?? 'luxo,bounder,cheetah').split(',').map((s) => s.trim()).filter(Boolean);
  const creatures = names.map((n) => loadCreature(`public/creatures/${n}.json`, '--creatures'));
  const bounded = (flag: string, text: string | undefined, def: number, max: number) => {
    const v = text ? positiveInteger(flag, text) : def;
    if (v > max) throw new UserError(`--${flag}: must be ≤ ${max} (got ${v})`);
    return v;
  };
  const seeds = bounded('seeds', f.seeds, 10, 50), random = bounded('random', f.random, 60, 2000);
  const trials = bounded('trials', f.trials, 300, 5000), cycles = bounded('cycles', f.cycles, 80, 1000);
  const workers = f.workers ? Number(f.workers) : undefined;
  if (workers !== undefined && !(Number.isInteger(workers) && workers >= 0)) throw new UserError('--workers: must be an integer ≥ 0');

  // The plan: synthesis trials of 4 s, plus per gait two scoring trials, a section and a
  // Lyapunov run (two trajectories) of `cycles` cycles each.
  const gaits = creatures.length * seeds * 2;
  const synthTrials = gaits * (random + trials + 10); // + the robustness re-check's 10 trials
  process.stderr.write(`experiment transitions: ${creatures.length} creatures × ${seeds} seeds × 2 = ${gaits} gaits, `
    + `${synthTrials} synthesis trials of ${TRIAL_SECONDS} s (${(synthTrials * TRIAL_SECONDS).toFixed(0)} simulated s) `
    + `+ per gait 2 trials and ${3 * cycles} cycles of analysis\n`);

  const t0 = performance.now();
  const reports: GaitReport[] = [];
  for (const creature of creatures) {
    for (const transitions of ['timed', 'events'] as const) {
      const base = defaultSettings(creature, { random, trials });
      const space = { ...base.space, timing: 'durations' as const, transitions };
      const job = { creature, space, trial: base.trial };
      const ev: Evaluator = workers === 0 ? createInlineEvaluator(job) : createNodePool(job, workers ? { workers } : {});
      try {
        for (let seed = 1; seed <= seeds; seed++) {
          const s = { ...defaultSettings(creature, { seed, random, trials }), space };
          const r = await synthesise(ev, creature, s);
          const rep = analyse(creature, r.gait, cycles);
          reports.push({ creature: creature.name, seed, transitions, ...rep });
          process.stderr.write(`${creature.name} seed ${seed} ${transitions}: ${JSON.stringify(rep)}\n`);
        }
      } finally {
        await ev.close();
      }
    }
  }
  const seconds = (performance.now() - t0) / 1000;
  const summary = summarise(reports);
  if (f.out) writeFileSync(f.out, JSON.stringify({ seeds, random, trials, cycles, seconds, summary, gaits: reports }, null, 2) + '\n');
  return JSON.stringify({ experiment: 'transitions', seconds: +seconds.toFixed(1), gaits: reports.length, summary, out: f.out ?? null });
}

/** Period, Lyapunov exponent and the dt / dt/4 scores of one gait. */
export function analyse(creature: CreatureFile, gait: GaitFile, cycles: number): Omit<GaitReport, 'creature' | 'seed' | 'transitions'> {
  const m = compile(creature);
  const ctrl = compileGait(m, gait);
  const score = runTrial(m, ctrl, { duration: TRIAL_SECONDS });
  const quarter = runTrial(m, ctrl, { duration: TRIAL_SECONDS, dt: m.dt / 4 });
  const transient = Math.floor(cycles / 2);
  const sec = poincareSection(m, ctrl, cycles);
  const kept = sec.states.slice(transient);
  const period = sec.failed ? null : detectPeriod(kept, { maxPeriod: 16, tail: kept.length, absTol: sectionTolerance(m.nDof) }).period;
  // An event-driven cycle is not Σ durations long: per second uses the measured mean cycle time.
  const times = sec.times.slice(transient);
  const cycleSeconds = times.length > 1 ? (times[times.length - 1] - times[0]) / (times.length - 1) : NaN;
  const lyap = largestLyapunov(m, ctrl, cycles - transient, transient);
  const a = score.failed ? -Infinity : score.distance, b = quarter.failed ? -Infinity : quarter.distance;
  const agree = Number.isFinite(a) && Number.isFinite(b) && Math.abs(b - a) <= AGREE * Math.abs(a);
  return {
    score: a, scoreQuarterDt: b, speed: a / TRIAL_SECONDS, period,
    lyapunovPerCycle: lyap.perCycle, lyapunovPerSecond: lyap.perCycle / cycleSeconds, cycleSeconds,
    events: (gait.events ?? []).filter((e) => e).length,
    robust: period === 1 && lyap.perCycle < 0 && agree,
  };
}

function summarise(reports: GaitReport[]) {
  const out: Record<string, unknown>[] = [];
  for (const creature of [...new Set(reports.map((r) => r.creature))]) {
    for (const transitions of ['timed', 'events'] as const) {
      const rs = reports.filter((r) => r.creature === creature && r.transitions === transitions);
      const speeds = rs.map((r) => r.speed).filter(Number.isFinite).sort((x, y) => x - y);
      out.push({ creature, transitions, gaits: rs.length, robust: rs.filter((r) => r.robust).length,
        robustFraction: rs.length ? rs.filter((r) => r.robust).length / rs.length : null,
        period1: rs.filter((r) => r.period === 1).length, negativeLyapunov: rs.filter((r) => r.lyapunovPerCycle < 0).length,
        medianSpeed: speeds.length ? speeds[speeds.length >> 1] : null });
    }
  }
  return out;
}
