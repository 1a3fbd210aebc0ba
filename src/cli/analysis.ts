// `windup sweep | phase | period | bifurcation`: the analysis views of the paper's §4–5 on the
// command line, each writing CSV and an SVG chart and printing a JSON summary.
import { getOwn } from '../formats/own.ts';
import type { BifurcationColumn } from '../analysis/bifurcation.ts';
import type { AnalysisJob, AnalysisResult } from '../analysis/analysis-job.ts';
import { inlineAnalysis } from '../analysis/analysis-pools.ts';
import { createNodeAnalysisPool } from '../analysis/node-analysis-pool.ts';
import { largestLyapunov } from '../analysis/lyapunov.ts';
import { getParam, linspace } from '../analysis/parameter-path.ts';
import { detectPeriod, returnMap } from '../analysis/periodicity.ts';
import { phaseTrace } from '../analysis/phase.ts';
import { poincareSection } from '../analysis/poincare.ts';
import { sectionTolerance } from '../analysis/bifurcation.ts';
import { MAX_SWEEP_MEMBERS, normaliseSweep, sweepRow, type Band, type SweepResult, type SweepRow } from '../analysis/sweep.ts';
import { variableReader, variableUnit } from '../analysis/variables.ts';
import { lineChartSvg } from '../charts/line-chart-svg.ts';
import { scatterSvg, type PointSet } from '../charts/scatter-svg.ts';
import { compile, compileGait } from '../sim/index.ts';
import { checkPoints, checkRangeSteps, cycleSeconds } from './analysis-limits.ts';
import { MAX_CHART_POINTS, MAX_DT, MAX_SECTION_CYCLES, MAX_SWEEP_VALUES, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS, MIN_DT } from '../limits.ts';
import { csvText, loadFiles, loadFilesText, outPath, outputDir, probeOutputs, writeOutputs } from './analysis-io.ts';
import type { Files } from '../analysis/parameter-path.ts';
import { gridFlags, GRID_USAGE, writeGrid } from './sweep-grid.ts';
import type { GridRow } from '../analysis/sweep-grid.ts';
import { SHARD_USAGE, shardFileName, shardIndices, shardOf, withShardFormat, writeShard } from './shard.ts';
import { checkTrialSteps, dtFlag, integerIn, parseFlags, trialSecondsFlag, workersFlag, type ParsedFlags } from './args.ts';
import { UserError } from './errors.ts';
import { progressLine } from './progress.ts';

const COMMON = { creature: { required: true, value: 'FILE' }, gait: { required: true, value: 'FILE' }, out: { value: 'DIR' }, dt: { value: 'S' } };

/** Runs the values of an analysis job in worker_threads (--workers 0: in this thread). */
async function runValues(job: AnalysisJob, values: number[], workers: number | undefined, label: string): Promise<AnalysisResult[]> {
  const pool = workers === 0 ? inlineAnalysis(job) : createNodeAnalysisPool(job, workers);
  const progress = progressLine(process.stderr);
  try {
    const out = await pool.run(values, { onProgress: (d, t) => progress(label, d, t) });
    progress.end();
    return out;
  } finally {
    await pool.close();
  }
}

const BLEW_UP = 'non-finite state (the simulation blew up)';

/** The flags that set a run's length, as a message names them: `--duration with --dt`. */
const withDt = (flag: string, dt: string | undefined) => (dt !== undefined ? `${flag} with --dt` : `${flag} (with the creature's dt)`);

/** --workers, read before any work. */
const workersOf = (text: string | undefined) => (text === undefined ? undefined : workersFlag(text));

function numberInRange(flag: string, text: string, min: number, max: number): number {
  const x = number(flag, text);
  if (!(x >= min && x <= max)) throw new UserError(`--${flag}: must be in [${min}, ${max}] (got ${text})`);
  return x;
}

function number(flag: string, text: string): number {
  const x = Number(text);
  if (text.trim() === '' || !Number.isFinite(x)) throw new UserError(`--${flag}: must be a number`);
  return x;
}

function checkVariable(files: ReturnType<typeof loadFiles>, name: string, flag: string): void {
  const r = variableReader(compile(files.creature), name);
  if (!r.ok) throw new UserError(`--${flag}: ${r.errors[0]}`);
}

function checkPath(files: ReturnType<typeof loadFiles>, path: string): number {
  const r = getParam(files, path);
  if (!r.ok) throw new UserError(`--param: ${r.errors[0]}`);
  return r.value;
}

export const SWEEP_USAGE = `usage: windup sweep --creature FILE --gait FILE --param PATH --from A --to B [--steps N] [--share J1,J2] [--duration S] [--dt S]
         [--members M] [--workers W] [--out DIR] [--shard I/N] [--param2 PATH2 --from2 A2 --to2 B2 [--steps2 N2]]
PATH as in docs/analysis.md, e.g. joints.*.passive.kd, joints.B1.passive.kp, links.chest.mass, ground.friction, durations[0], period.
--members M (≤ ${MAX_SWEEP_MEMBERS}, default 0): also M perturbed starts per value (joints ±0.5°, forward velocity ±0.01 m/s, seed 1);
the chart then shows their mean with the min–max band, normalised to the nominal value's ensemble mean, and omits a value
where more than half the members fell or failed.
Writes sweep.csv, sweep.svg (speed, effort and work share normalised to the nominal value) in --out DIR (default: the current
directory; both files or neither) and prints a summary. Defaults: steps 16, duration 4 s (≤ ${MAX_TRIAL_SECONDS}), the creature's dt
(in [${MIN_DT}, ${MAX_DT}]), one worker per core (--workers 0: this thread). Limits: steps ≤ ${MAX_SWEEP_VALUES}, ${MAX_TRIAL_STEPS} steps per trial.
${GRID_USAGE}
${SHARD_USAGE} Shard 0 also runs the nominal value.`;

const BAND_COLUMNS = (name: string) => ['mean', 'se', 'min', 'max'].map((k) => `${name}.${k}`);
const bandCells = (b: Band | undefined) => (b ? [b.mean, b.se, b.min, b.max] : [null, null, null, null]);

/** The chart's series: the single trial, or with an ensemble its mean and min–max band where most members stood. */
function sweepSeries(r: SweepResult, share: string) {
  const xs = r.rows.map((x) => x.value);
  const names = [['speed', 'speed'], ['effort', 'effort Σ τ²'], ['share', `work share of ${share}`]] as const;
  return names.map(([k, label]) => {
    if (!r.nominal.ensemble) return { label, x: xs, median: r.rows.map((x) => x[`${k}N`]) };
    const pick = (x: SweepRow, f: keyof Band) => {
      const e = x.ensemble!;
      return e.up * 2 > e.members ? e[`${k}N`][f] : NaN;
    };
    return { label: `${label} (mean, min–max)`, x: xs, median: r.rows.map((x) => pick(x, 'mean')), lower: r.rows.map((x) => pick(x, 'min')),
      upper: r.rows.map((x) => pick(x, 'max')) };
  });
}

/** A sweep's settings: every flag that changes its results, normalised (what a shard file records). */
export interface SweepSettings {
  param: string; from: number; to: number; steps: number; share: string[] | null; duration: number; dt: number | null; members: number;
  /** A two-parameter sweep's second parameter (absent for one parameter). */
  param2?: string; from2?: number; to2?: number; steps2?: number;
}

export const SWEEP_FLAGS = { ...COMMON, param: { required: true, value: 'PATH' }, from: { required: true, value: 'A' }, to: { required: true, value: 'B' },
  steps: { value: 'N' }, share: { value: 'J1,J2' }, duration: { value: 'S' }, workers: { value: 'W' }, members: { value: 'M' }, shard: { value: 'I/N' }, shards: { value: 'N' }, 'shard-format': { value: 'json|json.gz' },
  param2: { value: 'PATH' }, from2: { value: 'A' }, to2: { value: 'B' }, steps2: { value: 'N' } };

/** The flags' settings, checked against the files; `values` are the parameter values in order. */
export function sweepPlan(f: ParsedFlags, files: Files) {
  checkPath(files, f.param);
  const from = number('from', f.from), to = number('to', f.to);
  const steps = f.steps ? integerIn('steps', f.steps, 1, MAX_SWEEP_VALUES) : 16;
  const values = linspace(from, to, steps);
  const shareOf = f.share ? f.share.split(',') : undefined;
  for (const j of shareOf ?? []) if (!files.creature.joints.some((x) => x.name === j)) throw new UserError(`--share: no joint named "${j}"`);
  const members = f.members ? Number(f.members) : 0;
  if (!(Number.isInteger(members) && members >= 0 && members <= MAX_SWEEP_MEMBERS)) throw new UserError(`--members: must be an integer in 0…${MAX_SWEEP_MEMBERS}`);
  const options = { duration: f.duration ? trialSecondsFlag('duration', f.duration) : 4, dt: f.dt ? dtFlag(f.dt) : undefined, shareOf, members };
  const grid = gridFlags(f, files, steps);
  for (const g of grid ? grid.corners : [files]) checkRangeSteps(g, () => options.duration, options.dt, withDt('--duration', f.dt), f.param, [from, to]);
  const settings: SweepSettings = { param: f.param, from, to, steps, share: shareOf ?? null, duration: options.duration, dt: options.dt ?? null, members,
    ...(grid ? grid.settings : {}) };
  return { settings, values, options, grid: grid ? { param2: grid.settings.param2, values2: grid.values2 } : undefined };
}

/** Tasks of a sweep: its values, or a grid's cells (values × values2). */
export const sweepItems = (plan: ReturnType<typeof sweepPlan>) => plan.values.length * (plan.grid ? plan.grid.values2.length : 1);

/** The flags that give `s` back through sweepPlan (a merge re-checks the settings it reads). */
export function sweepFlags(s: SweepSettings): ParsedFlags {
  return { param: String(s.param), from: String(s.from), to: String(s.to), steps: String(s.steps), duration: String(s.duration), members: String(s.members),
    ...(s.share === null ? {} : { share: [...s.share].join(',') }), ...(s.dt === null ? {} : { dt: String(s.dt) }),
    ...(s.param2 === undefined ? {} : { param2: String(s.param2), from2: String(s.from2), to2: String(s.to2), steps2: String(s.steps2) }) };
}

export const SWEEP_OUTPUTS = ['sweep.csv', 'sweep.svg'];

export async function sweepCommand(argv: readonly string[]): Promise<string> {
  const f = parseFlags(argv, SWEEP_FLAGS);
  const shard = withShardFormat(shardOf(f.shard, f.shards), f['shard-format']);
  const workers = workersOf(f.workers);
  const { files, text } = loadFilesText(f.creature, f.gait);
  const plan = sweepPlan(f, files);
  const dir = outputDir(f.out);
  const grid = plan.grid;
  const job: AnalysisJob = grid ? { kind: 'sweep2', files, path: f.param, path2: grid.param2, values: plan.values, values2: grid.values2, options: plan.options }
    : { kind: 'sweep', files, path: f.param, options: plan.options };
  const tasks = (ks: number[]) => (grid ? ks : ks.map((k) => plan.values[k]));
  if (shard) {
    probeOutputs(dir, [shardFileName(shard)]);
    const indices = shardIndices(sweepItems(plan), shard);
    const nominal = shard.index === 0 ? sweepRow(files, f.param, checkPath(files, f.param), plan.options) : null;
    const rows = await runValues(job, tasks(indices), workers, 'sweep');
    return writeShard(dir, { command: 'sweep', settings: plan.settings, shard, text, indices, nominal, rows });
  }
  probeOutputs(dir, SWEEP_OUTPUTS);
  const nominal = sweepRow(files, f.param, checkPath(files, f.param), plan.options);
  const rows = (await runValues(job, tasks(Array.from({ length: sweepItems(plan) }, (_, k) => k)), workers, 'sweep')) as SweepRow[];
  return writeSweep(files, plan, nominal, rows, dir);
}

/** sweep.csv, sweep.svg and the summary from the raw rows (one run's or a merge's). */
export function writeSweep(files: Files, plan: ReturnType<typeof sweepPlan>, nominal: SweepRow, rows: SweepRow[], dir: string): string {
  if (plan.grid) return writeGrid(files, plan.settings, plan.values, plan.grid.values2, nominal, rows as GridRow[], plan.options, dir);
  const { values, options } = plan;
  const param = plan.settings.param, members = options.members;
  const r = normaliseSweep(files, param, nominal, rows, options);
  const f = { param };
  const joints = files.creature.joints.map((j) => j.name);
  const bands = ['speed', 'effort', 'share', 'speedN', 'effortN', 'shareN'] as const;
  const ensembleHead = members > 0 ? ['members', 'up', 'fell', 'failed', ...bands.flatMap(BAND_COLUMNS)] : [];
  const csv = csvText(['value', 'status', 'distance', 'speed', 'effort', 'share', 'speedN', 'effortN', 'shareN', ...joints.map((j) => `work.${j}`), ...ensembleHead, 'reason'],
    r.rows.map((x) => [x.value, x.status, x.distance, x.speed, x.effort, x.share, x.speedN, x.effortN, x.shareN, ...joints.map((j) => getOwn(x.work, j) ?? null),
      ...(members > 0 ? [x.ensemble?.members ?? null, x.ensemble?.up ?? null, x.ensemble?.fell ?? null, x.ensemble?.failed ?? null, ...bands.flatMap((b) => bandCells(x.ensemble?.[b]))] : []),
      x.reason]));
  const lost = r.rows.filter((x) => (x.ensemble ? !(x.ensemble.up * 2 > x.ensemble.members) : x.status !== 'ok'));
  const fmt = (v: number) => String(+v.toPrecision(2));
  const lostNote = lost.length === 0 ? '' : lost.length <= 4 ? `; no line where it fell or failed: ${lost.map((x) => fmt(x.value)).join(', ')}`
    : `; no line where it fell or failed (${lost.length} values in ${fmt(lost[0].value)}–${fmt(lost[lost.length - 1].value)})`;
  const svg = lineChartSvg({ title: `${files.creature.name}: ${f.param} from ${values[0]} to ${values[values.length - 1]} (normalised to the nominal ${r.nominalValue})`,
    xLabel: `${f.param}${lostNote}`, yLabel: members > 0 ? `relative to the nominal design (${members} perturbed starts)` : 'relative to the nominal design',
    yZero: true, series: sweepSeries(r, r.shareOf.join(', ') || '—') });
  const written = writeOutputs([{ path: outPath(dir, 'sweep.csv'), data: csv }, { path: outPath(dir, 'sweep.svg'), data: svg }]);
  return JSON.stringify({ param: f.param, nominalValue: r.nominalValue, nominal: { status: r.nominal.status, reason: r.nominal.reason,
    speed: r.nominal.speed, effort: r.nominal.effort, share: r.nominal.share,
    ...(r.nominal.ensemble ? { ensemble: r.nominal.ensemble } : {}) },
    shareOf: r.shareOf, values: r.rows.length, ok: r.rows.filter((x) => x.status === 'ok').length, fell: r.rows.filter((x) => x.status === 'fell').map((x) => x.value),
    failed: r.rows.filter((x) => x.status === 'failed').map((x) => x.value), invalid: r.rows.filter((x) => x.status === 'invalid').map((x) => x.value),
    ...(members > 0 ? { members, mostFell: lost.map((x) => x.value) } : {}),
    files: written });
}

export const PHASE_USAGE = `usage: windup phase --creature FILE --gait FILE [--x VAR] [--y VAR] [--duration S] [--transient S] [--every K] [--dt S] [--out DIR]
VAR: <link>.x|y|angle, <joint>.angle|rate|torque|target, root.x|y|angle|vx|vy|omega, com.x|y. Default x root.angle, y root.y,
duration 20 s, transient 5 s, every 20 steps. Writes phase.csv and phase.svg in --out DIR (default: the current directory).
Limits: ${MAX_TRIAL_STEPS} steps, ${MAX_CHART_POINTS} samples.`;

export function phaseCommand(argv: readonly string[]): string {
  const f = parseFlags(argv, { ...COMMON, x: { value: 'VAR' }, y: { value: 'VAR' }, duration: { value: 'S' }, transient: { value: 'S' }, every: { value: 'K' } });
  const files = loadFiles(f.creature, f.gait);
  const xv = f.x ?? 'root.angle', yv = f.y ?? 'root.y';
  checkVariable(files, xv, 'x');
  checkVariable(files, yv, 'y');
  const duration = f.duration ? trialSecondsFlag('duration', f.duration) : 20;
  const every = f.every ? integerIn('every', f.every, 1, MAX_TRIAL_STEPS) : 20;
  const dt = f.dt ? dtFlag(f.dt) : undefined;
  checkRangeSteps(files, () => duration, dt, withDt('--duration', f.dt));
  checkPoints(Math.round(duration / (dt ?? files.creature.simulation.dt)) / every + 1, '--duration, --dt and --every');
  probeOutputs(outputDir(f.out), ['phase.csv', 'phase.svg']);
  const p = phaseTrace(files, xv, yv, { duration, transient: f.transient ? numberInRange('transient', f.transient, 0, duration) : 5, every, dt });
  const dir = outputDir(f.out);
  const csv = csvText(['t', xv, yv, 'transient'], p.t.map((t, i) => [t, p.x[i], p.y[i], i < p.transientEnd ? 1 : 0]));
  const cut = p.transientEnd;
  const sets: PointSet[] = [
    { label: 'transient', x: p.x.slice(0, cut + 1), y: p.y.slice(0, cut + 1), connect: true, opacity: 0.25, colour: '#7f8c8d' },
    { label: 'settled', x: p.x.slice(cut), y: p.y.slice(cut), connect: true, opacity: 0.9, colour: '#3f6fb5' },
  ];
  const svg = scatterSvg({ title: `${files.creature.name}: ${yv} against ${xv}`, xLabel: `${xv} (${variableUnit(xv)})`, yLabel: `${yv} (${variableUnit(yv)})`, sets });
  const written = writeOutputs([{ path: outPath(dir, 'phase.csv'), data: csv }, { path: outPath(dir, 'phase.svg'), data: svg }]);
  return JSON.stringify({ x: xv, y: yv, samples: p.t.length, transientEnd: p.transientEnd, failed: p.failed, reason: p.reason,
    files: written });
}

export const PERIOD_USAGE = `usage: windup period --creature FILE --gait FILE [--cycles N] [--transient N] [--var VAR] [--dt S] [--out DIR]
Samples the state once per control cycle (a Poincaré section), reports the period (1, 2, 4, … or null: no period found),
an estimate of the largest Lyapunov exponent, and writes period.csv and return-map.svg (the return map of VAR, default root.y)
in --out DIR (default: the current directory). Defaults: cycles 200 (2–${MAX_SECTION_CYCLES}), transient half of them.`;

export function periodCommand(argv: readonly string[]): string {
  const f = parseFlags(argv, { ...COMMON, cycles: { value: 'N' }, transient: { value: 'N' }, var: { value: 'VAR' } });
  const files = loadFiles(f.creature, f.gait);
  const v = f.var ?? 'root.y';
  checkVariable(files, v, 'var');
  const cycles = f.cycles ? integerIn('cycles', f.cycles, 2, MAX_SECTION_CYCLES) : 200;
  const transient = f.transient ? integerIn('transient', f.transient, 1, MAX_SECTION_CYCLES) : Math.floor(cycles / 2);
  if (transient >= cycles) throw new UserError('--transient: must be fewer than --cycles');
  const dt = f.dt ? dtFlag(f.dt) : undefined;
  checkRangeSteps(files, (x) => cycles * cycleSeconds(x), dt, withDt('--cycles', f.dt));
  probeOutputs(outputDir(f.out), ['period.csv', 'return-map.svg']);
  const m = compile(files.creature);
  const ctrl = compileGait(m, files.gait);
  const reader = variableReader(m, v);
  if (!reader.ok) throw new UserError(`--var: ${reader.errors[0]}`);
  const sec = poincareSection(m, ctrl, cycles, [reader.value], { dt });
  // A blow-up between the section's own checks leaves NaN samples: report it as the failure it is.
  if (!sec.failed && sec.values.some((x) => !Number.isFinite(x[0]))) Object.assign(sec, { failed: true, reason: BLEW_UP });
  const kept = sec.states.slice(transient);
  const period = detectPeriod(kept, { maxPeriod: 16, tail: kept.length, absTol: sectionTolerance(m.nDof) });
  const lyap = largestLyapunov(m, ctrl, Math.min(100, cycles - transient), transient, { dt });
  const xs = sec.values.slice(transient).map((x) => x[0]);
  const map = returnMap(xs);
  const dir = outputDir(f.out);
  const csv = csvText(['cycle', 't', v], sec.values.map((x, k) => [k, sec.times[k], x[0]]));
  const svg = scatterSvg({ title: `${files.creature.name}: return map of ${v} (cycles ${transient}–${cycles})`,
    xLabel: `${v} at cycle k (${variableUnit(v)})`, yLabel: `${v} at cycle k + 1 (${variableUnit(v)})`, sets: [{ label: v, x: map.x, y: map.y, radius: 2.5 }] });
  const written = writeOutputs([{ path: outPath(dir, 'period.csv'), data: csv }, { path: outPath(dir, 'return-map.svg'), data: svg }]);
  return JSON.stringify({ period: period.period, cycles, transient, variable: v, failed: sec.failed, reason: sec.reason,
    lyapunov: { perSecond: lyap.perSecond, perCycle: lyap.perCycle, cycles: lyap.cycles }, spread: xs.length ? Math.max(...xs) - Math.min(...xs) : null,
    files: written });
}

export const BIFURCATION_USAGE = `usage: windup bifurcation --creature FILE --gait FILE --param PATH --from A --to B [--steps N] [--cycles N] [--transient N] [--var VAR] [--dt S] [--workers W] [--out DIR]
         [--shard I/N]
PATH: a gait parameter such as durations[1] (one transition time) or period (all durations scaled). Writes bifurcation.csv and bifurcation.svg
(the Poincaré samples of VAR, default root.y, against the parameter, coloured by the detected period) in --out DIR (default: the current
directory). Defaults: steps 100 (≤ ${MAX_SWEEP_VALUES}), cycles 150, transient 100, one worker per core (--workers 0: this thread).
${SHARD_USAGE}`;

/** A bifurcation diagram's settings: every flag that changes its results, normalised. */
export interface BifurcationSettings { param: string; from: number; to: number; steps: number; cycles: number; transient: number; variable: string; dt: number | null }

export const BIFURCATION_FLAGS = { ...COMMON, param: { required: true, value: 'PATH' }, from: { required: true, value: 'A' }, to: { required: true, value: 'B' },
  steps: { value: 'N' }, cycles: { value: 'N' }, transient: { value: 'N' }, var: { value: 'VAR' }, workers: { value: 'W' }, shard: { value: 'I/N' }, shards: { value: 'N' }, 'shard-format': { value: 'json|json.gz' } };

export function bifurcationPlan(f: ParsedFlags, files: Files) {
  checkPath(files, f.param);
  const v = f.var ?? 'root.y';
  checkVariable(files, v, 'var');
  const cycles = f.cycles ? integerIn('cycles', f.cycles, 2, MAX_SECTION_CYCLES) : 150;
  const transient = f.transient ? integerIn('transient', f.transient, 1, MAX_SECTION_CYCLES) : 100;
  if (transient >= cycles) throw new UserError('--transient: must be fewer than --cycles');
  const from = number('from', f.from), to = number('to', f.to);
  const steps = f.steps ? integerIn('steps', f.steps, 1, MAX_SWEEP_VALUES) : 100;
  const values = linspace(from, to, steps);
  const options = { cycles, transient, variable: v, dt: f.dt ? dtFlag(f.dt) : undefined };
  checkRangeSteps(files, (x) => cycles * cycleSeconds(x), options.dt, withDt('--cycles', f.dt), f.param, [from, to]);
  checkPoints(values.length * (cycles - transient + 1), '--steps, --cycles and --transient');
  const settings: BifurcationSettings = { param: f.param, from, to, steps, cycles, transient, variable: v, dt: options.dt ?? null };
  return { settings, values, options };
}

export function bifurcationFlags(s: BifurcationSettings): ParsedFlags {
  return { param: String(s.param), from: String(s.from), to: String(s.to), steps: String(s.steps), cycles: String(s.cycles), transient: String(s.transient),
    var: String(s.variable), ...(s.dt === null ? {} : { dt: String(s.dt) }) };
}

export const BIFURCATION_OUTPUTS = ['bifurcation.csv', 'bifurcation.svg'];

export async function bifurcationCommand(argv: readonly string[]): Promise<string> {
  const f = parseFlags(argv, BIFURCATION_FLAGS);
  const shard = withShardFormat(shardOf(f.shard, f.shards), f['shard-format']);
  const workers = workersOf(f.workers);
  const { files, text } = loadFilesText(f.creature, f.gait);
  const plan = bifurcationPlan(f, files);
  const dir = outputDir(f.out);
  const job: AnalysisJob = { kind: 'bifurcation', files, path: f.param, options: plan.options };
  if (shard) {
    probeOutputs(dir, [shardFileName(shard)]);
    const indices = shardIndices(plan.values.length, shard);
    const rows = await runValues(job, indices.map((k) => plan.values[k]), workers, 'bifurcation');
    return writeShard(dir, { command: 'bifurcation', settings: plan.settings, shard, text, indices, nominal: null, rows });
  }
  probeOutputs(dir, BIFURCATION_OUTPUTS);
  const raw = (await runValues(job, plan.values, workers, 'bifurcation')) as BifurcationColumn[];
  return writeBifurcation(files, plan, raw, dir);
}

/** bifurcation.csv, bifurcation.svg and the summary from the raw columns (one run's or a merge's). */
export function writeBifurcation(files: Files, plan: ReturnType<typeof bifurcationPlan>, raw: BifurcationColumn[], dir: string): string {
  const { transient, cycles } = plan.options, v = plan.options.variable;
  const f = { param: plan.settings.param };
  const cols = raw.map((c) => (c.status === 'ok' && c.samples.some((x) => !Number.isFinite(x)) ? { ...c, status: 'failed' as const, period: null, reason: BLEW_UP } : c));
  const csv = csvText(['value', 'status', 'period', 'cycle', v],
    cols.flatMap((c) => (c.samples.length ? c.samples.map((s, k) => [c.value, c.status, c.period, transient + k, s]) : [[c.value, c.status, c.period, null, null]])));
  const groups = new Map<string, { x: number[]; y: number[] }>();
  for (const c of cols) {
    const key = c.status !== 'ok' ? c.status : c.period === null ? 'no period found' : `period ${c.period}`;
    const g = groups.get(key) ?? { x: [], y: [] };
    for (const s of c.samples) {
      g.x.push(c.value);
      g.y.push(s);
    }
    groups.set(key, g);
  }
  const order = (k: string) => (k.startsWith('period') ? Number(k.slice(7)) : 1000);
  const sets: PointSet[] = [...groups.entries()].sort((a, b) => order(a[0]) - order(b[0])).map(([label, g]) => ({ label, x: g.x, y: g.y, radius: 1.2 }));
  const svg = scatterSvg({ title: `${files.creature.name}: bifurcation diagram over ${f.param}`, xLabel: `${f.param} (s)`,
    yLabel: `${v} once per cycle (${variableUnit(v)})`, sets });
  const written = writeOutputs([{ path: outPath(dir, 'bifurcation.csv'), data: csv }, { path: outPath(dir, 'bifurcation.svg'), data: svg }]);
  const periods = cols.map((c) => ({ value: c.value, period: c.period, status: c.status }));
  return JSON.stringify({ param: f.param, variable: v, values: cols.length, cycles, transient, periods, files: written });
}
