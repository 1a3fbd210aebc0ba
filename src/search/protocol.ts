// Messages between an evaluator pool and its workers: discriminated unions on `type`, with ids.
// The job (creature file and settings) is sent once per worker; the search's tasks are (point,
// member) pairs, the point a transferred Float64Array buffer; each reply carries its task's id.
import type { EvalJob, EvalResult, MemberTask } from './evaluation.ts';

export type ToWorker<J = EvalJob, T = MemberTask> =
  | { type: 'cancel-flag'; flag: SharedArrayBuffer } // sent before 'init' where memory can be shared: cancelFlag
  | { type: 'init'; job: J }
  | { type: 'eval'; id: number; x: T };

export type FromWorker<R = EvalResult> =
  | { type: 'ready' }
  | { type: 'result'; id: number; result: R }
  | { type: 'cancelled'; id: number; steps: number } // abandoned on the pool's request after `steps` steps
  | { type: 'error'; id: number | null; message: string };

/**
 * Cancelling a running task: a worker busy with a trial reads no messages, so the pool writes the
 * id of the task to abandon into an Int32Array shared with the worker, which the trial polls
 * (every 256 steps). Ids only grow, so a stale id never matches the task in hand. Needs shared
 * memory: always in Node, in a browser only on a cross-origin-isolated page (COOP + COEP headers,
 * vite.config.ts); elsewhere there is no flag and a discarded task runs to its end, ignored.
 */
export function cancelFlag(): { flag: SharedArrayBuffer; cancel: (id: number) => void } | null {
  if (typeof SharedArrayBuffer !== 'function' || (globalThis as { crossOriginIsolated?: boolean }).crossOriginIsolated === false) return null;
  const flag = new SharedArrayBuffer(4);
  const view = new Int32Array(flag);
  return { flag, cancel: (id) => Atomics.store(view, 0, id) };
}
