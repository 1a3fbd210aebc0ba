// The pools' watchdog and worker cap: a worker that hangs, goes silent (no event, as a Web Worker
// that closes itself) or exits quietly costs its task, never the search; a pool asked for 1000
// workers makes at most the cores; nothing is left running afterwards.
import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { MAX_WORKERS } from '../../src/limits.ts';
import type { EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { createNodePool } from '../../src/search/node-pool.ts';
import { poolSize } from '../../src/search/pool.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace, randomPoint } from '../../src/search/space.ts';
import { compile } from '../../src/sim/index.ts';
import { HANG, QUIET_EXIT, SILENT } from './fixtures/hang-marks.ts';

const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const job: EvalJob = { creature, space: { nState: 3, interpolation: 'hold', duration: 0.12, timing: 'fixed' },
  trial: { duration: 0.5, metric: 'distance', fallGuard: false } };
const space = makeSpace(compile(creature), job.space);
const points = Array.from({ length: 6 }, (_, i) => randomPoint(space, stream(5, 'random', i)));
const hangy = new URL('./fixtures/hangy.worker.mjs', import.meta.url);
const marked = (i: number, first: number) => {
  const x = Float64Array.from(points[i]);
  x[0] = first;
  return x;
};

describe('worker watchdog', () => {
  it('a hung or silent worker is killed and replaced, its trial failed with the reason; the others are bit-identical', async () => {
    const pool = createNodePool(job, { workers: 2, timeoutMs: 2000, workerUrl: hangy });
    try {
      const batch = [points[0], marked(1, HANG), points[2], marked(3, SILENT), points[4]];
      const inline = await createInlineEvaluator(job).evaluate([points[0], points[2], points[4]]);
      const r = await pool.evaluate(batch);
      expect(r[1]).toMatchObject({ failed: true, reason: 'worker timed out after 2 s', score: -Infinity });
      expect(r[3]).toMatchObject({ failed: true, reason: 'worker timed out after 2 s' });
      expect([r[0], r[2], r[4]].map((x) => [x.score, x.effort, x.failed])).toEqual(inline.map((x) => [x.score, x.effort, false]));
      expect(pool.timeouts).toBe(2);
      expect(pool.live).toBe(2); // both replaced
      const after = await pool.evaluate([points[5]]);
      expect(after[0].failed).toBe(false);
    } finally {
      await pool.close();
    }
    expect(pool.live).toBe(0);
  });

  it('a worker that exits with code 0 and no error is a death: retried once, then failed', async () => {
    const pool = createNodePool(job, { workers: 1, timeoutMs: 30_000, workerUrl: hangy });
    try {
      const r = await pool.evaluate([marked(0, QUIET_EXIT), points[1]]);
      expect(r[0]).toMatchObject({ failed: true, reason: 'worker died twice on this task (exit code 0)' });
      expect(r[1].failed).toBe(false);
      expect(pool.deaths).toBe(2);
      expect(pool.timeouts).toBe(0);
    } finally {
      await pool.close();
    }
  });

  it('a worker that never becomes ready is a start failure: the batch fails with a message', async () => {
    // The start-up watchdog shorter than loading a worker takes: every start "hangs".
    const pool = createNodePool(job, { workers: 1, startTimeoutMs: 1, workerUrl: hangy });
    const r = await pool.evaluate([points[0]]);
    expect(r[0]).toMatchObject({ failed: true, reason: 'workers fail to start (worker did not start within 0.001 s)' });
    await pool.close();
    expect(pool.live).toBe(0);
  });

  it('the search finishes and the process exits: no worker or timer is left behind', () => {
    const t0 = Date.now();
    const child = spawnSync(process.execPath, ['--import', 'tsx', 'tests/search/fixtures/hang-run.ts'], { encoding: 'utf8', timeout: 60_000 });
    expect(child.error).toBeUndefined(); // ETIMEDOUT if it never exited
    expect(child.stderr).toBe('');
    expect(child.status).toBe(0);
    const out = JSON.parse(child.stdout);
    expect(out).toEqual({ failed: [false, true, true, false], reasons: [null, 'worker timed out after 2 s', 'worker timed out after 2 s', null], live: 0 });
    console.log(`hang-run: a batch with a hung and a silent worker finished and its process exited in ${Date.now() - t0} ms`);
  });
});

describe('worker cap', () => {
  it('a pool asked for 1000 workers makes at most the cores (and MAX_WORKERS), and works', async () => {
    const cap = Math.min(availableParallelism(), MAX_WORKERS);
    const pool = createNodePool(job, { workers: 1000 });
    try {
      expect(pool.workers).toBe(cap);
      expect(pool.live).toBe(cap);
      const r = await pool.evaluate(points.slice(0, 2));
      expect(r.map((x) => x.failed)).toEqual([false, false]);
    } finally {
      await pool.close();
    }
  });

  it('poolSize: the request within [1, cores, MAX_WORKERS]; the cores less the spare by default; nonsense gives the default', () => {
    expect(poolSize(1000, 8)).toBe(8);
    expect(poolSize(1000, 500)).toBe(MAX_WORKERS);
    expect(poolSize(3, 8)).toBe(3);
    expect(poolSize(2.7, 8)).toBe(2);
    expect(poolSize(0, 8)).toBe(1);
    expect(poolSize(-5, 8)).toBe(1);
    expect(poolSize(undefined, 8)).toBe(8);
    expect(poolSize(undefined, 8, 1)).toBe(7);
    expect(poolSize(undefined, 1, 1)).toBe(1);
    expect(poolSize(NaN, 4, 1)).toBe(3);
    expect(poolSize(Infinity, 4)).toBe(4);
    expect(poolSize(2, NaN)).toBe(1);
  });
});
