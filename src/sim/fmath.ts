// Portable transcendental functions: sin, cos, exp and log from +, −, ×, ÷ alone, which IEEE 754
// rounds identically everywhere. Math.sin and friends are not specified to the last bit, and they
// do differ: Node 20's V8 and Chromium 156 disagree on sin, cos, exp, log, atan2, pow and tan (a
// hash over 200 000 arguments each; sqrt agrees, being correctly rounded). A simulation that calls
// Math.sin therefore ends in a different state in the browser than in Node after a few thousand
// steps of a chaotic gait. These follow the algorithms and minimax coefficients of Sun's fdlibm
// (k_sin.c, k_cos.c, e_rem_pio2.c, e_exp.c, e_log.c; FreeBSD's msun), accurate to about 1 ulp.

// Bit access for exp's scaling and log's decomposition (module-level scratch: nothing allocated).
const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);
const LITTLE = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
const HI = LITTLE ? 1 : 0;
const LO = LITTLE ? 0 : 1;

// ---- sin and cos ---------------------------------------------------------------------------
const S1 = -1.66666666666666324348e-1, S2 = 8.33333333332248946124e-3, S3 = -1.98412698298579493134e-4;
const S4 = 2.75573137070700676789e-6, S5 = -2.50507602534068634195e-8, S6 = 1.58969099521155010221e-10;
const C1 = 4.16666666666666019037e-2, C2 = -1.38888888888741095749e-3, C3 = 2.48015872894767294178e-5;
const C4 = -2.75573143513906633035e-7, C5 = 2.08757232129817482790e-9, C6 = -1.13596475577881948265e-11;

/** sin(x + y) for |x| ≤ π/4, y the tail of x (k_sin.c). */
function kSin(x: number, y: number): number {
  const z = x * x, v = z * x;
  const r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

/** cos(x + y) for |x| ≤ π/4 (k_cos.c). */
function kCos(x: number, y: number): number {
  const z = x * x;
  const r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const hz = 0.5 * z, w = 1 - hz;
  return w + (((1 - w) - hz) + (z * r - x * y));
}

// π/2 split into parts whose products with the quadrant count are exact (e_rem_pio2.c).
const INV_PIO2 = 6.36619772367581382433e-1;
const PIO2_1 = 1.57079632673412561417e0;
const PIO2_2 = 6.07710050630396597660e-11, PIO2_2T = 2.02226624879595063154e-21;
const PIO4 = 0.7853981633974483;
/** Beyond this the two-part reduction loses accuracy; angles this large mean a blown-up run. */
const REDUCE_LIMIT = 1e6;

let redHi = 0, redLo = 0;
/**
 * x = n·π/2 + (redHi + redLo); returns n. Cody–Waite reduction, e_rem_pio2.c's medium case with its
 * second round always taken (good to about 118 bits): cheaper than testing whether it is needed.
 */
function reduce(x: number): number {
  const fn = Math.round(x * INV_PIO2);
  const t = x - fn * PIO2_1;
  let w = fn * PIO2_2;
  const r = t - w;
  w = fn * PIO2_2T - ((t - r) - w);
  redHi = r - w;
  redLo = (r - redHi) - w;
  return fn;
}

export function sin(x: number): number {
  if (x <= PIO4 && x >= -PIO4) return kSin(x, 0);
  if (!(x < REDUCE_LIMIT && x > -REDUCE_LIMIT)) return Number.isFinite(x) ? Math.sin(x) : NaN;
  const n = reduce(x) & 3;
  return n === 0 ? kSin(redHi, redLo) : n === 1 ? kCos(redHi, redLo) : n === 2 ? -kSin(redHi, redLo) : -kCos(redHi, redLo);
}

export function cos(x: number): number {
  if (x <= PIO4 && x >= -PIO4) return kCos(x, 0);
  if (!(x < REDUCE_LIMIT && x > -REDUCE_LIMIT)) return Number.isFinite(x) ? Math.cos(x) : NaN;
  const n = reduce(x) & 3;
  return n === 0 ? kCos(redHi, redLo) : n === 1 ? -kSin(redHi, redLo) : n === 2 ? -kCos(redHi, redLo) : kSin(redHi, redLo);
}

/**
 * sin and cos of one angle with one reduction, written into `out` as [sin, cos]: the kinematics'
 * need, once per link per step. The same arithmetic as sin() and cos() (so the same bits), with the
 * reduction inlined into locals: the module-level results of reduce() cost a measurable share.
 */
export function sincos(x: number, out: Float64Array): void {
  let hi = x, lo = 0, n = 0;
  if (!(x <= PIO4 && x >= -PIO4)) {
    if (!(x < REDUCE_LIMIT && x > -REDUCE_LIMIT)) {
      out[0] = sin(x);
      out[1] = cos(x);
      return;
    }
    const fn = Math.round(x * INV_PIO2);
    const t = x - fn * PIO2_1;
    let w = fn * PIO2_2;
    const r = t - w;
    w = fn * PIO2_2T - ((t - r) - w);
    hi = r - w;
    lo = (r - hi) - w;
    n = fn & 3;
  }
  const s = kSin(hi, lo), c = kCos(hi, lo);
  out[0] = n === 0 ? s : n === 1 ? c : n === 2 ? -s : -c;
  out[1] = n === 0 ? c : n === 1 ? -s : n === 2 ? -c : s;
}

/** sincos(x) written straight into sinOut[i] and cosOut[i] (the kinematics' arrays): the same bits,
 *  without a scratch pair stored and read back. */
export function sincosAt(x: number, sinOut: Float64Array, cosOut: Float64Array, i: number): void {
  let hi = x, lo = 0, n = 0;
  if (!(x <= PIO4 && x >= -PIO4)) {
    if (!(x < REDUCE_LIMIT && x > -REDUCE_LIMIT)) {
      sinOut[i] = sin(x);
      cosOut[i] = cos(x);
      return;
    }
    const fn = Math.round(x * INV_PIO2);
    const t = x - fn * PIO2_1;
    let w = fn * PIO2_2;
    const r = t - w;
    w = fn * PIO2_2T - ((t - r) - w);
    hi = r - w;
    lo = (r - hi) - w;
    n = fn & 3;
  }
  const s = kSin(hi, lo), c = kCos(hi, lo);
  sinOut[i] = n === 0 ? s : n === 1 ? c : n === 2 ? -s : -c;
  cosOut[i] = n === 0 ? c : n === 1 ? -s : n === 2 ? -c : s;
}

// ---- exp -------------------------------------------------------------------------------------
const LN2_HI = 6.93147180369123816490e-1, LN2_LO = 1.90821492927058770002e-10, INV_LN2 = 1.44269504088896338700e0;
const P1 = 1.66666666666666019037e-1, P2 = -2.77777777770155933842e-3, P3 = 6.61375632143793436117e-5;
const P4 = -1.65339022054652515390e-6, P5 = 4.13813679705723846039e-8;

/** 2^k exactly, for integer k in [−1022, 1023], by writing the exponent bits. */
function pow2(k: number): number {
  u32[HI] = (k + 1023) << 20;
  u32[LO] = 0;
  return f64[0];
}

export function exp(x: number): number {
  if (x !== x) return NaN;
  if (x > 709.782712893384) return Infinity;
  if (x < -745.1332191019412) return 0;
  let hi = 0, lo = 0, k = 0;
  const ax = x < 0 ? -x : x;
  if (ax > 0.5 * LN2_HI) {
    // x = k·ln 2 + r, |r| ≤ ½ ln 2
    k = ax < 1.5 * LN2_HI ? (x < 0 ? -1 : 1) : Math.trunc(INV_LN2 * x + (x < 0 ? -0.5 : 0.5));
    hi = x - k * LN2_HI;
    lo = k * LN2_LO;
    x = hi - lo;
  } else if (ax < 3.725290298461914e-9) {
    return 1 + x;
  }
  const t = x * x;
  const c = x - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  if (k === 0) return 1 - ((x * c) / (c - 2) - x);
  const y = 1 - ((lo - (x * c) / (2 - c)) - hi);
  // Scale in two steps when 2^k alone would leave the normal range.
  if (k >= -1021 && k <= 1023) return y * pow2(k);
  return k > 0 ? y * pow2(1023) * pow2(k - 1023) : y * pow2(-1000) * pow2(k + 1000);
}

// ---- log -------------------------------------------------------------------------------------
const LG1 = 6.666666666666735130e-1, LG2 = 3.999999999940941908e-1, LG3 = 2.857142874366239149e-1;
const LG4 = 2.222219843214978396e-1, LG5 = 1.818357216161805012e-1, LG6 = 1.531383769920937332e-1;
const LG7 = 1.479819860511658591e-1;
const TWO54 = 1.80143985094819840000e16;

export function log(x: number): number {
  f64[0] = x;
  let hx = u32[HI] | 0;
  const lx = u32[LO];
  let k = 0;
  if (hx < 0x00100000) {
    if (((hx & 0x7fffffff) | lx) === 0) return -Infinity; // log(±0)
    if (hx < 0) return NaN; // log(negative)
    k -= 54; // subnormal: scale up
    x *= TWO54;
    f64[0] = x;
    hx = u32[HI] | 0;
  }
  if (hx >= 0x7ff00000) return x + x; // Infinity or NaN
  k += (hx >> 20) - 1023;
  hx &= 0x000fffff;
  const i0 = (hx + 0x95f64) & 0x100000;
  u32[HI] = hx | (i0 ^ 0x3ff00000); // normalise x into [√2/2, √2)
  x = f64[0];
  k += i0 >> 20;
  const f = x - 1;
  if ((0x000fffff & (2 + hx)) < 3) {
    // |f| < 2^-20
    if (f === 0) return k === 0 ? 0 : k * LN2_HI + k * LN2_LO;
    const R = f * f * (0.5 - 0.33333333333333333 * f);
    return k === 0 ? f - R : k * LN2_HI - ((R - k * LN2_LO) - f);
  }
  const s = f / (2 + f);
  const z = s * s;
  let i = hx - 0x6147a;
  const w = z * z;
  const j = 0x6b851 - hx;
  const t1 = w * (LG2 + w * (LG4 + w * LG6));
  const t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
  i |= j;
  const R = t2 + t1;
  if (i > 0) {
    const hfsq = 0.5 * f * f;
    return k === 0 ? f - (hfsq - s * (hfsq + R)) : k * LN2_HI - ((hfsq - (s * (hfsq + R) + k * LN2_LO)) - f);
  }
  return k === 0 ? f - s * (f - R) : k * LN2_HI - ((s * (f - R) - k * LN2_LO) - f);
}
