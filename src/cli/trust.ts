// `windup trust`: the trust verdict of a gait (src/analysis/trust.ts) as JSON — one word, the
// reasons, and every number — computed in worker_threads (--workers 0: in this thread; the
// report is the same to the bit either way).
import { createNodeAnalysisPool } from '../analysis/node-analysis-pool.ts';
import { assessTrustWith, MAX_CYCLES, trustSettings, MAX_MEMBERS, trustRunner, type TrustOptions, type TrustPart, type TrustReport } from '../analysis/trust.ts';
import type { Files } from '../analysis/parameter-path.ts';
import { loadFiles } from './analysis-io.ts';
import { checkTrialSteps, dtFlag, parseFlags, positiveInteger, positiveNumber, trialSecondsFlag, workersFlag } from './args.ts';
import { MAX_DT, MAX_TRIAL_STEPS, MIN_DT, MIN_DURATION } from '../limits.ts';
import { UserError } from './errors.ts';
import { progressLine } from './progress.ts';

export const TRUST_USAGE = `usage: windup trust --creature FILE --gait FILE [--dt S] [--members M] [--cycles N] [--duration S]
         [--metric distance|distance-per-effort] [--fall-guard on|off] [--max-turn DEG] [--workers W]
Prints the gait's trust verdict as JSON: robust, knife-edge, chaotic or fell, the reasons, the period and
Lyapunov exponent (N cycles, default 120, half dropped), the single score at dt, dt/2 and dt/4, and the mean
± standard error, sd, min and max over M perturbed starts (default 16) at each. docs/analysis.md has the rules.
Writes no file. Limits: --dt in [${MIN_DT}, ${MAX_DT}] s, --duration in [${MIN_DURATION}, 60] s and ≤ ${MAX_TRIAL_STEPS} steps at dt/4,
--workers 0 (this thread) to the machine's cores (default one per core).`;

const TRUST_MAX_SECONDS = 60; // a verdict's trial, s: as before (the verdict runs 3 × (M + 1) of them)

const FLAGS = {
  creature: { required: true, value: 'FILE' }, gait: { required: true, value: 'FILE' }, dt: { value: 'S' }, members: { value: 'M' },
  cycles: { value: 'N' }, duration: { value: 'S' }, metric: { value: 'distance|distance-per-effort' }, 'fall-guard': { value: 'on|off' },
  'max-turn': { value: 'DEG' }, workers: { value: 'W' },
};

function limited(flag: string, text: string, min: number, max: number): number {
  const x = positiveInteger(flag, text);
  if (x < min || x > max) throw new UserError(`--${flag}: must be an integer in ${min}–${max}`);
  return x;
}

export function parseTrustFlags(argv: readonly string[]): { files: Files; options: TrustOptions; workers: number | null } {
  const f = parseFlags(argv, FLAGS);
  const files = loadFiles(f.creature, f.gait);
  const options: TrustOptions = {};
  if (f.dt) options.dt = dtFlag(f.dt);
  if (f.members) options.members = limited('members', f.members, 1, MAX_MEMBERS);
  if (f.cycles) options.cycles = limited('cycles', f.cycles, 2, MAX_CYCLES);
  if (f.duration) options.duration = trialSecondsFlag('duration', f.duration, TRUST_MAX_SECONDS);
  if (f.metric) {
    if (f.metric !== 'distance' && f.metric !== 'distance-per-effort') throw new UserError(`--metric: must be one of distance, distance-per-effort (got "${f.metric}")`);
    options.metric = f.metric;
  }
  if (f['fall-guard']) {
    if (f['fall-guard'] !== 'on' && f['fall-guard'] !== 'off') throw new UserError(`--fall-guard: must be one of on, off (got "${f['fall-guard']}")`);
    options.fallGuard = f['fall-guard'] === 'on';
  }
  if (f['max-turn']) options.maxRootTurnDeg = positiveNumber('max-turn', f['max-turn'], 3600);
  const workers = f.workers ? workersFlag(f.workers) : null;
  checkVerdictSteps(files, options, f.dt ? '--dt' : '--creature (its simulation.dt)');
  return { files, options, workers };
}

/** A verdict's longest runs within MAX_TRIAL_STEPS: each trial again at dt/4, and the section of
 *  `cycles` control cycles at dt. Checked before any work (synth checks its finalists' verdicts too). */
export function checkVerdictSteps(files: Files, options: TrustOptions, flags: string): void {
  const s = trustSettings(files.creature, files.gait, options);
  checkTrialSteps(s.duration, s.dt, `--duration with ${flags}`, 4);
  checkTrialSteps(s.cycles * files.gait.durations.reduce((a, b) => a + b, 0), s.dt, `--cycles with ${flags}`);
}

/** The report, with its tasks run in `workers` worker_threads (0: this thread; null: one per core). */
export async function trustReport(files: Files, options: TrustOptions, workers: number | null, onProgress?: (d: number, t: number) => void): Promise<TrustReport> {
  return assessTrustWith(files.creature, files.gait, options, async (tasks) => {
    if (workers === 0) {
      const run = trustRunner(files.creature, files.gait, options);
      return tasks.map((k) => {
        const p = run(k);
        onProgress?.(k + 1, tasks.length);
        return p;
      });
    }
    const pool = createNodeAnalysisPool({ kind: 'trust', files, options }, workers ?? undefined);
    try {
      return (await pool.run(tasks, { onProgress })) as TrustPart[];
    } finally {
      await pool.close();
    }
  });
}

export async function trustCommand(argv: readonly string[]): Promise<string> {
  const { files, options, workers } = parseTrustFlags(argv);
  const progress = progressLine(process.stderr);
  const t0 = performance.now();
  const report = await trustReport(files, options, workers, (d, t) => progress('trust', d, t));
  progress.end();
  const seconds = +((performance.now() - t0) / 1000).toFixed(3);
  return JSON.stringify({ ...report, cost: { ...report.cost, seconds } });
}
