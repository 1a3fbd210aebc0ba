// Pause for a running search: the evaluator waits at the gate between chunks of trials, and the
// time spent paused is kept out of the trials/s and the ETA.
export class PauseGate {
  private gate: { promise: Promise<void>; resume: () => void; since: number } | null = null;
  private pausedMs = 0;
  private readonly t0 = performance.now();

  get paused(): boolean {
    return this.gate !== null;
  }

  /** Resolves at once when running, else when resumed (or released). */
  async wait(): Promise<void> {
    while (this.gate) await this.gate.promise;
  }

  pause(): void {
    if (this.gate) return;
    let resume = () => {};
    const promise = new Promise<void>((r) => (resume = r));
    this.gate = { promise, resume, since: performance.now() };
  }

  resume(): void {
    if (!this.gate) return;
    this.pausedMs += performance.now() - this.gate.since;
    this.gate.resume();
    this.gate = null;
  }

  /** Seconds since the gate was made, paused time left out. */
  activeSecs(): number {
    const now = performance.now();
    return (now - this.t0 - this.pausedMs - (this.gate ? now - this.gate.since : 0)) / 1000;
  }

  wallSecs(): number {
    return (performance.now() - this.t0) / 1000;
  }
}
