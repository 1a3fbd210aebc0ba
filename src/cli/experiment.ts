// `windup experiment fig6|fig7`: the paper's synthesis experiments on the bounder, in
// worker_threads; writes <DIR>/<name>.csv (every trial of every run), <name>.svg (median and
// interquartile band of the improvement across runs, one line per optimiser) and <name>.json.
import { APP_VERSION } from '../version.ts';
import path from 'node:path';
import { bandAcrossRuns } from '../charts/quantiles.ts';
import { lineChartSvg, type Series } from '../charts/line-chart-svg.ts';
import { assembleExperiment, experimentRuns, experimentSettings, experimentSpec, type ExperimentResult, type RunPart } from '../search/experiments.ts';
import { DEFAULT_ENSEMBLE, MAX_MEMBERS } from '../search/evaluation.ts';
import { createInlineEvaluator } from '../search/evaluator.ts';
import { createNodePool } from '../search/node-pool.ts';
import { csvRow } from '../formats/csv.ts';
import { MAX_CLI_RUNS, MAX_CLI_TRIALS, MAX_SEED } from '../limits.ts';
import { checkTrialSteps, dtFlag, integerIn, parseFlags, workersFlag, type ParsedFlags } from './args.ts';
import type { CreatureFile } from '../formats/types.ts';
import { parseCreatureText } from '../formats/index.ts';
import { readInputText } from './read-input.ts';
import { shardFileName, shardIndices, shardOf, withShardFormat, writeShard, SHARD_USAGE } from './shard.ts';
import { UserError } from './errors.ts';
import { probeWritable, writeFilesSafe } from './safe-write.ts';
import { allFailedError, tallied } from './failure-count.ts';
import { shippedCreaturePath } from './shipped.ts';
import { unwrap } from './simulate.ts';
import { progressLine } from './progress.ts';
import { TRANSITIONS_USAGE, transitionsCommand } from './experiment-transitions.ts';

export const EXPERIMENT_USAGE = `usage: windup experiment fig6|fig7 [--out DIR] [--workers W] [--seed N] [--dt S] [--extras on|off] [--runs R] [--trials N] [--creature FILE]
         [--objective single|ensemble] [--ensemble M] [--shard I/N]
Defaults: --out . (the current directory; the CSV, SVG and JSON are written all or none), one worker per core, seed 1, the creature's dt (1e-4 s; each run's final best is re-scored at dt/4
and the agreement reported), the optimisers beyond the paper as extra lines, the paper's runs and trials
(fig6: 6 × 500, fig7: 12 × 500), the bounder, objective single (the paper's one nominal trial; ensemble: the mean
over M = ${DEFAULT_ENSEMBLE.members} perturbed starts with racing, as synth's default).
${SHARD_USAGE} A shard computes runs, not values.
${TRANSITIONS_USAGE}`;

export const EXPERIMENT_FLAGS = {
  out: { value: 'DIR' }, workers: { value: 'W' }, seed: { value: 'N' }, dt: { value: 'S' }, extras: { value: 'on|off' },
  runs: { value: 'R' }, trials: { value: 'N' }, creature: { value: 'FILE' }, objective: { value: 'single|ensemble' }, ensemble: { value: 'M' },
  shard: { value: 'I/N' }, shards: { value: 'N' }, 'shard-format': { value: 'json|json.gz' },
};

/** An experiment's settings: every flag that changes its results, normalised (what a shard file records). */
export interface ExperimentSettings {
  name: 'fig6' | 'fig7'; seed: number; dt: number | null; extras: boolean; runs: number; trials: number; objective: 'single' | 'ensemble'; members: number;
}

/** The flags' settings, checked against the creature (as the command and a merge both read them). */
export function experimentPlan(name: 'fig6' | 'fig7', f: ParsedFlags, creature: CreatureFile) {
  if (f.objective && f.objective !== 'single' && f.objective !== 'ensemble') throw new UserError(`--objective: must be single or ensemble (got "${f.objective}")`);
  const objective: 'single' | 'ensemble' = f.objective === 'ensemble' ? 'ensemble' : 'single';
  if (f.ensemble && objective !== 'ensemble') throw new UserError('--ensemble: needs --objective ensemble');
  const members = f.ensemble ? integerIn('ensemble', f.ensemble, 1, MAX_MEMBERS) : DEFAULT_ENSEMBLE.members;
  if (f.extras && f.extras !== 'on' && f.extras !== 'off') throw new UserError(`--extras: must be on or off (got "${f.extras}")`);
  const seed = f.seed ? integerIn('seed', f.seed, 1, MAX_SEED) : 1;
  const dtFlagValue = f.dt ? dtFlag(f.dt) : undefined;
  const spec = experimentSpec(name, f.extras !== 'off');
  if (f.runs) spec.runs = integerIn('runs', f.runs, 1, MAX_CLI_RUNS);
  if (f.trials) spec.trials = integerIn('trials', f.trials, 1, MAX_CLI_TRIALS);
  const dt = dtFlagValue ?? creature.simulation.dt; // the accurate step (docs/physics.md), not a faster one
  const base = experimentSettings(creature, seed, dt, objective, members);
  // Each run's best is re-scored at dt/4: that trial too must stay within the step ceiling.
  checkTrialSteps(base.trial.duration ?? 4, dt, f.dt ? '--dt' : '--creature (its simulation.dt)', 4);
  const settings: ExperimentSettings = { name, seed, dt: dtFlagValue ?? null, extras: f.extras !== 'off', runs: spec.runs, trials: spec.trials, objective,
    members: objective === 'ensemble' ? members : DEFAULT_ENSEMBLE.members };
  return { settings, spec, base, objective, members };
}

/** The flags that give `s` back through experimentPlan (a merge re-checks the settings it reads). */
export function experimentFlags(s: ExperimentSettings): ParsedFlags {
  return { seed: String(s.seed), extras: s.extras ? 'on' : 'off', runs: String(s.runs), trials: String(s.trials), objective: String(s.objective),
    ...(s.objective === 'ensemble' ? { ensemble: String(s.members) } : {}), ...(s.dt === null ? {} : { dt: String(s.dt) }) };
}

export const experimentOutputs = (name: string) => ['csv', 'svg', 'json'].map((ext) => `${name}.${ext}`);

export async function experimentCommand(argv: readonly string[]): Promise<string> {
  const [name, ...rest] = argv;
  if (name === 'transitions') return transitionsCommand(rest);
  if (name !== 'fig6' && name !== 'fig7') throw new UserError(`experiment: expected fig6, fig7 or transitions (got ${name === undefined ? 'nothing' : `"${name}"`})`);
  const f = parseFlags(rest, EXPERIMENT_FLAGS);
  const shard = withShardFormat(shardOf(f.shard, f.shards), f['shard-format']);
  const workers = f.workers ? workersFlag(f.workers) : undefined;
  const creatureFile = f.creature ?? shippedCreaturePath('bounder')!;
  const creatureText = readInputText(creatureFile, '--creature');
  const creature = unwrap(creatureFile, parseCreatureText(creatureText));
  const { settings, spec, base, objective, members } = experimentPlan(name, f, creature);
  const job = { creature, space: base.space, trial: base.trial };
  const dir = f.out ?? '.';
  for (const file of shard ? [shardFileName(shard)] : experimentOutputs(name)) probeWritable(path.join(dir, file));
  const { ev, tally } = tallied(workers === 0 ? createInlineEvaluator(job) : createNodePool(job, workers ? { workers } : {}));
  const progress = progressLine(process.stderr);
  const only = shard ? shardIndices(spec.runs, shard) : undefined;
  const t0 = performance.now();
  let parts: RunPart[];
  try {
    parts = await experimentRuns(ev, creature, spec, base, { only, onProgress: (d, t) => progress(`experiment ${name}`, d, t) })
      .catch((e: unknown) => {
        progress.end();
        throw allFailedError(`experiment ${name}`, tally, e);
      });
    progress.end();
  } finally {
    await ev.close();
  }
  const seconds = (performance.now() - t0) / 1000;
  if (shard) {
    // A search's best point is not needed by any output: the file keeps scores only.
    const rows = parts.map((p) => ({ ...p, lines: p.lines.map((l) => ({ ...l, result: { ...l.result, best: { score: l.result.best.score } } })) }));
    return writeShard(dir, { command: 'experiment', settings, shard, text: { creature: creatureText, gait: '' }, indices: only!, nominal: null, rows,
      run: { seconds, workers: ev.workers } });
  }
  const result = assembleExperiment(creature, spec, base, parts, seconds);
  return writeExperimentAll(dir, result, creature.name, settings, ev.workers, objective, members);
}

/** The CSV, SVG and JSON and the summary from the whole result (one run's or a merge's). */
export function writeExperimentAll(dir: string, result: ExperimentResult, creatureName: string, s: ExperimentSettings, workers: number,
  objective: 'single' | 'ensemble', members: number): string {
  const files = writeExperiment(dir, result, creatureName, s.seed);
  return JSON.stringify({ experiment: s.name, creature: creatureName, seconds: +result.seconds.toFixed(2), trials: result.trials,
    trialsPerSecond: +(result.trials / result.seconds).toFixed(1), workers, objective, members: objective === 'ensemble' ? members : 1,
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
