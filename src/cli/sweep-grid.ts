// `windup sweep … --param2 PATH2 --from2 A2 --to2 B2 [--steps2 N2]` (issue 12): a two-parameter
// sweep over the grid values × values2 (src/analysis/sweep-grid.ts); writes sweep.csv (one row per
// cell, value2 after value) and sweep.svg, a heat map of the speed relative to the nominal design
// (fell, failed and invalid cells marked), and prints a summary. Shards and merges as a sweep does.
import { getParam, linspace, setParam, type Files } from '../analysis/parameter-path.ts';
import type { GridRow } from '../analysis/sweep-grid.ts';
import { normaliseSweep, type SweepOptions, type SweepRow } from '../analysis/sweep.ts';
import { sweepTable } from '../analysis/sweep-table.ts';
import { heatmapSvg } from '../charts/heatmap-svg.ts';
import { MAX_SWEEP_VALUES } from '../limits.ts';
import { csvText, outPath, writeOutputs } from './analysis-io.ts';
import { integerIn, type ParsedFlags } from './args.ts';
import { UserError } from './errors.ts';
import type { SweepSettings } from './analysis.ts';

export const GRID_USAGE = `--param2 PATH2 --from2 A2 --to2 B2 [--steps2 N2] (default 16): a two-parameter sweep over the grid of both ranges,
steps × steps2 ≤ ${MAX_SWEEP_VALUES} cells; sweep.csv has one row per cell (value, value2, …) and sweep.svg is a heat map of the speed
relative to the nominal design (both parameters as the files have them), fell, failed and invalid cells marked.`;

function gridNumber(flag: string, text: string): number {
  const x = Number(text);
  if (text.trim() === '' || !Number.isFinite(x)) throw new UserError(`--${flag}: must be a number`);
  return x;
}

/** The second parameter's flags, checked (undefined: a one-parameter sweep); `corners` are the
 *  files with the second parameter at each end, whose run lengths the caller bounds. */
export function gridFlags(f: ParsedFlags, files: Files, steps: number) {
  const given = ['param2', 'from2', 'to2', 'steps2'].filter((k) => f[k] !== undefined);
  if (given.length === 0) return undefined;
  for (const k of ['param2', 'from2', 'to2']) if (f[k] === undefined) throw new UserError(`--${k}: required with --${given[0]} (a two-parameter sweep)`);
  const param2 = f.param2;
  if (param2 === f.param) throw new UserError('--param2: must differ from --param');
  const nominal2 = getParam(files, param2);
  if (!nominal2.ok) throw new UserError(`--param2: ${nominal2.errors[0]}`);
  const from2 = gridNumber('from2', f.from2), to2 = gridNumber('to2', f.to2);
  const steps2 = f.steps2 ? integerIn('steps2', f.steps2, 1, MAX_SWEEP_VALUES) : 16;
  if (steps * steps2 > MAX_SWEEP_VALUES) throw new UserError(`--steps2: ${steps} × ${steps2} cells is more than ${MAX_SWEEP_VALUES}`);
  const corners = [files];
  for (const v of [from2, to2]) {
    const r = setParam(files, param2, v);
    if (r.ok) corners.push(r.value);
  }
  return { settings: { param2, from2, to2, steps2 }, values2: linspace(from2, to2, steps2), corners };
}

/** sweep.csv, sweep.svg and the summary of a grid from its raw cells (one run's or a merge's). */
export function writeGrid(files: Files, s: SweepSettings, values: number[], values2: number[], nominal: SweepRow, cells: GridRow[],
  options: SweepOptions, dir: string): string {
  const param = s.param, param2 = s.param2!;
  const r = normaliseSweep(files, param, nominal, cells, options);
  const nominal2 = getParam(files, param2);
  if (!nominal2.ok) throw new UserError(`--param2: ${nominal2.errors[0]}`);
  const table = sweepTable(r, files.creature.joints.map((j) => j.name));
  const csv = csvText(['value', 'value2', ...table.header.slice(1)], table.rows.map((row, k) => [row[0], cells[k].value2, ...row.slice(1)]));
  const members = options.members ?? 0;
  // With an ensemble, a cell shows the members' mean where most stood (as the one-parameter chart does).
  const mostDown = (x: GridRow) => (x.ensemble ? !(x.ensemble.up * 2 > x.ensemble.members) : false);
  const z = cells.map((x) => (x.ensemble ? x.ensemble.speedN.mean : x.speedN));
  const marks = cells.map((x) => (x.status !== 'ok' ? x.status : mostDown(x) ? 'most members fell or failed' : null));
  const svg = heatmapSvg({
    title: `${files.creature.name}: speed over ${param} × ${param2}`, xLabel: param, yLabel: param2,
    colourLabel: members > 0 ? `speed ÷ nominal (mean of ${members})` : 'speed ÷ nominal', x: values, y: values2, z, marks,
  });
  const written = writeOutputs([{ path: outPath(dir, 'sweep.csv'), data: csv }, { path: outPath(dir, 'sweep.svg'), data: svg }]);
  const at = (st: SweepRow['status']) => cells.filter((x) => x.status === st).map((x) => [x.value, x.value2]);
  return JSON.stringify({ param, param2, nominalValue: r.nominalValue, nominalValue2: nominal2.value,
    nominal: { status: r.nominal.status, reason: r.nominal.reason, speed: r.nominal.speed, effort: r.nominal.effort, share: r.nominal.share,
      ...(r.nominal.ensemble ? { ensemble: r.nominal.ensemble } : {}) },
    shareOf: r.shareOf, values: values.length, values2: values2.length, cells: cells.length, ok: cells.filter((x) => x.status === 'ok').length,
    fell: at('fell'), failed: at('failed'), invalid: at('invalid'), ...(members > 0 ? { members, mostFell: cells.filter(mostDown).map((x) => [x.value, x.value2]) } : {}),
    files: written });
}
