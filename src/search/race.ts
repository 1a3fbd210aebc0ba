// Racing a candidate against the incumbent under the ensemble objective (modify-and-test only).
// Members are read in a fixed order (it depends only on M), one at a time, so a run is bit-identical
// however many workers it had; they are requested in batches that may depend on the workers (a
// batch only decides what runs at once, and the steps a run reports are the members it read).
// From the paired differences d_k = c_k − i_k between the candidate's and the incumbent's member
// scores, a candidate is dropped as soon as an upper bound on what the full ensemble would find
// falls below the margin (0, or T·ln u for annealing: the acceptance test "c > i + T·ln u"
// rewritten). Pairing is what makes few members enough: under common random numbers the incumbent
// and a nearby candidate see the same perturbed starts and time steps, so most of a member's luck
// cancels in d_k. The bound is statistical, not hard (a score has no useful a-priori range): a
// candidate the full ensemble would accept can be dropped. That costs a missed improvement, never
// a wrong acceptance — every accepted candidate was scored on all M members.
//
// Two rules (EnsembleSettings.raceRule; a setting recorded without one is 'paired', so old
// provenance replays):
//  - 'paired' (the first rule): after each member from the second on,
//      UCB = mean(d) + z · sd(d) / √n,   z = 1.645,
//    members requested two at a time.
//  - 'pooled' (default): after each member,
//      n = 1:  UCB = d_1 + t(df) · s_p · √((M − 1)/M),
//      n ≥ 2:  UCB = mean(d) + z · sd(d) · √((M − n)/(M n)),
//    where s_p is the spread of the paired differences pooled over earlier candidates of the same
//    run (df degrees of freedom, Student's t quantile) and √((M − n)/M) is the finite-ensemble
//    factor: the decision being predicted is the full M-member mean's, whose unread part is
//    M − n members, not the mean of infinitely many. The pooled spread a candidate uses is the one
//    frozen at the acceptance that made its incumbent (Spread below), so a speculative trial never
//    reads what an undecided earlier trial would change: results do not depend on the worker count.
import { memberValue, type EvalResult } from './evaluation.ts';

export type RaceRule = 'paired' | 'pooled';
export const RACE_RULES: readonly RaceRule[] = ['paired', 'pooled'];
/** The rule of a setting that names none (recorded before 'pooled' existed). */
export const LEGACY_RACE_RULE: RaceRule = 'paired';

/** Members read before the first check ('paired': its own spread needs two). */
export function minMembers(rule: RaceRule): number {
  return rule === 'paired' ? 2 : 1;
}

/**
 * The order members are scored in: the trial's-dt members (even k, the cheap ones) first, then the
 * finer-step ones. Whether a candidate is dropped, and after how many members, depends only on
 * this order.
 */
export function raceOrder(members: number): number[] {
  const order: number[] = [];
  for (let k = 0; k < members; k += 2) order.push(k);
  for (let k = 1; k < members; k += 2) order.push(k);
  return order;
}

/**
 * How many members are requested at a time, in read order (sizes summing to M). With one worker,
 * one at a time under either rule (nothing runs past the member where the bound stops). 'pooled' with W ≥ 2: the dt
 * members one at a time (cheap, and a drop after any of them saves the rest), then the dt/2.5 ones
 * W at a time: a candidate that gets that far is usually scored in full (a close call or an
 * acceptance), and running its costly fine members side by side keeps the workers on it instead of
 * on speculation that an acceptance discards. 'paired' with W ≥ 2: two at a time (its first check needs two).
 * A member run past the one where the bound stopped is not read and not counted.
 */
export function raceBatches(rule: RaceRule, members: number, workers = 1): number[] {
  if (workers <= 1) return new Array<number>(members).fill(1);
  if (rule === 'pooled') {
    const out = new Array<number>(Math.ceil(members / 2)).fill(1);
    for (let left = Math.floor(members / 2); left > 0; left -= workers) out.push(Math.min(workers, left));
    return out;
  }
  const out: number[] = [];
  for (let left = members; left > 0; left -= 2) out.push(Math.min(2, left));
  return out;
}

/**
 * The batches of a candidate that leads the incumbent on its first member (d_1 > margin), or null
 * to keep raceBatches: 'pooled' with W ≥ 2 requests all the rest at once (the pool runs W at a
 * time, ahead of later trials; a drop cancels the rest, running ones included where the backend
 * can: WorkerPool.cancel). Such a candidate is often accepted (bounder, 200 trials on the raced
 * path: 16 of the 37 that led on seed 1, 26 of 29 on seed 2; docs/synthesis.md), and an
 * acceptance is the serial part of a speculative climb: everything launched behind it is
 * discarded, so its members are better run side by side than one at a time beside speculation.
 * A decision on what is already read, so it changes what runs, never a result.
 */
export function leaderBatches(rule: RaceRule, members: number, workers = 1): number[] | null {
  if (workers <= 1 || rule !== 'pooled' || members < 2) return null;
  return [1, members - 1];
}

export const Z95 = 1.6449;

// One-sided 95 % quantiles of Student's t, df = 1 … 30; beyond, the Cornish–Fisher series in z.
const T95 = [6.3138, 2.92, 2.3534, 2.1318, 2.015, 1.9432, 1.8946, 1.8595, 1.8331, 1.8125, 1.7959, 1.7823, 1.7709, 1.7613,
  1.7531, 1.7459, 1.7396, 1.7341, 1.7291, 1.7247, 1.7207, 1.7171, 1.7139, 1.7109, 1.7081, 1.7056, 1.7033, 1.7011, 1.6991, 1.6973];

/** The one-sided 95 % quantile of Student's t with df degrees of freedom (df ≥ 1). */
export function t95(df: number): number {
  if (df <= T95.length) return T95[Math.max(1, Math.floor(df)) - 1];
  const z = Z95, z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4 * df) + (5 * z5 + 16 * z3 + 3 * z) / (96 * df * df);
}

/** Pooled within-candidate sum of squares of paired differences, and its degrees of freedom. */
export interface Spread {
  ss: number;
  df: number;
}

/** Pooled spread needs this many degrees of freedom before it may drop a candidate on one member. */
export const MIN_POOLED_DF = 8;

/** Adds one decided candidate's paired differences (the members it was read on) to the pool. */
export function addToSpread(s: Spread, d: readonly number[]): Spread {
  const n = d.length;
  if (n < 2) return s;
  let mean = 0;
  for (const v of d) mean += v;
  mean /= n;
  let ss = 0;
  for (const v of d) ss += (v - mean) * (v - mean);
  return { ss: s.ss + ss, df: s.df + n - 1 };
}

export const NO_SPREAD: Spread = { ss: 0, df: 0 };

/** The upper confidence bound of the 'paired' rule on the mean paired difference (n ≥ 2). */
export function upperBound(members: readonly number[], values: readonly number[], incumbent: readonly number[]): number {
  return pairedBound(members.map((k, j) => values[j] - incumbent[k]));
}

// The mean and the sum of squared deviations, in the first rule's order of operations (so that
// recorded runs replay bit for bit); both rules read them.
function meanSs(d: readonly number[]): { mean: number; ss: number } {
  const n = d.length;
  let mean = 0;
  for (let j = 0; j < n; j++) mean += d[j];
  mean /= n;
  let ss = 0;
  for (let j = 0; j < n; j++) ss += (d[j] - mean) * (d[j] - mean);
  return { mean, ss };
}

function pairedBound(d: readonly number[]): number {
  const { mean, ss } = meanSs(d);
  return mean + Z95 * Math.sqrt(ss / (d.length - 1) / d.length);
}

function meanSd(d: readonly number[]): { mean: number; sd: number } {
  const { mean, ss } = meanSs(d);
  return { mean, sd: d.length > 1 ? Math.sqrt(ss / (d.length - 1)) : 0 };
}

/**
 * The 'pooled' rule's bound on the full M-member mean paired difference from the first n of the
 * differences d (read order); null when it cannot be formed (n = 1 without enough pooled spread).
 */
export function predictiveBound(d: readonly number[], members: number, spread: Spread): number | null {
  const n = d.length;
  const { mean, sd } = meanSd(d);
  if (n === 1) {
    if (spread.df < MIN_POOLED_DF) return null;
    return d[0] + t95(spread.df) * Math.sqrt(spread.ss / spread.df) * Math.sqrt((members - 1) / members);
  }
  return mean + Z95 * sd * Math.sqrt((members - n) / (members * n));
}

/** True when a candidate with these paired differences (read order) cannot beat the incumbent. */
export function cannotBeat(rule: RaceRule, d: readonly number[], members: number, spread: Spread, margin: number): boolean {
  if (d.length < minMembers(rule) || d.length >= members) return false;
  if (rule === 'paired') return pairedBound(d) < margin;
  const b = predictiveBound(d, members, spread);
  return b !== null && b < margin;
}

/** A member's paired difference with the incumbent's member scores (a failed member counts 0). */
export function pairedDifference(r: EvalResult, member: number, incumbent: readonly number[]): number {
  return memberValue(r) - incumbent[member];
}

/**
 * The members racing reads before stopping, for a candidate whose every member value is known
 * (tests and benchmarks compare it with the full evaluation): M when it runs to the end.
 */
export function racedMembers(candidate: readonly number[], incumbent: readonly number[], margin = 0,
  rule: RaceRule = LEGACY_RACE_RULE, spread: Spread = NO_SPREAD): number {
  const order = raceOrder(candidate.length);
  const d = order.map((k) => candidate[k] - incumbent[k]);
  for (let n = 1; n < order.length; n++) if (cannotBeat(rule, d.slice(0, n), candidate.length, spread, margin)) return n;
  return candidate.length;
}

/** Members run (steps paid) when racing reads `read` members in these batches (raceBatches). */
export function membersRun(read: number, batches: readonly number[]): number {
  let run = 0;
  for (const b of batches) {
    if (run >= read) break;
    run += b;
  }
  return run;
}

/** A candidate of a full-evaluation climb: its and its incumbent's member scores, and the full ensemble's decision. */
export interface ScoredCandidate {
  c: readonly number[];
  i: readonly number[];
  accepted: boolean;
  margin?: number; // default 0
  unchanged?: boolean; // the proposal changed nothing: its incumbent's result is reused, nothing is read
}

/**
 * Applies a rule to a full-evaluation climb in trial order, as modify-and-test does: the pooled
 * spread grows with every decided candidate and is frozen into the incumbent at each acceptance.
 * Returns the members read per candidate (M: scored in full; 0: unchanged, reused as in the search).
 */
export function replayRace(cases: readonly ScoredCandidate[], rule: RaceRule): number[] {
  let live = NO_SPREAD, frozen = NO_SPREAD;
  return cases.map((x) => {
    const m = x.c.length;
    if (x.unchanged) return 0;
    const order = raceOrder(m);
    const d = order.map((k) => x.c[k] - x.i[k]);
    let read = m;
    for (let n = 1; n < m; n++) if (cannotBeat(rule, d.slice(0, n), m, frozen, x.margin ?? 0)) { read = n; break; }
    live = addToSpread(live, d.slice(0, read));
    if (x.accepted && read === m) frozen = live;
    return read;
  });
}
