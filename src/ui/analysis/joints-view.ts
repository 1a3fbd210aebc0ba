// Analysis › Joints & energy: desired and actual angle and the torque of one joint against time,
// and the energy accounting of every joint over the trial (in this thread: a 2-s trial is ~20 ms).
import type { Files } from '../../analysis/parameter-path.ts';
import { h } from '../app/dom.ts';
import { AnalysisChart, type Series } from './analysis-chart.ts';
import { traceGait, withInterpolation, type GaitTrace } from './analysis-compute.ts';
import { BLUE, debounced, DEG, files, fmt, num, ORANGE, pct, select, type ViewContext } from './analysis-fields.ts';

export class JointsView {
  private readonly joint = select('Joint', 'an-joint');
  private readonly duration = num('Duration (s)', 'an-duration', 2, 0.2, 10, 0.5);
  private readonly compare = h('input', { type: 'checkbox', id: 'an-compare' });
  private readonly table = h('table', { class: 'energy', 'data-testid': 'energy-table' });
  private readonly status = h('output', { class: 'status', 'data-testid': 'joints-status' });
  private readonly angleChart: AnalysisChart;
  private readonly torqueChart: AnalysisChart;
  readonly schedule: () => void;

  constructor(private readonly v: ViewContext) {
    const angleBox = h('div'), torqueBox = h('div');
    v.section.append(
      h('div', { class: 'row' }, this.joint.wrap, this.duration.wrap, h('label', { class: 'check', for: 'an-compare' }, this.compare, 'hold and linear side by side')),
      angleBox, torqueBox, this.status,
      h('h3', { text: 'Energy accounting' }), this.table,
      h('p', { class: 'hint', text: 'Effort ∫τ² dt (actuated joints) and mechanical work ∫|τ·θ̇| dt of each joint over the trial above, and their shares of the total.' }));
    this.angleChart = new AnalysisChart(angleBox, 'joint-angle', 'Desired and actual angle of the chosen joint against time');
    this.torqueChart = new AnalysisChart(torqueBox, 'joint-torque', 'Torque of the chosen joint against time', 420, 180);
    this.schedule = debounced(80, v.visible, () => this.draw());
    for (const el of [this.joint.input, this.duration.input, this.compare]) el.addEventListener('change', this.schedule);
  }

  /** The joint menu follows the creature (the joint chosen is kept when it is still there). */
  sync(f: Files): void {
    const keep = this.joint.input.value;
    this.joint.input.replaceChildren(...f.creature.joints.map((j) => h('option', { value: j.name, text: `${j.name}${j.actuator ? '' : ' (passive)'}` })));
    if (f.creature.joints.some((j) => j.name === keep)) this.joint.input.value = keep;
  }

  private draw(): void {
    const t0 = performance.now();
    const f = files(this.v.ctx);
    const name = this.joint.input.value;
    const d = Math.min(10, Math.max(0.2, Number(this.duration.input.value) || 2));
    const both = this.compare.checked;
    const kinds: ('hold' | 'linear')[] = both ? ['hold', 'linear'] : [f.gait.interpolation];
    const traces = kinds.map((k) => ({ k, tr: traceGait({ creature: f.creature, gait: withInterpolation(f.gait, k) }, d) }));
    const mine = traces.find((t) => t.k === f.gait.interpolation)?.tr ?? traces[0].tr;
    this.v.hook.joints = mine;
    const angle: Series[] = [], torque: Series[] = [];
    for (const { k, tr } of traces) {
      const jt = tr.joints[name];
      if (!jt) continue;
      const c = k === 'hold' ? BLUE : ORANGE;
      const tag = both ? ` (${k})` : '';
      const passive = tr.energy.find((e) => e.joint === name)?.kind === 'passive'; // a spring: no desired angle
      if (!passive) angle.push({ kind: 'line', colour: c, x: jt.t, y: jt.target.map((v) => v * DEG), dash: '5 3', width: 1.2, label: `desired${tag}` });
      angle.push({ kind: 'line', colour: c, x: jt.t, y: jt.angle.map((v) => v * DEG), width: 1.8, label: `actual${tag}` });
      torque.push({ kind: 'line', colour: c, x: jt.t, y: jt.torque, label: both ? k : undefined });
    }
    this.angleChart.set({ xLabel: 'time (s)', yLabel: `${name} angle (deg)`, series: angle });
    this.torqueChart.set({ xLabel: 'time (s)', yLabel: `${name} torque (N·m)`, series: torque });
    this.status.value = mine.failed ? `The trial failed: ${mine.reason}` : `${f.gait.interpolation} interpolation · ${d} s · effort ${fmt(mine.effort)} N²·m²·s · work ${fmt(mine.work)} J`;
    this.fillTable(mine);
    this.status.dataset.ms = (performance.now() - t0).toFixed(1); // main-thread time of this view, for the tests
  }

  private fillTable(mine: GaitTrace): void {
    this.table.replaceChildren(
      h('tr', {}, ...['joint', '', 'effort share', 'work (J)', 'work share'].map((t) => h('th', { text: t }))),
      ...mine.energy.map((r) => h('tr', {}, h('td', { text: r.joint }), h('td', { class: 'muted', text: r.kind }),
        h('td', { text: r.kind === 'actuated' ? pct(r.effortShare) : '—' }), h('td', { text: r.work.toFixed(3) }), h('td', { text: pct(r.workShare) }))),
      h('tr', { class: 'total' }, h('td', { text: 'total' }), h('td'), h('td', { text: fmt(mine.effort) + ' N²·m²·s' }),
        h('td', { text: mine.work.toFixed(3) }), h('td', { text: '100 %' })));
  }
}
