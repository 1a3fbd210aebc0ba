// A Poincaré section of a gait: the state sampled once per control cycle, at the instant the
// pose graph wraps back to state 0. An open-loop gait is a periodically forced system, so a
// periodic motion shows as a repeating sequence of these samples (period 1 = the gait's own
// period, period 2 = a limp, …), and chaos as a sequence that never repeats.
import type { Controller } from '../sim/controller.ts';
import { updateKinematics } from '../sim/kinematics.ts';
import type { Model } from '../sim/model.ts';
import { createState, type State } from '../sim/state.ts';
import { step } from '../sim/step.ts';
import { cycleStepBound } from './cycle-bound.ts';
import type { Reader } from './variables.ts';

export interface Section {
  /** Per cycle: the state without the root's x (which drifts as the creature travels): q[1..], q̇. */
  states: Float64Array[];
  /** Per cycle: the requested variables. */
  values: number[][];
  /** Time of each sample, s. */
  times: number[];
  failed: boolean;
  reason: string | null;
}

export function sectionVector(m: Model, s: State, out = new Float64Array(m.nDof * 2 - 1)): Float64Array {
  for (let i = 1; i < m.nDof; i++) out[i - 1] = s.q[i];
  for (let i = 0; i < m.nDof; i++) out[m.nDof - 1 + i] = s.qd[i];
  return out;
}

/** Runs `cycles` control cycles from the creature's initial state and samples each cycle's start. */
export function poincareSection(m: Model, ctrl: Controller, cycles: number, readers: Reader[] = [], options: { dt?: number; state?: State } = {}): Section {
  const dt = options.dt ?? m.dt;
  const s = options.state ?? createState(m);
  const out: Section = { states: [], values: [], times: [], failed: false, reason: null };
  const record = () => {
    updateKinematics(m, s);
    out.states.push(sectionVector(m, s));
    out.values.push(readers.map((r) => r(s)));
    out.times.push(s.t);
  };
  record();
  // Bounded whatever the gait: a cycle that cannot end fails instead of spinning.
  const bound = cycleStepBound(ctrl, dt);
  if (typeof bound === 'string') return { ...out, failed: true, reason: `cannot run: ${bound}` };
  let k = 0, cycleStart = 0;
  while (out.states.length <= cycles) {
    const before = s.ctrlCycles;
    step(m, s, ctrl, dt);
    if (++k % 1000 === 0 && !Number.isFinite(s.q[1] + s.qd[0] + s.qd[2])) {
      out.failed = true;
      out.reason = `non-finite state at t = ${s.t.toFixed(3)} s`;
      break;
    }
    if (s.ctrlCycles !== before) {
      // Checked at every sample too (not only every 1000 steps), so a short section that blows up
      // never returns NaN samples as a success.
      if (!finiteState(m, s)) {
        out.failed = true;
        out.reason = `non-finite state at t = ${s.t.toFixed(3)} s`;
        break;
      }
      record();
      cycleStart = k;
    }
    else if (k - cycleStart > bound) {
      out.failed = true;
      out.reason = `no control cycle completed within ${bound} steps (t = ${s.t.toFixed(3)} s)`;
      break;
    }
    if (s.ctrlOverrun !== 0) {
      out.failed = true;
      out.reason = `controller: states far shorter than the time step at t = ${s.t.toFixed(3)} s`;
      break;
    }
  }
  return out;
}

function finiteState(m: Model, s: State): boolean {
  for (let i = 0; i < m.nDof; i++) if (!Number.isFinite(s.q[i]) || !Number.isFinite(s.qd[i])) return false;
  return true;
}
