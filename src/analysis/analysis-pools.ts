// Pools of analysis workers: worker_threads for the CLI, Web Workers for the app. A bifurcation
// diagram of hundreds of values, or a sweep, runs its values in parallel with progress and cancel.
// The same watchdog and worker cap as the search's pools (src/search/pool.ts).
import { poolSize, TaskPool, type PoolOptions } from '../search/pool.ts';
import { webCores, wrapWebWorker } from '../search/web-pool.ts';
import { analysisRunner, failedAnalysis, type AnalysisJob, type AnalysisResult } from './analysis-job.ts';

export type AnalysisPool = TaskPool<AnalysisJob, number, AnalysisResult>;

/** In this thread, behind the same interface (tests, fallback). */
export function inlineAnalysis(job: AnalysisJob): { run(values: readonly number[], o?: { onProgress?: (d: number, t: number) => void }): Promise<AnalysisResult[]>; close(): Promise<void> } {
  const run = analysisRunner(job);
  return {
    async run(values, o = {}) {
      return values.map((v, i) => {
        const r = run(v);
        o.onProgress?.(i + 1, values.length);
        return r;
      });
    },
    async close() {},
  };
}

export function createWebAnalysisPool(job: AnalysisJob, workers?: number, options: PoolOptions = {}): AnalysisPool {
  const spawn = () => wrapWebWorker<AnalysisJob, number, AnalysisResult>(new Worker(new URL('./analysis.worker.web.ts', import.meta.url), { type: 'module' }));
  return new TaskPool(job, spawn, poolSize(workers, webCores(), 1), failedAnalysis(job), options);
}
