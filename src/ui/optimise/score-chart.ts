// The live optimisation chart (d3): for every run, the best score so far as a line and each
// trial's score as a dot, against the trial number; several runs overlaid in distinct colours.
// Failed trials (no score) are red crosses in a strip of their own under the plot, never dots
// that would read as low scores. Redraws at most every MIN_REDRAW_MS, in an animation frame,
// however fast trials arrive; `flush` draws at once (a run's end, an export), so the picture and
// its exports always hold every finished trial. Styles are attributes, not CSS, so the exported
// SVG stands alone.
import * as d3 from 'd3';

export interface ChartRun {
  label: string;
  colour: string;
  scores: number[]; // each trial's score; −Infinity for a failed trial
  best: number[]; // best so far after each trial
}

const W = 420, H = 240, M = { top: 14, right: 12, bottom: 38, left: 52 };
const FAIL_STRIP = 12; // px under the plot area for failed trials
const RED = '#c0392b';
const COLOURS = ['#3f6fb5', '#d9822b', '#2a9d55', '#a23b72', '#6b5b95', '#b8860b'];
const MAX_RUNS = 6;
const MIN_REDRAW_MS = 200;
const VERDICT_COLOURS: Record<string, string> = { robust: '#1e6b3a', 'knife-edge': '#8a5a00', chaotic: '#8a1c4a', fell: '#8a1c12' };

const EMPTY_TEXT = 'Start an optimisation to see the scores climb';

export class ScoreChart {
  readonly svg: SVGSVGElement;
  private runs: ChartRun[] = [];
  private pending = false;
  private runCount = 0;
  private yHint = '';

  constructor(container: HTMLElement, private yLabel = 'distance in a 4-s trial (m)') {
    this.svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    this.svg.setAttribute('data-testid', 'score-chart');
    this.svg.setAttribute('role', 'img');
    this.svg.setAttribute('aria-label', 'Score against trial: best so far (lines) and each trial (dots)');
    this.svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    this.svg.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
    this.svg.classList.add('score-chart');
    container.append(this.svg);
    this.draw();
  }

  /** Starts a new series; the oldest is dropped beyond MAX_RUNS. */
  addRun(label: string): ChartRun {
    const run: ChartRun = { label, colour: COLOURS[this.runCount++ % COLOURS.length], scores: [], best: [] };
    this.runs.push(run);
    if (this.runs.length > MAX_RUNS) this.runs.shift();
    this.schedule();
    return run;
  }

  push(run: ChartRun, score: number, best: number): void {
    run.scores.push(score);
    run.best.push(best);
    this.svg.setAttribute('data-points', String(this.points)); // at once; the picture follows
    this.schedule();
  }

  /** Marks the search's final best with its trust verdict (null: no mark). */
  setFinal(f: { score: number; verdict: string } | null): void {
    this.final = f;
    this.svg.setAttribute('data-final-verdict', f?.verdict.replace(/[^a-z-]/gi, '') ?? '');
    this.schedule();
  }

  private final: { score: number; verdict: string } | null = null;

  /** The y axis's label, and what it means on hover ('' for none). */
  setYLabel(label: string, hint = ''): void {
    if (label !== this.yLabel || hint !== this.yHint) { this.yLabel = label; this.yHint = hint; this.schedule(); }
  }

  /** What an empty chart says (no run drawn yet): where the search is, or why it drew nothing. */
  setEmptyText(text: string): void {
    if (text !== this.emptyText) { this.emptyText = text; this.schedule(); }
  }

  private emptyText = EMPTY_TEXT;

  clear(): void {
    this.runs = [];
    this.final = null;
    this.emptyText = EMPTY_TEXT;
    this.svg.setAttribute('data-points', '0');
    this.schedule();
  }

  get points(): number {
    return this.runs.reduce((a, r) => a + r.scores.length, 0);
  }

  // A redraw rebuilds the chart (about 10 ms on a slow machine), so it happens at most every
  // MIN_REDRAW_MS, in an animation frame; the last trial of a run is always drawn.
  private schedule(): void {
    if (this.pending) return;
    this.pending = true;
    const wait = Math.max(0, this.lastDraw + MIN_REDRAW_MS - performance.now());
    setTimeout(() => requestAnimationFrame(() => {
      if (this.pending) this.draw();
    }), wait);
  }

  /** Draws now if anything is waiting to be drawn. */
  flush(): void {
    if (this.pending) this.draw();
  }

  private lastDraw = -Infinity;

  private draw(): void {
    this.pending = false;
    this.lastDraw = performance.now();
    const svg = d3.select(this.svg);
    svg.selectAll('*').remove();
    const failed = this.runs.reduce((a, r) => a + r.scores.filter((v) => !Number.isFinite(v)).length, 0);
    const last = this.runs[this.runs.length - 1];
    // What is drawn, for the tests: every trial (dots + crosses), the failed ones, the last run's best.
    svg.attr('data-points', this.points).attr('data-drawn', this.points).attr('data-failed', failed)
      .attr('data-best', last?.best.length ? last.best[last.best.length - 1] : null)
      .attr('font-family', 'system-ui, sans-serif').attr('font-size', 11);
    svg.append('rect').attr('width', W).attr('height', H).attr('fill', '#ffffff');
    const n = Math.max(10, ...this.runs.map((r) => r.scores.length));
    const finite = this.runs.flatMap((r) => r.scores.filter((s) => Number.isFinite(s)));
    const lo = Math.min(0, ...finite), hi = Math.max(0.01, ...finite);
    const x = d3.scaleLinear().domain([0, n]).range([M.left, W - M.right]);
    const top = M.top + 14 * this.runs.length; // room for the legend above the curves
    const bottom = H - M.bottom - FAIL_STRIP; // the failed-trial strip lies below the y range
    const y = d3.scaleLinear().domain([lo, hi]).nice().range([bottom, top]);
    svg.append('g').attr('transform', `translate(0,${H - M.bottom})`).call(d3.axisBottom(x).ticks(6));
    svg.append('g').attr('transform', `translate(${M.left},0)`).call(d3.axisLeft(y).ticks(6));
    if (failed) {
      svg.append('line').attr('x1', M.left).attr('x2', W - M.right).attr('y1', bottom + 2).attr('y2', bottom + 2)
        .attr('stroke', '#e3e6eb').attr('stroke-dasharray', '2,2');
      svg.append('text').attr('x', M.left - 4).attr('y', bottom + FAIL_STRIP / 2 + 3).attr('text-anchor', 'end').attr('font-size', 9).attr('fill', RED).text('failed');
    }
    svg.append('text').attr('x', (M.left + W - M.right) / 2).attr('y', H - 6).attr('text-anchor', 'middle').attr('fill', '#1d2430').text('trial');
    const yText = svg.append('text').attr('transform', `translate(13,${(M.top + H - M.bottom) / 2}) rotate(-90)`).attr('text-anchor', 'middle')
      .attr('fill', '#1d2430').text(this.yLabel);
    if (this.yHint) yText.append('title').text(this.yHint);
    // A label longer than the chart's height would be cut at its ends: squeeze it to fit instead.
    const room = H - 8, len = (yText.node() as SVGTextElement).getComputedTextLength?.() ?? 0;
    if (len > room) yText.attr('textLength', room).attr('lengthAdjust', 'spacingAndGlyphs');
    if (this.runs.length === 0) {
      svg.append('text').attr('x', (M.left + W - M.right) / 2).attr('y', (M.top + H - M.bottom) / 2).attr('text-anchor', 'middle')
        .attr('fill', '#8a909c').attr('data-testid', 'score-chart-empty').text(this.emptyText);
      return;
    }
    const line = d3.line<number>().x((_, i) => x(i + 1)).y((v) => y(v)).defined((v) => Number.isFinite(v));
    this.runs.forEach((run, r) => {
      // Dots as one path: thousands of trials stay one DOM node.
      let dots = '', crosses = '';
      const fy = H - M.bottom - FAIL_STRIP / 2;
      run.scores.forEach((s, i) => {
        const px = x(i + 1);
        if (Number.isFinite(s)) dots += `M${px.toFixed(1)},${y(s).toFixed(1)}h0.01`;
        else crosses += `M${(px - 2.5).toFixed(1)},${(fy - 2.5).toFixed(1)}l5,5m0,-5l-5,5`;
      });
      svg.append('path').attr('data-role', 'trials').attr('d', dots).attr('stroke', run.colour).attr('stroke-opacity', 0.35).attr('stroke-width', 3).attr('stroke-linecap', 'round');
      if (crosses) svg.append('path').attr('data-role', 'failed').attr('d', crosses).attr('fill', 'none').attr('stroke', RED).attr('stroke-width', 1.2);
      svg.append('path').attr('d', line(run.best) ?? '').attr('fill', 'none').attr('stroke', run.colour).attr('stroke-width', 2);
      const best = run.best[run.best.length - 1];
      svg.append('text').attr('x', M.left + 8).attr('y', M.top + 10 + 14 * r).attr('fill', run.colour)
        .text(`${run.label}${Number.isFinite(best) ? ` — best ${best.toFixed(3)}` : ''}`);
    });
    this.drawFinal(svg, x, y);
  }

  // The final best: a ring on the run that holds it, labelled with its verdict (not robust: ⚠).
  private drawFinal(svg: d3.Selection<SVGSVGElement, unknown, null, undefined>, x: d3.ScaleLinear<number, number>, y: d3.ScaleLinear<number, number>): void {
    const f = this.final;
    if (!f || !Number.isFinite(f.score)) return;
    const run = this.runs.find((r) => r.best.length && r.best[r.best.length - 1] === f.score) ?? this.runs[this.runs.length - 1];
    const px = x(Math.max(1, run.best.length)), py = y(f.score);
    const word = f.verdict.replace(/[^a-z-]/gi, '');
    const colour = VERDICT_COLOURS[word] ?? '#4a5260';
    const g = svg.append('g').attr('data-role', 'final').attr('data-verdict', word);
    g.append('circle').attr('cx', px).attr('cy', py).attr('r', 5).attr('fill', 'none').attr('stroke', colour).attr('stroke-width', 2);
    const label = `best · ${word === 'robust' || word === 'checking' ? '' : '⚠ '}${f.verdict}`;
    g.append('text').attr('x', px - 8).attr('y', py - 8).attr('text-anchor', 'end').attr('font-weight', 600).attr('fill', colour).text(label);
  }

  /** The chart as a standalone SVG document. */
  toSvgText(): string {
    this.flush();
    return new XMLSerializer().serializeToString(this.svg);
  }

  /** The chart as a PNG at 2× scale. */
  async toPng(): Promise<Blob> {
    const img = new Image();
    const url = URL.createObjectURL(new Blob([this.toSvgText()], { type: 'image/svg+xml' }));
    try {
      img.src = url;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = W * 2;
      c.height = H * 2;
      c.getContext('2d')!.drawImage(img, 0, 0, c.width, c.height);
      return await new Promise<Blob>((res, rej) => c.toBlob((b) => (b ? res(b) : rej(new Error('PNG export failed'))), 'image/png'));
    } finally {
      URL.revokeObjectURL(url);
    }
  }
}
