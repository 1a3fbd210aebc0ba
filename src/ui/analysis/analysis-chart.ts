// One d3 chart for all the analysis views: lines, dots (one path per series, so thousands of
// points stay a handful of DOM nodes) and crosses (trials that fell or failed, drawn at the bottom
// when they have no y), labelled axes with units and a legend. Redraws at most once per animation
// frame. Styles are attributes, not CSS, so the exported SVG stands alone.
import * as d3 from 'd3';
import { download, h } from '../app/dom.ts';

export interface Series {
  label?: string; // shown in the legend when set
  colour: string;
  kind: 'line' | 'dots' | 'crosses';
  x: ArrayLike<number>;
  y: ArrayLike<number>; // NaN: no value (a line breaks; a cross goes to the bottom)
  width?: number;
  opacity?: number;
  dash?: string;
}

export interface ChartSpec {
  xLabel: string;
  yLabel: string;
  series: Series[];
  /** Vertical marks (the nominal value, the selected column). */
  marks?: { x: number; colour: string; label?: string }[];
  /** Shown when there is nothing to plot. */
  empty?: string;
  /** Keep x and y to the same scale (return maps). */
  square?: boolean;
}

const MIN_REDRAW_MS = 150;
const M = { top: 12, right: 12, bottom: 36, left: 62 };

export class AnalysisChart {
  readonly svg: SVGSVGElement;
  private spec: ChartSpec;
  private pending = false;
  private x: d3.ScaleLinear<number, number> | null = null;
  private readonly actions: HTMLDivElement;
  /** Called with the x value under a click in the plot area. */
  onClickX: ((x: number) => void) | null = null;

  constructor(container: HTMLElement, readonly name: string, aria: string, readonly W = 420, readonly H = 230) {
    this.svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    this.svg.setAttribute('data-testid', `chart-${name}`);
    this.svg.setAttribute('role', 'img');
    this.svg.setAttribute('aria-label', aria);
    this.svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    this.svg.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
    this.svg.classList.add('score-chart');
    if (W < 420) this.svg.style.maxWidth = `${W}px`;
    this.spec = { xLabel: '', yLabel: '', series: [], empty: 'Nothing computed yet' };
    const svgButton = h('button', { type: 'button', text: 'SVG', title: 'Download this chart as SVG', 'data-testid': `export-${name}` });
    svgButton.addEventListener('click', () => download(`windup-${name}.svg`, this.toSvgText(), 'image/svg+xml'));
    this.actions = h('div', { class: 'row chart-actions' }, svgButton);
    container.append(this.svg, this.actions);
    this.svg.addEventListener('click', (e) => {
      if (!this.onClickX || !this.x) return;
      const r = this.svg.getBoundingClientRect();
      const px = ((e.clientX - r.left) / r.width) * this.W;
      if (px < M.left || px > this.W - M.right) return;
      this.onClickX(this.x.invert(px));
    });
    this.draw();
  }

  /** Another button beside the SVG export (a CSV of the data). */
  addAction(text: string, title: string, testid: string, fn: () => void): HTMLButtonElement {
    const b = h('button', { type: 'button', text, title, 'data-testid': testid });
    b.addEventListener('click', fn);
    this.actions.prepend(b);
    return b;
  }

  set(spec: ChartSpec): void {
    this.spec = spec;
    this.schedule();
  }

  /** Draws now (tests, screenshots). */
  flush(): void {
    this.pending = false;
    this.draw();
  }

  // At most one redraw every MIN_REDRAW_MS, in an animation frame (results may arrive faster).
  private schedule(): void {
    if (this.pending) return;
    this.pending = true;
    const wait = Math.max(0, this.lastDraw + MIN_REDRAW_MS - performance.now());
    setTimeout(() => requestAnimationFrame(() => {
      if (!this.pending) return;
      this.pending = false;
      this.draw();
    }), wait);
  }

  private lastDraw = -Infinity;
  /** ms: the longest redraw so far (for the tests). */
  maxDrawMs = 0;

  private draw(): void {
    const t0 = performance.now();
    this.lastDraw = t0;
    this.drawNow();
    this.maxDrawMs = Math.max(this.maxDrawMs, performance.now() - t0);
    this.svg.dataset.drawMs = this.maxDrawMs.toFixed(1);
  }

  private drawNow(): void {
    const { W, H, spec } = this;
    const svg = d3.select(this.svg);
    svg.selectAll('*').remove();
    svg.attr('font-family', 'system-ui, sans-serif').attr('font-size', 11);
    svg.append('rect').attr('width', W).attr('height', H).attr('fill', '#ffffff');
    const [xd, yd] = domains(spec);
    const { placed, rows } = placeLegend(spec.series, W);
    const top = M.top + (placed.length ? rows * 13 + 4 : 0);
    const x = d3.scaleLinear().domain(xd).range([M.left, W - M.right]);
    const y = d3.scaleLinear().domain(yd).range([H - M.bottom, top]);
    this.x = x;
    const fmt = d3.format('~g');
    svg.append('g').attr('transform', `translate(0,${H - M.bottom})`).call(d3.axisBottom(x).ticks(6).tickFormat((v) => fmt(+v)));
    svg.append('g').attr('transform', `translate(${M.left},0)`).call(d3.axisLeft(y).ticks(5).tickFormat((v) => fmt(+v)));
    svg.append('text').attr('x', (M.left + W - M.right) / 2).attr('y', H - 5).attr('text-anchor', 'middle').attr('fill', '#1d2430').text(spec.xLabel);
    svg.append('text').attr('transform', `translate(11,${(top + H - M.bottom) / 2}) rotate(-90)`).attr('text-anchor', 'middle')
      .attr('fill', '#1d2430').text(spec.yLabel);
    if (spec.series.every((s) => s.x.length === 0)) {
      svg.append('text').attr('x', (M.left + W - M.right) / 2).attr('y', (M.top + H - M.bottom) / 2).attr('text-anchor', 'middle')
        .attr('fill', '#8a909c').text(spec.empty ?? 'Nothing to show');
    }
    for (const m of spec.marks ?? []) {
      svg.append('line').attr('x1', x(m.x)).attr('x2', x(m.x)).attr('y1', top).attr('y2', H - M.bottom)
        .attr('stroke', m.colour).attr('stroke-dasharray', '4 3').attr('stroke-width', 1);
      if (m.label) svg.append('text').attr('x', x(m.x) + 3).attr('y', H - M.bottom - 4).attr('fill', m.colour).attr('font-size', 10).text(m.label);
    }
    const bottom = H - M.bottom - 5;
    for (const s of spec.series) drawSeries(svg, s, x, y, bottom);
    drawLegend(svg, placed);
  }

  toSvgText(): string {
    if (this.pending) this.flush();
    return new XMLSerializer().serializeToString(this.svg);
  }
}

type Svg = d3.Selection<SVGSVGElement, unknown, null, undefined>;
type Scale = d3.ScaleLinear<number, number>;

/** The x and y domains of the finite values (and the marks), padded; square charts share one. */
function domains(spec: ChartSpec): [[number, number], [number, number]] {
  const xs: number[] = [], ys: number[] = [];
  for (const s of spec.series) {
    for (let i = 0; i < s.x.length; i++) {
      if (Number.isFinite(s.x[i])) xs.push(s.x[i]);
      if (Number.isFinite(s.y[i])) ys.push(s.y[i]);
    }
  }
  for (const m of spec.marks ?? []) xs.push(m.x);
  const ext = (v: number[], pad: number): [number, number] => {
    if (v.length === 0) return [0, 1];
    let lo = Infinity, hi = -Infinity;
    for (const a of v) { if (a < lo) lo = a; if (a > hi) hi = a; }
    if (hi - lo < 1e-12) { const d = Math.abs(hi) * 0.05 || 0.5; return [lo - d, hi + d]; }
    return [lo - (hi - lo) * pad, hi + (hi - lo) * pad];
  };
  let xd = ext(xs, 0.02), yd = ext(ys, 0.05);
  if (spec.square) { const lo = Math.min(xd[0], yd[0]), hi = Math.max(xd[1], yd[1]); xd = yd = [lo, hi]; }
  return [xd, yd];
}

/** The legend flows in rows above the plot, so that it never hides a curve. */
function placeLegend(series: Series[], W: number): { placed: { s: Series; x: number; row: number }[]; rows: number } {
  const legend = series.filter((s) => s.label);
  const placed: { s: Series; x: number; row: number }[] = [];
  let lx = M.left, row = 0;
  for (const s of legend) {
    const w = 22 + s.label!.length * 5.6 + 12;
    if (lx + w > W - M.right && lx > M.left) { lx = M.left; row++; }
    placed.push({ s, x: lx, row });
    lx += w;
  }
  return { placed, rows: row + 1 };
}

function drawSeries(svg: Svg, s: Series, x: Scale, y: Scale, bottom: number): void {
  const n = s.x.length;
  let d = '';
  if (s.kind === 'line') {
    let pen = false;
    for (let i = 0; i < n; i++) {
      const ok = Number.isFinite(s.x[i]) && Number.isFinite(s.y[i]);
      if (!ok) { pen = false; continue; }
      d += `${pen ? 'L' : 'M'}${x(s.x[i]).toFixed(1)},${y(s.y[i]).toFixed(1)}`;
      pen = true;
    }
    svg.append('path').attr('d', d).attr('fill', 'none').attr('stroke', s.colour).attr('stroke-width', s.width ?? 1.5)
      .attr('stroke-opacity', s.opacity ?? 1).attr('stroke-dasharray', s.dash ?? null).attr('stroke-linejoin', 'round');
  } else if (s.kind === 'dots') {
    for (let i = 0; i < n; i++) {
      if (!Number.isFinite(s.x[i]) || !Number.isFinite(s.y[i])) continue;
      d += `M${x(s.x[i]).toFixed(1)},${y(s.y[i]).toFixed(1)}h0.01`;
    }
    svg.append('path').attr('d', d).attr('stroke', s.colour).attr('stroke-width', s.width ?? 3).attr('stroke-linecap', 'round')
      .attr('stroke-opacity', s.opacity ?? 1).attr('fill', 'none');
  } else {
    for (let i = 0; i < n; i++) {
      if (!Number.isFinite(s.x[i])) continue;
      const px = x(s.x[i]), py = Number.isFinite(s.y[i]) ? y(s.y[i]) : bottom;
      d += `M${(px - 3).toFixed(1)},${(py - 3).toFixed(1)}l6,6m0,-6l-6,6`;
    }
    svg.append('path').attr('d', d).attr('stroke', s.colour).attr('stroke-width', s.width ?? 1.6).attr('fill', 'none');
  }
}

function drawLegend(svg: Svg, placed: { s: Series; x: number; row: number }[]): void {
  for (const { s, x: px, row: r } of placed) {
    const g = svg.append('g').attr('transform', `translate(${px},${M.top - 2 + 13 * r})`);
    if (s.kind === 'crosses') g.append('path').attr('d', 'M5,-3l6,6m0,-6l-6,6').attr('stroke', s.colour).attr('stroke-width', 1.6);
    else g.append('line').attr('x1', 2).attr('x2', 18).attr('stroke', s.colour).attr('stroke-width', s.kind === 'dots' ? 4 : 2)
      .attr('stroke-dasharray', s.dash ?? null).attr('stroke-linecap', s.kind === 'dots' ? 'round' : null)
      .attr('stroke-opacity', s.kind === 'dots' ? s.opacity ?? 1 : Math.max(0.5, s.opacity ?? 1));
    g.append('text').attr('x', 22).attr('dy', '0.32em').attr('fill', '#1d2430').attr('font-size', 10).text(s.label!);
  }
}
