// Analysis › Phase & period: a phase diagram of two state variables, and the periodicity of the
// gait (a Poincaré section once per control cycle, its return map, the largest Lyapunov exponent),
// computed in a small dedicated worker.
import type { Files } from '../../analysis/parameter-path.ts';
import type { PhaseTrace } from '../../analysis/phase.ts';
import { h } from '../app/dom.ts';
import { AnalysisChart } from './analysis-chart.ts';
import { variableOptions } from './analysis-compute.ts';
import { BLUE, debounced, files, fillVars, fmt, num, PERIOD_COLOURS, select, varLabel, type ViewContext } from './analysis-fields.ts';
import { makePhaseClient, type PeriodReport } from './analysis-phase.ts';

const HINT = 'The state sampled once per control cycle (when the pose graph wraps to state 1): the period is the smallest p ≤ 16 with every kept sample equal to the one p cycles before; λ is Benettin’s estimate of the largest Lyapunov exponent (> 0: chaos).';

export class PhaseView {
  private readonly ph = {
    x: select('x', 'phase-x'), y: select('y', 'phase-y'), duration: num('Duration (s)', 'phase-duration', 20, 1, 600, 1),
    transient: num('Transient (s)', 'phase-transient', 5, 0, 600, 1),
  };
  private readonly pe = {
    variable: select('Section variable', 'period-var'), cycles: num('Cycles', 'period-cycles', 200, 4, 5000, 1),
    transient: num('Transient', 'period-transient', 100, 0, 5000, 1),
  };
  private readonly status = h('output', { class: 'status', 'data-testid': 'phase-status' });
  private readonly periodOut = h('output', { class: 'status period-result', 'data-testid': 'period-result', text: '…' });
  private readonly phaseChart: AnalysisChart;
  private readonly sectionChart: AnalysisChart;
  private readonly mapChart: AnalysisChart;
  private readonly ask = makePhaseClient();
  readonly schedule: () => void;

  constructor(private readonly v: ViewContext) {
    const { ph, pe } = this;
    const phaseBox = h('div'), sectionBox = h('div'), mapBox = h('div');
    v.section.append(h('div', { class: 'grid' }, ph.x.wrap, ph.y.wrap, ph.duration.wrap, ph.transient.wrap), phaseBox, this.status,
      h('h3', { text: 'Periodicity' }), h('div', { class: 'grid' }, h('div', { class: 'span2' }, pe.variable.wrap), pe.cycles.wrap, pe.transient.wrap),
      this.periodOut, sectionBox, mapBox, h('p', { class: 'hint', text: HINT }));
    this.phaseChart = new AnalysisChart(phaseBox, 'phase', 'Phase diagram: one state variable against another, the transient drawn fainter', 420, 260);
    this.sectionChart = new AnalysisChart(sectionBox, 'section', 'The section variable at each control cycle', 420, 170);
    this.mapChart = new AnalysisChart(mapBox, 'return-map', 'Return map: each cycle’s sample against the previous one', 300, 240);
    this.schedule = debounced(250, v.visible, () => void this.compute());
    for (const el of [...Object.values(ph), ...Object.values(pe)]) el.input.addEventListener('change', this.schedule);
  }

  /** The variable menus follow the creature (its root link's angle and height by default). */
  sync(f: Files): void {
    const rootLink = f.creature.links[0].name;
    fillVars(this.ph.x.input, variableOptions(f, true), `${rootLink}.angle`);
    fillVars(this.ph.y.input, variableOptions(f, true), `${rootLink}.y`);
    fillVars(this.pe.variable.input, variableOptions(f, false), 'root.y');
  }

  private async compute(): Promise<void> {
    const { ph, pe } = this;
    const f = files(this.v.ctx);
    this.status.value = 'computing…';
    this.periodOut.value = 'computing…';
    const dur = Number(ph.duration.input.value) || 20, tr = Number(ph.transient.input.value) || 0;
    const xv = ph.x.input.value, yv = ph.y.input.value;
    const pv = pe.variable.input.value, cycles = Math.round(Number(pe.cycles.input.value) || 200), ptr = Math.round(Number(pe.transient.input.value) || 0);
    const phase = this.ask({ kind: 'phase', files: f, x: xv, y: yv, duration: dur, transient: tr }).then((r) => {
      if (r && r.kind === 'phase') this.showPhase(r.trace, xv, yv, dur, tr);
    });
    const period = this.ask({ kind: 'period', files: f, variable: pv, cycles, transient: ptr }).then((r) => {
      if (r && r.kind === 'period') this.showPeriod(r.report, pv);
    });
    await Promise.all([phase, period]).catch((e) => {
      this.status.value = 'Failed.';
      this.v.ctx.errors.show('phase', (e as Error).message, this.status);
    });
  }

  private showPhase(t: PhaseTrace, xv: string, yv: string, dur: number, tr: number): void {
    this.v.hook.phase = t;
    const e = t.transientEnd;
    this.phaseChart.set({ xLabel: varLabel(xv), yLabel: varLabel(yv), series: [
      { kind: 'line', colour: BLUE, x: t.x.slice(0, e + 1), y: t.y.slice(0, e + 1), opacity: 0.25, width: 1, label: `transient (first ${tr} s)` },
      { kind: 'line', colour: BLUE, x: t.x.slice(e), y: t.y.slice(e), width: 1.2, label: 'settled' },
    ] });
    this.status.value = t.failed ? `The run failed: ${t.reason}` : `${dur} s, ${t.t.length} samples`;
  }

  private showPeriod(p: PeriodReport, pv: string): void {
    this.v.hook.period = p;
    const idx = p.samples.map((_, i) => i);
    this.sectionChart.set({ xLabel: 'control cycle', yLabel: varLabel(pv), series: [
      { kind: 'dots', colour: BLUE, x: idx.slice(0, p.transient), y: p.samples.slice(0, p.transient), opacity: 0.3, label: 'transient' },
      { kind: 'dots', colour: BLUE, x: idx.slice(p.transient), y: p.samples.slice(p.transient), label: 'kept' },
    ] });
    this.mapChart.set({ xLabel: `${pv} at cycle k`, yLabel: `at cycle k+1`, square: true, series: [
      { kind: 'dots', colour: p.period === null ? '#1d2430' : PERIOD_COLOURS[p.period] ?? '#b8860b', x: p.returnMap.x, y: p.returnMap.y, width: 3.5 },
    ] });
    this.periodOut.value = p.failed ? `The run failed: ${p.reason}`
      : `${p.period === null ? 'no period found (chaos, a period above 16, or still settling)' : `period ${p.period}`} · `
        + `largest Lyapunov exponent λ ≈ ${fmt(p.lyapunov.perSecond, 3)} /s (${fmt(p.lyapunov.perCycle, 3)} per cycle)`;
  }
}
