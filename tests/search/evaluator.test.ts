import { afterAll, describe, expect, it } from 'vitest';
import { readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { compile } from '../../src/sim/index.ts';
import type { EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { createNodePool } from '../../src/search/node-pool.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace, randomPoint } from '../../src/search/space.ts';

const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const job: EvalJob = { creature, space: { nState: 3, interpolation: 'hold', duration: 0.12, timing: 'fixed' },
  trial: { duration: 1, metric: 'distance', fallGuard: false } };
const space = makeSpace(compile(creature), job.space);
const points = Array.from({ length: 12 }, (_, i) => randomPoint(space, stream(9, 'random', i)));
const flag = path.join(os.tmpdir(), `windup-crash-once-${process.pid}`);
afterAll(() => rmSync(flag, { force: true }));

describe('evaluator backends', () => {
  it('in-thread and worker_threads (1 and 2 workers) give bit-identical scores', async () => {
    const inline = await createInlineEvaluator(job).evaluate(points);
    for (const workers of [1, 2]) {
      const pool = createNodePool(job, { workers });
      try {
        const pooled = await pool.evaluate(points);
        expect(pooled.map((r) => r.score)).toEqual(inline.map((r) => r.score));
        expect(pooled.map((r) => r.effort)).toEqual(inline.map((r) => r.effort));
      } finally {
        await pool.close();
      }
    }
    // The caller's arrays are untouched by the transfer to workers.
    expect(points[0].length).toBe(space.size);
  });

  it('reports progress and can be cancelled', async () => {
    const pool = createNodePool(job, { workers: 2 });
    try {
      const seen: number[] = [];
      await pool.evaluate(points.slice(0, 4), { onProgress: (done) => seen.push(done) });
      expect(seen).toEqual([1, 2, 3, 4]);
      const controller = new AbortController();
      const p = pool.evaluate(points, { signal: controller.signal, onProgress: (done) => done === 2 && controller.abort() });
      await expect(p).rejects.toThrow('cancelled');
      // The pool still works after a cancelled batch.
      const again = await pool.evaluate(points.slice(0, 2));
      expect(again).toHaveLength(2);
    } finally {
      await pool.close();
    }
  });

  it('a cancelled batch stops its running trial at its next poll: the worker is free at once, and the next results are unchanged', async () => {
    const long: EvalJob = { ...job, trial: { ...job.trial, duration: 300 } }; // 3 M steps: about a second or more of work
    const pool = createNodePool(long, { workers: 1 });
    try {
      // Cancel 0.3 s after asking: a task still queued (the worker starting up) is only dropped, so try again.
      for (let attempt = 0; attempt < 10 && pool.cancelled === 0; attempt++) {
        const controller = new AbortController();
        const p = pool.evaluate([{ x: points[0], member: 0 }], { signal: controller.signal });
        await new Promise((r) => setTimeout(r, 300));
        controller.abort();
        await expect(p).rejects.toThrow('cancelled');
        for (let k = 0; k < 100 && pool.completed === 0; k++) await new Promise((r) => setTimeout(r, 20)); // the worker's answer, if it had the task
      }
      expect(pool.cancelled).toBe(1);
      const ran = pool.stepsRun; // the abandoned trial's steps
      expect(ran).toBeGreaterThan(0);
      expect(ran).toBeLessThan(3_000_000);
      expect(ran % 256).toBe(0); // it stopped at a poll
      const [next] = await pool.evaluate([{ x: points[2], member: 0 }]);
      expect(next).toEqual((await createInlineEvaluator(long).evaluate([{ x: points[2], member: 0 }]))[0]);
    } finally {
      await pool.close();
    }
  }, 120_000);

  it('a worker that dies is replaced and its trial retried once; one that always dies is reported failed; the rest go on', async () => {
    process.env.WINDUP_CRASH_ONCE_FLAG = flag;
    rmSync(flag, { force: true });
    const pool = createNodePool(job, { workers: 2, workerUrl: new URL('./fixtures/crashy.worker.mjs', import.meta.url) });
    try {
      const once = Float64Array.from(points[1]);
      once[0] = -1002;
      const always = Float64Array.from(points[2]);
      always[0] = -1001;
      const batch = [points[0], once, always, points[3], points[4]];
      const inline = await createInlineEvaluator(job).evaluate(batch.map((x, i) => (i === 2 ? points[0] : x)));
      const r = await pool.evaluate(batch);
      expect(r[1].failed).toBe(false); // retried on a fresh worker
      expect(r[1].score).toBe(inline[1].score);
      expect(r[2].failed).toBe(true);
      expect(r[2].reason).toMatch(/worker died twice/);
      for (const i of [0, 3, 4]) expect(r[i].score).toBe(inline[i].score);
      expect(pool.deaths).toBe(3);
      const after = await pool.evaluate([points[5]]);
      expect(after[0].failed).toBe(false);
    } finally {
      await pool.close();
    }
  });

  it('workers that cannot start fail the batch with a message instead of hanging', async () => {
    const pool = createNodePool(job, { workers: 1, workerUrl: new URL('./fixtures/missing.worker.mjs', import.meta.url) });
    const r = await pool.evaluate([points[0]]);
    expect(r[0].failed).toBe(true);
    expect(r[0].reason).toMatch(/workers fail to start/);
    await pool.close();
  });
});
