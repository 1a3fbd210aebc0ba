// Messages between an evaluator pool and its workers: discriminated unions on `type`, with ids.
// The job (creature file and settings) is sent once per worker; the search's tasks are (point,
// member) pairs, the point a transferred Float64Array buffer; each reply carries its task's id.
import type { EvalJob, EvalResult, MemberTask } from './evaluation.ts';

export type ToWorker<J = EvalJob, T = MemberTask> =
  | { type: 'init'; job: J }
  | { type: 'eval'; id: number; x: T };

export type FromWorker<R = EvalResult> =
  | { type: 'ready' }
  | { type: 'result'; id: number; result: R }
  | { type: 'error'; id: number | null; message: string };
