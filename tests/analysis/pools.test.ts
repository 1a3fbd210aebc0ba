import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { inlineAnalysis } from '../../src/analysis/analysis-pools.ts';
import { createNodeAnalysisPool } from '../../src/analysis/node-analysis-pool.ts';
import type { AnalysisJob } from '../../src/analysis/analysis-job.ts';
import { MAX_WORKERS } from '../../src/limits.ts';
import { HANG, SILENT } from '../search/fixtures/hang-marks.ts';

const files = {
  creature: JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8')),
  gait: JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8')),
};

describe('analysis in worker_threads', () => {
  it('bifurcation columns and sweep rows are bit-identical to the in-thread ones', async () => {
    const jobs: AnalysisJob[] = [
      { kind: 'bifurcation', files, path: 'period', options: { cycles: 12, transient: 6, variable: 'upper.y' } },
      { kind: 'sweep', files, path: 'joints.A2.actuator.kp', options: { duration: 0.5 } },
    ];
    const values = [[0.3, 0.36, 0.42], [0.06, 0.08, -1]];
    for (const [i, job] of jobs.entries()) {
      const inline = await inlineAnalysis(job).run(values[i]);
      const pool = createNodeAnalysisPool(job, 2);
      try {
        const pooled = await pool.run(values[i]);
        expect(pooled).toEqual(inline);
      } finally {
        await pool.close();
      }
    }
  });
});

describe('analysis pool watchdog', () => {
  it('a value whose worker hangs or goes silent is a failed row with the reason; the other rows are bit-identical; nothing is left running', async () => {
    const job: AnalysisJob = { kind: 'sweep', files, path: 'joints.A2.actuator.kp', options: { duration: 0.5 } };
    const inline = await inlineAnalysis(job).run([0.06, 0.08]);
    const pool = createNodeAnalysisPool(job, 2, { timeoutMs: 2000, workerUrl: new URL('../search/fixtures/hangy.worker.mjs', import.meta.url) });
    let rows;
    try {
      rows = await pool.run([0.06, HANG, SILENT, 0.08]);
    } finally {
      await pool.close();
    }
    expect(rows[1]).toMatchObject({ value: HANG, status: 'failed', reason: 'worker timed out after 2 s' });
    expect(rows[2]).toMatchObject({ value: SILENT, status: 'failed', reason: 'worker timed out after 2 s' });
    expect([rows[0], rows[3]]).toEqual(inline);
    expect(pool.timeouts).toBe(2);
    expect(pool.live).toBe(0);
  });

  it('a pool asked for 1000 workers makes at most the cores', async () => {
    const pool = createNodeAnalysisPool({ kind: 'sweep', files, path: 'joints.A2.actuator.kp', options: { duration: 0.2 } }, 1000);
    try {
      expect(pool.workers).toBe(Math.min(availableParallelism(), MAX_WORKERS));
      expect(((await pool.run([0.06]))[0] as { status: string }).status).not.toBe('failed');
    } finally {
      await pool.close();
    }
  });
});
