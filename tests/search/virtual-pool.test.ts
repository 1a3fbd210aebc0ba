import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { DEFAULT_ENSEMBLE, type EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { modifyAndTest, type ModifySettings } from '../../src/search/modify-and-test.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace, randomPoint } from '../../src/search/space.ts';
import { compile } from '../../src/sim/index.ts';
import { createVirtualPool } from '../../bench/virtual-pool.ts';

const luxo = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const spaceSpec = { nState: 3, interpolation: 'hold' as const, duration: 0.12, timing: 'fixed' as const };
const space = makeSpace(compile(luxo), spaceSpec);
const job: EvalJob = { creature: luxo, space: spaceSpec, trial: { duration: 0.6, metric: 'distance', fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, seed: 7 } } };
const start = { x: randomPoint(space, stream(4, 'random', 0)), score: 0 };
const s: ModifySettings = { rule: 'random-delta', changes: 1, deltaStart: 0.5, trials: 24, objective: { members: DEFAULT_ENSEMBLE.members, race: true, raceRule: 'pooled' } };

async function virtualRun(workers: number, cancel?: { poll: number }) {
  const { pool, clock } = createVirtualPool(job, workers, undefined, undefined, cancel);
  try {
    const run = await clock.drive(modifyAndTest(pool, space, start, s, 5, 0));
    return { run, makespan: clock.now, stepsRun: pool.stepsRun, cancelled: pool.cancelled };
  } finally {
    await pool.close();
  }
}

describe('the virtual-clock pool (bench: the speed-up the scheduling allows on perfect cores)', () => {
  it('gives the real results; one worker is busy the whole time; two are never faster than half the work, and cancelling running trials saves work', async () => {
    const ref = await modifyAndTest(createInlineEvaluator(job), space, start, s, 5, 0);
    const one = await virtualRun(1), two = await virtualRun(2), uncancelled = await virtualRun(2, { poll: 0 });
    for (const v of [one, two, uncancelled]) {
      expect(v.run.history).toEqual(ref.history);
      expect(v.run.best).toEqual(ref.best);
      expect(v.run.steps).toBe(ref.steps);
    }
    expect(one.makespan).toBe(ref.steps); // one worker: nothing discarded, never idle
    expect(one.stepsRun).toBe(ref.steps);
    expect(two.stepsRun).toBeGreaterThanOrEqual(ref.steps); // speculation and members run past a drop
    expect(2 * two.makespan).toBeGreaterThanOrEqual(two.stepsRun); // two workers cannot do more than their time allows
    expect(two.makespan).toBeLessThan(one.makespan);
    expect((await virtualRun(2)).makespan).toBe(two.makespan); // the clock is deterministic
    // Workers that can abandon a running trial (discarded speculation, members past a drop) do less.
    expect(uncancelled.cancelled).toBe(0);
    expect(two.cancelled).toBeGreaterThan(0);
    expect(two.stepsRun).toBeLessThan(uncancelled.stepsRun);
  }, 120_000);
});
