// Main-thread analysis (each a few tens of ms at most): the joint trace of the current gait
// (paper Figs. 2, 3) with energy accounting, and the lists of parameter paths and state variables
// offered for the current creature.
import type { GaitFile } from '../../formats/types.ts';
import type { Files } from '../../analysis/parameter-path.ts';
import { compile, compileGait, JOINT_ACTUATED, runTrial } from '../../sim/index.ts';
import type { BifurcationColumn } from '../../analysis/bifurcation.ts';
import type { SweepResult } from '../../analysis/sweep.ts';
import { sweepTable } from '../../analysis/sweep-table.ts';
import { csvTable } from '../../formats/csv.ts';

export interface JointTrace {
  t: number[];
  target: number[]; // rad
  angle: number[]; // rad
  torque: number[]; // N·m
}

export interface EnergyRow {
  joint: string;
  kind: 'actuated' | 'passive';
  effort: number; // ∫τ² dt, N²·m²·s (actuated joints; 0 for passive)
  effortShare: number;
  work: number; // ∫|τ·θ̇| dt, J
  workShare: number;
}

export interface GaitTrace {
  joints: Record<string, JointTrace>;
  energy: EnergyRow[];
  effort: number; // the trial's total, N²·m²·s
  work: number; // J
  failed: boolean;
  reason: string | null;
}

/** One trial of `duration` s, every step recorded (so the per-joint effort sums to the trial's). */
export function traceGait(files: Files, duration: number): GaitTrace {
  const m = compile(files.creature);
  const joints: Record<string, JointTrace> = Object.create(null); // names are data: "__proto__" is a key
  const bodies = files.creature.joints.map((j) => ({ name: j.name, b: m.jointBody.get(j.name)! }));
  for (const j of bodies) joints[j.name] = { t: [], target: [], angle: [], torque: [] };
  const effort = new Float64Array(m.nBody);
  const dt = m.dt;
  const nSteps = Math.round(duration / dt);
  let k = 0;
  const every = Math.max(1, Math.round(0.002 / dt)); // plotted every ~2 ms
  const r = runTrial(m, compileGait(m, files.gait), { duration, traceEvery: 1, onSample: (s) => {
    // Called after each step's forward stage with the torque applied over that step, then once
    // more with the final state: that last one is plotted, not integrated.
    if (k < nSteps) for (const j of bodies) if (m.jointType[j.b] === JOINT_ACTUATED) effort[j.b] += s.torque[j.b] ** 2 * dt;
    if (k % every === 0 || k === nSteps) {
      for (const j of bodies) {
        const tr = joints[j.name];
        tr.t.push(s.t);
        tr.target.push(s.target[j.b]);
        tr.angle.push(s.q[2 + j.b]);
        tr.torque.push(s.torque[j.b]);
      }
    }
    k++;
  } });
  let totalEffort = 0, totalWork = 0;
  for (const j of bodies) { totalEffort += effort[j.b]; totalWork += r.work[j.b]; }
  const energy: EnergyRow[] = bodies.map((j) => ({
    joint: j.name, kind: m.jointType[j.b] === JOINT_ACTUATED ? 'actuated' : 'passive',
    effort: effort[j.b], effortShare: totalEffort > 0 ? effort[j.b] / totalEffort : 0,
    work: r.work[j.b], workShare: totalWork > 0 ? r.work[j.b] / totalWork : 0,
  }));
  return { joints, energy, effort: totalEffort, work: totalWork, failed: r.failed, reason: r.reason };
}

export function withInterpolation(gait: GaitFile, interpolation: 'hold' | 'linear'): GaitFile {
  return { ...gait, interpolation };
}

export interface ParamOption { path: string; label: string; unit: string }

/** The parameter paths that exist for this creature and gait, grouped for a select. */
export function parameterOptions(files: Files): { group: string; options: ParamOption[] }[] {
  const { creature, gait } = files;
  const joints: ParamOption[] = [];
  const passive = creature.joints.filter((j) => j.passive);
  if (passive.length > 1) {
    joints.push({ path: 'joints.*.passive.kp', label: `all passive joints kp (${passive.map((j) => j.name).join(', ')})`, unit: 'N·m/rad' });
    joints.push({ path: 'joints.*.passive.kd', label: 'all passive joints kd', unit: 'N·m·s/rad' });
  }
  for (const j of creature.joints) {
    const part = j.actuator ? 'actuator' : j.passive ? 'passive' : null;
    if (!part) continue;
    joints.push({ path: `joints.${j.name}.${part}.kp`, label: `${j.name} kp (${part})`, unit: 'N·m/rad' });
    joints.push({ path: `joints.${j.name}.${part}.kd`, label: `${j.name} kd (${part})`, unit: 'N·m·s/rad' });
  }
  const links = creature.links.map((l) => ({ path: `links.${l.name}.mass`, label: `${l.name} mass`, unit: 'kg' }));
  const timing: ParamOption[] = [{ path: 'period', label: 'period T (all durations scaled)', unit: 's' },
    ...gait.durations.map((_, k) => ({ path: `durations[${k}]`, label: `duration of state ${k + 1}`, unit: 's' }))];
  return [
    { group: 'gait timing', options: timing },
    { group: 'joints', options: joints },
    { group: 'links', options: links },
    { group: 'ground', options: [{ path: 'ground.friction', label: 'ground friction μ', unit: '' }] },
  ];
}

export function paramUnit(files: Files, path: string): string {
  for (const g of parameterOptions(files)) for (const o of g.options) if (o.path === path) return o.unit;
  return '';
}

/** State variables for phase diagrams (all) or sections (positions and angles only). */
export function variableOptions(files: Files, all: boolean): string[] {
  const { creature } = files;
  const out: string[] = [];
  for (const l of creature.links) out.push(...(all ? [`${l.name}.x`, `${l.name}.y`, `${l.name}.angle`] : [`${l.name}.y`, `${l.name}.angle`]));
  if (all) for (const j of creature.joints) out.push(`${j.name}.angle`, `${j.name}.rate`);
  out.push('root.y', 'root.angle');
  if (all) out.push('root.vx', 'root.vy', 'root.omega', 'com.x', 'com.y');
  return out;
}

/** CSV with round-trip numbers (RFC 4180 quoting, headers too: a joint may be named "knee, left"). */
export function csv(header: string[], rows: (string | number | null)[][]): string {
  return csvTable(header, rows);
}

/** The columns of the CLI's sweep.csv (src/analysis/sweep-table.ts), ensemble bands included. */
export function sweepCsv(r: SweepResult, joints: string[]): string {
  const t = sweepTable(r, joints);
  return csvTable(t.header, t.rows);
}

export function bifurcationCsv(cols: BifurcationColumn[], variable: string, transient: number): string {
  return csv(['value', 'status', 'period', 'cycle', variable],
    cols.flatMap((c) => (c.samples.length ? c.samples.map((s, k) => [c.value, c.status, c.period, transient + k, s]) : [[c.value, c.status, c.period, null, null]])));
}
