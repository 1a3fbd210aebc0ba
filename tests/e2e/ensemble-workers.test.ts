// The ensemble objective in Web Workers: the pool splits each point into (point, member) tasks and
// folds them back; the result must be bit-identical to worker_threads and the in-thread evaluator.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_ENSEMBLE, type EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { modifyAndTest } from '../../src/search/modify-and-test.ts';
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

  it('the periodic objective gives the same weighted scores in Web Workers, worker_threads and this thread', async () => {
    const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
    const job: EvalJob = { creature, space: { nState: 3, interpolation: 'hold', duration: 0.12, timing: 'fixed' },
      trial: { duration: 1.5, metric: 'distance', fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, seed: 2 }, periodic: true } };
    const space = makeSpace(compile(creature), job.space);
    const points = Array.from({ length: 4 }, (_, i) => Array.from(randomPoint(space, stream(6, 'random', i))));
    const { inline, threads, web, pageErrors } = await evaluateThreeWays(env.browser(), env.url(), job, points);
    expect(pageErrors).toEqual([]);
    const plain = createInlineEvaluator({ ...job, trial: { ...job.trial, periodic: undefined } });
    const unweighted = await plain.evaluate(points.map((p) => Float64Array.from(p)));
    // The weight is at most 1: no member scores more than without it (a flip fails it outright).
    for (let i = 0; i < points.length; i++) for (let k = 0; k < DEFAULT_ENSEMBLE.members; k++)
      expect(inline[i].memberScores![k]).toBeLessThanOrEqual(Math.max(0, unweighted[i].memberScores![k]));
    const key = (rs: typeof inline) => rs.map((r) => [r.score, r.standardError, r.memberScores, r.steps]);
    expect(key(web)).toEqual(key(inline));
    expect(key(threads)).toEqual(key(inline));
  }, 120_000);
});

describe('a raced climb in Chromium', () => {
  it('modify-and-test with the ensemble objective is bit-identical in 1 and 2 Web Workers and in this thread, and two workers cancel discarded trials', async () => {
    const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
    const job: EvalJob = { creature, space: { nState: 3, interpolation: 'hold', duration: 0.12, timing: 'fixed' },
      trial: { duration: 1, metric: 'distance', fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, seed: 3 } } };
    const space = makeSpace(compile(creature), job.space);
    const start = randomPoint(space, stream(4, 'random', 0));
    const settings = { rule: 'random-delta' as const, changes: 1, deltaStart: 0.5, trials: 24,
      objective: { members: DEFAULT_ENSEMBLE.members, race: true, raceRule: DEFAULT_ENSEMBLE.raceRule } };
    const inline = await modifyAndTest(createInlineEvaluator(job), space, { x: start, score: -Infinity }, settings, 5, 0);
    const page = await env.browser().newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(env.url());
    await page.waitForFunction(() => window.windupTest !== undefined);
    const climb = (w: number) => page.evaluate(([j, x, s, w]) => window.windupTest!.climbInWorkers(j, x, s, 5, w), [job, Array.from(start), settings, w] as const);
    const [one, two] = [await climb(1), await climb(2)];
    await page.close();
    expect(errors).toEqual([]);
    const want = { best: inline.best.score, steps: inline.steps, history: inline.history.map((h) => [h.score, h.accepted, h.steps]) };
    expect(inline.history.some((h) => h.raced)).toBe(true); // racing dropped some, so the members were read one by one
    for (const got of [one, two]) expect({ best: got.best, steps: got.steps, history: got.history }).toEqual(want);
    // The page is cross-origin isolated (vite.config.ts), so two workers abandon running trials that
    // became discarded speculation; one worker never speculates.
    expect(two.isolated).toBe(true);
    expect(one.cancelled).toBe(0);
    expect(two.cancelled).toBeGreaterThan(0);
  }, 180_000);
});
