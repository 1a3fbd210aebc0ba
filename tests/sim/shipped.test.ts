import { describe, expect, it } from 'vitest';
import { centreOfMass, compileGait, createState, runTrial, step, updateKinematics } from '../../src/sim/index.ts';
import { loadShipped } from '../shipped.ts';

const shipped = loadShipped();
// m in 4 s: the cheetah and the bounder go at least 1 m; the smaller and calmer toys less (docs/creatures.md).
const MIN_DISTANCE: Record<string, number> = { luxo: 0.15, inchworm: 0.1, trotter: 0.5, pogo: 0.1, biped: 0.1, snake: 0.1 };

describe.each(shipped.map((s) => [s.name, s] as const))('shipped creature %s', (name, { model, gait }) => {
  it('stands still at rest: settled within 0.5 s, no creep', () => {
    const s = createState(model);
    const com = [0, 0];
    const steps = (t: number) => Math.round(t / model.dt);
    for (let k = 0; k < steps(0.5); k++) step(model, s, null);
    updateKinematics(model, s);
    centreOfMass(model, s, com);
    const [x05, y05] = com;
    let wander = 0;
    let x2 = 0;
    for (let k = steps(0.5); k < steps(4); k++) {
      step(model, s, null);
      if (k % 100 !== 0) continue;
      updateKinematics(model, s);
      centreOfMass(model, s, com);
      wander = Math.max(wander, Math.hypot(com[0] - x05, com[1] - y05));
      if (k === steps(2)) x2 = com[0];
    }
    expect(wander).toBeLessThan(1e-4); // m: after 0.5 s nothing moves by a tenth of a millimetre
    expect(Math.abs(com[0] - x2)).toBeLessThan(1e-5); // m: from 2 s to 4 s, no creep
    // And it stands on its feet (or base): no fragile link on the ground.
    for (let i = 0; i < model.nContact; i++) if (model.fragile[model.contactBody[i]]) expect(s.contactOn[i]).toBe(0);
  });

  it('its shipped gait moves it forward without failing', () => {
    const r = runTrial(model, compileGait(model, gait));
    expect(r.failed).toBe(false);
    expect(r.distance).toBeGreaterThan(MIN_DISTANCE[name] ?? 1);
  });
});

describe('Luxo', () => {
  it('hops: its base leaves the ground by ≥ 5 mm in at least 8 separate flights', () => {
    const { model, gait } = shipped.find((s) => s.name === 'luxo')!;
    let flights = 0, airborne = false, peak = 0;
    runTrial(model, compileGait(model, gait), { traceEvery: 10, onSample: (s) => {
      let lowest = Infinity;
      for (let i = 0; i < model.nContact; i++) lowest = Math.min(lowest, s.q[1] + s.contactRy[i]);
      if (lowest > 0.001) {
        airborne = true;
        peak = Math.max(peak, lowest);
      } else if (airborne) {
        airborne = false;
        if (peak >= 0.005) flights++;
        peak = 0;
      }
    } });
    expect(flights).toBeGreaterThanOrEqual(8);
  });
});
