// The MuJoCo twin of the peer benchmark (bench/peer-mujoco.ts) must be the same creature, or the
// speed ratio it prints compares different work: same masses and gains, and it moves like ours.
import { describe, expect, it } from 'vitest';
import { loadCase as load, mujocoTwin, PEER_CASES } from '../../bench/peer-mujoco.ts';
import { compileGait, runTrial } from '../../src/sim/index.ts';

describe('the MuJoCo twin of a Windup creature', () => {
  it.each(PEER_CASES.map(([c, g]) => [c, g]))('%s (%s): the same bodies and gains, on the ground, moving the same way', async (creature, gaitName) => {
    const { model: m, gait } = load(creature, gaitName);
    const twin = await mujocoTwin(m, gait);
    try {
      // MuJoCo's world body is body 0, so Windup's body b is MuJoCo's body b + 1 (same depth-first
      // order for the chains; the masses are compared as sorted lists for trees).
      const byValue = (a: number, b: number) => a - b;
      const theirMasses = Array.from({ length: m.nBody }, (_, b) => twin.model.body_mass[b + 1] as number).sort(byValue);
      expect(theirMasses).toEqual(Array.from(m.mass).sort(byValue));
      expect(twin.model.nu).toBe(m.nAct);
      // actuator_gainprm holds mjNGAIN = 10 numbers per actuator, the first being kp.
      for (let a = 0; a < m.nAct; a++) expect(twin.model.actuator_gainprm[10 * a]).toBeCloseTo(m.kp[m.actBody[a]], 12);
      const steps = Math.round(4 / m.dt);
      const theirs = twin.run(steps, true);
      const ours = runTrial(m, compileGait(m, gait));
      expect(theirs.contacts).toBeGreaterThan(0.3); // it stands on and pushes off the ground
      expect(Math.abs(theirs.y)).toBeLessThan(0.5); // neither sinking nor flung away
      expect(Math.sign(theirs.x)).toBe(Math.sign(ours.distance)); // the gait moves it the same way
      expect(Math.abs(theirs.x)).toBeGreaterThan(0.5 * Math.abs(ours.distance));
      expect(Math.abs(theirs.x)).toBeLessThan(2 * Math.abs(ours.distance));
    } finally {
      twin.close();
    }
  });

  it('refuses an event-driven gait (it cannot end a state on a touchdown)', async () => {
    const { model, gait } = load('cheetah', 'cheetah-bound');
    await expect(mujocoTwin(model, gait)).rejects.toThrow(/timed hold gaits only/);
  });
});
