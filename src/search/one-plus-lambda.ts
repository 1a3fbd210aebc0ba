// (1+λ) modify-and-test, beyond the paper: each generation proposes λ changes of the current
// gait with the random-delta rule and scores them as one batch, so every worker is busy; the
// best of the batch replaces the current gait if it is better. The trial budget counts every
// candidate, so it compares fairly with the sequential climb.
import type { Evaluator } from './evaluator.ts';
import { emptyRun, record, type Scored, type SearchRun, type TrialRecord } from './modify-and-test.ts';
import { stream } from './rng.ts';
import type { Space } from './space.ts';
import { propose, type StepSettings } from './step-rules.ts';

export interface OnePlusLambdaSettings extends StepSettings {
  trials: number;
  lambda: number; // candidates per generation, default the evaluator's worker count (at least 2)
  signal?: AbortSignal;
}

export async function onePlusLambda(ev: Evaluator, space: Space, start: Scored, s: OnePlusLambdaSettings, seed: number, run: number,
  onTrial?: (t: number, rec: TrialRecord) => void): Promise<SearchRun> {
  const out: SearchRun = emptyRun(start);
  let current = out.best;
  for (let t = 0, gen = 0; t < s.trials; gen++) {
    const k = Math.min(s.lambda, s.trials - t);
    const xs = Array.from({ length: k }, (_, j) => propose(space, current.x, s, t, s.trials, stream(seed, 'one-plus-lambda', run, gen, j)).x);
    const rs = await ev.evaluate(xs, { signal: s.signal });
    let bi = 0;
    for (let j = 1; j < k; j++) if (rs[j].score > rs[bi].score) bi = j;
    const improved = rs[bi].score > current.score;
    if (improved) current = { x: xs[bi], score: rs[bi].score };
    for (let j = 0; j < k; j++) {
      record(out, xs[j], rs[j], improved && j === bi);
      onTrial?.(t, out.history[t]);
      t++;
    }
  }
  return out;
}
