// The Evaluator a search in the app runs on: the Web Worker pool, held by Pause, with every point
// scored reported once (whichever phase, run or strategy found it), so that Stop can offer the best.
import { combineMembers, memberCount, type EvalResult, type TrialSettings } from '../../search/evaluation.ts';
import { abortError, type Evaluator } from '../../search/evaluator.ts';
import type { createWebPool } from '../../search/web-pool.ts';
import { MAX_PARTIAL_POINTS, TRIALS_PER_WORKER_CHUNK } from '../../limits.ts';
import type { PauseGate } from './pause-gate.ts';

type Pool = ReturnType<typeof createWebPool>;

/**
 * A large batch (phase 1) goes in chunks, so that Pause holds it too; points are independent, so
 * the results are the same. Under the ensemble objective raced candidates are scored as (point,
 * member) tasks: a member's score is not the point's objective, so members are gathered per point
 * and a point counts once all of them are in (combined in member order, as every evaluator does).
 */
export function searchEvaluator(pool: Pool, trial: TrialSettings, gate: PauseGate, scored: (x: Float64Array, r: EvalResult) => void): Evaluator {
  const members = memberCount(trial);
  const chunk = Math.max(1, Math.ceil((pool.workers * TRIALS_PER_WORKER_CHUNK) / members));
  const partial = new Map<string, EvalResult[]>();
  const gather = (t: { x: Float64Array; member: number }, r: EvalResult) => {
    const id = t.x.join(',');
    let got = partial.get(id);
    if (!got) {
      partial.set(id, (got = []));
      if (partial.size > MAX_PARTIAL_POINTS) partial.delete(partial.keys().next().value!); // raced-out points never complete
    }
    got[t.member] = r;
    if (got.filter((m) => m !== undefined).length === members) { partial.delete(id); scored(t.x, combineMembers(got, members)); }
  };
  return {
    workers: pool.workers,
    async evaluate(xs, o = {}) {
      const out: EvalResult[] = [];
      for (let i = 0; i < xs.length; i += chunk) {
        await gate.wait();
        if (o.signal?.aborted) throw abortError();
        const part = xs.slice(i, i + chunk);
        const rs = await pool.evaluate(part, { ...o, onProgress: o.onProgress && ((d) => o.onProgress!(i + d, xs.length)) });
        rs.forEach((r, k) => {
          const t = part[k];
          if (t instanceof Float64Array) scored(t, r);
          else gather(t, r);
        });
        out.push(...rs);
      }
      return out;
    },
    close: () => pool.close(),
  };
}
