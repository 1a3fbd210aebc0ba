// A pool of workers, the same for Web Workers and worker_threads (each backend supplies only
// `spawn`), and for any kind of job: the search's points (WorkerPool, behind the Evaluator
// interface) and the analysis's sweep values and bifurcation columns. Each worker gets the job
// once, then one task at a time; batches from concurrent callers (independent runs) share the
// queue, which keeps every worker busy. A worker that dies is replaced and its task retried once,
// then reported failed; the rest goes on. Every task has a watchdog: a worker that has not answered
// in `timeoutMs` is killed and replaced and its task reported failed (not retried: a hang on an
// input hangs again). It is the only way to see a Web Worker that went silent (self.close() or a
// crash fires no event), and it ends a trial that never finishes.
import { MAX_WORKERS, WORKER_START_TIMEOUT_MS, WORKER_TASK_TIMEOUT_MS } from '../limits.ts';
import { abortError, evaluateByMembers, type EvaluateOptions, type Evaluator, type Task as EvalTask } from './evaluator.ts';
import type { EvalJob, EvalResult, MemberTask } from './evaluation.ts';
import type { FromWorker, ToWorker } from './protocol.ts';

export interface WorkerLike<J = EvalJob, T = MemberTask, R = EvalResult> {
  post(message: ToWorker<J, T>, transfer?: ArrayBuffer[]): void;
  onMessage(listener: (message: FromWorker<R>) => void): void;
  /** Called once if the worker dies (crash, exit, load error), with why. */
  onDeath(listener: (why: string) => void): void;
  terminate(): void;
  /**
   * Asks the worker to abandon task `id` if it is still running it (a discarded speculation): it
   * answers 'cancelled' or, if it finished first, the result. A backend that cannot reach a busy
   * worker leaves this out and the task runs to its end, ignored; results are the same either way.
   */
  cancel?(id: number): void;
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
  /** The watchdog of the task in hand, or of the start-up (until 'ready'). */
  timer: ReturnType<typeof setTimeout> | null;
}

export interface PoolOptions {
  /** ms a worker may take over one task before it is taken as hung. */
  timeoutMs?: number;
  /** ms a worker may take to load and build the job ('ready'). */
  startTimeoutMs?: number;
}

/**
 * Workers a pool makes: the request (by default the cores less `spare`, kept for the UI), never
 * more than the cores or MAX_WORKERS, never fewer than 1 — `--workers 1000` or a crafted share
 * link gets the machine's cores, not 1000 threads.
 */
export function poolSize(requested: number | undefined, cores: number, spare = 0): number {
  const c = Number.isFinite(cores) && cores >= 1 ? Math.floor(cores) : 1;
  const want = requested !== undefined && Number.isFinite(requested) ? Math.floor(requested) : c - spare;
  return Math.max(1, Math.min(want, c, MAX_WORKERS));
}

const seconds = (ms: number) => `${Number((ms / 1000).toPrecision(3))} s`;
/** A delay setTimeout honours: above 2³¹ − 1 ms it would fire at once, NaN means 0. */
const timerMs = (ms: number) => (Number.isFinite(ms) ? Math.min(Math.max(1, ms), 2 ** 31 - 1) : 2 ** 31 - 1);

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

  /** Running tasks abandoned on request (their batch was cancelled) before they finished. */
  cancelled = 0;

  /** Every result a worker returns, whether or not its batch is still wanted (accounting only). */
  protected resultSeen(_r: R): void {}
  /** Steps a worker ran of a task it then abandoned (accounting only). */
  protected cancelledSeen(_steps: number): void {}

  private setBusy(delta: number): void {
    const now = performance.now();
    if (this.busy > 0) this.busySeconds += (this.busy * (now - this.lastChange)) / 1000;
    this.lastChange = now;
    this.busy += delta;
  }
  private startFailures = 0;
  private broken: string | null = null;
  private readonly timeoutMs: number;
  private readonly startTimeoutMs: number;
  /** Workers that were killed for not answering in time (counted in `deaths` too). */
  timeouts = 0;
  /** Workers made by this pool and not yet terminated or dead: 0 after close(). */
  live = 0;
  /** Workers the pool keeps (the request, capped). */
  readonly workers: number;

  constructor(private readonly job: J, private readonly spawn: () => WorkerLike<J, T, R>, workers: number,
    private readonly failed: (reason: string, task: T) => R, options: PoolOptions = {}) {
    this.workers = Number.isFinite(workers) ? poolSize(workers, MAX_WORKERS) : 1; // the backends cap it at the cores
    this.timeoutMs = timerMs(options.timeoutMs ?? WORKER_TASK_TIMEOUT_MS);
    this.startTimeoutMs = timerMs(options.startTimeoutMs ?? WORKER_START_TIMEOUT_MS);
    for (let i = 0; i < this.workers; i++) this.slots.push(this.start());
  }

  private start(): Slot<J, T, R> {
    const slot: Slot<J, T, R> = { worker: this.spawn(), ready: false, task: null, timer: null };
    this.live++;
    slot.worker.onMessage((m) => this.onMessage(slot, m));
    slot.worker.onDeath((why) => this.onDeath(slot, why));
    slot.worker.post({ type: 'init', job: this.job });
    this.watch(slot, `worker did not start within ${seconds(this.startTimeoutMs)}`, this.startTimeoutMs);
    return slot;
  }

  private watch(slot: Slot<J, T, R>, why: string, ms = this.timeoutMs): void {
    if (slot.timer !== null) clearTimeout(slot.timer);
    slot.timer = setTimeout(() => {
      slot.timer = null;
      this.timeouts++;
      this.onDeath(slot, why, false);
    }, ms);
  }

  private unwatch(slot: Slot<J, T, R>): void {
    if (slot.timer !== null) clearTimeout(slot.timer);
    slot.timer = null;
  }

  private kill(slot: Slot<J, T, R>): void {
    this.unwatch(slot);
    slot.worker.terminate();
    this.live--;
  }

  private onMessage(slot: Slot<J, T, R>, m: FromWorker<R>): void {
    if (!this.slots.includes(slot)) return; // a replaced worker's last words
    this.unwatch(slot);
    if (m.type === 'ready') slot.ready = true;
    else {
      const task = slot.task;
      slot.task = null;
      if (task) {
        this.completed++;
        this.setBusy(-1);
      }
      if (task && m.type === 'result' && m.id === task.id) {
        this.resultSeen(m.result);
        task.done(m.result);
      }
      else if (task && m.type === 'cancelled' && m.id === task.id) {
        this.cancelled++;
        this.cancelledSeen(m.steps);
        task.done(this.failed('cancelled', task.x)); // its batch was cancelled: nobody reads it
      }
      else if (task && m.type === 'error') task.done(this.failed(`error in the worker: ${m.message}`, task.x));
      else if (task) task.done(this.failed(`the worker answered task ${m.type === 'result' ? m.id : '?'} instead of ${task.id}`, task.x));
    }
    // The caller that just got a result usually asks for its next task at once (a raced trial's next
    // member), in promise callbacks that run after this handler: hand the free worker out only then,
    // so that task goes first by its priority instead of waiting behind a speculative one that took
    // the worker meanwhile (a running task cannot be taken back).
    this.dispatchSoon();
  }

  private dispatchPending = false;
  private dispatchSoon(): void {
    if (this.dispatchPending) return;
    this.dispatchPending = true;
    afterCallbacks(() => {
      this.dispatchPending = false;
      if (!this.closed) this.dispatch();
    });
  }

  /** The worker in `slot` died (`retry`: its task may run again) or hung (it is killed here). */
  private onDeath(slot: Slot<J, T, R>, why: string, retry = true): void {
    const i = this.slots.indexOf(slot);
    if (i < 0) return;
    this.kill(slot);
    this.deaths++;
    if (slot.task) this.setBusy(-1);
    // A worker that dies before it is ready will die again (a load error): after a few in a row,
    // give up rather than respawn for ever, and fail what is waiting.
    this.startFailures = slot.ready ? 0 : this.startFailures + 1;
    if (this.startFailures >= MAX_START_FAILURES) {
      this.closed = true;
      this.broken = `workers fail to start (${why})`;
      for (const s of this.slots) if (s !== slot) this.kill(s);
      this.slots.length = 0;
      const waiting = this.queue.splice(0);
      if (slot.task) waiting.push(slot.task);
      for (const t of waiting) t.done(this.failed(this.broken, t.x));
      return;
    }
    const task = slot.task;
    if (task) {
      task.attempts++;
      if (!retry) task.done(this.failed(why, task.x));
      else if (task.attempts <= 1) this.queue.unshift(task);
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
      this.watch(slot, `worker timed out after ${seconds(this.timeoutMs)}`);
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
        // Drop this batch's queued points and ask the workers running the others to abandon them
        // (a backend that cannot lets them finish, ignored).
        for (const t of mine) {
          const q = this.queue.indexOf(t);
          if (q >= 0) this.queue.splice(q, 1);
          t.done = () => {};
          if (q < 0) for (const slot of this.slots) if (slot.task === t) slot.worker.cancel?.(t.id);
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
    for (const slot of this.slots) this.kill(slot);
    this.slots.length = 0;
  }
}

/**
 * Runs fn as a new task of the event loop, after the promise callbacks queued now: setImmediate in
 * Node, a MessageChannel message in browsers (setTimeout(0) may wait 1–4 ms).
 */
function afterCallbacks(fn: () => void): void {
  const g = globalThis as { setImmediate?: (f: () => void) => void };
  if (typeof g.setImmediate === 'function') { g.setImmediate(fn); return; }
  const ch = new MessageChannel();
  ch.port1.onmessage = () => { ch.port1.close(); fn(); };
  ch.port2.postMessage(null);
}

function isMemberTask(x: unknown): x is MemberTask {
  return typeof x === 'object' && x !== null && (x as MemberTask).x instanceof Float64Array && typeof (x as MemberTask).member === 'number';
}

/** The search's pool: points (split into their members, one trial per task) in, scores out. */
export class WorkerPool extends TaskPool<EvalJob, MemberTask, EvalResult> implements Evaluator {
  /** Steps simulated by the workers, discarded speculation included: against a run's own steps, the work thrown away. */
  stepsRun = 0;

  constructor(private readonly evalJob: EvalJob, spawn: () => WorkerLike, workers: number, options: PoolOptions = {}) {
    super(evalJob, spawn, workers, failedResult, options);
  }

  protected override resultSeen(r: EvalResult): void {
    this.stepsRun += r.steps;
  }
  protected override cancelledSeen(steps: number): void {
    this.stepsRun += steps;
  }

  evaluate(tasks: readonly EvalTask[], options: EvaluateOptions = {}): Promise<EvalResult[]> {
    return evaluateByMembers(this.evalJob, tasks, options, (ms, o, onDone) => this.run(ms, { signal: o.signal, priority: o.priority }, onDone));
  }
}
