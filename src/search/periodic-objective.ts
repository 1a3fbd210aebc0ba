// The periodic objective (`--objective periodic`): an objective that rewards a gait for repeating,
// to test the paper's claim that sensor-driven transitions "might" remove chaotic modes (§5–6)
// under a search that is asked for repeatable motion, not only distance. Over long runs most
// gaits the distance objective finds are chaotic, yet their 4-s distance hardly varies between
// perturbed starts (docs/reproduction.md), so the ensemble's spread cannot see the chaos. The
// trial's own Poincaré samples can: the state at each wrap of the pose graph to state 0 (the
// verdict's section). A member's score is its distance times
//     w = 1 / max(1, mismatch),
// where mismatch is the period-1 test of the trust verdict (periodicity.ts: each component of the
// section within 1 % of its size or the section's absolute floor) over the trial's last
// TAIL_SAMPLES samples, in units of that tolerance: w = 1 for a motion that repeats by the time
// the trial ends, 1/10 for one off by ten tolerances, 0 for a trial too short to have the samples.
// A distance ≤ 0 is left as it is (a weight < 1 would raise a backward gait towards 0). A member
// whose root turns past FLIP_DEG fails (counts 0), as with --max-turn 90: a creature that flips
// onto its back and lies there repeats perfectly.
import { sectionTolerance } from '../analysis/bifurcation.ts';
import type { Model, State } from '../sim/index.ts';

/** Section samples at the end of a trial that must repeat (two cycle-to-cycle differences). */
export const TAIL_SAMPLES = 3;
/** deg: the root's turn that ends a member of the periodic objective (the trust verdict's flip). */
export const FLIP_DEG = 90;
const REL_TOL = 1e-2;

/** The last TAIL_SAMPLES section vectors of a trial, in a ring allocated once per evaluation. */
export class CycleTail {
  private readonly ring: Float64Array[];
  private readonly floor: Float64Array;
  private n = 0;

  constructor(private readonly model: Model) {
    this.ring = Array.from({ length: TAIL_SAMPLES }, () => new Float64Array(2 * model.nDof - 1));
    this.floor = sectionTolerance(model.nDof);
  }

  reset(): void {
    this.n = 0;
  }

  /** Records the state as a section sample (q[1..], q̇: the root's x drifts as the creature travels). */
  readonly record = (s: State): void => {
    const out = this.ring[this.n % TAIL_SAMPLES];
    const m = this.model;
    for (let i = 1; i < m.nDof; i++) out[i - 1] = s.q[i];
    for (let i = 0; i < m.nDof; i++) out[m.nDof - 1 + i] = s.qd[i];
    this.n++;
  };

  /** The worst cycle-to-cycle difference of the last samples, in tolerances; Infinity with too few samples. */
  mismatch(): number {
    if (this.n < TAIL_SAMPLES) return Infinity;
    const dims = this.floor.length;
    let worst = 0;
    for (let d = 0; d < dims; d++) {
      let big = 0;
      for (const v of this.ring) big = Math.max(big, Math.abs(v[d]));
      const tol = Math.max(REL_TOL * big, this.floor[d]);
      for (let j = 1; j < TAIL_SAMPLES; j++) {
        const a = this.ring[(this.n - j) % TAIL_SAMPLES], b = this.ring[(this.n - j - 1) % TAIL_SAMPLES];
        worst = Math.max(worst, Math.abs(a[d] - b[d]) / tol);
      }
    }
    return Number.isNaN(worst) ? Infinity : worst;
  }
}

/** The weight of a mismatch: 1 when the trial's last cycles repeat, falling as 1/mismatch beyond. */
export function periodicWeight(mismatch: number): number {
  return mismatch <= 1 ? 1 : 1 / mismatch;
}

/** A distance-like score weighted by periodicity; a score ≤ 0 (or −Infinity, failed) unchanged. */
export function periodicScore(score: number, mismatch: number): number {
  return score > 0 ? score * periodicWeight(mismatch) : score;
}
