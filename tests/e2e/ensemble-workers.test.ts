// The ensemble objective in Web Workers: the pool splits each point into (point, member) tasks and
// folds them back; the result must be bit-identical to worker_threads and the in-thread evaluator.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_ENSEMBLE, type EvalJob } from '../../src/search/evaluation.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace, randomPoint } from '../../src/search/space.ts';
import { compile } from '../../src/sim/index.ts';
import { useServedApp } from './served-app.ts';
import { evaluateThreeWays } from './three-evaluators.ts';

const env = useServedApp();

describe('ensemble members in Chromium', () => {
  it('Web Workers give bit-identical ensemble means, standard errors and member scores', async () => {
    const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
    const job: EvalJob = { creature, space: { nState: 3, interpolation: 'hold', duration: 0.12, timing: 'fixed' },
      trial: { duration: 0.5, metric: 'distance', fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, seed: 2 } } };
    const space = makeSpace(compile(creature), job.space);
    const points = Array.from({ length: 4 }, (_, i) => Array.from(randomPoint(space, stream(6, 'random', i))));
    const { inline, threads, web, pageErrors } = await evaluateThreeWays(env.browser(), env.url(), job, points);
    expect(pageErrors).toEqual([]);
    const key = (rs: typeof inline) => rs.map((r) => [r.score, r.standardError, r.memberScores, r.steps]);
    expect(inline[0].memberScores).toHaveLength(DEFAULT_ENSEMBLE.members);
    expect(key(web)).toEqual(key(inline));
    expect(key(threads)).toEqual(key(inline));
  }, 120_000);
});
