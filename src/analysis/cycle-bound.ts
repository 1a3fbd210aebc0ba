// How many steps one control cycle can take: every state ends by its timeout at the latest (an
// event only ends it sooner), so a cycle is at most Σ ⌈duration/dt⌉ steps, plus one per state
// for the controller's rounding. Loops that run "until the next cycle" stop there instead of
// spinning on a gait no validator has seen (an infinite duration, a zero step).
import { MAX_TRIAL_STEPS, MIN_DT } from '../limits.ts';
import type { Controller } from '../sim/controller.ts';

/** The bound, or why no cycle can be run. */
export function cycleStepBound(ctrl: Controller, dt: number): number | string {
  if (!(dt >= MIN_DT) || !Number.isFinite(dt)) return `time step ${dt} s (the smallest is ${MIN_DT.toExponential()} s)`;
  let steps = 0;
  for (let k = 0; k < ctrl.nState; k++) {
    const d = ctrl.durations[k];
    if (!(d > 0) || !Number.isFinite(d)) return `state ${k} has duration ${d} s`;
    steps += Math.ceil(d / dt) + 2;
  }
  return steps > MAX_TRIAL_STEPS ? `a control cycle would take ${steps} steps (at most ${MAX_TRIAL_STEPS})` : steps;
}
