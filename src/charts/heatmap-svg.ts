// A standalone SVG heat map as a string (two-parameter sweeps, issue 12): one cell per grid point,
// coloured by its value on a viridis scale with a colour bar legend; cells that carry a mark (a
// trial that fell, failed or made an invalid file) are grey with a cross, and cells without a
// finite value are white with a hatch, each named in the legend. The same frame style as the other
// charts (chart-frame.ts): title, nice ticks on both axes, axis labels, white background. Pure and
// DOM-free.
import { interpolateViridis } from 'd3';
import { CHART_STYLE, escapeXml, finite, n, niceAxis, svgOpen, textWidth, titleAndLabelsSvg, titleFontSize, type Axis } from './chart-frame.ts';

export interface HeatmapOptions {
  title: string;
  xLabel: string;
  yLabel: string;
  /** What the colour shows (the colour bar's label). */
  colourLabel: string;
  /** Grid coordinates, each in order (increasing or decreasing); a cell is centred on (x[i], y[j]). */
  x: readonly number[];
  y: readonly number[];
  /** z[i * y.length + j] for (x[i], y[j]); NaN: no value. */
  z: ArrayLike<number>;
  /** A mark per cell (null: none), e.g. 'fell': drawn grey with a cross whatever z is. */
  marks?: readonly (string | null)[];
  /** px, default 720. */
  width?: number;
  /** px, default 480. */
  height?: number;
}

const { TICK_SIZE, LEGEND_SIZE, TEXT_COLOUR, AXIS_COLOUR } = CHART_STYLE;
const MARK_FILL = '#d0d0d0';
const BAR_W = 14;
const BAR_STEPS = 32;

/** Cell edges around centres: midpoints, and half a spacing beyond the ends (one centre: ±0.5 or ±10 %). */
function edges(c: readonly number[]): number[] {
  if (c.length === 1) {
    const h = c[0] === 0 ? 0.5 : Math.abs(c[0]) * 0.1;
    return [c[0] - h, c[0] + h];
  }
  const e = [c[0] - (c[1] - c[0]) / 2];
  for (let i = 1; i < c.length; i++) e.push((c[i - 1] + c[i]) / 2);
  e.push(c[c.length - 1] + (c[c.length - 1] - c[c.length - 2]) / 2);
  return e;
}

const span = (e: number[]): [number, number] => [Math.min(e[0], e[e.length - 1]), Math.max(e[0], e[e.length - 1])];

function ticksSvg(axis: Axis, at: (v: number) => [number, number, number, number], label: (v: number) => [number, number, string]): string[] {
  const out = [`<g stroke="${AXIS_COLOUR}" stroke-width="1">`];
  for (const t of axis.ticks) {
    const [x1, y1, x2, y2] = at(t);
    out.push(`<line x1="${n(x1)}" y1="${n(y1)}" x2="${n(x2)}" y2="${n(y2)}"/>`);
  }
  out.push('</g>', `<g font-size="${TICK_SIZE}" fill="${TEXT_COLOUR}">`);
  for (const t of axis.ticks) {
    const [x, y, anchor] = label(t);
    out.push(`<text x="${n(x)}" y="${n(y)}" text-anchor="${anchor}">${escapeXml(axis.format(t))}</text>`);
  }
  out.push('</g>');
  return out;
}

export function heatmapSvg(o: HeatmapOptions): string {
  const W = o.width ?? 720, H = o.height ?? 480;
  const nx = o.x.length, ny = o.y.length;
  const marks = o.marks ?? [];
  const values: number[] = [];
  for (let k = 0; k < nx * ny; k++) if (!marks[k] && finite(o.z[k])) values.push(o.z[k]);
  const lo = values.length ? Math.min(...values) : 0, hi = values.length ? Math.max(...values) : 1;
  const colourAxis = (range: [number, number]) => niceAxis([lo, hi === lo ? lo + 1 : hi], range, false);
  const markNames = [...new Set(marks.filter((m): m is string => !!m))].sort();
  const hasBlank = Array.from({ length: nx * ny }, (_, k) => !marks[k] && !finite(o.z[k])).some(Boolean);
  const legendW = Math.max(BAR_W + 8 + Math.max(...colourAxis([0, 1]).ticks.map((t) => textWidth(colourAxis([0, 1]).format(t), TICK_SIZE))),
    ...[...markNames, ...(hasBlank ? ['no value'] : [])].map((m) => 22 + textWidth(m, LEGEND_SIZE)), textWidth(o.colourLabel, LEGEND_SIZE));
  const titleSize = titleFontSize(o.title, W);
  const ex = edges(o.x), ey = edges(o.y);
  const yAxis0 = niceAxis(span(ey), [H, 0], false);
  const left = Math.ceil(12 + 13 + 12 + Math.max(0, ...yAxis0.ticks.map((t) => textWidth(yAxis0.format(t), TICK_SIZE))) + 10);
  const plot = { l: left, r: W - Math.ceil(legendW + 40), t: 18 + titleSize + 16, b: H - (6 + 4 + TICK_SIZE + 12 + 13 + 10) };
  const xAxis = niceAxis(span(ex), [plot.l, plot.r], false), yAxis = niceAxis(span(ey), [plot.b, plot.t], false);
  const sx = xAxis.scale, sy = yAxis.scale;
  const parts = svgOpen(W, H, o.title);
  parts.push('<defs><pattern id="hm-hatch" width="6" height="6" patternUnits="userSpaceOnUse"><path d="M0 6 L6 0" stroke="#999" stroke-width="1"/></pattern></defs>');
  // One <rect> per cell; marked cells also get their cross in a single path.
  const cross: string[] = [];
  parts.push('<g class="cells" shape-rendering="crispEdges">');
  for (let i = 0; i < nx; i++) {
    const x0 = Math.min(sx(ex[i]), sx(ex[i + 1])), x1 = Math.max(sx(ex[i]), sx(ex[i + 1]));
    for (let j = 0; j < ny; j++) {
      const k = i * ny + j;
      const y0 = Math.min(sy(ey[j]), sy(ey[j + 1])), y1 = Math.max(sy(ey[j]), sy(ey[j + 1]));
      const z = o.z[k];
      const fill = marks[k] ? MARK_FILL : finite(z) ? interpolateViridis(hi === lo ? 0.5 : (z - lo) / (hi - lo)) : 'url(#hm-hatch)';
      parts.push(`<rect x="${n(x0)}" y="${n(y0)}" width="${n(x1 - x0)}" height="${n(y1 - y0)}" fill="${fill}"/>`);
      if (marks[k]) {
        const px = (x1 - x0) * 0.25, py = (y1 - y0) * 0.25;
        cross.push(`M${n(x0 + px)} ${n(y0 + py)}L${n(x1 - px)} ${n(y1 - py)}M${n(x0 + px)} ${n(y1 - py)}L${n(x1 - px)} ${n(y0 + py)}`);
      }
    }
  }
  parts.push('</g>');
  if (cross.length) parts.push(`<path class="marks" d="${cross.join('')}" stroke="#555" stroke-width="1" fill="none"/>`);
  parts.push(`<rect x="${n(plot.l)}" y="${n(plot.t)}" width="${n(plot.r - plot.l)}" height="${n(plot.b - plot.t)}" fill="none" stroke="${AXIS_COLOUR}"/>`);
  parts.push(...ticksSvg(xAxis, (t) => [sx(t), plot.b, sx(t), plot.b + 6], (t) => [sx(t), plot.b + 10 + TICK_SIZE, 'middle']));
  parts.push(...ticksSvg(yAxis, (t) => [plot.l - 6, sy(t), plot.l, sy(t)], (t) => [plot.l - 10, sy(t) + TICK_SIZE * 0.35, 'end']));
  parts.push(...titleAndLabelsSvg(W, plot, titleSize, { title: o.title, xLabel: o.xLabel, yLabel: o.yLabel }));
  // The legend: the colour bar with its ticks, then one swatch per mark (and for cells without a value).
  const bx = plot.r + 24, barTop = plot.t + LEGEND_SIZE + 8, barBottom = Math.max(barTop + 40, plot.b - (markNames.length + (hasBlank ? 1 : 0)) * 22 - 10);
  const bar = colourAxis([barBottom, barTop]);
  parts.push(`<g class="legend" font-size="${LEGEND_SIZE}" fill="${TEXT_COLOUR}">`);
  parts.push(`<text x="${n(bx)}" y="${n(plot.t + LEGEND_SIZE * 0.8)}">${escapeXml(o.colourLabel)}</text>`);
  const h = (barBottom - barTop) / BAR_STEPS;
  for (let s = 0; s < BAR_STEPS; s++) {
    parts.push(`<rect x="${n(bx)}" y="${n(barBottom - (s + 1) * h)}" width="${BAR_W}" height="${n(h + 0.5)}" fill="${interpolateViridis((s + 0.5) / BAR_STEPS)}"/>`);
  }
  parts.push('</g>');
  parts.push(...ticksSvg(bar, (t) => [bx + BAR_W, bar.scale(t), bx + BAR_W + 4, bar.scale(t)], (t) => [bx + BAR_W + 7, bar.scale(t) + TICK_SIZE * 0.35, 'start']));
  parts.push(`<g class="legend" font-size="${LEGEND_SIZE}" fill="${TEXT_COLOUR}">`);
  [...markNames, ...(hasBlank ? ['no value'] : [])].forEach((m, r) => {
    const y = barBottom + 16 + r * 22;
    const blank = hasBlank && r === markNames.length;
    parts.push(`<rect x="${n(bx)}" y="${n(y)}" width="14" height="14" fill="${blank ? 'url(#hm-hatch)' : MARK_FILL}" stroke="#999"/>`);
    if (!blank) parts.push(`<path d="M${n(bx + 3)} ${n(y + 3)}L${n(bx + 11)} ${n(y + 11)}M${n(bx + 3)} ${n(y + 11)}L${n(bx + 11)} ${n(y + 3)}" stroke="#555"/>`);
    parts.push(`<text x="${n(bx + 22)}" y="${n(y + 11)}">${escapeXml(m)}</text>`);
  });
  parts.push('</g>', '</svg>');
  return parts.join('\n') + '\n';
}
