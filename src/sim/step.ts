// One step of the simulator, as a named sequence of stages:
//   forward:   kinematics → controller targets → joint torques → ground contacts → dynamics (q̈),
//              re-solved while a contact changes mode
//   integrate: q̇ += dt·q̈ (with the implicit joint terms), applied torques and metrics, q += dt·q̇,
//              controller clock.
// The two halves are separate so that a trace can sample the state together with the torque and
// target applied over the following step.
import { advanceController, updateTargets, type Controller } from './controller.ts';
import { updateContacts } from './contact.ts';
import { forwardDynamics, settleContacts } from './dynamics.ts';
import { updateJointTorques } from './joint-torques.ts';
import { updateKinematics } from './kinematics.ts';
import { JOINT_ACTUATED, type Model } from './model.ts';
import type { State } from './state.ts';

const ACTUATED = JOINT_ACTUATED; // a private copy: an imported binding is loaded from its cell and checked at every use

export function forward(m: Model, s: State, ctrl: Controller | null, dt: number): void {
  updateKinematics(m, s);
  if (ctrl) updateTargets(m, s, ctrl);
  updateJointTorques(m, s, dt);
  updateContacts(m, s, dt);
  forwardDynamics(m, s);
  settleContacts(m, s); // the contact active set: solve again while a contact changes mode
  // The torque actually applied over the step is the implicit one, τ = tauExp − cImpl·q̈.
  const torque = s.torque, tauExp = s.tauExp, cImpl = s.cImpl, qdd = s.qdd;
  for (let b = 1; b < m.nBody; b++) torque[b] = tauExp[b] - cImpl[b] * qdd[2 + b];
}

export function integrate(m: Model, s: State, ctrl: Controller | null, dt: number): void {
  const q = s.q, qd = s.qd, qdd = s.qdd, nDof = m.nDof;
  // q̇ then q, coordinate by coordinate in one loop (each coordinate's two updates are independent of the others').
  for (let i = 0; i < nDof; i++) {
    const w = qd[i] + dt * qdd[i];
    qd[i] = w;
    q[i] += dt * w;
  }
  let effort = 0;
  const torque = s.torque, work = s.work, jointType = m.jointType;
  for (let b = 1; b < m.nBody; b++) {
    const tau = torque[b];
    const p = tau * qd[2 + b];
    work[b] += (p < 0 ? -p : p) * dt;
    if (jointType[b] === ACTUATED) effort += tau * tau;
  }
  s.effort += effort * dt;
  s.steps++;
  s.t = s.steps * dt; // a product, not a running sum: trace times stay exact multiples of dt
  if (ctrl) advanceController(s, ctrl, dt);
}

/** Advances the state by one step of dt (default: the model's). Allocates nothing. */
export function step(m: Model, s: State, ctrl: Controller | null, dt: number = m.dt): void {
  forward(m, s, ctrl, dt);
  integrate(m, s, ctrl, dt);
}
