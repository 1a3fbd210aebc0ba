// A WorkerPool whose workers run in this thread on a virtual clock: a task takes as long as the steps
// it simulates (one step = one time unit), so the pool's own scheduling (its queue, priorities and
// dispatch, and the optimiser's speculation above it) is timed exactly, with perfect cores and no
// message latency. On a shared, noisy machine this is the figure a wall clock cannot give: the
// speed-up the scheduling itself allows. Results are the real ones (each task is simulated when it
// is handed out), so a run is bit-identical to any other backend's.
import { Evaluation, type EvalJob, type EvalResult, type MemberTask } from '../src/search/evaluation.ts';
import { WorkerPool, type WorkerLike } from '../src/search/pool.ts';
import type { FromWorker, ToWorker } from '../src/search/protocol.ts';
import { STOP_POLL_STEPS } from '../src/sim/trial.ts';

interface Delivery { at: number; seq: number; send: () => void }

export class VirtualClock {
  now = 0;
  private due: Delivery[] = [];
  private seq = 0;

  schedule(after: number, send: () => void): Delivery {
    const d = { at: this.now + after, seq: this.seq++, send };
    this.due.push(d);
    return d;
  }

  /** Takes back a delivery not yet made: false if it was made. */
  unschedule(d: Delivery): boolean {
    const i = this.due.indexOf(d);
    if (i >= 0) this.due.splice(i, 1);
    return i >= 0;
  }

  /** Runs deliveries in time order (ties in the order they were scheduled) until `done` settles. */
  async drive<T>(done: Promise<T>): Promise<T> {
    let settled = false;
    const out = done.finally(() => { settled = true; });
    for (;;) {
      await quiet(); // every promise callback and the pool's deferred dispatch ran
      if (settled) return out;
      if (this.due.length === 0) throw new Error('virtual pool: nothing running and the run not finished');
      let k = 0;
      for (let i = 1; i < this.due.length; i++) {
        const a = this.due[i], b = this.due[k];
        if (a.at < b.at || (a.at === b.at && a.seq < b.seq)) k = i;
      }
      const [d] = this.due.splice(k, 1);
      this.now = d.at;
      d.send();
    }
  }
}

/** A few turns of the event loop: the pool hands a freed worker out one setImmediate after a result. */
async function quiet(): Promise<void> {
  for (let i = 0; i < 4; i++) await new Promise<void>((r) => setImmediate(r));
}

/** Told of every task a virtual worker runs, when it starts (accounting in benchmarks). */
export type TaskSeen = (task: MemberTask, r: EvalResult, startedAt: number) => void;

/** How a virtual worker answers a cancellation: `poll` time units between its looks at the flag (0: none, the task runs to its end). */
export interface VirtualCancel { poll: number }

function virtualWorker(clock: VirtualClock, costOf: (r: EvalResult) => number, seen?: TaskSeen, cancel?: VirtualCancel): WorkerLike {
  let listener: ((m: FromWorker) => void) | null = null;
  let evaluation: Evaluation | null = null;
  let dead = false;
  let running: { id: number; startedAt: number; cost: number; delivery: Delivery } | null = null;
  const send = (m: FromWorker) => () => { if (!dead) { if (m.type !== 'ready') running = null; listener?.(m); } };
  return {
    post(m: ToWorker) {
      if (m.type === 'init') {
        evaluation = new Evaluation(m.job);
        clock.schedule(0, send({ type: 'ready' }));
      } else if (m.type === 'eval') {
        const r = evaluation!.member((m.x as MemberTask).x, (m.x as MemberTask).member);
        seen?.(m.x as MemberTask, r, clock.now);
        const cost = costOf(r);
        running = { id: m.id, startedAt: clock.now, cost, delivery: clock.schedule(cost, send({ type: 'result', id: m.id, result: r })) };
      }
    },
    ...(cancel && cancel.poll > 0 ? {
      cancel(id: number) {
        if (!running || running.id !== id) return;
        // The trial looks at the flag every `poll` units of its run: it stops at the next look.
        const ran = clock.now - running.startedAt;
        const at = Math.ceil(ran / cancel.poll) * cancel.poll;
        if (at >= running.cost || !clock.unschedule(running.delivery)) return; // it finishes first
        running.delivery = clock.schedule(at - ran, send({ type: 'cancelled', id, steps: at }));
      },
    } : {}),
    onMessage(l) { listener = l; },
    onDeath() {},
    terminate() { dead = true; },
  };
}

/**
 * A pool of `workers` virtual workers; a task's duration is its steps unless `costOf` says
 * otherwise. By default a running task can be cancelled, stopping at the next of its polls, as
 * real workers do (runTrial's `stop`, every STOP_POLL_STEPS steps); `{ poll: 0 }` is a backend
 * that cannot (a page that is not cross-origin isolated).
 */
export function createVirtualPool(job: EvalJob, workers: number, costOf: (r: EvalResult) => number = (r) => r.steps,
  seen?: TaskSeen, cancel: VirtualCancel = { poll: STOP_POLL_STEPS }): { pool: WorkerPool; clock: VirtualClock } {
  const clock = new VirtualClock();
  // Watchdogs are real timers; virtual runs finish long before the default minutes.
  return { pool: new WorkerPool(job, () => virtualWorker(clock, costOf, seen, cancel), workers), clock };
}
