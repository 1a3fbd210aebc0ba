// The timeline scrubber over the sampled trial: drag to any frame, step one frame with the buttons
// or ←/→ (the slider, or the preview canvas, focused), and mark the span's in and out at the
// current frame. The span itself (times in s) is the panel's; the scrubber only draws it.
import { h } from '../app/dom.ts';

export interface ScrubberEvents {
  scrub(k: number): void; // the current frame changed
  markIn(k: number): void;
  markOut(k: number): void;
}

export class Scrubber {
  readonly el: HTMLElement;
  private readonly slider: HTMLInputElement;
  private readonly readout: HTMLOutputElement;
  private readonly range: HTMLElement;
  private count = 1;
  private fps = 30;

  constructor(private readonly on: ScrubberEvents, keysOn: HTMLElement[]) {
    this.slider = h('input', { type: 'range', min: 0, max: 0, step: 1, value: 0, 'data-testid': 'export-scrub', 'aria-label': 'Frame of the trial (←/→ step one frame)' });
    this.readout = h('output', { 'data-testid': 'export-time', 'aria-live': 'off' });
    this.range = h('div', { class: 'export-range', 'data-testid': 'export-range' });
    const button = (text: string, testid: string, label: string, fn: () => void) => {
      const b = h('button', { type: 'button', text, 'data-testid': testid, 'aria-label': label, title: label });
      b.addEventListener('click', fn);
      return b;
    };
    this.el = h('div', { class: 'export-scrubber' },
      h('div', { class: 'export-track' }, this.range, this.slider),
      h('div', { class: 'row' },
        button('◀', 'export-prev', 'Previous frame (←)', () => this.step(-1)),
        button('▶', 'export-next', 'Next frame (→)', () => this.step(1)),
        this.readout,
        button('Mark in', 'export-mark-in', 'Start the span at this frame', () => this.on.markIn(this.frame)),
        button('Mark out', 'export-mark-out', 'End the span at this frame', () => this.on.markOut(this.frame))));
    this.slider.addEventListener('input', () => this.changed());
    for (const el of keysOn) {
      el.addEventListener('keydown', (e) => {
        if (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight') return;
        e.preventDefault();
        this.step(e.key === 'ArrowLeft' ? -1 : 1);
      });
    }
  }

  /** A new timeline of `count` frames at `fps`; the current frame stays where it can. */
  setTimeline(count: number, fps: number): void {
    const t = this.frame / this.fps;
    this.count = Math.max(1, count);
    this.fps = fps;
    this.slider.max = String(this.count - 1);
    this.slider.value = String(Math.min(this.count - 1, Math.round(t * fps)));
    this.changed();
  }

  get frame(): number {
    return Number(this.slider.value);
  }

  set frame(k: number) {
    this.slider.value = String(Math.max(0, Math.min(this.count - 1, Math.round(k))));
    this.changed();
  }

  step(d: number): void {
    this.frame = this.frame + d;
  }

  /** Shades the span [from, to] (s) over the timeline. */
  showSpan(from: number, to: number): void {
    const end = Math.max(1e-9, (this.count - 1) / this.fps);
    this.range.style.left = `${Math.min(100, (100 * from) / end)}%`;
    this.range.style.width = `${Math.max(0, Math.min(100, (100 * (to - from)) / end))}%`;
  }

  private changed(): void {
    const k = this.frame;
    this.readout.value = `frame ${k} of ${this.count - 1} · t = ${(k / this.fps).toFixed(3)} s`;
    this.on.scrub(k);
  }
}
