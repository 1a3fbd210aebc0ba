// The WebAssembly kernel of bench/wasm-kernel.ts must compute what the TypeScript stages compute, to
// the bit, or its speed ratio compares different work. A change to src/sim/kinematics.ts or
// dynamics.ts that this test catches needs the same change in bench/wasm-kernel/kin-dyn.as.ts.
import { beforeAll, describe, expect, it } from 'vitest';
import { compileKernel, kernelFor, midGait } from '../../bench/wasm-kernel.ts';
import { updateKinematics } from '../../src/sim/kinematics.ts';
import { forwardDynamics } from '../../src/sim/dynamics.ts';
import { loadShipped } from '../shipped.ts';

let mod: WebAssembly.Module;
beforeAll(async () => { mod = await compileKernel(); }, 60_000);

describe('the WebAssembly kinematics + dynamics kernel', () => {
  it.each(loadShipped().map((c) => c.name.toLowerCase()))('%s: bit-identical to the TypeScript at every 0.1 s of its gait', (name) => {
    const g = midGait(name, 0);
    const every = Math.round(0.1 / g.m.dt);
    let contactsOn = 0;
    for (let sample = 0; sample < 40; sample++) {
      for (let i = 0; i < every; i++) g.step();
      contactsOn += g.s.contactMode.reduce((k, mode) => k + (mode >= 2 ? 1 : 0), 0);
      const k = kernelFor(mod, g.m, g.s); // the state's inputs as the step left them
      updateKinematics(g.m, g.s);
      forwardDynamics(g.m, g.s);
      k.run();
      expect(k.mismatches(g.s)).toEqual([]);
    }
    expect(contactsOn).toBeGreaterThan(0); // the samples include the ground's terms
  }, 60_000);

  it('a deliberately different input is seen (the comparison can fail)', () => {
    const g = midGait('luxo', 3000);
    const k = kernelFor(mod, g.m, g.s);
    g.s.q[3] += 1e-9;
    updateKinematics(g.m, g.s);
    forwardDynamics(g.m, g.s);
    k.run();
    expect(k.mismatches(g.s).length).toBeGreaterThan(0);
  });
});
