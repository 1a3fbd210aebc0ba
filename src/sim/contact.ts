// The ground: the line y = 0, touched only at the links' contact points.
// Normal: a spring-damper on the penetration depth that never pulls (the damper cannot hold a
// foot down). Tangential: a spring-damper to a friction anchor laid where the point first touched;
// when it would need more than μ·normal the point slips at exactly μ·normal (Coulomb stick-slip,
// as in the paper's lab simulator), and the anchor is dragged along without the spring ever
// storing energy that no force put in (moveAnchors).
//
// Why the dampers are implicit. On a ~1 g foot the explicit damper d = 10 N·s/m is stable only for
// dt < 2·m/d ≈ 2e-4 s: beyond it a resting creature gains energy and walks. As for the joint
// dampers (joint-torques.ts), the damper is evaluated at the velocity the step produces,
//   f = −k·y − d·v' = [−k·y − d·v] − dt·d·(P·a),   v' = v + dt·P·a,
// where a is the body's spatial acceleration and P the row mapping it to the point's acceleration
// along the direction (normal: P = (rx, 0, 1); tangential: (−ry, 1, 0), r the point from O). The
// −dt·d·P·a term moves to the left-hand side of the body's equation as the rank-1 spatial inertia
// dt·d·PᵀP (dynamics.ts, pass 1): the ABA stays O(n), symmetric positive definite, allocation-free.
// The springs stay explicit: with the damper implicit and the damper-to-spring ratio d/k of the
// ground, semi-implicit Euler is stable for every mode while dt < 2·d/k (10 ms here), whatever the
// mass, and an explicit spring does not bleed energy the way an implicit one would.
//
// The inequalities (fn ≥ 0, |ft| ≤ μ·fn) are kept exactly by a small active-set loop:
//   1. updateContacts chooses each touching point's mode from the explicit estimate: FREE (the
//      spring-damper would pull: no force), STICK (implicit normal and tangential dampers) or SLIP
//      (implicit normal, friction guessed at μ times the explicit normal);
//   2. forwardDynamics solves with those modes;
//   3. resolveContacts computes the forces actually applied. A normal force below zero makes the
//      point FREE; a stick force beyond μ·fn, or a slip guess that no longer equals μ·fn, FROZEN:
//      its force becomes the constant (±μ·fn, fn) of this solve. If anything changed, solve again.
// A point only moves from an implicit mode to FREE or FROZEN, so the loop ends within nContact + 1
// solves (usually 1, 2 when something slips; a point on the root only reruns the last two ABA
// stages; dynamics.settleContacts runs the loop). Reported forces are the applied ones.
import type { Model } from './model.ts';
import { ABI_A, ABI_PA, ABI_STRIDE, type State } from './state.ts';

// The step uses private copies of the exported codes: an exported (or imported) binding lives in a
// cell that optimised code loads and checks on every use, a private const is folded to its value.
const OFF = 0, FREE = 1, STICK = 2, SLIP = 3, FROZEN = 4;
export const CONTACT_OFF = OFF; // above the ground line
export const CONTACT_FREE = FREE; // below it, but spring + damper would pull: no force
export const CONTACT_STICK = STICK; // implicit normal and tangential dampers
export const CONTACT_SLIP = SLIP; // implicit normal damper, friction μ·(explicit normal)
export const CONTACT_FROZEN = FROZEN; // a constant force (±μ·fn, fn) fixed by an earlier solve

/** Stage 1: contact points, modes, explicit forces and implicit coefficients (dt·d) for this step. */
export function updateContacts(m: Model, s: State, dt: number): void {
  const nc = m.nContact;
  const k = m.groundK, d = m.groundD, kt = m.groundKt, dtan = m.groundDt, mu = m.friction;
  const cN = dt * d, cT = dt * dtan;
  const x0 = s.q[0], y0 = s.q[1];
  const cosA = s.cosA, sinA = s.sinA, ox = s.ox, oy = s.oy, v = s.v;
  const on = s.contactOn, anchor = s.contactAnchor, fxs = s.contactFx, fys = s.contactFy;
  const mode = s.contactMode, e = s.contactTerms; // per contact: ex, ey, ct, cn
  const cBody = m.contactBody, cXY = m.contactXY, rxs = s.contactRx, rys = s.contactRy;
  for (let i = 0; i < nc; i++) {
    const b = cBody[i];
    const lx = cXY[2 * i], ly = cXY[2 * i + 1];
    const cs = cosA[b], sn = sinA[b];
    const rx = ox[b] + cs * lx - sn * ly;
    const ry = oy[b] + sn * lx + cs * ly;
    rxs[i] = rx;
    rys[i] = ry;
    const y = y0 + ry;
    if (y >= 0) {
      on[i] = 0;
      mode[i] = OFF;
      fxs[i] = 0;
      fys[i] = 0;
      continue;
    }
    const x = x0 + rx;
    if (on[i] === 0) {
      on[i] = 1;
      anchor[i] = x;
    }
    // Velocity of the point: v_O + ω ẑ × r.
    const w = v[3 * b];
    const vx = v[3 * b + 1] - w * ry;
    const vy = v[3 * b + 2] + w * rx;
    const fn = -k * y - d * vy;
    if (fn <= 0) {
      // The damper lets go, and the anchor with it: an unloaded point keeps no tangential spring.
      mode[i] = FREE;
      anchor[i] = x;
      fxs[i] = 0;
      fys[i] = 0;
      continue;
    }
    const ft = -kt * (x - anchor[i]) - dtan * vx;
    const cap = mu * fn;
    const j = 4 * i;
    e[j + 1] = fn;
    e[j + 3] = cN;
    if (ft > cap || ft < -cap) {
      mode[i] = SLIP;
      e[j] = ft > 0 ? cap : -cap;
      e[j + 2] = 0;
    } else {
      mode[i] = STICK;
      e[j] = ft;
      e[j + 2] = cT;
    }
  }
}

const DONE = 0, ROOT = 1, ALL = 2; // private copies, as above
const W = ABI_STRIDE, A = ABI_A, PA = ABI_PA; // State.abi's layout (dynamics.ts), private copies
export const RESOLVED = DONE; // every force final
export const RESOLVE_ROOT = ROOT; // only the root's contacts changed: dynamics.accelerations suffices
export const RESOLVE_ALL = ALL; // solve the dynamics again (forwardDynamics)

/**
 * Stage 3, after a forward-dynamics solve: the forces actually applied, written into contactFx/Fy.
 * Returns what must be solved again when a mode changed (RESOLVE_ROOT: only points on the root
 * changed, and their new terms are patched into its articulated inertia and bias, which pass 2
 * does not propagate further); on RESOLVED, moves the anchors of slipping points.
 */
export function resolveContacts(m: Model, s: State): number {
  const nc = m.nContact, mu = m.friction;
  const z = s.abi, cBody = m.contactBody, rxs = s.contactRx, rys = s.contactRy;
  const mode = s.contactMode, e = s.contactTerms; // per contact: ex, ey, ct, cn
  const fxs = s.contactFx, fys = s.contactFy;
  let again = DONE, slipping = false;
  for (let i = 0; i < nc; i++) {
    const md = mode[i];
    if (md < STICK) continue; // OFF, FREE: no force (contactFx/Fy set to 0 in updateContacts)
    const j = 4 * i;
    let fx = e[j], fy = e[j + 1];
    if (md !== FROZEN) {
      const b = cBody[i], t = W * b + A, a0 = z[t];
      const rx = rxs[i], ry = rys[i];
      fy -= e[j + 3] * (rx * a0 + z[t + 2]);
      if (md === STICK) fx -= e[j + 2] * (z[t + 1] - ry * a0);
      const cap = mu * fy;
      if (fy < 0 || (md === SLIP ? fy !== e[j + 1] : fx > cap || fx < -cap)) {
        // fy < 0: the implicit damper would pull, so this point carries nothing (FREE). Otherwise
        // it slips: the friction is exactly μ·fn (sign of the would-be stick force or of the
        // guess), with fn from this solve, both now constant (FROZEN).
        let nx = 0, ny = 0;
        if (fy < 0) {
          mode[i] = FREE;
          s.contactAnchor[i] = s.q[0] + rx;
        } else {
          nx = fx > 0 ? cap : -cap;
          ny = fy;
          mode[i] = FROZEN;
        }
        if (b === 0 && again !== ALL) {
          // The change of this root contact's terms, patched into the root's IA (z[0…5]) and pA
          // (z[PA…]). Written out here, not called: a call that the optimiser did not inline
          // boxes its six numbers, an allocation in the step.
          const dEx = nx - e[j], dEy = ny - e[j + 1], dCt = -e[j + 2], dCn = -e[j + 3];
          z[PA] -= rx * dEy - ry * dEx;
          z[PA + 1] -= dEx;
          z[PA + 2] -= dEy;
          z[0] += dCt * ry * ry + dCn * rx * rx;
          z[1] -= dCt * ry;
          z[2] += dCn * rx;
          z[3] += dCt;
          z[5] += dCn;
          again = ROOT;
        } else again = ALL;
        e[j] = nx;
        e[j + 1] = ny;
        e[j + 2] = 0;
        e[j + 3] = 0;
        fx = nx;
        fy = ny;
      }
    }
    if (mode[i] >= SLIP) slipping = true;
    fxs[i] = fx;
    fys[i] = fy;
  }
  if (again === DONE && slipping) moveAnchors(m, s);
  return again;
}

/**
 * A slipping point's anchor. The spring is loaded only by the point's own motion (the stretch that
 * integration adds), as a bristle is; a slip only ever unloads it: its force is cut to at most the
 * friction μ·fn, and to zero if it pulls against the friction. So the spring never holds energy
 * that no force put in. (Before, the anchor was laid so that the spring alone carried μ·fn: a fast
 * touchdown, its anchor just laid at the point, stored ½(μ·fn)²/kt at once and released it later.)
 */
function moveAnchors(m: Model, s: State): void {
  const nc = m.nContact, kt = m.groundKt;
  const mode = s.contactMode, rxs = s.contactRx, anchor = s.contactAnchor, fxs = s.contactFx, x0 = s.q[0];
  for (let i = 0; i < nc; i++) {
    if (mode[i] !== FROZEN && mode[i] !== SLIP) continue;
    const x = x0 + rxs[i];
    const ft = fxs[i];
    let fs = -kt * (x - anchor[i]);
    if (ft >= 0) fs = fs < 0 ? 0 : fs > ft ? ft : fs;
    else fs = fs > 0 ? 0 : fs < ft ? ft : fs;
    anchor[i] = x + fs / kt;
  }
}
