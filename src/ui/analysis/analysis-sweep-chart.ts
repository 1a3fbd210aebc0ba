// The sweep chart with an ensemble (Starts M > 0): each quantity's mean over the members that stood,
// with thin lines at their min and max, as `windup sweep --members M` draws it. A value where most
// members fell or failed leaves a gap in the lines and a cross at the bottom.
import { bandWhereUp } from '../../analysis/sweep-table.ts';
import type { SweepResult } from '../../analysis/sweep.ts';
import type { ChartSpec, Series } from './analysis-chart.ts';

const BLUE = '#3f6fb5', ORANGE = '#d9822b', GREEN = '#2a9d55', RED = '#c0392b', GREY = '#5a6270';

export function ensembleSweepSpec(r: SweepResult, xLabel: string): ChartSpec {
  const xs = r.rows.map((x) => x.value);
  const m = r.nominal.ensemble!.members;
  const quantities = [['speedN', 'speed', BLUE], ['effortN', 'effort Σ τ²', ORANGE],
    ...(r.shareOf.length ? [['shareN', `work share of ${r.shareOf.join(', ')}`, GREEN] as const] : [])] as const;
  const series: Series[] = [];
  for (const [key, label, colour] of quantities) {
    series.push({ kind: 'line', colour, x: xs, y: bandWhereUp(r, key, 'mean'), label: `${label} (mean of ${m}, min–max)` },
      { kind: 'dots', colour, x: xs, y: bandWhereUp(r, key, 'mean') },
      { kind: 'line', colour, x: xs, y: bandWhereUp(r, key, 'min'), width: 1, opacity: 0.45, dash: '3 3' },
      { kind: 'line', colour, x: xs, y: bandWhereUp(r, key, 'max'), width: 1, opacity: 0.45, dash: '3 3' });
  }
  const lost = r.rows.filter((x) => !(x.ensemble && x.ensemble.up * 2 > x.ensemble.members));
  const fell = lost.filter((x) => x.ensemble !== undefined && x.ensemble.fell > 0 && x.ensemble.fell >= x.ensemble.failed);
  const bad = lost.filter((x) => !fell.includes(x));
  if (fell.length) series.push({ kind: 'crosses', colour: RED, x: fell.map((x) => x.value), y: fell.map(() => NaN), label: 'most starts fell' });
  if (bad.length) series.push({ kind: 'crosses', colour: GREY, x: bad.map((x) => x.value), y: bad.map(() => NaN), label: 'most failed / invalid' });
  return { xLabel, yLabel: `relative to nominal (${m} perturbed starts)`, series, marks: [{ x: r.nominalValue, colour: GREY, label: 'nominal' }] };
}
