// The worker_threads backend (Node: the CLI, benchmarks, tests): one worker per core by default,
// never more than the cores. Workers run the TypeScript sources through tsx (registered by the
// .mjs bootstrap), the same loader the CLI runs under.
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import type { EvalJob } from './evaluation.ts';
import { poolSize, WorkerPool, type PoolOptions, type WorkerLike } from './pool.ts';
import { cancelFlag, type FromWorker } from './protocol.ts';

const DEFAULT_WORKER = new URL('./eval.worker.node.mjs', import.meta.url);

export interface NodePoolOptions extends PoolOptions {
  workers?: number;
  /** Another worker entry (tests: workers that crash or hang on purpose). */
  workerUrl?: URL;
  /** false: running tasks are never cancelled, they run to their end, ignored (benchmarks: what cancelling buys). */
  cancel?: boolean;
}

export function createNodePool(job: EvalJob, options: NodePoolOptions = {}): WorkerPool {
  const url = options.workerUrl ?? DEFAULT_WORKER;
  return new WorkerPool(job, () => spawnNodeWorker(url, options.cancel ?? true), poolSize(options.workers, availableParallelism()), options);
}

/** A worker_thread running `url` (a .mjs bootstrap that registers tsx), as the pool sees workers.
 *  Any exit the pool did not ask for is a death, with or without an error event before it. */
export function spawnNodeWorker<J, T, R>(url: URL, cancellable = true): WorkerLike<J, T, R> {
  const w = new Worker(url);
  const flag = cancellable ? cancelFlag() : null; // shared memory is always there in Node
  if (flag) w.postMessage({ type: 'cancel-flag', flag: flag.flag });
  let dead = false;
  const die = (listener: (why: string) => void) => (why: string) => {
    if (dead) return;
    dead = true;
    listener(why);
  };
  return {
    post: (m, transfer) => w.postMessage(m, transfer),
    onMessage: (listener) => w.on('message', (m: FromWorker<R>) => listener(m)),
    onDeath: (listener) => {
      const d = die(listener);
      w.on('error', (e) => d(e.message));
      w.on('exit', (code) => d(`exit code ${code}`));
    },
    terminate: () => {
      dead = true;
      void w.terminate();
    },
    ...(flag ? { cancel: flag.cancel } : {}),
  };
}
