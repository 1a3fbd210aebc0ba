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

/**
 * How far apart a few values are, relative to their size: (max − min) / max(max |v|, floor).
 * The floor keeps a creature that stands still (scores ≈ 0) from "disagreeing" by 100 % over a
 * millimetre. Infinite when a value is missing or not finite.
 */
export function relativeSpread(values: readonly (number | null)[], floor: number): number {
  let lo = Infinity, hi = -Infinity, big = 0;
  for (const v of values) {
    if (v === null || !Number.isFinite(v)) return Infinity;
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
    big = Math.max(big, Math.abs(v));
  }
  return values.length === 0 ? 0 : (hi - lo) / Math.max(big, floor);
}
