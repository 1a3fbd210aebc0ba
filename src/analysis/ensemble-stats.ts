// Summary statistics of an ensemble of scores (the trust verdict's perturbed starts). Plain
// arithmetic only (sqrt is exact in IEEE 754), so the numbers agree to the bit everywhere.
export interface EnsembleStats {
  members: number; // trials run
  counted: number; // trials that did not fail (a failed trial has no score)
  mean: number | null;
  se: number | null; // standard error of the mean: sd / √counted
  sd: number | null; // sample standard deviation (n − 1)
  min: number | null;
  max: number | null;
  median: number | null;
}

/** Statistics of the finite scores; −Infinity (a failed trial) is counted in `members` only. */
export function ensembleStats(scores: readonly number[]): EnsembleStats {
  const ok = scores.filter((s) => Number.isFinite(s)).sort((a, b) => a - b);
  const n = ok.length;
  if (n === 0) return { members: scores.length, counted: 0, mean: null, se: null, sd: null, min: null, max: null, median: null };
  let sum = 0;
  for (const s of ok) sum += s;
  const mean = sum / n;
  let ss = 0;
  for (const s of ok) ss += (s - mean) * (s - mean);
  const sd = n > 1 ? Math.sqrt(ss / (n - 1)) : 0;
  const median = n % 2 === 1 ? ok[(n - 1) / 2] : (ok[n / 2 - 1] + ok[n / 2]) / 2;
  return { members: scores.length, counted: n, mean, se: sd / Math.sqrt(n), sd, min: ok[0], max: ok[n - 1], median };
}

export interface Spread {
  spread: number | null; // max − min, null when a value is missing (a failed trial)
  relative: number | null; // spread / max |value| (null when missing or all zero)
  big: number | null; // max |value|
}

/** How far apart a few values are: absolute, and relative to the largest of them. */
export function spreadOf(values: readonly (number | null)[]): Spread {
  let lo = Infinity, hi = -Infinity, big = 0;
  for (const v of values) {
    if (v === null || !Number.isFinite(v)) return { spread: null, relative: null, big: null };
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
    big = Math.max(big, Math.abs(v));
  }
  if (values.length === 0) return { spread: 0, relative: 0, big: 0 };
  return { spread: hi - lo, relative: big > 0 ? (hi - lo) / big : null, big };
}
