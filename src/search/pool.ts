// A pool of workers, the same for Web Workers and worker_threads (each backend supplies only
// `spawn`), and for any kind of job: the search's points (WorkerPool, behind the Evaluator
// interface) and the analysis's sweep values and bifurcation columns. Each worker gets the job
// once, then one task at a time; batches from concurrent callers (independent runs) share the
// queue, which keeps every worker busy. A worker that dies is replaced and its task retried once,
// then reported failed; the rest goes on.
import { abortError, evaluateByMembers, type EvaluateOptions, type Evaluator, type Task as EvalTask } from './evaluator.ts';
import type { EvalJob, EvalResult, MemberTask } from './evaluation.ts';
import type { FromWorker, ToWorker } from './protocol.ts';

export interface WorkerLike<J = EvalJob, T = MemberTask, R = EvalResult> {
  post(message: ToWorker<J, T>, transfer?: ArrayBuffer[]): void;
  onMessage(listener: (message: FromWorker<R>) => void): void;
  /** Called once if the worker dies (crash, exit, load error), with why. */
  onDeath(listener: (why: string) => void): void;
  terminate(): void;
}

interface Task<T, R> {
  id: number;
  x: T;
  priority: number;
  attempts: number;
  done: (r: R) => void;
}

interface Slot<J, T, R> {
  worker: WorkerLike<J, T, R>;
  ready: boolean;
  task: Task<T, R> | null;
}

const MAX_START_FAILURES = 3;

export function failedResult(reason: string): EvalResult {
  return { score: -Infinity, distance: 0, effort: 0, failed: true, fell: false, reason, steps: 0 };
}

export class TaskPool<J, T, R> {
  private readonly slots: Slot<J, T, R>[] = [];
  private readonly queue: Task<T, R>[] = [];
  private nextId = 1;
  private closed = false;
  /** Workers that died and were replaced, for reports. */
  deaths = 0;
  /** Tasks that workers finished, including any whose batch was cancelled (for reports of wasted speculation). */
  completed = 0;
  /** Σ over time of the workers holding a task, in worker-seconds: with the wall time, how busy the pool was. */
  busySeconds = 0;
  private busy = 0;
  private lastChange = 0;

  private setBusy(delta: number): void {
    const now = performance.now();
    if (this.busy > 0) this.busySeconds += (this.busy * (now - this.lastChange)) / 1000;
    this.lastChange = now;
    this.busy += delta;
  }
  private startFailures = 0;
  private broken: string | null = null;

  constructor(private readonly job: J, private readonly spawn: () => WorkerLike<J, T, R>, readonly workers: number,
    private readonly failed: (reason: string, task: T) => R) {
    for (let i = 0; i < workers; i++) this.slots.push(this.start());
  }

  private start(): Slot<J, T, R> {
    const slot: Slot<J, T, R> = { worker: this.spawn(), ready: false, task: null };
    slot.worker.onMessage((m) => this.onMessage(slot, m));
    slot.worker.onDeath((why) => this.onDeath(slot, why));
    slot.worker.post({ type: 'init', job: this.job });
    return slot;
  }

  private onMessage(slot: Slot<J, T, R>, m: FromWorker<R>): void {
    if (m.type === 'ready') slot.ready = true;
    else {
      const task = slot.task;
      slot.task = null;
      if (task) {
        this.completed++;
        this.setBusy(-1);
      }
      if (task && m.type === 'result' && m.id === task.id) task.done(m.result);
      else if (task && m.type === 'error') task.done(this.failed(`error in the worker: ${m.message}`, task.x));
    }
    this.dispatch();
  }

  private onDeath(slot: Slot<J, T, R>, why: string): void {
    const i = this.slots.indexOf(slot);
    if (i < 0) return;
    this.deaths++;
    if (slot.task) this.setBusy(-1);
    // A worker that dies before it is ready will die again (a load error): after a few in a row,
    // give up rather than respawn for ever, and fail what is waiting.
    this.startFailures = slot.ready ? 0 : this.startFailures + 1;
    if (this.startFailures >= MAX_START_FAILURES) {
      this.closed = true;
      this.broken = `workers fail to start (${why})`;
      for (const s of this.slots) s.worker.terminate();
      const waiting = this.queue.splice(0);
      if (slot.task) waiting.push(slot.task);
      for (const t of waiting) t.done(this.failed(this.broken, t.x));
      return;
    }
    const task = slot.task;
    if (task) {
      task.attempts++;
      if (task.attempts <= 1) this.queue.unshift(task);
      else task.done(this.failed(`worker died twice on this task (${why})`, task.x));
    }
    if (!this.closed) this.slots[i] = this.start();
    this.dispatch();
  }

  private dispatch(): void {
    for (const slot of this.slots) {
      if (!slot.ready || slot.task || this.queue.length === 0) continue;
      const task = this.queue.shift()!;
      slot.task = task;
      this.setBusy(1);
      // The caller keeps its array; a copy is transferred.
      if (task.x instanceof Float64Array) {
        const copy = Float64Array.from(task.x) as T & Float64Array;
        slot.worker.post({ type: 'eval', id: task.id, x: copy }, [copy.buffer as ArrayBuffer]);
      } else if (isMemberTask(task.x)) {
        const copy = Float64Array.from(task.x.x);
        slot.worker.post({ type: 'eval', id: task.id, x: { x: copy, member: task.x.member } as T }, [copy.buffer as ArrayBuffer]);
      } else {
        slot.worker.post({ type: 'eval', id: task.id, x: task.x });
      }
    }
  }

  /** Runs a batch; `onTaskDone(i)` is told when task i finishes (for callers that group tasks). */
  run(xs: readonly T[], options: EvaluateOptions = {}, onTaskDone?: (index: number) => void): Promise<R[]> {
    if (this.closed) return Promise.reject(new Error(this.broken ?? 'pool is closed'));
    const { signal, onProgress } = options;
    const priority = options.priority ?? Infinity;
    if (signal?.aborted) return Promise.reject(abortError());
    return new Promise((resolve, reject) => {
      const results = new Array<R>(xs.length);
      let done = 0;
      const mine: Task<T, R>[] = xs.map((x, i) => ({ id: this.nextId++, x, priority, attempts: 0, done: (r: R) => {
        results[i] = r;
        done++;
        onTaskDone?.(i);
        onProgress?.(done, xs.length);
        if (done === xs.length) {
          signal?.removeEventListener('abort', abort);
          resolve(results);
        }
      } }));
      const abort = () => {
        // Drop this batch's queued points; points already running finish and are ignored.
        for (const t of mine) {
          const q = this.queue.indexOf(t);
          if (q >= 0) this.queue.splice(q, 1);
          t.done = () => {};
        }
        reject(abortError());
      };
      signal?.addEventListener('abort', abort, { once: true });
      if (xs.length === 0) resolve([]);
      // Lowest priority first, first come first within a priority: a speculative climb's next trial
      // goes ahead of the trials after it.
      let at = this.queue.length;
      while (at > 0 && this.queue[at - 1].priority > priority) at--;
      this.queue.splice(at, 0, ...mine);
      this.dispatch();
    });
  }

  async close(): Promise<void> {
    this.closed = true;
    for (const slot of this.slots) slot.worker.terminate();
    this.slots.length = 0;
  }
}

function isMemberTask(x: unknown): x is MemberTask {
  return typeof x === 'object' && x !== null && (x as MemberTask).x instanceof Float64Array && typeof (x as MemberTask).member === 'number';
}

/** The search's pool: points (split into their members, one trial per task) in, scores out. */
export class WorkerPool extends TaskPool<EvalJob, MemberTask, EvalResult> implements Evaluator {
  constructor(private readonly evalJob: EvalJob, spawn: () => WorkerLike, workers: number) {
    super(evalJob, spawn, workers, failedResult);
  }

  evaluate(tasks: readonly EvalTask[], options: EvaluateOptions = {}): Promise<EvalResult[]> {
    return evaluateByMembers(this.evalJob, tasks, options, (ms, o, onDone) => this.run(ms, { signal: o.signal, priority: o.priority }, onDone));
  }
}
