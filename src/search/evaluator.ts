// One interface for scoring batches, whatever runs them: in this thread (tests, the fallback), a
// pool of Web Workers (browser) or of worker_threads (Node). Optimisers only see this. A task is a
// whole point (its objective: one trial, or the mean over the ensemble's members) or one member of
// a point (one trial, for racing); backends split whole points into members so that an ensemble's
// members run in parallel, and combine them with the same function (`combineMembers`) in member
// order, so every backend returns bit-identical numbers.
import { combineMembers, Evaluation, memberCount, type EvalJob, type EvalResult, type MemberTask } from './evaluation.ts';

export interface EvaluateOptions {
  signal?: AbortSignal; // cancels the batch: the promise rejects with an AbortError
  onProgress?: (done: number, total: number) => void; // in tasks as given (whole points count once)
  priority?: number; // pools run queued tasks lowest priority first (ties and unset: first come); never changes a result
}

export type Task = Float64Array | MemberTask;

export interface Evaluator {
  readonly workers: number; // trials run at once
  evaluate(tasks: readonly Task[], options?: EvaluateOptions): Promise<EvalResult[]>;
  close(): Promise<void>;
}

export function abortError(): Error {
  const e = new Error('cancelled');
  e.name = 'AbortError';
  return e;
}

/**
 * Runs `tasks` as member trials through `runMembers` (one batch, so they share the workers) and
 * folds each whole point's members back into its objective. Progress counts given tasks.
 */
export async function evaluateByMembers(job: EvalJob, tasks: readonly Task[], options: EvaluateOptions,
  runMembers: (ms: MemberTask[], options: EvaluateOptions, onDone: (index: number) => void) => Promise<EvalResult[]>): Promise<EvalResult[]> {
  const n = memberCount(job.trial);
  const flat: MemberTask[] = [];
  const owner: number[] = []; // flat index → task index
  for (let i = 0; i < tasks.length; i++) {
    const t = tasks[i];
    if (t instanceof Float64Array) for (let k = 0; k < n; k++) { flat.push({ x: t, member: k }); owner.push(i); }
    else { flat.push(t); owner.push(i); }
  }
  const left = tasks.map((t) => (t instanceof Float64Array ? n : 1));
  let done = 0;
  const onProgress = options.onProgress;
  const rs = await runMembers(flat, options, (index) => {
    if (--left[owner[index]] === 0) onProgress?.(++done, tasks.length);
  });
  const out: EvalResult[] = [];
  let j = 0;
  for (const t of tasks) {
    if (t instanceof Float64Array) { out.push(combineMembers(rs.slice(j, j + n), n)); j += n; }
    else out.push(rs[j++]);
  }
  return out;
}

/** Scores tasks one after the other in the calling thread. */
export function createInlineEvaluator(job: EvalJob): Evaluator {
  const evaluation = new Evaluation(job);
  return {
    workers: 1,
    evaluate(tasks, options = {}) {
      return evaluateByMembers(job, tasks, options, async (ms, o, onDone) => {
        const out: EvalResult[] = [];
        for (const m of ms) {
          if (o.signal?.aborted) throw abortError();
          out.push(evaluation.member(m.x, m.member));
          onDone(out.length - 1);
        }
        return out;
      });
    },
    async close() {},
  };
}
