// The Export panel's job line: the status text (a bad setting shown naming its field), the progress
// bar and Cancel, shared by every kind of export (a file, a video, a strobe). One job at a time:
// starting one aborts the last. Cancel ends the export worker at once (ExportClient.cancel).
import { h } from '../app/dom.ts';
import { JobFailed, type ExportClient } from './export-client.ts';

/** A button with a test id and an optional tooltip. */
export function button(text: string, testid: string, fn: () => void, title = ''): HTMLButtonElement {
  const b = h('button', { type: 'button', text, 'data-testid': testid, title: title || undefined });
  b.addEventListener('click', fn);
  return b;
}

export class JobStatus {
  readonly line: HTMLElement;
  readonly progress: HTMLProgressElement;
  readonly cancel: HTMLButtonElement;
  /** Links to the files of the last several-file export (a browser may block a second download). */
  readonly links: HTMLElement;
  private abort: AbortController | null = null;
  private urls: string[] = [];

  constructor(private readonly client: ExportClient) {
    this.line = h('p', { class: 'export-status', role: 'status', 'data-testid': 'export-status' });
    this.progress = h('progress', { max: 1, value: 0, 'data-testid': 'export-progress', 'aria-label': 'Export progress' });
    this.cancel = button('Cancel', 'export-cancel', () => this.abort?.abort());
    this.cancel.disabled = true;
    this.links = h('p', { class: 'hint export-links', 'data-testid': 'export-links', hidden: true });
  }

  show(text: string, error = false): void {
    this.line.textContent = text;
    this.line.classList.toggle('error', error);
  }

  fail(e: unknown): void {
    const d = e instanceof JobFailed ? e.detail : { message: e instanceof Error ? e.message : String(e), field: null };
    const cancelled = d.message === 'cancelled';
    this.show(cancelled ? 'Cancelled.' : `${d.field && !d.message.startsWith(d.field) ? `${d.field}: ` : ''}${d.message}`, !cancelled);
  }

  begin(): AbortSignal {
    this.abort?.abort();
    const abort = new AbortController();
    this.abort = abort;
    abort.signal.addEventListener('abort', () => this.client.cancel());
    this.cancel.disabled = false;
    this.progress.value = 0;
    this.showLinks([]);
    return abort.signal;
  }

  end(): void {
    this.abort = null;
    this.cancel.disabled = true;
  }

  /** Runs one job between begin and end; its failure goes to the status line. */
  async run(job: (signal: AbortSignal) => Promise<void>): Promise<void> {
    const signal = this.begin();
    try {
      await job(signal);
      this.progress.value = 1;
    } catch (e) {
      this.fail(e);
    } finally {
      this.end();
    }
  }

  /** Lists `files` as download links (kept until the next job). */
  showLinks(files: { name: string; blob: Blob }[]): void {
    for (const u of this.urls) URL.revokeObjectURL(u);
    this.urls = files.map((f) => URL.createObjectURL(f.blob));
    this.links.replaceChildren(...(files.length ? [h('span', { text: 'Files: ' })] : []),
      ...files.flatMap((f, i) => [h('a', { href: this.urls[i], download: f.name, text: f.name }), h('span', { text: i < files.length - 1 ? ' · ' : '' })]));
    this.links.hidden = files.length === 0;
  }
}
