// The panel's door to the export worker: one request at a time per kind is what the panel needs,
// and cancel() ends the worker at once (a sampling run cannot be interrupted otherwise); the next
// request starts a fresh one. Without workers (blocked), the jobs run in this thread.
import { jobError, runExportJob, type ExportJob, type ExportReply, type JobError } from './export-jobs.ts';

export class JobFailed extends Error {
  constructor(readonly detail: JobError) {
    super(detail.message);
  }
}

export class ExportClient {
  private worker: Worker | null = null;
  private next = 1;
  private readonly waiting = new Map<number, { resolve: (r: ExportReply) => void; reject: (e: Error) => void }>();

  private spawn(): Worker | null {
    if (this.worker) return this.worker;
    try {
      const w = new Worker(new URL('./export.worker.ts', import.meta.url), { type: 'module' });
      w.addEventListener('message', (e: MessageEvent<{ id: number; reply?: ExportReply; error?: JobError }>) => {
        const p = this.waiting.get(e.data.id);
        if (!p) return;
        this.waiting.delete(e.data.id);
        if (e.data.error) p.reject(new JobFailed(e.data.error));
        else p.resolve(e.data.reply!);
      });
      w.addEventListener('error', (e) => {
        e.preventDefault();
        this.fail(new Error(`the export worker stopped: ${e.message || 'unknown error'}`));
      });
      this.worker = w;
    } catch {
      this.worker = null;
    }
    return this.worker;
  }

  run<K extends ExportJob['kind']>(job: ExportJob & { kind: K }): Promise<Extract<ExportReply, { kind: K }>> {
    return new Promise((resolve, reject) => {
      const w = this.spawn();
      if (!w) {
        try { resolve(runExportJob(job) as Extract<ExportReply, { kind: K }>); } catch (e) { reject(new JobFailed(jobError(e))); }
        return;
      }
      const id = this.next++;
      this.waiting.set(id, { resolve: resolve as (r: ExportReply) => void, reject });
      w.postMessage({ id, job });
    });
  }

  /** Ends whatever is running; its promises reject with "cancelled". */
  cancel(): void {
    this.fail(new Error('cancelled'));
  }

  private fail(e: Error): void {
    this.worker?.terminate();
    this.worker = null;
    for (const [, p] of this.waiting) p.reject(e);
    this.waiting.clear();
  }
}
