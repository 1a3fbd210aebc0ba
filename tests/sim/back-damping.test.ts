import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { centreOfMass, compile, compileGait, createState, forward, integrate, runTrial, updateKinematics } from '../../src/sim/index.ts';
import { forwardDynamics } from '../../src/sim/dynamics.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';

const cheetah = JSON.parse(readFileSync('public/creatures/cheetah.json', 'utf8')) as CreatureFile;
const gait = JSON.parse(readFileSync('tests/fixtures/cheetah-stiff-back-2.gait.json', 'utf8')) as GaitFile;

function stiffBack(kd: number): CreatureFile {
  const c = structuredClone(cheetah);
  for (const j of c.joints) if (j.passive) j.passive.kd = kd;
  return c;
}

function track(file: CreatureFile, dt: number, duration: number) {
  const m = compile(file);
  const ctrl = compileGait(m, gait);
  const xs: number[][] = [];
  const com = [0, 0];
  const every = Math.round(0.01 / dt);
  const r = runTrial(m, ctrl, { dt, duration, traceEvery: every, onSample: (s) => {
    updateKinematics(m, s);
    centreOfMass(m, s, com);
    xs.push([com[0], com[1], s.q[3]]);
  } });
  return { r, xs };
}

describe('implicit joint damping', () => {
  it('the cheetah back at kd = 0.15 is far beyond explicit Euler’s limit at the creature’s dt', () => {
    // Explicit damping is stable only while dt < 2/λ, λ the largest eigenvalue of M⁻¹·C. C is
    // kd on the two back joints, so λ is kd times the largest eigenvalue of the back block of M⁻¹,
    // whose columns are the accelerations the ABA gives for unit back torques at rest.
    const file = stiffBack(0.15);
    file.gravity = 0;
    file.initial.rootPosition = [0, 10];
    const m = compile(file);
    const s = createState(m);
    updateKinematics(m, s);
    const backs = ['B1', 'B2'].map((name) => m.jointBody.get(name)!);
    const block = backs.map((j) => {
      s.tauExp.fill(0);
      s.cImpl.fill(0);
      s.tauExp[j] = 1;
      forwardDynamics(m, s);
      return backs.map((b) => s.qdd[2 + b]);
    });
    const [[a, b], [c, d]] = block;
    expect(b).toBeCloseTo(c, 6); // M⁻¹ is symmetric
    const lambda = 0.15 * ((a + d) / 2 + Math.sqrt(((a - d) / 2) ** 2 + b * c));
    // 2/λ ≈ 5.9e-5 s: explicit damping would blow up at the creature's dt of 1e-4 s.
    expect(2 / lambda).toBeLessThan(0.6 * cheetah.simulation.dt);
  });

  it('treated explicitly, the same damping blows up at the creature’s dt within 10 ms', () => {
    // forward() with dt = 0 makes cImpl = 0: the damper then acts on the old velocity only.
    const m = compile(stiffBack(0.15));
    const ctrl = compileGait(m, gait);
    const dt = cheetah.simulation.dt;
    const explicit = createState(m), implicit = createState(m);
    let blewUp = false;
    for (let k = 0; k < 100; k++) {
      forward(m, explicit, ctrl, 0);
      integrate(m, explicit, ctrl, dt);
      forward(m, implicit, ctrl, dt);
      integrate(m, implicit, ctrl, dt);
      if (!(Math.abs(explicit.qd[3]) < 1e4)) blewUp = true;
    }
    expect(blewUp).toBe(true);
    expect(Math.abs(implicit.qd[3])).toBeLessThan(100);
  });

  it('kd = 0.15 on the cheetah’s back is stable and accurate at the creature’s dt', () => {
    const dt = cheetah.simulation.dt;
    const fine = track(stiffBack(0.15), dt / 8, 1);
    const coarse = track(stiffBack(0.15), dt, 1);
    expect(coarse.r.failed).toBe(false);
    let dev = 0;
    for (let i = 0; i < fine.xs.length; i++) dev = Math.max(dev, Math.hypot(coarse.xs[i][0] - fine.xs[i][0], coarse.xs[i][1] - fine.xs[i][1]));
    expect(dev).toBeLessThan(0.01); // m: the centre of mass over the first second, 3.5 % of a body length
    const m = compile(stiffBack(0.15));
    const ctrl = compileGait(m, gait);
    const full = runTrial(m, ctrl, { dt }), ref = runTrial(m, ctrl, { dt: dt / 8 });
    expect(full.failed).toBe(false);
    expect(Math.abs(full.distance - ref.distance) / Math.abs(ref.distance)).toBeLessThan(0.05);
  });
});
