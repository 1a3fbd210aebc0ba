// State: the mutable half of the simulator (like MuJoCo's mjData). Everything a step writes is
// allocated here once, so that a step allocates nothing. Spatial quantities are planar 3-vectors
// (ω, vx, vy) or forces (τ, fx, fy) in world axes about the point O that coincides with the root
// frame's origin at the current instant (see dynamics.ts for why).
import type { Model } from './model.ts';

export interface State {
  t: number; // s
  steps: number; // integration steps taken
  readonly q: Float64Array; // (nDof) root x m, root y m, root θ rad, joint angles rad
  readonly qd: Float64Array; // (nDof) their rates
  readonly qdd: Float64Array; // (nDof) accelerations of the last forward pass

  // controller
  ctrlIndex: number; // current pose-graph state
  ctrlTime: number; // s since the state was entered
  ctrlCycles: number; // completed trips round the ring (the index wrapped to 0): what a Poincaré section counts
  ctrlOverrun: number; // steps in which the controller hit MAX_STATES_PER_STEP (an invalid gait: the trial fails)
  // Event transitions: the contacts as the controller last saw them, and the step count then. An
  // edge counts only against the previous step's copy (steps − 1), so a reset, a start in contact
  // or a controller swapped in mid-run never reads as a touchdown.
  readonly contactPrev: Uint8Array; // (nContact)
  contactPrevStep: number;
  readonly target: Float64Array; // rad, (nBody) clamped desired angle of actuated joints
  readonly torque: Float64Array; // N·m, (nBody) joint torque applied over the current step

  // contacts
  readonly contactOn: Uint8Array; // (nContact) 1 while below the ground line
  readonly contactAnchor: Float64Array; // m, (nContact) world x of the friction anchor
  readonly contactFx: Float64Array; // N, (nContact) ground force on the point, as applied over the step
  readonly contactFy: Float64Array;
  // contact scratch (contact.ts): mode, explicit force and implicit coefficients of this step
  readonly contactMode: Uint8Array; // (nContact) CONTACT_OFF | _FREE | _STICK | _SLIP | _FROZEN
  /** (4·nContact) per contact i from 4·i on: the explicit part of the ground force (x, N; y, N) and
   *  the implicit tangential and normal coefficients dt·d_t and dt·d (kg). One array for the four,
   *  as State.abi and for the same reason. */
  readonly contactTerms: Float64Array;
  readonly contactRx: Float64Array; // m, (nContact) point relative to O
  readonly contactRy: Float64Array;

  // accumulators (metrics)
  effort: number; // N²·m²·s, ∫ Σ_actuated τ² dt
  readonly work: Float64Array; // J, (nBody) ∫ |τ·θ̇| dt per joint

  // kinematics scratch, (nBody) each, relative to O
  readonly angle: Float64Array; // rad, world angle of each body
  readonly cosA: Float64Array; // cos of the body's world angle
  readonly sinA: Float64Array;
  readonly ox: Float64Array; // m, link frame origin
  readonly oy: Float64Array;
  readonly px: Float64Array; // m, joint point (root: O itself)
  readonly py: Float64Array;
  readonly cx: Float64Array; // m, centre of mass
  readonly cy: Float64Array;
  readonly v: Float64Array; // (3·nBody) spatial velocity at O
  // dynamics scratch
  readonly tauExp: Float64Array; // N·m, (nBody) explicit part of the joint torque
  readonly cImpl: Float64Array; // N·m·s²/rad, (nBody) implicit coefficient dt·kd + dt²·kp
  /** (ABI_STRIDE·nBody) the articulated-body quantities of body b from ABI_STRIDE·b on, laid out
   *  as the ABI_* offsets say. One array, not seven: optimised code checks the map, length and
   *  base of every array a loop touches on every iteration, which cost more than the arithmetic. */
  readonly abi: Float64Array;
}

// State.abi, per body: articulated inertia IA (6, symmetric: 00 01 02 11 12 22), articulated bias
// force pA (3), U = IA·S (3), velocity-product acceleration c (3; its ω part is always 0), spatial
// acceleration a (3), 1/D = 1/(Sᵀ·IA·S + cImpl), the inverse of the joint's articulated inertia,
// and u = τ − Sᵀ·pA.
export const ABI_IA = 0, ABI_PA = 6, ABI_U = 9, ABI_C = 12, ABI_A = 15, ABI_D = 18, ABI_UB = 19, ABI_STRIDE = 20;

export function createState(model: Model): State {
  const n = model.nBody;
  const f = (k: number) => new Float64Array(k);
  const s: State = {
    t: 0, steps: 0, q: f(model.nDof), qd: f(model.nDof), qdd: f(model.nDof),
    ctrlIndex: 0, ctrlTime: 0, ctrlCycles: 0, ctrlOverrun: 0, contactPrev: new Uint8Array(model.nContact), contactPrevStep: -1, target: f(n), torque: f(n),
    contactOn: new Uint8Array(model.nContact), contactAnchor: f(model.nContact),
    contactFx: f(model.nContact), contactFy: f(model.nContact),
    contactRx: f(model.nContact), contactRy: f(model.nContact),
    contactMode: new Uint8Array(model.nContact), contactTerms: f(4 * model.nContact),
    effort: 0, work: f(n),
    angle: f(n), cosA: f(n), sinA: f(n), ox: f(n), oy: f(n), px: f(n), py: f(n), cx: f(n), cy: f(n), v: f(3 * n),
    tauExp: f(n), cImpl: f(n), abi: f(ABI_STRIDE * n),
  };
  resetState(model, s);
  return s;
}

/** Puts the state back at the creature's initial pose, at rest (or its initial velocity). */
export function resetState(model: Model, s: State): void {
  s.t = 0;
  s.steps = 0;
  s.q.set(model.q0);
  s.qd.set(model.qd0);
  s.qdd.fill(0);
  s.ctrlIndex = 0;
  s.ctrlTime = 0;
  s.ctrlCycles = 0;
  s.ctrlOverrun = 0;
  s.contactPrev.fill(0);
  s.contactPrevStep = -1;
  // Without a controller the actuators hold the initial pose (clamped to their ranges).
  for (let b = 0; b < model.nBody; b++) {
    const th = model.q0[2 + b];
    s.target[b] = b === 0 ? 0 : Math.min(model.rangeMax[b], Math.max(model.rangeMin[b], th));
  }
  s.torque.fill(0);
  s.contactOn.fill(0);
  s.contactAnchor.fill(0);
  s.contactFx.fill(0);
  s.contactFy.fill(0);
  s.contactMode.fill(0);
  s.contactTerms.fill(0);
  s.effort = 0;
  s.work.fill(0);
}

/** Copies the dynamic part of a state (for snapshots, perturbations and tests). */
export function copyState(from: State, to: State): void {
  to.t = from.t;
  to.steps = from.steps;
  to.q.set(from.q);
  to.qd.set(from.qd);
  to.qdd.set(from.qdd);
  to.ctrlIndex = from.ctrlIndex;
  to.ctrlTime = from.ctrlTime;
  to.ctrlCycles = from.ctrlCycles;
  to.ctrlOverrun = from.ctrlOverrun;
  to.contactPrev.set(from.contactPrev);
  to.contactPrevStep = from.contactPrevStep;
  to.target.set(from.target);
  to.torque.set(from.torque);
  to.contactOn.set(from.contactOn);
  to.contactAnchor.set(from.contactAnchor);
  to.effort = from.effort;
  to.work.set(from.work);
}
