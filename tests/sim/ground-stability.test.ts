// The ground at larger time steps (issue 8, item 4): a creature at rest stays at rest and gains no
// energy up to dt = 1e-3 s, and a slipping contact stores no energy that no force put in.
import { describe, expect, it } from 'vitest';
import {
  compile, createState, forward, integrate, kineticEnergy, makeController, potentialEnergy, step, updateKinematics,
  JOINT_ACTUATED, type Controller, type Model, type State,
} from '../../src/sim/index.ts';
import { loadShipped } from '../shipped.ts';
import { box } from './scenes.ts';

/**
 * Total mechanical energy, J: kinetic, gravity, passive and limit springs (potentialEnergy), the PD
 * springs towards their *fixed* targets (conservative while the targets do not move), and the
 * ground's normal and friction-anchor springs. Reads the kinematics of the last forward stage.
 */
function mechanicalEnergy(m: Model, s: State): number {
  let e = kineticEnergy(m, s) + potentialEnergy(m, s);
  for (let b = 1; b < m.nBody; b++) if (m.jointType[b] === JOINT_ACTUATED) e += 0.5 * m.kp[b] * (s.target[b] - s.q[2 + b]) ** 2;
  for (let i = 0; i < m.nContact; i++) {
    const y = s.q[1] + s.contactRy[i];
    if (y >= 0) continue;
    e += 0.5 * m.groundK * y * y + 0.5 * m.groundKt * (s.q[0] + s.contactRx[i] - s.contactAnchor[i]) ** 2;
  }
  return e;
}

/** Steps for `duration` s; energy is read after each forward stage (anchors laid, forces chosen). */
function run(m: Model, ctrl: Controller | null, dt: number, duration: number, settle = 0.5) {
  const s = createState(m);
  forward(m, s, ctrl, dt);
  const E0 = mechanicalEnergy(m, s), x0 = s.q[0];
  let min = E0, riseFromStart = 0, riseAboveMin = 0, riseSettled = 0, drift = 0;
  for (let k = 0; k < Math.round(duration / dt); k++) {
    integrate(m, s, ctrl, dt);
    forward(m, s, ctrl, dt);
    const E = mechanicalEnergy(m, s);
    riseFromStart = Math.max(riseFromStart, E - E0);
    riseAboveMin = Math.max(riseAboveMin, E - min);
    if (s.t > settle) riseSettled = Math.max(riseSettled, E - min);
    min = Math.min(min, E);
    drift = Math.max(drift, Math.abs(s.q[0] - x0));
  }
  return { E0, riseFromStart, riseAboveMin, riseSettled, drift, s };
}

const DTS = [1e-4, 2e-4, 5e-4, 1e-3];

describe.each(loadShipped().map((x) => [x.name, x] as const))('%s at rest', (name, { model, gait }) => {
  it.each(DTS)('without a controller stays put and gains no energy at dt = %s s', (dt) => {
    const r = run(model, null, dt, 2);
    expect(Number.isFinite(r.E0)).toBe(true);
    // Energy never above its start; and once settled (after 0.5 s) never above its running minimum
    // beyond rounding. (The explicit damper gained 2.2 mJ in 2 s on a floppy bounder at 2e-4 s;
    // here it gained up to 0.3 J at 1e-3 s.) The settling itself ripples by O(dt), < 0.1 mJ.
    expect(r.riseFromStart).toBeLessThanOrEqual(1e-9);
    expect(r.riseSettled).toBeLessThan(1e-12);
    expect(r.riseAboveMin).toBeLessThan(1e-4);
    expect(r.drift).toBeLessThan(1e-3); // m: the root does not walk (it walked 5–17 cm at 3e-4 s)
  });

  it.each(DTS)('holding the first pose of its gait gains no energy at dt = %s s', (dt) => {
    // The creature moves into the pose and settles; with the targets fixed, the PD springs are
    // conservative, so the total can only fall.
    const poses = Float64Array.from(model.actNames, (n) => (gait.poses[0][n] * Math.PI) / 180);
    const ctrl = makeController(model, poses, new Float64Array([10]), false);
    const r = run(model, ctrl, dt, 2);
    expect(r.riseFromStart).toBeLessThanOrEqual(1e-9);
    expect(r.riseSettled).toBeLessThan(1e-12);
  });
});

describe('a slipping contact', () => {
  it.each([1e-4, 1e-3])('a box dropped with horizontal velocity never gains energy (dt = %s s)', (dt) => {
    // A fast touchdown slips at once. The old anchor rule laid the spring at the full μ·fn there,
    // energy from nothing: the 5 mm drop then rose 1.2 mJ above its start (8 % of it) at 1e-4 s
    // and 1.0 mJ at 1e-3 s. Allowed here: the integrator's O(dt) ripple, 2e-3·E0 per ms of dt.
    for (const [y, vx, mu] of [[0.005, 1, 0.5], [0.001, 2, 1], [0.02, 0.5, 1]]) {
      const r = run(compile(box(0.1, y, vx, mu)), null, dt, 1);
      expect(r.riseFromStart).toBeLessThanOrEqual(2 * dt * r.E0);
      expect(r.riseSettled).toBeLessThan(1e-12); // at rest after 0.5 s, it stays there
    }
  });

  it('a box slid to a stop springs back by no more than the friction spring\'s give at μ·fn', () => {
    const mass = 0.1, mu = 0.5;
    const m = compile(box(mass, -0.000245, 1, mu));
    const s = createState(m);
    let maxX = -Infinity;
    for (let k = 0; k < 10000; k++) {
      step(m, s, null);
      maxX = Math.max(maxX, s.q[0]);
    }
    const expected = 1 / (2 * mu * 9.81);
    expect(Math.abs(maxX - expected) / expected).toBeLessThan(0.01);
    // What remains in the anchor springs at the stop is what the slide's own motion put there, at
    // most μ·fn per corner, so the box gives back about the springs' give μ·m·g/(2·kt) (0.12 mm;
    // measured 0.13 mm, the overshoot of an underdamped rebound), not more.
    const give = (mu * mass * 9.81) / (2 * m.groundKt);
    expect(maxX - s.q[0]).toBeLessThan(1.2 * give);
    expect(Math.abs(s.qd[0])).toBeLessThan(1e-9); // and then it is still
  });

  it('every applied force keeps fn ≥ 0 and |ft| ≤ μ·fn, on the creatures too', () => {
    for (const { model, gait } of loadShipped()) {
      const ctrl = makeController(model, Float64Array.from(gait.poses.flatMap((p) => model.actNames.map((n) => (p[n] * Math.PI) / 180))),
        Float64Array.from(gait.durations), gait.interpolation === 'linear');
      const s = createState(model);
      let slips = 0;
      for (let k = 0; k < 10000; k++) {
        forward(model, s, ctrl, model.dt);
        for (let i = 0; i < model.nContact; i++) {
          expect(s.contactFy[i]).toBeGreaterThanOrEqual(0);
          expect(Math.abs(s.contactFx[i])).toBeLessThanOrEqual(model.friction * s.contactFy[i]);
          if (s.contactFy[i] > 0 && Math.abs(s.contactFx[i]) === model.friction * s.contactFy[i]) slips++;
        }
        integrate(model, s, ctrl, model.dt);
      }
      expect(slips).toBeGreaterThan(0); // the gaits do slip, so the slip branch was exercised
    }
  });
});
