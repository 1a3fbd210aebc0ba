// The sweep as a table: the columns of `windup sweep`'s sweep.csv and of the app's CSV export, in
// one place so the two stay the same file. With an ensemble (members > 0) each band adds its mean,
// standard error, min and max.
import type { Band, SweepResult } from './sweep.ts';

const BANDS = ['speed', 'effort', 'share', 'speedN', 'effortN', 'shareN'] as const;
const BAND_FIELDS = ['mean', 'se', 'min', 'max'] as const;

export type Cell = string | number | null;

export function sweepTable(r: SweepResult, joints: readonly string[]): { header: string[]; rows: Cell[][] } {
  const ensemble = r.nominal.ensemble !== undefined || r.rows.some((x) => x.ensemble !== undefined);
  const header = ['value', 'status', 'distance', 'speed', 'effort', 'share', 'speedN', 'effortN', 'shareN', ...joints.map((j) => `work.${j}`),
    ...(ensemble ? ['members', 'up', 'fell', 'failed', ...BANDS.flatMap((b) => BAND_FIELDS.map((f) => `${b}.${f}`))] : []), 'reason'];
  const cells = (b: Band | undefined): Cell[] => BAND_FIELDS.map((f) => (b ? b[f] : null));
  // Names are data: a joint called "__proto__" or "constructor" is looked up as an own key only.
  const work = (w: Record<string, number>, j: string): Cell => (Object.hasOwn(w, j) ? w[j] : null);
  const rows = r.rows.map((x): Cell[] => [x.value, x.status, x.distance, x.speed, x.effort, x.share, x.speedN, x.effortN, x.shareN,
    ...joints.map((j) => work(x.work, j)),
    ...(ensemble ? [x.ensemble?.members ?? null, x.ensemble?.up ?? null, x.ensemble?.fell ?? null, x.ensemble?.failed ?? null,
      ...BANDS.flatMap((b) => cells(x.ensemble?.[b]))] : []),
    x.reason]);
  return { header, rows };
}

/** Where most members stood: there the band means something; elsewhere the chart shows a gap. */
export function bandWhereUp(r: SweepResult, key: 'speedN' | 'effortN' | 'shareN', field: keyof Band): number[] {
  return r.rows.map((x) => {
    const e = x.ensemble;
    return e && e.up * 2 > e.members ? e[key][field] : NaN;
  });
}
