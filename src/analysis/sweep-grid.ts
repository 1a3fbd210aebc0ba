// Two-parameter sweeps (issue 12): the grid of values (v1, v2) of two named parameters, cell
// k = i · steps2 + j for (values[i], values2[j]); each cell is one sweep row (sweep.ts) of the
// first parameter in the files with the second already set, so a grid normalises exactly as a
// sweep does, to the nominal row (both parameters as the files have them).
import { setParam, type Files } from './parameter-path.ts';
import { sweepRow, type SweepOptions, type SweepRow } from './sweep.ts';

export interface GridRow extends SweepRow {
  value2: number;
}

/** Cell (v1, v2): what a worker computes (not yet normalised). */
export function sweepCell(files: Files, path: string, path2: string, v1: number, v2: number, o: SweepOptions = {}): GridRow {
  const set = setParam(files, path2, v2);
  if (!set.ok) {
    return { value: v1, value2: v2, status: 'invalid', reason: set.errors[0], distance: NaN, speed: NaN, effort: NaN, work: {}, share: NaN,
      speedN: NaN, effortN: NaN, shareN: NaN };
  }
  return { ...sweepRow(set.value, path, v1, o), value2: v2 };
}

/** The grid coordinates of cell k. */
export const cellValues = (k: number, values: readonly number[], values2: readonly number[]) =>
  [values[Math.floor(k / values2.length)], values2[k % values2.length]] as const;
