// worker_threads pool for analysis tasks (the CLI): one worker per core by default, never more.
import { availableParallelism } from 'node:os';
import { spawnNodeWorker } from '../search/node-pool.ts';
import { poolSize, TaskPool, type PoolOptions } from '../search/pool.ts';
import { failedAnalysis, type AnalysisJob, type AnalysisResult } from './analysis-job.ts';

const WORKER = new URL('./analysis.worker.node.mjs', import.meta.url);

export function createNodeAnalysisPool(job: AnalysisJob, workers?: number, options: PoolOptions & { workerUrl?: URL } = {}): TaskPool<AnalysisJob, number, AnalysisResult> {
  const url = options.workerUrl ?? WORKER;
  return new TaskPool(job, () => spawnNodeWorker<AnalysisJob, number, AnalysisResult>(url), poolSize(workers, availableParallelism()), failedAnalysis(job), options);
}
