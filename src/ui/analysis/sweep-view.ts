// Analysis › Sweep: one trial of the current gait per value of a parameter (in Web Workers via the
// analysis pool, with progress and cancel); speed, effort and work share relative to the nominal.
// Rows are drawn as they arrive, and a cancelled sweep keeps the rows it finished.
import { createWebAnalysisPool } from '../../analysis/analysis-pools.ts';
import { getParam, linspace, type Files } from '../../analysis/parameter-path.ts';
import { MAX_SWEEP_MEMBERS, normaliseSweep, type SweepOptions, type SweepRow } from '../../analysis/sweep.ts';
import { download, h } from '../app/dom.ts';
import { AnalysisChart, type Series } from './analysis-chart.ts';
import { sweepCsv } from './analysis-compute.ts';
import { BLUE, files, fillParams, fmt, GREEN, GREY, label, num, ORANGE, pct, RED, select, setRange, wholeIn, type NumField, type SweepRun, type ViewContext } from './analysis-fields.ts';
import { ensembleSweepSpec } from './analysis-sweep-chart.ts';

const HINT = 'For each value, a trial of the current gait: speed, effort and the passive joints’ share of the work, each relative to the nominal value (dashed). Crosses at the bottom: trials that fell (red) or failed / invalid values (grey). With Starts M > 0: the mean over M perturbed starts, their min and max as thin dashed lines, a cross where most of them fell.';

/** The rows as they come in: drawn throttled, and kept for a cancelled sweep. */
interface Arrivals { rows: (SweepRow | undefined)[]; nominal: SweepRow | null; done: number; timer: ReturnType<typeof setTimeout> | null }

export class SweepView {
  private readonly sp = {
    param: select('Parameter', 'sweep-param'), from: num('From', 'sweep-from', 0, -1e9, 1e9), to: num('To', 'sweep-to', 1, -1e9, 1e9),
    steps: num('Steps', 'sweep-steps', 16, 1, 1000, 1), duration: num('Trial (s)', 'sweep-duration', 4, 0.5, 60, 0.5),
    members: num('Starts M', 'sweep-members', 0, 0, MAX_SWEEP_MEMBERS, 1,
      'Also M perturbed starts per value (joints ±0.5°, forward velocity ±0.01 m/s): the chart shows their mean and min–max, so a chaotic gait’s single trial is not read as the parameter’s effect (CLI --members M)'),
  };
  private readonly run = h('button', { type: 'button', class: 'primary', 'data-testid': 'sweep-run', text: 'Run sweep' });
  private readonly cancel = h('button', { type: 'button', 'data-testid': 'sweep-cancel', text: 'Cancel', disabled: true });
  private readonly runRow = h('div', { class: 'row' }, this.run, this.cancel);
  private readonly bar = h('progress', { max: 1, value: 0, 'aria-label': 'Sweep progress' });
  readonly status = h('output', { class: 'status', 'data-testid': 'sweep-status', text: 'Idle.' });
  private readonly chart: AnalysisChart;
  private abort: AbortController | null = null;

  constructor(private readonly v: ViewContext, workers: NumField) {
    const box = h('div');
    const sp = this.sp;
    v.section.append(h('div', { class: 'grid' }, h('div', { class: 'span2' }, sp.param.wrap), sp.from.wrap, sp.to.wrap, sp.steps.wrap, sp.duration.wrap, sp.members.wrap, workers.wrap),
      this.runRow, h('div', { class: 'progress' }, this.bar, this.status), box, h('p', { class: 'hint', text: HINT }));
    this.chart = new AnalysisChart(box, 'sweep', 'Speed, effort and work share against the parameter, normalised to the nominal value');
    sp.param.input.addEventListener('change', () => setRange(sp, files(v.ctx), sp.param.input.value));
    this.chart.addAction('CSV', 'Download the sweep as CSV (the columns of windup sweep)', 'export-sweep-csv', () => {
      const r = v.hook.sweep?.result;
      if (r) download('windup-sweep.csv', sweepCsv(r, Object.keys(r.nominal.work).length ? Object.keys(r.nominal.work) : v.ctx.store.doc.creature.joints.map((j) => j.name)), 'text/csv');
    });
    this.run.addEventListener('click', () => void this.runSweep(Number(workers.input.value)));
    this.cancel.addEventListener('click', () => this.abort?.abort());
  }

  /** The parameter menu follows the creature; a new creature gets its passive kd and its range. */
  sync(f: Files, newCreature: boolean): void {
    fillParams(this.sp.param.input, f, false);
    if (!newCreature) return;
    const passive = f.creature.joints.filter((j) => j.passive);
    this.sp.param.input.value = passive.length > 1 ? 'joints.*.passive.kd' : passive.length ? `joints.${passive[0].name}.passive.kd` : 'period';
    setRange(this.sp, f, this.sp.param.input.value);
  }

  private draw(run: SweepRun): void {
    const r = run.result;
    const xLabel = label(files(this.v.ctx), run.path);
    if (!r) { this.chart.set({ xLabel, yLabel: 'relative to nominal', series: [], empty: 'Running…' }); return; }
    if (r.nominal.ensemble) { this.chart.set(ensembleSweepSpec(r, xLabel)); return; }
    const ok = r.rows.filter((x) => x.status === 'ok');
    const xs = ok.map((x) => x.value);
    const series: Series[] = [
      { kind: 'line', colour: BLUE, x: xs, y: ok.map((x) => x.speedN), label: 'speed' },
      { kind: 'dots', colour: BLUE, x: xs, y: ok.map((x) => x.speedN) },
      { kind: 'line', colour: ORANGE, x: xs, y: ok.map((x) => x.effortN), label: 'effort Σ τ²' },
      { kind: 'dots', colour: ORANGE, x: xs, y: ok.map((x) => x.effortN) },
    ];
    if (r.shareOf.length) {
      series.push({ kind: 'line', colour: GREEN, x: xs, y: ok.map((x) => x.shareN), label: `work share of ${r.shareOf.join(', ')}` },
        { kind: 'dots', colour: GREEN, x: xs, y: ok.map((x) => x.shareN) });
    }
    const fell = r.rows.filter((x) => x.status === 'fell'), bad = r.rows.filter((x) => x.status === 'failed' || x.status === 'invalid');
    if (fell.length) series.push({ kind: 'crosses', colour: RED, x: fell.map((x) => x.value), y: fell.map(() => NaN), label: 'fell' });
    if (bad.length) series.push({ kind: 'crosses', colour: GREY, x: bad.map((x) => x.value), y: bad.map(() => NaN), label: 'failed / invalid' });
    this.chart.set({ xLabel, yLabel: 'relative to nominal', series, marks: [{ x: r.nominalValue, colour: GREY, label: 'nominal' }] });
  }

  private async runSweep(workers: number): Promise<void> {
    const { ctx, hook } = this.v;
    const f = files(ctx);
    const path = this.sp.param.input.value;
    const nominal = getParam(f, path);
    if (!nominal.ok) { ctx.errors.show('sweep', nominal.errors, this.sp.param.wrap); return; }
    ctx.errors.clear('sweep');
    // Counts are whole and within their range; the field then shows what runs, and the status says so.
    const notes: string[] = [];
    const steps = wholeIn(this.sp.steps.input, 'Steps', 1, 1000, 16, notes);
    const members = wholeIn(this.sp.members.input, 'Starts M', 0, MAX_SWEEP_MEMBERS, 0, notes);
    const values = linspace(Number(this.sp.from.input.value), Number(this.sp.to.input.value), steps);
    const options: SweepOptions = { duration: Number(this.sp.duration.input.value) || 4, ...(members > 0 ? { members } : {}) };
    const run: SweepRun = { path, values, options, result: null, done: false };
    hook.sweep = run;
    this.draw(run);
    const pool = createWebAnalysisPool({ kind: 'sweep', files: f, path, options }, workers);
    const signal = (this.abort = new AbortController()).signal;
    this.setRunning(true);
    const prefix = notes.map((n) => `${n} · `).join('');
    this.status.value = `${prefix}0 / ${values.length + 1} trials…`;
    const t0 = performance.now();
    const got: Arrivals = { rows: new Array(values.length), nominal: null, done: 0, timer: null };
    try {
      await this.collect(run, f, nominal.value, got, pool, signal, t0);
      this.finished(run, f, nominal.value, got, prefix, t0);
    } catch (e) {
      if ((e as Error).name === 'AbortError') this.cancelled(run, f, got);
      else { this.status.value = 'Failed.'; ctx.errors.show('sweep', (e as Error).message, this.runRow); }
    } finally {
      if (got.timer) clearTimeout(got.timer);
      this.abort = null;
      await pool.close();
      this.setRunning(false);
    }
  }

  private setRunning(on: boolean): void {
    this.run.disabled = on;
    this.cancel.disabled = !on;
    if (on) this.bar.value = 0;
  }

  /** One batch per value (the nominal row first), so that rows are kept and drawn as they arrive. */
  private async collect(run: SweepRun, f: Files, nominal: number, got: Arrivals, pool: ReturnType<typeof createWebAnalysisPool>, signal: AbortSignal, t0: number): Promise<void> {
    const total = run.values.length + 1;
    const arrived = () => {
      got.done++;
      this.bar.value = got.done / total;
      this.status.value = `${got.done} / ${total} trials · ${((performance.now() - t0) / 1000).toFixed(1)} s`;
      got.timer ??= setTimeout(() => { got.timer = null; this.partial(run, f, got); }, 150); // redraws throttled
    };
    await Promise.all([
      pool.run([nominal], { signal }).then(([r]) => { got.nominal = r as SweepRow; arrived(); }),
      ...run.values.map((v, i) => pool.run([v], { signal }).then(([r]) => { got.rows[i] = r as SweepRow; arrived(); })),
    ]);
  }

  private partial(run: SweepRun, f: Files, got: Arrivals): void {
    if (!got.nominal) return;
    const rows = run.values.flatMap((_, i) => (got.rows[i] ? [got.rows[i]!] : []));
    run.result = normaliseSweep(f, run.path, got.nominal, rows, run.options);
    this.draw(run);
  }

  private finished(run: SweepRun, f: Files, nominal: number, got: Arrivals, prefix: string, t0: number): void {
    const all = got.rows as SweepRow[];
    const nom = got.nominal!;
    run.result = normaliseSweep(f, run.path, nom, all, run.options);
    run.done = true;
    const falls = all.filter((x) => x.status !== 'ok').length;
    this.status.value = `${prefix}done: ${run.values.length} values in ${((performance.now() - t0) / 1000).toFixed(1)} s · nominal ${fmt(nominal)}: `
      + (nom.status === 'ok' ? `${nom.speed.toFixed(3)} m/s, work share ${pct(nom.share)}` : `the nominal trial ${nom.status}`)
      + (falls ? ` · ${falls} fell or failed` : '');
    this.draw(run);
  }

  private cancelled(run: SweepRun, f: Files, got: Arrivals): void {
    this.partial(run, f, got);
    const kept = run.result?.rows.length ?? 0;
    this.status.value = `Cancelled after ${kept} of ${run.values.length} values` + (kept ? '; the rows finished are drawn.' : '.');
    if (!run.result) this.chart.set({ xLabel: label(f, run.path), yLabel: 'relative to nominal', series: [], empty: 'Cancelled before any row finished' });
  }
}
