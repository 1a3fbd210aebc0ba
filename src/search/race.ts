// Racing a candidate against the incumbent under the ensemble objective (modify-and-test only).
// Members are scored in fixed rounds (their sizes depend only on M, never on the number of
// workers, so a run is bit-identical however many workers it had). After each round but the last,
// with n ≥ MIN_MEMBERS members seen, the paired differences d_k = c_k − i_k between the candidate's
// and the incumbent's member scores give a one-sided upper confidence bound on the mean difference,
//   UCB = mean(d) + t(0.95; n − 1) · sd(d) / √n,
// and the candidate is dropped when UCB < margin (0, or T·ln u for annealing: the acceptance test
// "c > i + T·ln u" rewritten). Pairing is what makes a few members enough: under common random
// numbers the incumbent and a nearby candidate see the same perturbed starts and the same time
// steps, so most of a member's luck cancels in d_k. The bound is statistical, not hard (a score
// has no useful a-priori range): a candidate that the full ensemble would have accepted can be
// dropped. tests/search/race.test.ts measures how often on a seeded set of cases; see
// docs/synthesis.md for the figures. A dropped candidate is only ever a rejection; every accepted
// candidate has been scored on all M members.
import { memberValue, type EvalResult } from './evaluation.ts';

export const MIN_MEMBERS = 2;

/**
 * The members of each round, in scoring order: the first round is two members at the trial's dt
 * (the cheap ones; member k runs at dt for even k), the second the first two at the finer step,
 * then rounds that double, the last taking whatever is left.
 */
export function raceRounds(members: number): number[][] {
  if (members <= 2) return [Array.from({ length: members }, (_, k) => k)];
  const order = [0, 2, 1, 3];
  for (let k = 4; k < members; k++) order.push(k);
  const seq = order.filter((k) => k < members);
  const rounds: number[][] = [];
  let size = 2;
  for (let i = 0; i < seq.length; ) {
    const take = rounds.length < 2 ? 2 : size;
    rounds.push(seq.slice(i, i + take));
    i += take;
    if (rounds.length >= 2) size *= 2;
  }
  return rounds;
}

// One-sided 95 % quantiles of Student's t for 1…30 degrees of freedom; beyond, the
// Cornish-Fisher expansion z + (z³ + z)/(4ν), within 0.1 % of the table at ν = 30.
const T95 = [6.314, 2.920, 2.353, 2.132, 2.015, 1.943, 1.895, 1.860, 1.833, 1.812, 1.796, 1.782, 1.771, 1.761, 1.753,
  1.746, 1.740, 1.734, 1.729, 1.725, 1.721, 1.717, 1.714, 1.711, 1.708, 1.706, 1.703, 1.701, 1.699, 1.697];

export function t95(dof: number): number {
  if (dof <= 30) return T95[Math.max(1, dof) - 1];
  const z = 1.6449;
  return z + (z * z * z + z) / (4 * dof);
}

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
  return mean + t95(n - 1) * Math.sqrt(ss / (n - 1) / n);
}

/** True when a candidate with these members seen cannot beat the incumbent (by the bound above). */
export function cannotBeat(seen: readonly { member: number; r: EvalResult }[], incumbent: readonly number[], margin: number): boolean {
  return seen.length >= MIN_MEMBERS && upperBound(seen.map((m) => m.member), seen.map((m) => memberValue(m.r)), incumbent) < margin;
}

/**
 * The members racing would score before stopping, for a candidate whose every member value is
 * known (tests and benchmarks compare it with the full evaluation): M when it runs to the end.
 */
export function racedMembers(candidate: readonly number[], incumbent: readonly number[], margin = 0): number {
  const rounds = raceRounds(candidate.length);
  const seen: number[] = [];
  for (let i = 0; i < rounds.length; i++) {
    seen.push(...rounds[i]);
    if (i < rounds.length - 1 && seen.length >= MIN_MEMBERS && upperBound(seen, seen.map((k) => candidate[k]), incumbent) < margin) return seen.length;
  }
  return candidate.length;
}
