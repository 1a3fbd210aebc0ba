// The Web Worker pool's watchdog in Chromium: a worker that closes itself (self.close()) fires no
// event at all, so only the per-task timeout can notice it. The batch must still finish, that one
// trial failed with the reason, every other trial bit-identical to Node's, and every worker closed
// with the pool.
import type { Worker as PageWorker } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import type { EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace, randomPoint } from '../../src/search/space.ts';
import { compile } from '../../src/sim/index.ts';
import { openApp } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
// 20-s trials (~70 ms each on a free core, 24 of them over 2 workers): the batch is still running
// when the worker closes itself 300 ms in, however fast the machine (4-s trials were over first).
const job: EvalJob = { creature, space: { nState: 3, interpolation: 'hold', duration: 0.12, timing: 'fixed' },
  trial: { duration: 20, metric: 'distance', fallGuard: false } };
const space = makeSpace(compile(creature), job.space);
const points = Array.from({ length: 24 }, (_, i) => Array.from(randomPoint(space, stream(11, 'random', i))));

describe('Web Worker pool watchdog', () => {
  it('a worker that calls self.close() mid-batch costs one trial (timed out), not the batch', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const workers: { w: PageWorker; closed: boolean }[] = [];
      page.on('worker', (w) => {
        if (!/eval\.worker/.test(w.url())) return;
        const seen = { w, closed: false };
        workers.push(seen);
        w.on('close', () => (seen.closed = true));
      });
      await page.evaluate(([j, p]) => {
        (window as unknown as { run: unknown }).run = window.windupTest!.evaluateInWorkers(j, p, 2, { timeoutMs: 3000 });
      }, [job, points] as const);
      await expect.poll(() => workers.length).toBeGreaterThanOrEqual(2);
      // Runs between two of its tasks (a worker's event loop is busy during one), then closes it
      // a moment later: the next task sent to it is never answered, and nothing says so.
      await workers[0].w.evaluate(() => { setTimeout(() => self.close(), 300); });
      const r = await page.evaluate(() => (window as unknown as { run: Promise<import('../../src/search/evaluation.ts').EvalResult[]> }).run);

      const failed = r.flatMap((x, i) => (x.failed ? [i] : []));
      expect(failed.length).toBe(1);
      expect(r[failed[0]].reason).toBe('worker timed out after 3 s');
      const inline = await createInlineEvaluator(job).evaluate(points.map((p) => Float64Array.from(p)));
      for (let i = 0; i < points.length; i++) if (i !== failed[0]) expect([r[i].score, r[i].effort]).toEqual([inline[i].score, inline[i].effort]);
      // (A replacement is started at the timeout; if the batch ends then, the pool closes it at
      // once, sometimes before the browser reports it: 2 or 3 workers are seen.)
      await expect.poll(() => workers.filter((x) => !x.closed).length, { timeout: 10_000 }).toBe(0);
      console.log(`Web pool: trial ${failed[0]} of ${points.length} failed (${r[failed[0]].reason}), the other ${points.length - 1} equal Node's; ${workers.length} workers started, all closed`);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);
});
