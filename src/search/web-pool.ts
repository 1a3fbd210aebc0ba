// The Web Worker backend (browser): one worker per core less one for the UI, never more than
// hardwareConcurrency. A Web Worker that closes itself or is killed fires no event at all: the
// pool's per-task watchdog is what notices it. A running task can be cancelled only on a
// cross-origin-isolated page (protocol.ts, cancelFlag).
import type { EvalJob, EvalResult, MemberTask } from './evaluation.ts';
import { poolSize, WorkerPool, type PoolOptions, type WorkerLike } from './pool.ts';
import { cancelFlag, type FromWorker, type ToWorker } from './protocol.ts';

/** Wraps a Web Worker as the pool sees workers; an 'error' event (a load or uncaught error) is a death. */
export function wrapWebWorker<J = EvalJob, T = MemberTask, R = EvalResult>(w: Worker): WorkerLike<J, T, R> {
  const flag = cancelFlag(); // only on a cross-origin-isolated page
  if (flag) w.postMessage({ type: 'cancel-flag', flag: flag.flag });
  return {
    post: (m: ToWorker<J, T>, transfer?: ArrayBuffer[]) => w.postMessage(m, transfer ?? []),
    onMessage: (listener) => w.addEventListener('message', (e: MessageEvent<FromWorker<R>>) => listener(e.data)),
    onDeath: (listener) => w.addEventListener('error', (e) => { e.preventDefault(); listener(e.message || 'worker error'); }),
    terminate: () => w.terminate(),
    ...(flag ? { cancel: flag.cancel } : {}),
  };
}

/** The browser's cores (hardwareConcurrency), 2 if it does not say. */
export function webCores(): number {
  return typeof navigator !== 'undefined' ? navigator.hardwareConcurrency || 2 : 2;
}

export function createWebPool(job: EvalJob, workers?: number, options: PoolOptions = {}): WorkerPool {
  const spawn = () => wrapWebWorker(new Worker(new URL('./eval.worker.web.ts', import.meta.url), { type: 'module' }));
  return new WorkerPool(job, spawn, poolSize(workers, webCores(), 1), options);
}
