// Single-thread speed of the simulator: steps/s and 4-second trials/s for the shipped creatures
// with their gaits, and for chains of 3…24 links to show the cost per link stays flat (O(n)).
// Figures only, printed as JSON; the machine is shared and noisy, so read ratios within one run
// (and compare two simulators with bench/sim-ab.ts, which alternates them in fresh processes).
import { compile, compileGait, createState, makeController, runTrial, step, type Controller, type Model } from '../src/sim/index.ts';
import { chain } from '../tests/sim/scenes.ts';
import { loadShipped } from '../tests/shipped.ts';

/** Median of `repeats` timings of `fn`, in seconds of this process's CPU time (on a loaded machine
 *  wall time counts the waits for a core too), after one warm-up call. */
function time(fn: () => void, repeats = 5): number {
  fn();
  const t: number[] = [];
  for (let i = 0; i < repeats; i++) {
    const t0 = process.cpuUsage();
    fn();
    const d = process.cpuUsage(t0);
    t.push((d.user + d.system) / 1e6);
  }
  t.sort((a, b) => a - b);
  return t[repeats >> 1];
}

function stepsPerSecond(m: Model, ctrl: Controller | null, steps: number): number {
  const s = createState(m);
  const seconds = time(() => {
    for (let i = 0; i < steps; i++) step(m, s, ctrl);
  });
  return steps / seconds;
}

function trialsPerSecond(m: Model, ctrl: Controller | null, trials: number): number {
  const state = createState(m);
  const seconds = time(() => {
    for (let i = 0; i < trials; i++) runTrial(m, ctrl, { state });
  }, 3);
  return trials / seconds;
}

export function simSpeed() {
  const creatures = loadShipped().map(({ name, model, gait }) => {
    const ctrl = compileGait(model, gait);
    const sps = stepsPerSecond(model, ctrl, 200_000);
    return {
      creature: name, links: model.nBody, contacts: model.nContact, dt: model.dt,
      stepsPerSecond: Math.round(sps), trialsPerSecond: +trialsPerSecond(model, ctrl, 5).toFixed(1),
      nsPerStep: +(1e9 / sps).toFixed(1),
    };
  });
  const chains = [3, 6, 12, 24].map((n) => {
    // A chain lying on the ground with a contact per link, driven by a two-pose gait.
    const m = compile(chain(n, 'actuated', { y: 0.01, contacts: true }));
    const poses = new Float64Array(2 * m.nAct);
    for (let i = 0; i < m.nAct; i++) poses[m.nAct + i] = 0.3 * (i % 2 === 0 ? 1 : -1);
    const ctrl = makeController(m, poses, new Float64Array([0.1, 0.1]), false);
    const sps = stepsPerSecond(m, ctrl, Math.round(2_000_000 / n));
    return { links: n, stepsPerSecond: Math.round(sps), nsPerStep: +(1e9 / sps).toFixed(1), nsPerLinkStep: +(1e9 / sps / n).toFixed(1) };
  });
  const perLink = chains.map((c) => c.nsPerLinkStep);
  return { creatures, chains, perLinkCostRatio24to3: +(perLink[3] / perLink[0]).toFixed(2) };
}
