// An estimate of the largest Lyapunov exponent of a gait (beyond the paper), by Benettin's method
// on the Poincaré section: a companion run starts a distance d₀ away; after each control cycle the
// distance d is measured and the companion pulled back to d₀ along the same direction, and
// λ ≈ Σ ln(d/d₀) / elapsed time. λ > 0: nearby starts separate (chaos); λ < 0: they converge to
// the same motion. Distances mix lengths, angles and rates: rates are scaled by the cycle time.
// The ground contacts' friction anchors are copied from the nominal run at each renormalisation,
// so this is an estimate, not an exact exponent of the hybrid system.
import type { Controller } from '../sim/controller.ts';
import type { Model } from '../sim/model.ts';
import { copyState, createState } from '../sim/state.ts';
import { step } from '../sim/step.ts';
import { log } from '../sim/fmath.ts'; // portable: the app and the CLI agree to the bit
import { cycleStepBound } from './cycle-bound.ts';

export interface LyapunovResult {
  perSecond: number; // 1/s
  perCycle: number;
  cycles: number;
}

export function largestLyapunov(m: Model, ctrl: Controller, cycles: number, transient: number, options: { dt?: number; d0?: number } = {}): LyapunovResult {
  const dt = options.dt ?? m.dt;
  const d0 = options.d0 ?? 1e-7;
  let period = 0;
  for (let k = 0; k < ctrl.nState; k++) period += ctrl.durations[k];
  const a = createState(m), b = createState(m);
  // false when the cycle did not end within its bound (cycle-bound.ts), whatever the gait.
  const bound = cycleStepBound(ctrl, dt);
  if (typeof bound === 'string') return { perSecond: NaN, perCycle: NaN, cycles: 0 };
  const runCycle = (...ss: (typeof a)[]): boolean => {
    for (let n = 0; n <= bound; n++) {
      const before = ss[0].ctrlCycles;
      for (const s of ss) step(m, s, ctrl, dt);
      if (ss[0].ctrlOverrun !== 0) return false; // an invalid gait: states shorter than a step
      if (ss[0].ctrlCycles !== before) return true;
    }
    return false;
  };
  for (let k = 0; k < transient; k++) if (!runCycle(a)) return { perSecond: NaN, perCycle: NaN, cycles: 0 };
  copyState(a, b);
  b.q[1] += d0; // nudge the root's height
  // Elapsed time is measured, not assumed: a cycle of an event-driven gait (states that end on a
  // touchdown) is shorter than the sum of its timeouts.
  let sum = 0, counted = 0, elapsed = 0;
  for (let k = 0; k < cycles; k++) {
    const t0 = a.t;
    if (!runCycle(a, b)) break;
    let d2 = 0;
    for (let i = 1; i < m.nDof; i++) d2 += (b.q[i] - a.q[i]) ** 2;
    for (let i = 0; i < m.nDof; i++) d2 += ((b.qd[i] - a.qd[i]) * period) ** 2;
    const d = Math.sqrt(d2);
    if (!(d > 0) || !Number.isFinite(d)) break;
    sum += log(d / d0);
    counted++;
    elapsed += a.t - t0;
    // Pull the companion back to distance d₀ along the current separation.
    const f = d0 / d;
    const q = Float64Array.from(a.q), qd = Float64Array.from(a.qd);
    for (let i = 1; i < m.nDof; i++) q[i] += (b.q[i] - a.q[i]) * f;
    for (let i = 0; i < m.nDof; i++) qd[i] += (b.qd[i] - a.qd[i]) * f;
    copyState(a, b);
    b.q.set(q);
    b.qd.set(qd);
  }
  return { perSecond: counted ? sum / elapsed : NaN, perCycle: counted ? sum / counted : NaN, cycles: counted };
}
