// Racing a candidate against the incumbent under the ensemble objective (modify-and-test only).
// Members are read in a fixed order and requested in fixed batches (both depend only on M, never
// on the number of workers, so a run is bit-identical however many workers it had). After each
// member from the second on, short of the last, the n ≥ 2 paired differences d_k = c_k − i_k between the candidate's and the incumbent's member
// scores give a one-sided upper confidence bound on the mean difference,
//   UCB = mean(d) + z · sd(d) / √n,   z = 1.645 (95 %, normal approximation),
// and the candidate is dropped when UCB < margin (0, or T·ln u for annealing: the acceptance test
// "c > i + T·ln u" rewritten). Pairing is what makes two members enough: under common random
// numbers the incumbent and a nearby candidate see the same perturbed starts and time steps, so
// most of a member's luck cancels in d_k. The bound is statistical, not hard (a score has no
// useful a-priori range), and with n = 2 the normal quantile is optimistic (Student's t would be
// 6.3, which drops almost nothing on the bounder): a candidate the full ensemble would accept can
// be dropped. That costs a missed improvement, never a wrong acceptance — every accepted
// candidate was scored on all M members. Measured on seeded climbs (docs/synthesis.md,
// tests/search/race.test.ts): 0–2 % of the candidates the full ensemble accepts.
import { memberValue, type EvalResult } from './evaluation.ts';

export const MIN_MEMBERS = 2;

/**
 * The order members are scored in: the trial's-dt members (even k, the cheap ones) first, then the
 * finer-step ones. The bound is checked after every member from the second on, so whether a
 * candidate is dropped, and after how many members, depends only on this order.
 */
export function raceOrder(members: number): number[] {
  const order: number[] = [];
  for (let k = 0; k < members; k += 2) order.push(k);
  for (let k = 1; k < members; k += 2) order.push(k);
  return order;
}

/**
 * Members are requested in fixed batches of this many (both workers of a 2-core machine on one
 * candidate); a batch may run past the member where the bound stops the race, which costs those
 * steps but changes no result: the decision reads the members in order, one at a time.
 */
export const RACE_BATCH = 2;

export const Z95 = 1.6449;

/** The upper confidence bound on the mean paired difference, from the members seen so far. */
export function upperBound(members: readonly number[], values: readonly number[], incumbent: readonly number[]): number {
  const n = members.length;
  let mean = 0;
  for (let j = 0; j < n; j++) mean += values[j] - incumbent[members[j]];
  mean /= n;
  let ss = 0;
  for (let j = 0; j < n; j++) {
    const e = values[j] - incumbent[members[j]] - mean;
    ss += e * e;
  }
  return mean + Z95 * Math.sqrt(ss / (n - 1) / n);
}

/** True when a candidate with these members seen cannot beat the incumbent (by the bound above). */
export function cannotBeat(seen: readonly { member: number; r: EvalResult }[], incumbent: readonly number[], margin: number): boolean {
  return seen.length >= MIN_MEMBERS && upperBound(seen.map((m) => m.member), seen.map((m) => memberValue(m.r)), incumbent) < margin;
}

/**
 * The members racing reads before stopping, for a candidate whose every member value is known
 * (tests and benchmarks compare it with the full evaluation): M when it runs to the end.
 */
export function racedMembers(candidate: readonly number[], incumbent: readonly number[], margin = 0): number {
  const order = raceOrder(candidate.length);
  for (let n = MIN_MEMBERS; n < order.length; n++) {
    const seen = order.slice(0, n);
    if (upperBound(seen, seen.map((k) => candidate[k]), incumbent) < margin) return n;
  }
  return candidate.length;
}
