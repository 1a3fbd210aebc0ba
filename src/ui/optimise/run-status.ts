// A search run's progress line: trials done of the total, trials/s and ETA over the time not
// paused, the best so far and the failed trials.
import type { PauseGate } from './pause-gate.ts';

export interface StatusOut { bar: HTMLProgressElement; status: HTMLOutputElement }

export class RunStatus {
  done = 0;
  failed = 0;
  charted = 0;

  constructor(
    private readonly out: StatusOut,
    readonly total: number,
    public phase: string,
    private readonly unit: string,
    private readonly objective: string, // " (mean of M)" under the ensemble objective
    private readonly gate: PauseGate,
    private readonly bestScore: () => number | null,
  ) {}

  best(): string {
    const b = this.bestScore();
    return b !== null ? ` · best ${b.toFixed(3)}${this.unit}${this.objective}` : '';
  }

  failures(): string {
    return this.failed ? ` · ${this.failed} of ${this.charted} trials failed (× on the chart)` : '';
  }

  show(): void {
    const { bar, status } = this.out;
    bar.value = this.total ? this.done / this.total : 1;
    const secs = this.gate.activeSecs();
    const rate = secs > 0.05 ? this.done / secs : 0;
    const eta = rate > 0 ? (this.total - this.done) / rate : Infinity;
    status.dataset.activeS = secs.toFixed(3);
    status.dataset.wallS = this.gate.wallSecs().toFixed(3);
    status.value = `${this.phase}${this.gate.paused ? ' (paused)' : ''}: ${this.done} / ${this.total} trials · ${rate > 0 ? rate.toFixed(0) : '—'} trials/s · ETA ${Number.isFinite(eta) ? `${eta.toFixed(0)} s` : '—'}`
      + this.best() + this.failures();
  }

  doneText(): string {
    return `done: ${this.done} / ${this.total} trials in ${this.gate.activeSecs().toFixed(1)} s`;
  }

  /** The finished line (`done` fixed when it was taken before a last check), with `extra` after it. */
  finish(done = this.doneText(), extra = ''): void {
    this.out.status.value = done + this.best() + this.failures() + extra;
  }

  set(text: string): void {
    this.out.status.value = text;
  }

  /** The line after Stop (or an abort because the creature changed: `why`). */
  stopped(why: string | null, name: string): void {
    const b = this.bestScore();
    this.set(why
      ? `Stopped after ${this.done} trials: ${why}. Its results are for the ${name} it started on and are not applied to another creature.`
      : `Stopped after ${this.done} trials` + (b !== null ? `; best so far ${b.toFixed(3)}${this.unit}${this.objective} — “Apply best” gives it.` : '.'));
  }
}
