// A trial (paper §3): the creature starts at rest in its initial pose, the gait drives it for
// `duration` seconds, and the run is scored. A simulation that blows up ends early with
// `failed: true` and a reason; it never throws into a search (only TrialCancelled, when its caller's
// `stop` asks). Nor does a trial it cannot run (a
// time step below MIN_DT, more than MAX_TRIAL_STEPS steps or MAX_TRIAL_SECONDS, a duration that
// is not a number ≥ 0): it fails at once, with the reason, whatever the caller skipped validating.
import { MAX_STATES_PER_STEP, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS, MIN_DT } from '../limits.ts';
import type { Controller } from './controller.ts';
import { updateKinematics } from './kinematics.ts';
import { centreOfMass, kineticEnergy } from './metrics.ts';
import type { Model } from './model.ts';
import { createState, resetState, type State } from './state.ts';
import { forward, integrate } from './step.ts';

export interface TrialOptions {
  /** s, default 4 (the paper's trial length). */
  duration?: number;
  /** s, default the creature's own `simulation.dt`. */
  dt?: number;
  /** Called with the state at t = 0, every `traceEvery` steps and at the end (after the forward stage, so torques and targets are those applied over the following step). */
  onSample?: (s: State) => void;
  /** Steps between samples, default 10. */
  traceEvery?: number;
  /** J/kg: kinetic energy per unit mass beyond which the run counts as blown up. Default 200 (a 20 m/s toy). */
  maxSpecificEnergy?: number;
  /** Reuse this state (reset first) instead of allocating one: for searches running many trials. */
  state?: State;
  /** Fall guard: the trial fails as soon as a contact of a link marked `fragile` touches the ground. */
  fallGuard?: boolean;
  /** deg: the trial fails once the root link has turned further than this from its initial angle. */
  maxRootTurnDeg?: number;
  /** Called once after the reset, before the first step: to perturb the start (robustness checks). */
  onStart?: (s: State) => void;
  /** Called after each step in which the pose graph wrapped back to state 0: a Poincaré sample (q, q̇ as integrated; kinematics not updated). */
  onCycle?: (s: State) => void;
  /** Polled every STOP_POLL_STEPS (256) steps: once it returns true the trial is abandoned and runTrial throws TrialCancelled (a worker dropping a discarded speculation). */
  stop?: () => boolean;
}

/** Thrown by runTrial when its `stop` said so: the only thing it throws, and only when asked. */
export class TrialCancelled extends Error {
  constructor(readonly steps: number) {
    super(`cancelled after ${steps} steps`);
    this.name = 'TrialCancelled';
  }
}

export interface TrialResult {
  distance: number; // m, horizontal displacement of the centre of mass
  effort: number; // N²·m²·s, ∫ Σ_actuated τ² dt
  work: number[]; // J, (nBody) ∫|τ·θ̇| dt per joint; index 0 (the root) is 0
  steps: number;
  failed: boolean;
  /** true when a guard ended the trial (a fall), false for a blow-up or success. */
  fell: boolean;
  reason: string | null;
}

// How often the blow-up checks run: non-finite numbers every 16 steps (a sum over q and q̇), the
// energy and fall-through bound every 256 (it needs the kinematics). A diverging run takes far
// longer than that to overflow, and the checks then cost under 1 % of a step.
const CHECK_EVERY = 16; // both powers of two (the loop masks with them)
const ENERGY_EVERY = 256;
/** Steps between a trial's looks at its `stop` (with the energy check). */
export const STOP_POLL_STEPS = ENERGY_EVERY;

export function runTrial(model: Model, ctrl: Controller | null, options: TrialOptions = {}): TrialResult {
  const duration = options.duration ?? 4;
  const dt = options.dt ?? model.dt;
  const refused = refusal(duration, dt, ctrl);
  if (refused) return { distance: 0, effort: 0, work: new Array<number>(model.nBody).fill(0), steps: 0, failed: true, fell: false, reason: refused };
  const every = Math.max(1, Math.floor(options.traceEvery ?? 10));
  const maxE = (options.maxSpecificEnergy ?? 200) * model.totalMass;
  const onSample = options.onSample;
  const onCycle = options.onCycle;
  const stop = options.stop;
  const s = options.state ?? createState(model);
  resetState(model, s);
  options.onStart?.(s);
  const fragile: number[] = [];
  if (options.fallGuard) for (let i = 0; i < model.nContact; i++) if (model.fragile[model.contactBody[i]]) fragile.push(i);
  const nFragile = fragile.length;
  const maxTurn = options.maxRootTurnDeg === undefined ? Infinity : (options.maxRootTurnDeg * Math.PI) / 180;
  const theta0 = s.q[2];
  let fell = false;

  const nSteps = Math.round(duration / dt);
  const com = new Float64Array(2);
  updateKinematics(model, s);
  centreOfMass(model, s, com);
  const x0 = com[0];
  let lastX = x0;
  let reason: string | null = null;
  let cycles = s.ctrlCycles;

  for (let k = 0; k < nSteps; k++) {
    forward(model, s, ctrl, dt);
    if (onSample && k % every === 0) onSample(s);
    for (let i = 0; i < nFragile; i++) {
      if (s.contactOn[fragile[i]] === 1) {
        reason = `fell: ${model.linkNames[model.contactBody[fragile[i]]]} touched the ground at t = ${s.t.toFixed(4)} s`;
        break;
      }
    }
    if (!reason && (s.q[2] - theta0 > maxTurn || theta0 - s.q[2] > maxTurn)) {
      reason = `fell: the root turned past ${options.maxRootTurnDeg}° at t = ${s.t.toFixed(4)} s`;
    }
    if (reason) {
      fell = true;
      centreOfMass(model, s, com);
      lastX = com[0];
      break;
    }
    integrate(model, s, ctrl, dt);
    if (onCycle !== undefined && s.ctrlCycles !== cycles) {
      cycles = s.ctrlCycles;
      onCycle(s);
    }
    if (((k + 1) & (CHECK_EVERY - 1)) === 0 || k + 1 === nSteps) { // powers of two: a mask, not a division
      reason = checkFinite(model, s);
      if (!reason && (((k + 1) & (ENERGY_EVERY - 1)) === 0 || k + 1 === nSteps)) {
        if (stop !== undefined && stop()) throw new TrialCancelled(s.steps);
        reason = checkEnergy(model, s, maxE);
        if (!reason) {
          centreOfMass(model, s, com); // checkEnergy brought the kinematics up to date
          lastX = com[0];
        }
      }
      if (reason) break;
    }
  }
  if (!reason) {
    forward(model, s, ctrl, dt); // the final state's kinematics (and, for a trace, its torques)
    if (onSample) onSample(s);
    centreOfMass(model, s, com);
    lastX = com[0];
    // A sum that overflowed while the state stayed finite (an absurd gain): not a result. The
    // accumulators only grow, so checking them once at the end is enough.
    reason = checkTotals(model, s, lastX - x0);
  }
  const work = Array.from(s.work);
  return { distance: lastX - x0, effort: s.effort, work, steps: s.steps, failed: reason !== null, fell, reason };
}

/** Why a trial cannot be run at all, or null. Every check is one a validated file passes. */
function refusal(duration: number, dt: number, ctrl: Controller | null): string | null {
  if (!(dt >= MIN_DT) || !Number.isFinite(dt)) return `cannot run: time step ${dt} s (the smallest is ${MIN_DT.toExponential()} s)`;
  if (!(duration >= 0) || !Number.isFinite(duration)) return `cannot run: duration ${duration} s`;
  if (duration > MAX_TRIAL_SECONDS) return `cannot run: duration ${duration} s (at most ${MAX_TRIAL_SECONDS} s)`;
  const nSteps = Math.round(duration / dt);
  if (nSteps > MAX_TRIAL_STEPS) return `cannot run: ${duration} s at a step of ${dt} s is ${nSteps} steps (at most ${MAX_TRIAL_STEPS})`;
  if (ctrl) {
    for (let k = 0; k < ctrl.nState; k++) {
      const d = ctrl.durations[k];
      if (!(d > 0) || !Number.isFinite(d)) return `cannot run: state ${k} has duration ${d} s`;
    }
  }
  return null;
}

/** null when every coordinate and rate is finite and the controller kept up, else why not. */
function checkFinite(m: Model, s: State): string | null {
  let sum = 0;
  for (let i = 0; i < m.nDof; i++) sum += s.q[i] + s.qd[i];
  if (!Number.isFinite(sum)) return `non-finite state at t = ${s.t.toFixed(4)} s`;
  return s.ctrlOverrun === 0 ? null : `controller: states far shorter than the time step (over ${MAX_STATES_PER_STEP} in one step) at t = ${s.t.toFixed(4)} s`;
}

/** null when the distance, effort and every joint's work are finite numbers, else why not. */
function checkTotals(m: Model, s: State, distance: number): string | null {
  let sum = s.effort + distance;
  for (let b = 0; b < m.nBody; b++) sum += s.work[b];
  return Number.isFinite(sum) ? null : `overflow: the effort, a joint's work or the distance is not a finite number (effort ${s.effort})`;
}

/** null when the energy and height are sane, else why not. */
function checkEnergy(m: Model, s: State, maxEnergy: number): string | null {
  updateKinematics(m, s);
  const ke = kineticEnergy(m, s);
  if (!(ke <= maxEnergy)) return `runaway energy at t = ${s.t.toFixed(4)} s (kinetic ${ke.toPrecision(3)} J)`;
  if (s.q[1] < -1) return `fell through the ground at t = ${s.t.toFixed(4)} s`;
  return null;
}
