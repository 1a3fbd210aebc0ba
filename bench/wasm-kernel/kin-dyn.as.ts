// AssemblyScript port of the step's two heaviest stages, src/sim/kinematics.ts (updateKinematics, with
// fmath.ts's sincos) and src/sim/dynamics.ts (forwardDynamics with accelerations), for the benchmark
// bench/wasm-kernel.ts: what compiled WebAssembly of the same algorithm gains on this machine.
// Not part of the simulator. The same operations in the same order as the TypeScript, so the results
// are bit-identical (tests/bench/wasm-kernel.test.ts checks it): WebAssembly's f64 arithmetic is IEEE
// with no fused multiply-add, and jsRound is JavaScript's Math.round. Out of scope: angles beyond
// fmath's reduction limit (|θ| ≥ 1e6, a blown-up run), where the TypeScript falls back to Math.sin.
// Arrays are addresses in linear memory (f64, i32 or u8 elements), set once by setLayout.
@inline function ld(p: usize, i: i32): f64 { return load<f64>(p + (<usize>i << 3)); }
@inline function st(p: usize, i: i32, x: f64): void { store<f64>(p + (<usize>i << 3), x); }
@inline function ldi(p: usize, i: i32): i32 { return load<i32>(p + (<usize>i << 2)); }
@inline function ldb(p: usize, i: i32): i32 { return <i32>load<u8>(p + <usize>i); }

const S1: f64 = -1.66666666666666324348e-1, S2: f64 = 8.33333333332248946124e-3, S3: f64 = -1.98412698298579493134e-4;
const S4: f64 = 2.75573137070700676789e-6, S5: f64 = -2.50507602534068634195e-8, S6: f64 = 1.58969099521155010221e-10;
const C1: f64 = 4.16666666666666019037e-2, C2: f64 = -1.38888888888741095749e-3, C3: f64 = 2.48015872894767294178e-5;
const C4: f64 = -2.75573143513906633035e-7, C5: f64 = 2.08757232129817482790e-9, C6: f64 = -1.13596475577881948265e-11;
const INV_PIO2: f64 = 6.36619772367581382433e-1;
const PIO2_1: f64 = 1.57079632673412561417e0;
const PIO2_2: f64 = 6.07710050630396597660e-11, PIO2_2T: f64 = 2.02226624879595063154e-21;
const PIO4: f64 = 0.7853981633974483;

@inline function kSin(x: f64, y: f64): f64 {
  const z = x * x, v = z * x;
  const r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}
@inline function kCos(x: f64, y: f64): f64 {
  const z = x * x;
  const r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const hz = 0.5 * z, w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + (z * r - x * y));
}
@inline function jsRound(x: f64): f64 { const c = Math.ceil(x); return c - 0.5 > x ? c - 1.0 : c; }

let n: i32 = 0, nc: i32 = 0, g: f64 = 0;
let parent: usize = 0, geom: usize = 0, q: usize = 0, qd: usize = 0, ang: usize = 0, cosA: usize = 0, sinA: usize = 0;
let ox: usize = 0, oy: usize = 0, px: usize = 0, py: usize = 0, cx: usize = 0, cy: usize = 0, v: usize = 0;
let mass: usize = 0, inertia: usize = 0, z: usize = 0, cImpl: usize = 0, tauExp: usize = 0;
let cBody: usize = 0, cMode: usize = 0, cRx: usize = 0, cRy: usize = 0, cTerms: usize = 0, qdd: usize = 0;

/** The model's sizes and gravity, and the address of every array the two stages read or write. */
export function setLayout(nBody: i32, nContact: i32, gravity: f64, layout: usize): void {
  n = nBody; nc = nContact; g = gravity;
  parent = ldi(layout, 0); geom = ldi(layout, 1); q = ldi(layout, 2); qd = ldi(layout, 3); ang = ldi(layout, 4);
  cosA = ldi(layout, 5); sinA = ldi(layout, 6); ox = ldi(layout, 7); oy = ldi(layout, 8); px = ldi(layout, 9);
  py = ldi(layout, 10); cx = ldi(layout, 11); cy = ldi(layout, 12); v = ldi(layout, 13); mass = ldi(layout, 14);
  inertia = ldi(layout, 15); z = ldi(layout, 16); cImpl = ldi(layout, 17); tauExp = ldi(layout, 18); cBody = ldi(layout, 19);
  cMode = ldi(layout, 20); cRx = ldi(layout, 21); cRy = ldi(layout, 22); cTerms = ldi(layout, 23); qdd = ldi(layout, 24);
}

/** updateKinematics. */
function kin(): void {
  for (let b: i32 = 0; b < n; b++) {
    const p = ldi(parent, b), o = 6 * b;
    let angle = ld(q, 2), jx: f64 = 0, jy: f64 = 0;
    if (b > 0) {
      const pc = ld(cosA, p), ps = ld(sinA, p), apx = ld(geom, o), apy = ld(geom, o + 1);
      jx = ld(ox, p) + pc * apx - ps * apy;
      jy = ld(oy, p) + ps * apx + pc * apy;
      angle = ld(ang, p) + ld(q, 2 + b);
    }
    let hi = angle, lo: f64 = 0, nq: i32 = 0;
    if (!(angle <= PIO4 && angle >= -PIO4)) {
      const fn = jsRound(angle * INV_PIO2);
      const t = angle - fn * PIO2_1;
      let w = fn * PIO2_2;
      const r = t - w;
      w = fn * PIO2_2T - ((t - r) - w);
      hi = r - w;
      lo = (r - hi) - w;
      nq = (<i32><i64>fn) & 3;
    }
    const s0 = kSin(hi, lo), c0 = kCos(hi, lo);
    const sn = nq == 0 ? s0 : nq == 1 ? c0 : nq == 2 ? -s0 : -c0;
    const cs = nq == 0 ? c0 : nq == 1 ? -s0 : nq == 2 ? -c0 : s0;
    st(sinA, b, sn); st(cosA, b, cs);
    const comX = ld(geom, o + 4), comY = ld(geom, o + 5);
    st(ang, b, angle); st(px, b, jx); st(py, b, jy);
    if (b == 0) {
      st(ox, 0, 0); st(oy, 0, 0);
      st(cx, 0, cs * comX - sn * comY);
      st(cy, 0, sn * comX + cs * comY);
      st(v, 0, ld(qd, 2)); st(v, 1, ld(qd, 0)); st(v, 2, ld(qd, 1));
      continue;
    }
    const acx = ld(geom, o + 2), acy = ld(geom, o + 3);
    const bx = jx - (cs * acx - sn * acy);
    const by = jy - (sn * acx + cs * acy);
    st(ox, b, bx); st(oy, b, by);
    st(cx, b, bx + cs * comX - sn * comY);
    st(cy, b, by + sn * comX + cs * comY);
    const w = ld(qd, 2 + b);
    st(v, 3 * b, ld(v, 3 * p) + w);
    st(v, 3 * b + 1, ld(v, 3 * p + 1) + jy * w);
    st(v, 3 * b + 2, ld(v, 3 * p + 2) - jx * w);
  }
}

const W = 20, PA = 6, UU = 9, C = 12, A = 15, DI = 18, UB = 19;
/** forwardDynamics, then accelerations. */
function dyn(): void {
  for (let b: i32 = 0; b < n; b++) {
    const M = ld(mass, b), x = ld(cx, b), y = ld(cy, b);
    const i00 = ld(inertia, b) + M * (x * x + y * y), i01 = -M * y, i02 = M * x;
    const o = W * b;
    st(z, o, i00); st(z, o + 1, i01); st(z, o + 2, i02); st(z, o + 3, M); st(z, o + 4, 0); st(z, o + 5, M);
    const w = ld(v, 3 * b), vx = ld(v, 3 * b + 1), vy = ld(v, 3 * b + 2);
    const hx = i01 * w + M * vx;
    const hy = i02 * w + M * vy;
    st(z, o + PA, -vy * hx + vx * hy + M * g * x);
    st(z, o + PA + 1, -w * hy);
    st(z, o + PA + 2, w * hx + M * g);
    if (b > 0) {
      const wq = ld(qd, 2 + b);
      st(z, o + C + 1, (vy + w * ld(px, b)) * wq);
      st(z, o + C + 2, (-vx + w * ld(py, b)) * wq);
    }
  }
  for (let i: i32 = 0; i < nc; i++) {
    if (ldb(cMode, i) < 2) continue;
    const j = 4 * i;
    const fx = ld(cTerms, j), fy = ld(cTerms, j + 1), rx = ld(cRx, i), ry = ld(cRy, i);
    const o = W * ldi(cBody, i);
    st(z, o + PA, ld(z, o + PA) - (rx * fy - ry * fx));
    st(z, o + PA + 1, ld(z, o + PA + 1) - fx);
    st(z, o + PA + 2, ld(z, o + PA + 2) - fy);
    const ct = ld(cTerms, j + 2), cn = ld(cTerms, j + 3);
    if (ct == 0 && cn == 0) continue;
    st(z, o, ld(z, o) + (ct * ry * ry + cn * rx * rx));
    st(z, o + 1, ld(z, o + 1) - ct * ry);
    st(z, o + 2, ld(z, o + 2) + cn * rx);
    st(z, o + 3, ld(z, o + 3) + ct);
    st(z, o + 5, ld(z, o + 5) + cn);
  }
  for (let b: i32 = n - 1; b > 0; b--) {
    const o = W * b;
    const sx = ld(py, b), sy = -ld(px, b);
    const i00 = ld(z, o), i01 = ld(z, o + 1), i02 = ld(z, o + 2), i11 = ld(z, o + 3), i12 = ld(z, o + 4), i22 = ld(z, o + 5);
    const p0 = ld(z, o + PA), p1 = ld(z, o + PA + 1), p2 = ld(z, o + PA + 2);
    const U0 = i00 + i01 * sx + i02 * sy;
    const U1 = i01 + i11 * sx + i12 * sy;
    const U2 = i02 + i12 * sx + i22 * sy;
    const Db = U0 + sx * U1 + sy * U2 + ld(cImpl, b);
    const ub = ld(tauExp, b) - (p0 + sx * p1 + sy * p2);
    st(z, o + UU, U0); st(z, o + UU + 1, U1); st(z, o + UU + 2, U2);
    const inv = 1.0 / Db;
    st(z, o + DI, inv); st(z, o + UB, ub);
    const a00 = i00 - U0 * U0 * inv, a01 = i01 - U0 * U1 * inv, a02 = i02 - U0 * U2 * inv;
    const a11 = i11 - U1 * U1 * inv, a12 = i12 - U1 * U2 * inv, a22 = i22 - U2 * U2 * inv;
    const c1 = ld(z, o + C + 1), c2 = ld(z, o + C + 2);
    const k = ub * inv;
    const po = W * ldi(parent, b);
    st(z, po, ld(z, po) + a00); st(z, po + 1, ld(z, po + 1) + a01); st(z, po + 2, ld(z, po + 2) + a02);
    st(z, po + 3, ld(z, po + 3) + a11); st(z, po + 4, ld(z, po + 4) + a12); st(z, po + 5, ld(z, po + 5) + a22);
    st(z, po + PA, ld(z, po + PA) + (p0 + a01 * c1 + a02 * c2 + U0 * k));
    st(z, po + PA + 1, ld(z, po + PA + 1) + (p1 + a11 * c1 + a12 * c2 + U1 * k));
    st(z, po + PA + 2, ld(z, po + PA + 2) + (p2 + a12 * c1 + a22 * c2 + U2 * k));
  }
  {
    const i00 = ld(z, 0), i01 = ld(z, 1), i02 = ld(z, 2), i11 = ld(z, 3), i12 = ld(z, 4), i22 = ld(z, 5);
    const r0 = -ld(z, PA), r1 = -ld(z, PA + 1), r2 = -ld(z, PA + 2);
    const m00 = i11 * i22 - i12 * i12, m01 = i02 * i12 - i01 * i22, m02 = i01 * i12 - i02 * i11;
    const m11 = i00 * i22 - i02 * i02, m12 = i01 * i02 - i00 * i12, m22 = i00 * i11 - i01 * i01;
    const inv = 1.0 / (i00 * m00 + i01 * m01 + i02 * m02);
    const a0 = (m00 * r0 + m01 * r1 + m02 * r2) * inv;
    const a1 = (m01 * r0 + m11 * r1 + m12 * r2) * inv;
    const a2 = (m02 * r0 + m12 * r1 + m22 * r2) * inv;
    st(z, A, a0); st(z, A + 1, a1); st(z, A + 2, a2);
    const w = ld(v, 0);
    st(qdd, 2, a0); st(qdd, 0, a1 - w * ld(v, 2)); st(qdd, 1, a2 + w * ld(v, 1));
  }
  for (let b: i32 = 1; b < n; b++) {
    const o = W * b, po = W * ldi(parent, b);
    const sx = ld(py, b), sy = -ld(px, b);
    const e0 = ld(z, po + A), e1 = ld(z, po + A + 1) + ld(z, o + C + 1), e2 = ld(z, po + A + 2) + ld(z, o + C + 2);
    const acc = (ld(z, o + UB) - (ld(z, o + UU) * e0 + ld(z, o + UU + 1) * e1 + ld(z, o + UU + 2) * e2)) * ld(z, o + DI);
    st(qdd, 2 + b, acc);
    st(z, o + A, e0 + acc); st(z, o + A + 1, e1 + sx * acc); st(z, o + A + 2, e2 + sy * acc);
  }
}
/** One evaluation of both stages. */
export function kinDyn(): void {
  kin();
  dyn();
}

/** reps evaluations in one call: the kernels' speed without a JavaScript → WebAssembly call per step. */
export function kinDynLoop(reps: i32): void {
  for (let r: i32 = 0; r < reps; r++) {
    kin();
    dyn();
  }
}
