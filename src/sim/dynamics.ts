// Forward dynamics of the planar tree by the articulated-body algorithm (Featherstone), O(n).
//
// Planar spatial algebra: a motion vector is (ω, vx, vy), the velocity field of a body seen at a
// point; a force vector is (τ, fx, fy), a moment about that point and a force. All vectors here
// are in world axes about one inertial point O, chosen each step to coincide with the root frame's
// origin (kinematics.ts). In a single fixed frame no coordinate transforms are needed between
// parent and child; the cost is that each joint axis S depends on the joint's position:
//   S_b = (1, py, −px)          a unit rotation about the joint point p, seen at O
//   Ṡ_b = v_b ×ₘ S_b            so the velocity-product term is c_b = (v_b ×ₘ S_b)·q̇_b
//   v ×ₘ m = (0, vy·mω − ω·my, −vx·mω + ω·mx)
//   v ×f f = (−vy·fx + vx·fy, −ω·fy, ω·fx)     (= −(v ×ₘ)ᵀ f)
// A body of mass M, COM c (from O) and central inertia J has spatial inertia
//   I = [[J + M|c|², −M·cy, M·cx], [−M·cy, M, 0], [M·cx, 0, M]].
// The root is a free 3-DOF body: with O at its frame origin its motion subspace is the identity,
// so its spatial acceleration solves IA₀·a₀ = −pA₀, and the classical acceleration of its origin
// is a₀ + ω ẑ × v (the spatial acceleration at a fixed point is not a point's acceleration).
import { RESOLVE_ALL, resolveContacts } from './contact.ts';
import type { Model } from './model.ts';
import { ABI_A, ABI_C, ABI_D, ABI_PA, ABI_STRIDE, ABI_U, ABI_UB, type State } from './state.ts';

// Private copies of imported constants (an imported binding is loaded from its cell and checked at
// every use, a private const is folded). State.abi's layout: body b's quantities start at W·b, its
// articulated inertia IA at +0…5, bias force pA at +PA, U at +UU, c at +C, a at +A, 1/D at +DI, u at +UB.
const ALL = RESOLVE_ALL;
const W = ABI_STRIDE, PA = ABI_PA, UU = ABI_U, C = ABI_C, A = ABI_A, DI = ABI_D, UB = ABI_UB;

/** Computes q̈ (and every body's spatial acceleration a) from the current kinematics, joint torques (tauExp, cImpl) and contact modes. */
export function forwardDynamics(m: Model, s: State): void {
  const n = m.nBody;
  const parent = m.parent, mass = m.mass, inertia = m.inertia;
  const v = s.v, cx = s.cx, cy = s.cy, px = s.px, py = s.py, qd = s.qd;
  const z = s.abi;
  const g = m.gravity;
  const cImpl = s.cImpl, tauExp = s.tauExp;
  const nc = m.nContact, cBody = m.contactBody, cMode = s.contactMode, cRx = s.contactRx, cRy = s.contactRy;
  const cTerms = s.contactTerms; // per contact: ex, ey, ct, cn

  // Pass 1: rigid-body inertias and bias forces, velocity-product accelerations.
  for (let b = 0; b < n; b++) {
    const M = mass[b], x = cx[b], y = cy[b];
    const i00 = inertia[b] + M * (x * x + y * y), i01 = -M * y, i02 = M * x;
    const o = W * b;
    z[o] = i00;
    z[o + 1] = i01;
    z[o + 2] = i02;
    z[o + 3] = M;
    z[o + 4] = 0;
    z[o + 5] = M;
    const w = v[3 * b], vx = v[3 * b + 1], vy = v[3 * b + 2];
    // h = I·v, bias = v ×f h − f_gravity; gravity (0, −Mg) at the COM is (−M·g·x, 0, −M·g) about O.
    const hx = i01 * w + M * vx;
    const hy = i02 * w + M * vy;
    z[o + PA] = -vy * hx + vx * hy + M * g * x;
    z[o + PA + 1] = -w * hy;
    z[o + PA + 2] = w * hx + M * g;
    if (b > 0) {
      const wq = qd[2 + b];
      // c's ω part (z[o + C]) is 0: never written, never read.
      z[o + C + 1] = (vy + w * px[b]) * wq;
      z[o + C + 2] = (-vx + w * py[b]) * wq;
    }
  }
  // Ground contacts (contact.ts): the explicit force (rx·fy − ry·fx, fx, fy) about O, and the
  // implicit dampers' rank-1 inertias ct·PxᵀPx + cn·PyᵀPy with Px = (−ry, 1, 0), Py = (rx, 0, 1).
  for (let i = 0; i < nc; i++) {
    if (cMode[i] < 2) continue; // CONTACT_OFF, CONTACT_FREE
    const j = 4 * i;
    const fx = cTerms[j], fy = cTerms[j + 1], rx = cRx[i], ry = cRy[i];
    const o = W * cBody[i];
    z[o + PA] -= rx * fy - ry * fx;
    z[o + PA + 1] -= fx;
    z[o + PA + 2] -= fy;
    const ct = cTerms[j + 2], cn = cTerms[j + 3];
    if (ct === 0 && cn === 0) continue;
    z[o] += ct * ry * ry + cn * rx * rx;
    z[o + 1] -= ct * ry;
    z[o + 2] += cn * rx;
    z[o + 3] += ct;
    z[o + 5] += cn;
  }

  // Pass 2, leaves to root: articulated inertias and bias forces.
  for (let b = n - 1; b > 0; b--) {
    const o = W * b;
    const sx = py[b], sy = -px[b]; // S = (1, sx, sy)
    const i00 = z[o], i01 = z[o + 1], i02 = z[o + 2], i11 = z[o + 3], i12 = z[o + 4], i22 = z[o + 5];
    const p0 = z[o + PA], p1 = z[o + PA + 1], p2 = z[o + PA + 2];
    const U0 = i00 + i01 * sx + i02 * sy;
    const U1 = i01 + i11 * sx + i12 * sy;
    const U2 = i02 + i12 * sx + i22 * sy;
    const Db = U0 + sx * U1 + sy * U2 + cImpl[b];
    const ub = tauExp[b] - (p0 + sx * p1 + sy * p2);
    z[o + UU] = U0;
    z[o + UU + 1] = U1;
    z[o + UU + 2] = U2;
    const inv = 1 / Db;
    z[o + DI] = inv; // kept as 1/D: pass 3 multiplies instead of dividing again
    z[o + UB] = ub;
    // Ia = IA − U·Uᵀ/D; pa = pA + Ia·c + U·u/D
    const a00 = i00 - U0 * U0 * inv, a01 = i01 - U0 * U1 * inv, a02 = i02 - U0 * U2 * inv;
    const a11 = i11 - U1 * U1 * inv, a12 = i12 - U1 * U2 * inv, a22 = i22 - U2 * U2 * inv;
    const c1 = z[o + C + 1], c2 = z[o + C + 2]; // c's ω part is 0
    const k = ub * inv;
    const po = W * parent[b];
    z[po] += a00;
    z[po + 1] += a01;
    z[po + 2] += a02;
    z[po + 3] += a11;
    z[po + 4] += a12;
    z[po + 5] += a22;
    z[po + PA] += p0 + a01 * c1 + a02 * c2 + U0 * k;
    z[po + PA + 1] += p1 + a11 * c1 + a12 * c2 + U1 * k;
    z[po + PA + 2] += p2 + a12 * c1 + a22 * c2 + U2 * k;
  }

  accelerations(m, s);
}

/**
 * The last two stages alone: root acceleration and pass 3, from the articulated inertias and bias
 * forces already in s. A change to the root's own external terms (its contacts) needs no more,
 * since pass 2 only carries a body's quantities to its parent (contact.ts, resolveContacts).
 */
export function accelerations(m: Model, s: State): void {
  const n = m.nBody, parent = m.parent;
  const v = s.v, px = s.px, py = s.py, qdd = s.qdd, z = s.abi;
  // Root: solve the symmetric 3×3 system IA₀·a₀ = −pA₀ by Cramer's rule (it is SPD and tiny).
  {
    const i00 = z[0], i01 = z[1], i02 = z[2], i11 = z[3], i12 = z[4], i22 = z[5];
    const r0 = -z[PA], r1 = -z[PA + 1], r2 = -z[PA + 2];
    const m00 = i11 * i22 - i12 * i12, m01 = i02 * i12 - i01 * i22, m02 = i01 * i12 - i02 * i11;
    const m11 = i00 * i22 - i02 * i02, m12 = i01 * i02 - i00 * i12, m22 = i00 * i11 - i01 * i01;
    const inv = 1 / (i00 * m00 + i01 * m01 + i02 * m02);
    const a0 = (m00 * r0 + m01 * r1 + m02 * r2) * inv;
    const a1 = (m01 * r0 + m11 * r1 + m12 * r2) * inv;
    const a2 = (m02 * r0 + m12 * r1 + m22 * r2) * inv;
    z[A] = a0;
    z[A + 1] = a1;
    z[A + 2] = a2;
    const w = v[0];
    qdd[2] = a0;
    qdd[0] = a1 - w * v[2];
    qdd[1] = a2 + w * v[1];
  }

  // Pass 3, root to leaves: joint accelerations.
  for (let b = 1; b < n; b++) {
    const o = W * b, po = W * parent[b];
    const sx = py[b], sy = -px[b];
    const e0 = z[po + A], e1 = z[po + A + 1] + z[o + C + 1], e2 = z[po + A + 2] + z[o + C + 2];
    const acc = (z[o + UB] - (z[o + UU] * e0 + z[o + UU + 1] * e1 + z[o + UU + 2] * e2)) * z[o + DI];
    qdd[2 + b] = acc;
    z[o + A] = e0 + acc;
    z[o + A + 1] = e1 + sx * acc;
    z[o + A + 2] = e2 + sy * acc;
  }
}

/**
 * After forwardDynamics: checks the contact forces actually applied (contact.ts) and solves again
 * while a contact changes mode, in full or, when only the root's contacts changed, the last stages.
 */
export function settleContacts(m: Model, s: State): void {
  for (let r = resolveContacts(m, s); r !== 0; r = resolveContacts(m, s)) {
    if (r === ALL) forwardDynamics(m, s);
    else accelerations(m, s);
  }
}
