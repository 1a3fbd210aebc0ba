// Analysis › Bifurcation: for each value of a timing parameter, many control cycles with the
// transient dropped, one Poincaré sample per cycle, coloured by the detected period (in Web
// Workers, each column drawn as it arrives). Clicking a column loads that value (undoable).
import { createWebAnalysisPool } from '../../analysis/analysis-pools.ts';
import type { BifurcationColumn, BifurcationOptions } from '../../analysis/bifurcation.ts';
import { linspace, setParam, type Files } from '../../analysis/parameter-path.ts';
import { download, h } from '../app/dom.ts';
import { AnalysisChart, type Series } from './analysis-chart.ts';
import { bifurcationCsv, variableOptions } from './analysis-compute.ts';
import { files, fillParams, fillVars, fmt, label, num, PERIOD_COLOURS, PURPLE, RED, select, setRange, varLabel, type BifurcationRun, type ViewContext } from './analysis-fields.ts';

const HINT = 'For each value: many control cycles, the transient dropped, the variable sampled once per cycle (a Poincaré section), coloured by the detected period. Click a column to load that value into the editor (undoable).';

const columnText = (c: BifurcationColumn) => (c.status !== 'ok' ? c.status : c.period === null ? 'no period found' : `period ${c.period}`);

export class BifurcationView {
  private readonly bf;
  private readonly run = h('button', { type: 'button', class: 'primary', 'data-testid': 'bif-run', text: 'Run' });
  private readonly cancel = h('button', { type: 'button', 'data-testid': 'bif-cancel', text: 'Cancel', disabled: true });
  private readonly runRow = h('div', { class: 'row' }, this.run, this.cancel);
  private readonly bar = h('progress', { max: 1, value: 0, 'aria-label': 'Bifurcation progress' });
  readonly status = h('output', { class: 'status', 'data-testid': 'bif-status', text: 'Idle.' });
  private readonly box = h('div');
  private readonly chart: AnalysisChart;
  private abort: AbortController | null = null;
  private picked: number | null = null; // the value loaded from a column, marked on the chart

  constructor(private readonly v: ViewContext, cores: number) {
    const bf = (this.bf = {
      param: select('Parameter', 'bif-param'), from: num('From', 'bif-from', 0, 0, 100), to: num('To', 'bif-to', 1, 0, 100),
      steps: num('Steps', 'bif-steps', 60, 1, 2000, 1), cycles: num('Cycles', 'bif-cycles', 150, 2, 10000, 1),
      transient: num('Transient', 'bif-transient', 100, 0, 10000, 1), variable: select('Variable', 'bif-var'),
      workers: num('Workers', 'bif-workers', Math.max(1, cores - 1), 1, 32, 1),
    });
    v.section.append(
      h('div', { class: 'grid' }, h('div', { class: 'span2' }, bf.param.wrap), bf.from.wrap, bf.to.wrap, bf.steps.wrap, bf.cycles.wrap, bf.transient.wrap, bf.variable.wrap, bf.workers.wrap),
      this.runRow, h('div', { class: 'progress' }, this.bar, this.status), this.box, h('p', { class: 'hint', text: HINT }));
    this.chart = new AnalysisChart(this.box, 'bifurcation', 'Bifurcation diagram: Poincaré samples against the parameter, coloured by period', 420, 260);
    bf.param.input.addEventListener('change', () => setRange(bf, files(v.ctx), bf.param.input.value));
    this.chart.addAction('CSV', 'Download the diagram as CSV (the columns of windup bifurcation)', 'export-bifurcation-csv', () => {
      const run = v.hook.bifurcation;
      if (run) download('windup-bifurcation.csv', bifurcationCsv(run.columns.filter((c): c is BifurcationColumn => !!c), run.options.variable ?? 'root.y',
        Math.min(run.options.transient ?? 100, (run.options.cycles ?? 150) - 1)), 'text/csv');
    });
    this.run.addEventListener('click', () => void this.runDiagram());
    this.cancel.addEventListener('click', () => this.abort?.abort());
    this.chart.onClickX = (x) => this.pick(x);
  }

  /** The menus follow the creature; a new creature starts from its period and its range. */
  sync(f: Files, newCreature: boolean): void {
    fillParams(this.bf.param.input, f, true);
    fillVars(this.bf.variable.input, variableOptions(f, false), 'root.y');
    if (!newCreature) return;
    this.bf.param.input.value = 'period';
    setRange(this.bf, f, 'period');
  }

  private draw(run: BifurcationRun): void {
    const groups = new Map<string, { colour: string; x: number[]; y: number[]; order: number }>();
    const failed: number[] = [];
    for (const c of run.columns) {
      if (!c) continue;
      if (c.status !== 'ok') { failed.push(c.value); continue; }
      const key = c.period === null ? 'no period found' : `period ${c.period}`;
      let g = groups.get(key);
      if (!g) {
        g = { colour: c.period === null ? '#1d2430' : PERIOD_COLOURS[c.period] ?? '#b8860b', x: [], y: [], order: c.period ?? 99 };
        groups.set(key, g);
      }
      for (const s of c.samples) { g.x.push(c.value); g.y.push(s); }
    }
    const series: Series[] = [...groups.entries()].sort((a, b) => a[1].order - b[1].order)
      .map(([key, g]) => ({ kind: 'dots', colour: g.colour, x: g.x, y: g.y, width: 3.2, opacity: key === 'no period found' ? 0.75 : 1, label: key }));
    if (failed.length) series.push({ kind: 'crosses', colour: RED, x: failed, y: failed.map(() => NaN), label: 'failed / invalid' });
    this.chart.set({ xLabel: label(files(this.v.ctx), run.path), yLabel: varLabel(run.options.variable ?? 'root.y'), series, empty: 'Running…',
      marks: this.picked !== null ? [{ x: this.picked, colour: PURPLE, label: 'loaded' }] : [] });
  }

  private async runDiagram(): Promise<void> {
    const { ctx, hook } = this.v;
    const bf = this.bf;
    const f = files(ctx);
    const path = bf.param.input.value;
    const values = linspace(Number(bf.from.input.value), Number(bf.to.input.value), Math.max(1, Math.round(Number(bf.steps.input.value))));
    const options: BifurcationOptions = { cycles: Math.round(Number(bf.cycles.input.value)), transient: Math.round(Number(bf.transient.input.value)), variable: bf.variable.input.value };
    const run: BifurcationRun = { creature: f.creature.name, path, values, options, columns: new Array(values.length).fill(undefined), done: false };
    hook.bifurcation = run;
    this.picked = null;
    this.draw(run);
    ctx.errors.clear('bifurcation');
    const pool = createWebAnalysisPool({ kind: 'bifurcation', files: f, path, options }, Number(bf.workers.input.value));
    const signal = (this.abort = new AbortController()).signal;
    this.run.disabled = true;
    this.cancel.disabled = false;
    this.bar.value = 0;
    this.status.value = `0 / ${values.length} values…`;
    const t0 = performance.now();
    let done = 0;
    try {
      // One batch per value, so that each column is drawn as soon as it arrives.
      await Promise.all(values.map((_, i) => pool.run([values[i]], { signal }).then(([c]) => {
        run.columns[i] = c as BifurcationColumn;
        done++;
        this.bar.value = done / values.length;
        const secs = (performance.now() - t0) / 1000;
        this.status.value = `${done} / ${values.length} values · ${secs.toFixed(1)} s · ETA ${((secs / done) * (values.length - done)).toFixed(0)} s`;
        this.draw(run);
      })));
      run.done = true;
      this.finished(run, t0);
    } catch (e) {
      if ((e as Error).name === 'AbortError') this.status.value = `Cancelled after ${done} of ${values.length} values.`;
      else { this.status.value = 'Failed.'; ctx.errors.show('bifurcation', (e as Error).message, this.runRow); }
    } finally {
      this.abort = null;
      await pool.close();
      this.run.disabled = false;
      this.cancel.disabled = true;
    }
  }

  private finished(run: BifurcationRun, t0: number): void {
    const periods = new Map<string, number>();
    for (const c of run.columns) { const k = c!.status !== 'ok' ? c!.status : c!.period === null ? 'none' : String(c!.period); periods.set(k, (periods.get(k) ?? 0) + 1); }
    this.status.value = `done: ${run.values.length} values in ${((performance.now() - t0) / 1000).toFixed(1)} s · `
      + [...periods].map(([k, n]) => `${n}× ${k === 'none' ? 'no period' : /^\d/.test(k) ? `period ${k}` : k}`).join(', ');
  }

  /** A click on the chart loads the nearest column's value into the editor (one undo step). */
  private pick(x: number): void {
    const { ctx, hook } = this.v;
    const run = hook.bifurcation;
    if (!run || run.values.length === 0) return;
    let best = 0;
    run.values.forEach((v, i) => { if (Math.abs(v - x) < Math.abs(run.values[best] - x)) best = i; });
    const value = run.values[best];
    if (ctx.store.doc.creature.name !== run.creature) {
      ctx.errors.show('bifurcation', `this diagram is of ${run.creature}; load it again (or run the diagram for ${ctx.store.doc.creature.name}) to pick a column`, this.box);
      return;
    }
    const r = setParam(files(ctx), run.path, value);
    if (!r.ok) { ctx.errors.show('bifurcation', r.errors, this.box); return; }
    ctx.errors.clear('bifurcation');
    this.picked = value;
    ctx.store.edit(`${run.path} = ${fmt(value)}`, (d) => { d.creature = r.value.creature; d.gait = r.value.gait; });
    this.draw(run);
    const c = run.columns[best];
    this.status.value = `Loaded ${run.path} = ${fmt(value)}${c ? ` (${columnText(c)})` : ''} into the editor; Ctrl+Z undoes it.`;
  }
}
