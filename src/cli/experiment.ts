// `windup experiment fig6|fig7`: the paper's synthesis experiments on the bounder, in
// worker_threads; writes <DIR>/<name>.csv (every trial of every run), <name>.svg (median and
// interquartile band of the improvement across runs, one line per optimiser) and <name>.json.
import { APP_VERSION } from '../version.ts';
import path from 'node:path';
import { bandAcrossRuns } from '../charts/quantiles.ts';
import { lineChartSvg, type Series } from '../charts/line-chart-svg.ts';
import { experimentSettings, experimentSpec, runExperiment, type ExperimentResult } from '../search/experiments.ts';
import { DEFAULT_ENSEMBLE, MAX_MEMBERS } from '../search/evaluation.ts';
import { createInlineEvaluator } from '../search/evaluator.ts';
import { createNodePool } from '../search/node-pool.ts';
import { csvRow } from '../formats/csv.ts';
import { MAX_CLI_RUNS, MAX_CLI_TRIALS, MAX_SEED } from '../limits.ts';
import { checkTrialSteps, dtFlag, integerIn, parseFlags, workersFlag } from './args.ts';
import { UserError } from './errors.ts';
import { probeWritable, writeFilesSafe } from './safe-write.ts';
import { allFailedError, tallied } from './failure-count.ts';
import { shippedCreaturePath } from './shipped.ts';
import { loadCreature } from './simulate.ts';
import { progressLine } from './progress.ts';
import { TRANSITIONS_USAGE, transitionsCommand } from './experiment-transitions.ts';

export const EXPERIMENT_USAGE = `usage: windup experiment fig6|fig7 [--out DIR] [--workers W] [--seed N] [--dt S] [--extras on|off] [--runs R] [--trials N] [--creature FILE]
         [--objective single|ensemble] [--ensemble M]
Defaults: --out . (the current directory; the CSV, SVG and JSON are written all or none), one worker per core, seed 1, the creature's dt (1e-4 s; each run's final best is re-scored at dt/4
and the agreement reported), the optimisers beyond the paper as extra lines, the paper's runs and trials
(fig6: 6 × 500, fig7: 12 × 500), the bounder, objective single (the paper's one nominal trial; ensemble: the mean
over M = ${DEFAULT_ENSEMBLE.members} perturbed starts with racing, as synth's default).
${TRANSITIONS_USAGE}`;

export async function experimentCommand(argv: readonly string[]): Promise<string> {
  const [name, ...rest] = argv;
  if (name === 'transitions') return transitionsCommand(rest);
  if (name !== 'fig6' && name !== 'fig7') throw new UserError(`experiment: expected fig6, fig7 or transitions (got ${name === undefined ? 'nothing' : `"${name}"`})`);
  const f = parseFlags(rest, {
    out: { value: 'DIR' }, workers: { value: 'W' }, seed: { value: 'N' }, dt: { value: 'S' }, extras: { value: 'on|off' },
    runs: { value: 'R' }, trials: { value: 'N' }, creature: { value: 'FILE' }, objective: { value: 'single|ensemble' }, ensemble: { value: 'M' },
  });
  if (f.objective && f.objective !== 'single' && f.objective !== 'ensemble') throw new UserError(`--objective: must be single or ensemble (got "${f.objective}")`);
  const objective = f.objective === 'ensemble' ? 'ensemble' : 'single';
  if (f.ensemble && objective !== 'ensemble') throw new UserError('--ensemble: needs --objective ensemble');
  const members = f.ensemble ? integerIn('ensemble', f.ensemble, 1, MAX_MEMBERS) : DEFAULT_ENSEMBLE.members;
  if (f.extras && f.extras !== 'on' && f.extras !== 'off') throw new UserError(`--extras: must be on or off (got "${f.extras}")`);
  const seed = f.seed ? integerIn('seed', f.seed, 1, MAX_SEED) : 1;
  const dtFlagValue = f.dt ? dtFlag(f.dt) : undefined;
  const workers = f.workers ? workersFlag(f.workers) : undefined;
  const spec = experimentSpec(name, f.extras !== 'off');
  if (f.runs) spec.runs = integerIn('runs', f.runs, 1, MAX_CLI_RUNS);
  if (f.trials) spec.trials = integerIn('trials', f.trials, 1, MAX_CLI_TRIALS);
  const creature = loadCreature(f.creature ?? shippedCreaturePath('bounder')!, '--creature');
  const dt = dtFlagValue ?? creature.simulation.dt; // the accurate step (docs/physics.md), not a faster one
  const settings = experimentSettings(creature, seed, dt, objective, members);
  // Each run's best is re-scored at dt/4: that trial too must stay within the step ceiling.
  checkTrialSteps(settings.trial.duration ?? 4, dt, f.dt ? '--dt' : '--creature (its simulation.dt)', 4);
  const job = { creature, space: settings.space, trial: settings.trial };
  const dir = f.out ?? '.';
  for (const ext of ['csv', 'svg', 'json']) probeWritable(path.join(dir, `${name}.${ext}`));
  const { ev, tally } = tallied(workers === 0 ? createInlineEvaluator(job) : createNodePool(job, workers ? { workers } : {}));
  const progress = progressLine(process.stderr);
  let result: ExperimentResult;
  try {
    result = await runExperiment(ev, creature, spec, settings, { onProgress: (d, t) => progress(`experiment ${name}`, d, t) })
      .catch((e: unknown) => {
        progress.end();
        throw allFailedError(`experiment ${name}`, tally, e);
      });
    progress.end();
  } finally {
    await ev.close();
  }
  const files = writeExperiment(dir, result, creature.name, seed);
  return JSON.stringify({ experiment: name, creature: creature.name, seconds: +result.seconds.toFixed(2), trials: result.trials,
    trialsPerSecond: +(result.trials / result.seconds).toFixed(1), workers: ev.workers, objective, members: objective === 'ensemble' ? members : 1,
    steps: result.steps, dtCheck: result.dtCheck, final: finalTable(result), files });
}

/** Improvement after every trial, per run, for one line. */
function improvements(r: ExperimentResult, label: string): number[][] {
  return r.runs.filter((x) => x.line.label === label).map((x) => x.result.history.map((h) => h.best - r.starts[x.run]));
}

function finalTable(r: ExperimentResult) {
  return r.spec.lines.map((line) => {
    const runs = improvements(r, line.label);
    const finals = runs.map((h) => h[h.length - 1]).sort((a, b) => a - b);
    const [q1, med, q3] = bandAcrossRuns(runs.map((h) => [h[h.length - 1]]), [0.25, 0.5, 0.75]).map((a) => a[0]);
    const failed = r.runs.filter((x) => x.line.label === line.label).reduce((a, x) => a + x.result.failedTrials, 0);
    return { line: line.label, paper: line.paper, medianImprovement: +med.toFixed(4), q1: +q1.toFixed(4), q3: +q3.toFixed(4),
      min: +finals[0].toFixed(4), max: +finals[finals.length - 1].toFixed(4), failedTrials: failed };
  });
}

function writeExperiment(dir: string, r: ExperimentResult, creatureName: string, seed: number): string[] {
  const name = r.spec.name;
  const rows = [csvRow(['line', 'strategy', 'changes', 'run', 'trial', 'score', 'best', 'improvement'])];
  for (const { line, run, result } of r.runs) {
    result.history.forEach((h, t) => rows.push(csvRow([line.label, line.strategy, line.changes, run, t + 1, h.score, h.best, h.best - r.starts[run]])));
  }
  const csv = path.join(dir, `${name}.csv`), svg = path.join(dir, `${name}.svg`), json = path.join(dir, `${name}.json`);
  const csvData = rows.join('\n') + '\n';
  const series: Series[] = r.spec.lines.map((line) => {
    const [lower, median, upper] = bandAcrossRuns(improvements(r, line.label));
    return { label: `${line.label}${line.paper ? '' : ' (beyond the paper)'}`, x: median.map((_, t) => t + 1), median, lower, upper,
      dash: line.paper ? undefined : '6 4' };
  });
  const title = name === 'fig6'
    ? `Fig. 6: step-size strategies, ${creatureName}, ${r.spec.runs} runs × ${r.spec.trials} trials (median, quartiles)`
    : `Fig. 7: single vs multiple changes, ${creatureName}, ${r.spec.runs} runs × ${r.spec.trials} trials (median, quartiles)`;
  const svgData = lineChartSvg({ title, xLabel: 'trial', yLabel: 'improvement in distance in 4 s (m)', series });
  const jsonData = JSON.stringify({ experiment: name, creature: creatureName, seed, appVersion: APP_VERSION, runs: r.spec.runs, trials: r.spec.trials,
    seconds: r.seconds, objective: r.objective, dtCheck: r.dtCheck, starts: r.starts, final: finalTable(r) }, null, 2) + '\n';
  // All three or none: a failed write leaves a previous run's outputs as they were.
  writeFilesSafe([{ path: csv, data: csvData }, { path: svg, data: svgData }, { path: json, data: jsonData }]);
  return [csv, svg, json];
}
