// The whole of a worker's logic, shared by the Web Worker and worker_threads entry points: build
// the job's state once on 'init', then answer each task. It only dispatches.
import { Evaluation, type EvalJob, type MemberTask } from './evaluation.ts';
import type { FromWorker, ToWorker } from './protocol.ts';

export function makeTaskHandler<J, T, R>(init: (job: J) => (task: T) => R, post: (m: FromWorker<R>) => void): (m: ToWorker<J, T>) => void {
  let run: ((task: T) => R) | null = null;
  return (m) => {
    try {
      if (m.type === 'init') {
        run = init(m.job);
        post({ type: 'ready' });
      } else if (m.type === 'eval') {
        if (!run) throw new Error('task before init');
        post({ type: 'result', id: m.id, result: run(m.x) });
      }
    } catch (e) {
      post({ type: 'error', id: m.type === 'eval' ? m.id : null, message: e instanceof Error ? e.message : String(e) });
    }
  };
}

/** The search's worker: keep the job's compiled Evaluation, run each (point, member) trial. */
export function makeWorkerHandler(post: (m: FromWorker) => void): (m: ToWorker) => void {
  return makeTaskHandler((job: EvalJob) => {
    const evaluation = new Evaluation(job);
    return (t: MemberTask) => evaluation.member(t.x, t.member);
  }, post);
}
