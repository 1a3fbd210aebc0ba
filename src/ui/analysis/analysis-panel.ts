// The analysis panel (paper §4–5): joint plots and energy accounting of the current gait (in this
// thread: a 2-s trial is ~20 ms), parameter sweeps and bifurcation diagrams (in Web Workers via
// the analysis pools, with progress and cancel), phase diagrams and periodicity (in a small
// dedicated worker). Every chart exports as SVG. The last results are exposed on
// `window.windupAnalysis` for the browser tests.
import { createWebAnalysisPool } from '../../analysis/analysis-pools.ts';
import type { BifurcationColumn, BifurcationOptions } from '../../analysis/bifurcation.ts';
import { getParam, linspace, setParam, type Files } from '../../analysis/parameter-path.ts';
import type { PhaseTrace } from '../../analysis/phase.ts';
import { MAX_SWEEP_MEMBERS, normaliseSweep, type SweepOptions, type SweepResult, type SweepRow } from '../../analysis/sweep.ts';
import { ensembleSweepSpec } from './analysis-sweep-chart.ts';
import { variableUnit } from '../../analysis/variables.ts';
import { AnalysisChart, type Series } from './analysis-chart.ts';
import { bifurcationCsv, paramUnit, parameterOptions, sweepCsv, traceGait, variableOptions, withInterpolation, type GaitTrace } from './analysis-compute.ts';
import { makePhaseClient, type PeriodReport } from './analysis-phase.ts';
import { download, h } from '../app/dom.ts';
import type { AppContext } from '../app/context.ts';
import { bindTabs } from '../app/tabs.ts';

const DEG = 180 / Math.PI;
const BLUE = '#3f6fb5', ORANGE = '#d9822b', GREEN = '#2a9d55', RED = '#c0392b', PURPLE = '#7a4fb5', GREY = '#5a6270';

export interface BifurcationRun { creature: string; path: string; values: number[]; options: BifurcationOptions; columns: (BifurcationColumn | undefined)[]; done: boolean }
export interface SweepRun { path: string; values: number[]; options: SweepOptions; result: SweepResult | null; done: boolean }
export interface AnalysisHook {
  joints: GaitTrace | null;
  sweep: SweepRun | null;
  bifurcation: BifurcationRun | null;
  phase: PhaseTrace | null;
  period: PeriodReport | null;
}
declare global {
  interface Window { windupAnalysis?: AnalysisHook }
}

const files = (ctx: AppContext): Files => structuredClone(ctx.store.doc) as Files;
const fmt = (v: number, p = 4) => (Number.isFinite(v) ? String(Number(v.toPrecision(p))) : '—');
const pct = (v: number) => (Number.isFinite(v) ? `${(100 * v).toFixed(1)} %` : '—');

function num(label: string, id: string, value: number, min: number, max: number, step: number | 'any' = 'any', title?: string) {
  const input = h('input', { type: 'number', id, value, min, max, step, title });
  return { input, wrap: h('label', { class: 'field', for: id }, h('span', { text: label }), input) };
}

function select(label: string, id: string) {
  const input = h('select', { id });
  return { input, wrap: h('label', { class: 'field', for: id }, h('span', { text: label }), input) };
}

function fillParams(sel: HTMLSelectElement, f: Files, timingOnly: boolean): void {
  const keep = sel.value;
  sel.replaceChildren(...parameterOptions(f).filter((g) => !timingOnly || g.group === 'gait timing').map((g) =>
    h('optgroup', { label: g.group }, ...g.options.map((o) => h('option', { value: o.path, text: o.label })))));
  if ([...sel.options].some((o) => o.value === keep)) sel.value = keep;
}

function fillVars(sel: HTMLSelectElement, names: string[], preferred: string): void {
  const keep = sel.value;
  sel.replaceChildren(...names.map((n) => h('option', { value: n, text: n })));
  sel.value = names.includes(keep) ? keep : names.includes(preferred) ? preferred : names[0];
}

/** A sensible range around the nominal value of a path. */
function defaultRange(f: Files, path: string): [number, number] {
  const v = getParam(f, path);
  const x = v.ok ? v.value : 1;
  if (path === 'period' || path.startsWith('durations')) return [x * 0.75, x * 1.25];
  if (path.includes('.mass')) return [x * 0.5, x * 2];
  return [0, x > 0 ? x * 2 : 1];
}

const label = (f: Files, path: string) => { const u = paramUnit(f, path); return `${path}${u ? ` (${u})` : ''}`; };
const varLabel = (name: string) => { const u = variableUnit(name); return `${name}${u ? ` (${u})` : ''}`; };

export function initAnalysisPanel(root: HTMLElement, ctx: AppContext): void {
  const hook: AnalysisHook = { joints: null, sweep: null, bifurcation: null, phase: null, period: null };
  window.windupAnalysis = hook;
  const cores = navigator.hardwareConcurrency || 2;
  const workers = num('Workers', 'sweep-workers', Math.max(1, cores - 1), 1, 32, 1);

  const views = [['joints', 'Joints & energy'], ['sweep', 'Sweep'], ['bifurcation', 'Bifurcation'], ['phase', 'Phase & period']] as const;
  const tabList = h('div', { class: 'subtabs', role: 'tablist', 'aria-label': 'Analysis views' },
    ...views.map(([id, text]) => h('button', { role: 'tab', type: 'button', id: `an-tab-${id}`, 'aria-controls': `an-${id}`, text })));
  const sections = Object.fromEntries(views.map(([id]) => [id, h('div', { id: `an-${id}`, role: 'tabpanel', 'aria-labelledby': `an-tab-${id}`, class: 'an-view' })])) as Record<(typeof views)[number][0], HTMLDivElement>;
  root.append(h('h2', { text: 'Analysis' }), tabList, ...Object.values(sections));
  bindTabs(tabList);
  const visible = (id: keyof typeof sections) => !root.hidden && !sections[id].hidden;

  // ---- Joints & energy -------------------------------------------------------------------
  const joint = select('Joint', 'an-joint');
  const duration = num('Duration (s)', 'an-duration', 2, 0.2, 10, 0.5);
  const compare = h('input', { type: 'checkbox', id: 'an-compare' });
  const angleBox = h('div'), torqueBox = h('div');
  const energyTable = h('table', { class: 'energy', 'data-testid': 'energy-table' });
  const jointStatus = h('output', { class: 'status', 'data-testid': 'joints-status' });
  sections.joints.append(
    h('div', { class: 'row' }, joint.wrap, duration.wrap, h('label', { class: 'check', for: 'an-compare' }, compare, 'hold and linear side by side')),
    angleBox, torqueBox, jointStatus,
    h('h3', { text: 'Energy accounting' }), energyTable,
    h('p', { class: 'hint', text: 'Effort ∫τ² dt (actuated joints) and mechanical work ∫|τ·θ̇| dt of each joint over the trial above, and their shares of the total.' }));
  const angleChart = new AnalysisChart(angleBox, 'joint-angle', 'Desired and actual angle of the chosen joint against time');
  const torqueChart = new AnalysisChart(torqueBox, 'joint-torque', 'Torque of the chosen joint against time', 420, 180);

  const drawJoints = () => {
    const t0 = performance.now();
    const f = files(ctx);
    const name = joint.input.value;
    const d = Math.min(10, Math.max(0.2, Number(duration.input.value) || 2));
    const kinds: ('hold' | 'linear')[] = compare.checked ? ['hold', 'linear'] : [f.gait.interpolation];
    const traces = kinds.map((k) => ({ k, tr: traceGait({ creature: f.creature, gait: withInterpolation(f.gait, k) }, d) }));
    const mine = traces.find((t) => t.k === f.gait.interpolation)?.tr ?? traces[0].tr;
    hook.joints = mine;
    const angle: Series[] = [], torque: Series[] = [];
    for (const { k, tr } of traces) {
      const jt = tr.joints[name];
      if (!jt) continue;
      const c = k === 'hold' ? BLUE : ORANGE;
      const tag = compare.checked ? ` (${k})` : '';
      const passive = tr.energy.find((e) => e.joint === name)?.kind === 'passive'; // a spring: no desired angle
      if (!passive) angle.push({ kind: 'line', colour: c, x: jt.t, y: jt.target.map((v) => v * DEG), dash: '5 3', width: 1.2, label: `desired${tag}` });
      angle.push({ kind: 'line', colour: c, x: jt.t, y: jt.angle.map((v) => v * DEG), width: 1.8, label: `actual${tag}` });
      torque.push({ kind: 'line', colour: c, x: jt.t, y: jt.torque, label: compare.checked ? k : undefined });
    }
    angleChart.set({ xLabel: 'time (s)', yLabel: `${name} angle (deg)`, series: angle });
    torqueChart.set({ xLabel: 'time (s)', yLabel: `${name} torque (N·m)`, series: torque });
    jointStatus.value = mine.failed ? `The trial failed: ${mine.reason}` : `${f.gait.interpolation} interpolation · ${d} s · effort ${fmt(mine.effort)} N²·m²·s · work ${fmt(mine.work)} J`;
    energyTable.replaceChildren(
      h('tr', {}, ...['joint', '', 'effort share', 'work (J)', 'work share'].map((t) => h('th', { text: t }))),
      ...mine.energy.map((r) => h('tr', {}, h('td', { text: r.joint }), h('td', { class: 'muted', text: r.kind }),
        h('td', { text: r.kind === 'actuated' ? pct(r.effortShare) : '—' }), h('td', { text: r.work.toFixed(3) }), h('td', { text: pct(r.workShare) }))),
      h('tr', { class: 'total' }, h('td', { text: 'total' }), h('td'), h('td', { text: fmt(mine.effort) + ' N²·m²·s' }),
        h('td', { text: mine.work.toFixed(3) }), h('td', { text: '100 %' })));
    jointStatus.dataset.ms = (performance.now() - t0).toFixed(1); // main-thread time of this view, for the tests
  };
  let jointTimer: ReturnType<typeof setTimeout> | null = null;
  const scheduleJoints = () => {
    if (jointTimer) clearTimeout(jointTimer);
    jointTimer = setTimeout(() => { jointTimer = null; if (visible('joints')) drawJoints(); }, 80);
  };
  for (const el of [joint.input, duration.input, compare]) el.addEventListener('change', scheduleJoints);

  // ---- Parameter sweep -------------------------------------------------------------------
  const sp = {
    param: select('Parameter', 'sweep-param'), from: num('From', 'sweep-from', 0, -1e9, 1e9), to: num('To', 'sweep-to', 1, -1e9, 1e9),
    steps: num('Steps', 'sweep-steps', 16, 1, 1000, 1), duration: num('Trial (s)', 'sweep-duration', 4, 0.5, 60, 0.5),
    members: num('Starts M', 'sweep-members', 0, 0, MAX_SWEEP_MEMBERS, 1,
      'Also M perturbed starts per value (joints ±0.5°, forward velocity ±0.01 m/s): the chart shows their mean and min–max, so a chaotic gait’s single trial is not read as the parameter’s effect (CLI --members M)'),
  };
  const sweepRun = h('button', { type: 'button', class: 'primary', 'data-testid': 'sweep-run', text: 'Run sweep' });
  const sweepCancel = h('button', { type: 'button', 'data-testid': 'sweep-cancel', text: 'Cancel', disabled: true });
  const sweepBar = h('progress', { max: 1, value: 0, 'aria-label': 'Sweep progress' });
  const sweepStatus = h('output', { class: 'status', 'data-testid': 'sweep-status', text: 'Idle.' });
  const sweepBox = h('div');
  sections.sweep.append(h('div', { class: 'grid' }, h('div', { class: 'span2' }, sp.param.wrap), sp.from.wrap, sp.to.wrap, sp.steps.wrap, sp.duration.wrap, sp.members.wrap, workers.wrap),
    h('div', { class: 'row' }, sweepRun, sweepCancel), h('div', { class: 'progress' }, sweepBar, sweepStatus), sweepBox,
    h('p', { class: 'hint', text: 'For each value, a trial of the current gait: speed, effort and the passive joints’ share of the work, each relative to the nominal value (dashed). Crosses at the bottom: trials that fell (red) or failed / invalid values (grey). With Starts M > 0: the mean over M perturbed starts, their min and max as thin dashed lines, a cross where most of them fell.' }));
  const sweepChart = new AnalysisChart(sweepBox, 'sweep', 'Speed, effort and work share against the parameter, normalised to the nominal value');
  sp.param.input.addEventListener('change', () => setRange(sp, sp.param.input.value));
  sweepChart.addAction('CSV', 'Download the sweep as CSV (the columns of windup sweep)', 'export-sweep-csv', () => {
    const r = hook.sweep?.result;
    if (r) download('windup-sweep.csv', sweepCsv(r, Object.keys(r.nominal.work).length ? Object.keys(r.nominal.work) : ctx.store.doc.creature.joints.map((j) => j.name)), 'text/csv');
  });

  function setRange(g: { from: { input: HTMLInputElement }; to: { input: HTMLInputElement } }, path: string) {
    const [a, b] = defaultRange(files(ctx), path);
    g.from.input.value = fmt(a);
    g.to.input.value = fmt(b);
  }

  const drawSweep = (run: SweepRun) => {
    const r = run.result;
    const f = files(ctx);
    if (!r) { sweepChart.set({ xLabel: label(f, run.path), yLabel: 'relative to nominal', series: [], empty: 'Running…' }); return; }
    if (r.nominal.ensemble) { sweepChart.set(ensembleSweepSpec(r, label(f, run.path))); return; }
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
    sweepChart.set({ xLabel: label(f, run.path), yLabel: 'relative to nominal', series, marks: [{ x: r.nominalValue, colour: GREY, label: 'nominal' }] });
  };

  let sweepAbort: AbortController | null = null;
  async function runSweep(): Promise<void> {
    const f = files(ctx);
    const path = sp.param.input.value;
    const nominal = getParam(f, path);
    if (!nominal.ok) { ctx.errors.show('sweep', nominal.errors); return; }
    ctx.errors.clear('sweep');
    // Counts are whole and within their range; the field then shows what runs, and the status says so.
    const notes: string[] = [];
    const steps = wholeIn(sp.steps.input, 'Steps', 1, 1000, 16, notes);
    const members = wholeIn(sp.members.input, 'Starts M', 0, MAX_SWEEP_MEMBERS, 0, notes);
    const values = linspace(Number(sp.from.input.value), Number(sp.to.input.value), steps);
    const options: SweepOptions = { duration: Number(sp.duration.input.value) || 4, ...(members > 0 ? { members } : {}) };
    const run: SweepRun = { path, values, options, result: null, done: false };
    hook.sweep = run;
    drawSweep(run);
    const pool = createWebAnalysisPool({ kind: 'sweep', files: f, path, options }, Number(workers.input.value));
    sweepAbort = new AbortController();
    sweepRun.disabled = true;
    sweepCancel.disabled = false;
    sweepBar.value = 0;
    sweepStatus.value = `${notes.map((n) => `${n} · `).join('')}0 / ${values.length + 1} trials…`;
    const t0 = performance.now();
    const total = values.length + 1;
    // One batch per value (the nominal row first), so that rows are kept and drawn as they arrive
    // and a cancelled sweep still shows what it finished.
    const rows: (SweepRow | undefined)[] = new Array(values.length);
    let nominalRow: SweepRow | null = null;
    let done = 0;
    let drawTimer: ReturnType<typeof setTimeout> | null = null;
    const partial = () => {
      if (!nominalRow) return;
      const got = values.flatMap((_, i) => (rows[i] ? [rows[i]!] : []));
      run.result = normaliseSweep(f, path, nominalRow, got, options);
      drawSweep(run);
    };
    const arrived = () => {
      done++;
      sweepBar.value = done / total;
      sweepStatus.value = `${done} / ${total} trials · ${((performance.now() - t0) / 1000).toFixed(1)} s`;
      drawTimer ??= setTimeout(() => { drawTimer = null; partial(); }, 150); // redraws throttled
    };
    const signal = sweepAbort.signal;
    try {
      await Promise.all([
        pool.run([nominal.value], { signal }).then(([r]) => { nominalRow = r as SweepRow; arrived(); }),
        ...values.map((v, i) => pool.run([v], { signal }).then(([r]) => { rows[i] = r as SweepRow; arrived(); })),
      ]);
      const all = rows as SweepRow[];
      const nom = nominalRow as unknown as SweepRow;
      run.result = normaliseSweep(f, path, nom, all, options);
      run.done = true;
      const falls = all.filter((x) => x.status !== 'ok').length;
      sweepStatus.value = `${notes.map((n) => `${n} · `).join('')}done: ${values.length} values in ${((performance.now() - t0) / 1000).toFixed(1)} s · nominal ${fmt(nominal.value)}: `
        + (nom.status === 'ok' ? `${nom.speed.toFixed(3)} m/s, work share ${pct(nom.share)}` : `the nominal trial ${nom.status}`)
        + (falls ? ` · ${falls} fell or failed` : '');
      drawSweep(run);
    } catch (e) {
      if ((e as Error).name === 'AbortError') {
        partial();
        const kept = run.result?.rows.length ?? 0;
        sweepStatus.value = `Cancelled after ${kept} of ${values.length} values` + (kept ? '; the rows finished are drawn.' : '.');
        if (!run.result) sweepChart.set({ xLabel: label(f, run.path), yLabel: 'relative to nominal', series: [], empty: 'Cancelled before any row finished' });
      } else { sweepStatus.value = 'Failed.'; ctx.errors.show('sweep', (e as Error).message); }
    } finally {
      if (drawTimer) clearTimeout(drawTimer);
      sweepAbort = null;
      await pool.close();
      sweepRun.disabled = false;
      sweepCancel.disabled = true;
    }
  }
  sweepRun.addEventListener('click', () => void runSweep());
  sweepCancel.addEventListener('click', () => sweepAbort?.abort());

  // ---- Bifurcation diagram ---------------------------------------------------------------
  const bf = {
    param: select('Parameter', 'bif-param'), from: num('From', 'bif-from', 0, 0, 100), to: num('To', 'bif-to', 1, 0, 100),
    steps: num('Steps', 'bif-steps', 60, 1, 2000, 1), cycles: num('Cycles', 'bif-cycles', 150, 2, 10000, 1),
    transient: num('Transient', 'bif-transient', 100, 0, 10000, 1), variable: select('Variable', 'bif-var'),
    workers: num('Workers', 'bif-workers', Math.max(1, cores - 1), 1, 32, 1),
  };
  const bifRun = h('button', { type: 'button', class: 'primary', 'data-testid': 'bif-run', text: 'Run' });
  const bifCancel = h('button', { type: 'button', 'data-testid': 'bif-cancel', text: 'Cancel', disabled: true });
  const bifBar = h('progress', { max: 1, value: 0, 'aria-label': 'Bifurcation progress' });
  const bifStatus = h('output', { class: 'status', 'data-testid': 'bif-status', text: 'Idle.' });
  const bifBox = h('div');
  sections.bifurcation.append(
    h('div', { class: 'grid' }, h('div', { class: 'span2' }, bf.param.wrap), bf.from.wrap, bf.to.wrap, bf.steps.wrap, bf.cycles.wrap, bf.transient.wrap, bf.variable.wrap, bf.workers.wrap),
    h('div', { class: 'row' }, bifRun, bifCancel), h('div', { class: 'progress' }, bifBar, bifStatus), bifBox,
    h('p', { class: 'hint', text: 'For each value: many control cycles, the transient dropped, the variable sampled once per cycle (a Poincaré section), coloured by the detected period. Click a column to load that value into the editor (undoable).' }));
  const bifChart = new AnalysisChart(bifBox, 'bifurcation', 'Bifurcation diagram: Poincaré samples against the parameter, coloured by period', 420, 260);
  bf.param.input.addEventListener('change', () => setRange(bf, bf.param.input.value));
  bifChart.addAction('CSV', 'Download the diagram as CSV (the columns of windup bifurcation)', 'export-bifurcation-csv', () => {
    const run = hook.bifurcation;
    if (run) download('windup-bifurcation.csv', bifurcationCsv(run.columns.filter((c): c is BifurcationColumn => !!c), run.options.variable ?? 'root.y',
      Math.min(run.options.transient ?? 100, (run.options.cycles ?? 150) - 1)), 'text/csv');
  });
  let picked: number | null = null;

  const PERIOD_COLOURS: Record<number, string> = { 1: BLUE, 2: ORANGE, 4: GREEN, 8: PURPLE };
  const drawBif = (run: BifurcationRun) => {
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
    const f = files(ctx);
    bifChart.set({ xLabel: label(f, run.path), yLabel: varLabel(run.options.variable ?? 'root.y'), series, empty: 'Running…',
      marks: picked !== null ? [{ x: picked, colour: PURPLE, label: 'loaded' }] : [] });
  };

  let bifAbort: AbortController | null = null;
  async function runBif(): Promise<void> {
    const f = files(ctx);
    const path = bf.param.input.value;
    const values = linspace(Number(bf.from.input.value), Number(bf.to.input.value), Math.max(1, Math.round(Number(bf.steps.input.value))));
    const options: BifurcationOptions = { cycles: Math.round(Number(bf.cycles.input.value)), transient: Math.round(Number(bf.transient.input.value)), variable: bf.variable.input.value };
    const run: BifurcationRun = { creature: f.creature.name, path, values, options, columns: new Array(values.length).fill(undefined), done: false };
    hook.bifurcation = run;
    picked = null;
    drawBif(run);
    ctx.errors.clear('bifurcation');
    const pool = createWebAnalysisPool({ kind: 'bifurcation', files: f, path, options }, Number(bf.workers.input.value));
    bifAbort = new AbortController();
    const signal = bifAbort.signal;
    bifRun.disabled = true;
    bifCancel.disabled = false;
    bifBar.value = 0;
    bifStatus.value = `0 / ${values.length} values…`;
    const t0 = performance.now();
    let done = 0;
    try {
      // One batch per value, so that each column is drawn as soon as it arrives.
      await Promise.all(values.map((v, i) => pool.run([v], { signal }).then(([c]) => {
        run.columns[i] = c as BifurcationColumn;
        done++;
        bifBar.value = done / values.length;
        const secs = (performance.now() - t0) / 1000;
        bifStatus.value = `${done} / ${values.length} values · ${secs.toFixed(1)} s · ETA ${((secs / done) * (values.length - done)).toFixed(0)} s`;
        drawBif(run);
      })));
      run.done = true;
      const periods = new Map<string, number>();
      for (const c of run.columns) { const k = c!.status !== 'ok' ? c!.status : c!.period === null ? 'none' : String(c!.period); periods.set(k, (periods.get(k) ?? 0) + 1); }
      bifStatus.value = `done: ${values.length} values in ${((performance.now() - t0) / 1000).toFixed(1)} s · `
        + [...periods].map(([k, n]) => `${n}× ${k === 'none' ? 'no period' : /^\d/.test(k) ? `period ${k}` : k}`).join(', ');
    } catch (e) {
      if ((e as Error).name === 'AbortError') bifStatus.value = `Cancelled after ${done} of ${values.length} values.`;
      else { bifStatus.value = 'Failed.'; ctx.errors.show('bifurcation', (e as Error).message); }
    } finally {
      bifAbort = null;
      await pool.close();
      bifRun.disabled = false;
      bifCancel.disabled = true;
    }
  }
  bifRun.addEventListener('click', () => void runBif());
  bifCancel.addEventListener('click', () => bifAbort?.abort());
  bifChart.onClickX = (x) => {
    const run = hook.bifurcation;
    if (!run || run.values.length === 0) return;
    let best = 0;
    run.values.forEach((v, i) => { if (Math.abs(v - x) < Math.abs(run.values[best] - x)) best = i; });
    const value = run.values[best];
    if (ctx.store.doc.creature.name !== run.creature) {
      ctx.errors.show('bifurcation', `this diagram is of ${run.creature}; load it again (or run the diagram for ${ctx.store.doc.creature.name}) to pick a column`);
      return;
    }
    const r = setParam(files(ctx), run.path, value);
    if (!r.ok) { ctx.errors.show('bifurcation', r.errors); return; }
    ctx.errors.clear('bifurcation');
    picked = value;
    ctx.store.edit(`${run.path} = ${fmt(value)}`, (d) => { d.creature = r.value.creature; d.gait = r.value.gait; });
    drawBif(run);
    const c = run.columns[best];
    bifStatus.value = `Loaded ${run.path} = ${fmt(value)}${c ? ` (${c.status !== 'ok' ? c.status : c.period === null ? 'no period found' : `period ${c.period}`})` : ''} into the editor; Ctrl+Z undoes it.`;
  };

  // ---- Phase diagram and periodicity -----------------------------------------------------
  const ph = {
    x: select('x', 'phase-x'), y: select('y', 'phase-y'), duration: num('Duration (s)', 'phase-duration', 20, 1, 600, 1),
    transient: num('Transient (s)', 'phase-transient', 5, 0, 600, 1),
  };
  const pe = {
    variable: select('Section variable', 'period-var'), cycles: num('Cycles', 'period-cycles', 200, 4, 5000, 1),
    transient: num('Transient', 'period-transient', 100, 0, 5000, 1),
  };
  const phaseBox = h('div'), sectionBox = h('div'), mapBox = h('div');
  const phaseStatus = h('output', { class: 'status', 'data-testid': 'phase-status' });
  const periodOut = h('output', { class: 'status period-result', 'data-testid': 'period-result', text: '…' });
  sections.phase.append(h('div', { class: 'grid' }, ph.x.wrap, ph.y.wrap, ph.duration.wrap, ph.transient.wrap), phaseBox, phaseStatus,
    h('h3', { text: 'Periodicity' }), h('div', { class: 'grid' }, h('div', { class: 'span2' }, pe.variable.wrap), pe.cycles.wrap, pe.transient.wrap),
    periodOut, sectionBox, mapBox,
    h('p', { class: 'hint', text: 'The state sampled once per control cycle (when the pose graph wraps to state 1): the period is the smallest p ≤ 16 with every kept sample equal to the one p cycles before; λ is Benettin’s estimate of the largest Lyapunov exponent (> 0: chaos).' }));
  const phaseChart = new AnalysisChart(phaseBox, 'phase', 'Phase diagram: one state variable against another, the transient drawn fainter', 420, 260);
  const sectionChart = new AnalysisChart(sectionBox, 'section', 'The section variable at each control cycle', 420, 170);
  const mapChart = new AnalysisChart(mapBox, 'return-map', 'Return map: each cycle’s sample against the previous one', 300, 240);
  const ask = makePhaseClient();

  const computePhaseView = async () => {
    const f = files(ctx);
    phaseStatus.value = 'computing…';
    periodOut.value = 'computing…';
    const dur = Number(ph.duration.input.value) || 20, tr = Number(ph.transient.input.value) || 0;
    const xv = ph.x.input.value, yv = ph.y.input.value;
    const pv = pe.variable.input.value, cycles = Math.round(Number(pe.cycles.input.value) || 200), ptr = Math.round(Number(pe.transient.input.value) || 0);
    const phase = ask({ kind: 'phase', files: f, x: xv, y: yv, duration: dur, transient: tr }).then((r) => {
      if (!r || r.kind !== 'phase') return;
      const t = r.trace;
      hook.phase = t;
      const e = t.transientEnd;
      phaseChart.set({ xLabel: varLabel(xv), yLabel: varLabel(yv), series: [
        { kind: 'line', colour: BLUE, x: t.x.slice(0, e + 1), y: t.y.slice(0, e + 1), opacity: 0.25, width: 1, label: `transient (first ${tr} s)` },
        { kind: 'line', colour: BLUE, x: t.x.slice(e), y: t.y.slice(e), width: 1.2, label: 'settled' },
      ] });
      phaseStatus.value = t.failed ? `The run failed: ${t.reason}` : `${dur} s, ${t.t.length} samples`;
    });
    const period = ask({ kind: 'period', files: f, variable: pv, cycles, transient: ptr }).then((r) => {
      if (!r || r.kind !== 'period') return;
      const p = r.report;
      hook.period = p;
      const idx = p.samples.map((_, i) => i);
      sectionChart.set({ xLabel: 'control cycle', yLabel: varLabel(pv), series: [
        { kind: 'dots', colour: BLUE, x: idx.slice(0, p.transient), y: p.samples.slice(0, p.transient), opacity: 0.3, label: 'transient' },
        { kind: 'dots', colour: BLUE, x: idx.slice(p.transient), y: p.samples.slice(p.transient), label: 'kept' },
      ] });
      mapChart.set({ xLabel: `${pv} at cycle k`, yLabel: `at cycle k+1`, square: true, series: [
        { kind: 'dots', colour: p.period === null ? '#1d2430' : PERIOD_COLOURS[p.period] ?? '#b8860b', x: p.returnMap.x, y: p.returnMap.y, width: 3.5 },
      ] });
      periodOut.value = p.failed ? `The run failed: ${p.reason}`
        : `${p.period === null ? 'no period found (chaos, a period above 16, or still settling)' : `period ${p.period}`} · `
          + `largest Lyapunov exponent λ ≈ ${fmt(p.lyapunov.perSecond, 3)} /s (${fmt(p.lyapunov.perCycle, 3)} per cycle)`;
    });
    await Promise.all([phase, period]).catch((e) => { phaseStatus.value = 'Failed.'; ctx.errors.show('phase', (e as Error).message); });
  };
  let phaseTimer: ReturnType<typeof setTimeout> | null = null;
  const schedulePhase = () => {
    if (phaseTimer) clearTimeout(phaseTimer);
    phaseTimer = setTimeout(() => { phaseTimer = null; if (visible('phase')) void computePhaseView(); }, 250);
  };
  for (const el of [...Object.values(ph), ...Object.values(pe)]) el.input.addEventListener('change', schedulePhase);

  // ---- Follow the document ---------------------------------------------------------------
  let shape = '';
  const sync = () => {
    const f = files(ctx);
    const k = `${f.creature.name}|${f.creature.joints.map((j) => j.name)}|${f.creature.links.map((l) => l.name)}|${f.gait.durations.length}`;
    if (k === shape) return;
    const newCreature = shape.split('|')[0] !== f.creature.name;
    shape = k;
    const keepJoint = joint.input.value;
    joint.input.replaceChildren(...f.creature.joints.map((j) => h('option', { value: j.name, text: `${j.name}${j.actuator ? '' : ' (passive)'}` })));
    if (f.creature.joints.some((j) => j.name === keepJoint)) joint.input.value = keepJoint;
    fillParams(sp.param.input, f, false);
    fillParams(bf.param.input, f, true);
    const rootLink = f.creature.links[0].name;
    const passive = f.creature.joints.filter((j) => j.passive);
    if (newCreature) {
      sp.param.input.value = passive.length > 1 ? 'joints.*.passive.kd' : passive.length ? `joints.${passive[0].name}.passive.kd` : 'period';
      bf.param.input.value = 'period';
    }
    fillVars(bf.variable.input, variableOptions(f, false), 'root.y');
    fillVars(ph.x.input, variableOptions(f, true), `${rootLink}.angle`);
    fillVars(ph.y.input, variableOptions(f, true), `${rootLink}.y`);
    fillVars(pe.variable.input, variableOptions(f, false), 'root.y');
    if (newCreature) { setRange(sp, sp.param.input.value); setRange(bf, bf.param.input.value); }
  };
  sync();
  const STALE = ' · (the gait has changed since)';
  ctx.store.subscribe(() => {
    for (const [run, out] of [[hook.sweep, sweepStatus], [hook.bifurcation, bifStatus]] as const) {
      if (run?.done && !out.value.endsWith(STALE)) out.value += STALE;
    }
    sync();
    scheduleJoints();
    schedulePhase();
  });
  // Compute a view when it is shown (the panel or its sub-tab opened).
  const onShow = () => { scheduleJoints(); schedulePhase(); };
  tabList.addEventListener('click', onShow);
  document.querySelector('.tabs')!.addEventListener('click', onShow);
  new MutationObserver(onShow).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  onShow(); // the autosave may have reopened this panel before it was built
}

/** A whole number from a field, clamped into [min, max] (empty: `fallback`); the field is set to the
 *  value used, and a note is added when that differs from what was typed. */
function wholeIn(input: HTMLInputElement, label: string, min: number, max: number, fallback: number, notes: string[]): number {
  const typed = input.value.trim();
  const x = typed === '' ? fallback : Number(typed);
  const v = Number.isFinite(x) ? Math.max(min, Math.min(max, Math.round(x))) : fallback;
  if (String(v) !== typed) {
    notes.push(`${label} ${typed === '' ? 'empty' : typed} → ${v} (a whole number in ${min}–${max})`);
    input.value = String(v);
  }
  return v;
}
