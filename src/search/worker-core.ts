// The whole of a worker's logic, shared by the Web Worker and worker_threads entry points: build
// the job's state once on 'init', then answer each task. It only dispatches. A search task polls
// the shared cancel flag, if the pool sent one, and is answered 'cancelled' when it was abandoned.
import { Evaluation, type EvalJob, type MemberTask } from './evaluation.ts';
import type { FromWorker, ToWorker } from './protocol.ts';
import { TrialCancelled } from '../sim/trial.ts';

export function makeTaskHandler<J, T, R>(init: (job: J) => (task: T, stop?: () => boolean) => R, post: (m: FromWorker<R>) => void): (m: ToWorker<J, T>) => void {
  let run: ((task: T, stop?: () => boolean) => R) | null = null;
  let flag: Int32Array | null = null; // the id of a task the pool wants abandoned (protocol.ts, cancelFlag)
  return (m) => {
    try {
      if (m.type === 'cancel-flag') flag = new Int32Array(m.flag);
      else if (m.type === 'init') {
        run = init(m.job);
        post({ type: 'ready' });
      } else if (m.type === 'eval') {
        if (!run) throw new Error('task before init');
        const f = flag, id = m.id;
        post({ type: 'result', id, result: run(m.x, f ? () => Atomics.load(f, 0) === id : undefined) });
      }
    } catch (e) {
      if (e instanceof TrialCancelled && m.type === 'eval') {
        post({ type: 'cancelled', id: m.id, steps: e.steps });
        return;
      }
      post({ type: 'error', id: m.type === 'eval' ? m.id : null, message: e instanceof Error ? e.message : String(e) });
    }
  };
}

/** The search's worker: keep the job's compiled Evaluation, run each (point, member) trial. */
export function makeWorkerHandler(post: (m: FromWorker) => void): (m: ToWorker) => void {
  return makeTaskHandler((job: EvalJob) => {
    const evaluation = new Evaluation(job);
    return (t: MemberTask, stop?: () => boolean) => evaluation.member(t.x, t.member, stop);
  }, post);
}
