// CMA-ES on the same bounded parameter vector, beyond the paper: each generation's λ candidates
// are scored as one batch. It starts at the given gait with a step of `sigma` of each range.
import { Cmaes } from './cmaes.ts';
import type { Evaluator } from './evaluator.ts';
import { emptyRun, record, type Scored, type SearchRun, type TrialRecord } from './modify-and-test.ts';
import { stream } from './rng.ts';
import type { Space } from './space.ts';

export interface CmaesSettings {
  trials: number;
  sigma: number; // initial step, fraction of each parameter's range; default 0.2
  lambda?: number; // default 4 + ⌊3 ln n⌋
  signal?: AbortSignal;
}

export async function cmaesSearch(ev: Evaluator, space: Space, start: Scored, s: CmaesSettings, seed: number, run: number,
  onTrial?: (t: number, rec: TrialRecord) => void): Promise<SearchRun> {
  const out: SearchRun = emptyRun(start);
  const es = new Cmaes({ lower: space.lower, upper: space.upper, mean: start.x, sigma: s.sigma, lambda: s.lambda, random: stream(seed, 'cmaes', run) });
  for (let t = 0; t < s.trials; ) {
    const xs = es.ask();
    const k = Math.min(xs.length, s.trials - t);
    const rs = await ev.evaluate(xs.slice(0, k), { signal: s.signal });
    for (let j = 0; j < k; j++) {
      record(out, xs[j], rs[j], false);
      onTrial?.(t, out.history[t]);
      t++;
    }
    if (k < xs.length) break; // out of budget mid-generation
    es.tell(xs, rs.map((r) => r.score));
  }
  return out;
}
