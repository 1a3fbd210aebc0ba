// Joint torques: PD actuators, passive spring-dampers and hard limits, split into an explicit part
// and an implicit coefficient so that the velocity update treats joint damping implicitly.
//
// Semi-implicit Euler takes q̇' = q̇ + dt·q̈ and q' = q + dt·q̇'. Evaluating the damper at the *new*
// velocity, τ = kp(θd − θ) − kd·q̇', and substituting q̇' gives
//   τ = [kp(θd − θ) − kd·q̇] − dt·kd·q̈ = tauExp − cImpl·q̈.
// The −cImpl·q̈ term moves to the left-hand side: it is added to the joint's articulated inertia
// D = Sᵀ·IA·S in the articulated-body algorithm (dynamics.ts), exactly like MuJoCo's armature.
// Explicit damping at these masses needs dt ≤ 5e-5 s for the cheetah's back swept to kd = 0.15;
// this form is stable for any kd, so one dt serves the whole sweep.
//
// The springs stay explicit. Treating kp implicitly too (adding dt²·kp to D) was tried and
// rejected: it is backward Euler for the spring, which bleeds energy at a rate of about kp·dt
// (2.8 % in 0.3 s on a test oscillator at dt = 1e-5), so undamped springs no longer conserve
// energy; and it is not needed for stability: the stiffest joint here (a 3 g shin on kp = 0.4,
// ω ≈ 200 rad/s) has ω·dt ≈ 0.02 at dt = 1e-4, far inside semi-implicit Euler's limit of 2.
import { JOINT_ACTUATED, JOINT_PASSIVE, type Model } from './model.ts';
import type { State } from './state.ts';

// Private copies: an imported binding is loaded from its cell and checked at every use.
const ACTUATED = JOINT_ACTUATED, PASSIVE = JOINT_PASSIVE;

export function updateJointTorques(m: Model, s: State, dt: number): void {
  const n = m.nBody;
  const q = s.q, qd = s.qd, tauExp = s.tauExp, cImpl = s.cImpl, target = s.target;
  const jointType = m.jointType, kps = m.kp, kds = m.kd, rest = m.rest, maxTorque = m.maxTorque, limitOn = m.limitOn;
  for (let b = 1; b < n; b++) {
    const th = q[2 + b], w = qd[2 + b];
    const type = jointType[b];
    const kp = kps[b], kd = kds[b];
    let e = 0;
    if (type === ACTUATED) e = target[b] - th;
    else if (type === PASSIVE) e = rest[b] - th;
    let tau = kp * e - kd * w;
    let c = dt * kd;
    const maxT = maxTorque[b];
    if (maxT !== Infinity) {
      // A saturated motor gives a constant torque: nothing left to treat implicitly.
      if (tau > maxT) {
        tau = maxT;
        c = 0;
      } else if (tau < -maxT) {
        tau = -maxT;
        c = 0;
      }
    }
    if (limitOn[b] === 1) {
      // Beyond a hard limit a stiff spring-damper pushes back (its damper implicit too).
      const lo = m.limitMin[b], hi = m.limitMax[b];
      if (th < lo || th > hi) {
        const k = m.limitK[b], d = m.limitD[b];
        tau += k * ((th < lo ? lo : hi) - th) - d * w;
        c += dt * d;
      }
    }
    tauExp[b] = tau;
    cImpl[b] = c;
  }
}
