// The Export panel's settings: frame rate, the trial the scrubber covers, in place, the picture
// (size, background, camera: for the drawn formats, video and the strobe), the format (the
// registry's, so formats added there appear here, plus video) and the strobe's copies and interval.
// `read` checks each against src/limits.ts and names the field; the picture is checked by the
// core's own checkDraw (the CLI's rule), and only when the export draws.
import { checkDraw } from '../../export/draw-style.ts';
import { EXPORT_FORMATS, type DrawOptions } from '../../export/registry.ts';
import { MAX_DRAW_PX, MAX_EXPORT_FPS, MAX_STROBE_COPIES, MAX_STROBE_INTERVAL, MAX_TIMELINE_SECONDS, MIN_DRAW_PX, MIN_STROBE_INTERVAL } from '../../limits.ts';
import { h } from '../app/dom.ts';
import { JobFailed } from './export-client.ts';
import type { CameraMode } from './frame-draw.ts';
import { VIDEO_CHOICES } from './video-choices.ts';

/** Registry formats listed by their own buttons rather than in the format list. */
const OWN_SECTION = new Set(['strobe-svg']);

const videoLabel = (label: string) => `${label} (exact frame rate)`;

export interface Settings {
  fps: number;
  seconds: number;
  draw: DrawOptions;
  camera: CameraMode;
  inPlace: boolean;
  format: string; // a registry id, or a VIDEO_CHOICES id
  strobeCount: number;
  strobeInterval: number | null; // s; null: spread over the span
}

export type Read = { ok: true; value: Settings } | { ok: false; field: string; message: string };

export class SettingsForm {
  readonly el: HTMLElement;
  readonly strobeEl: HTMLElement;
  readonly format: HTMLSelectElement;
  readonly inPlace: HTMLInputElement;
  /** The picture's fields, greyed out while a format that draws nothing is chosen. */
  private readonly picture: HTMLFieldSetElement;
  private readonly pictureNote: HTMLElement;
  private readonly inputs: Record<string, HTMLInputElement | HTMLSelectElement> = {};

  constructor() {
    const num = (key: string, label: string, value: string, attrs: Record<string, string | number> = {}) => {
      const input = h('input', { type: 'number', value, 'data-testid': `export-${key}`, 'aria-label': label, ...attrs });
      this.inputs[key] = input;
      return h('label', { class: 'field' }, h('span', { text: label }), input);
    };
    const select = (key: string, label: string, options: [string, string][]) => {
      const s = h('select', { 'data-testid': `export-${key}`, 'aria-label': label });
      for (const [v, t] of options) s.append(new Option(t, v));
      this.inputs[key] = s;
      return { s, wrap: h('label', { class: 'field' }, h('span', { text: label }), s) };
    };
    this.format = select('format', 'Format', []).s;
    for (const f of EXPORT_FORMATS.values()) if (!OWN_SECTION.has(f.id)) this.format.append(new Option(f.label, f.id));
    for (const v of VIDEO_CHOICES) this.format.append(new Option(videoLabel(v.label), v.id));
    this.inPlace = h('input', { type: 'checkbox', 'data-testid': 'export-in-place' });
    const colour = h('input', { type: 'color', value: '#ffffff', 'data-testid': 'export-bg-colour', 'aria-label': 'Background colour' });
    this.inputs['bg-colour'] = colour;
    const bg = select('background', 'Background', [['colour', 'colour'], ['transparent', 'transparent (PNG, SVG)']]);
    bg.s.addEventListener('change', () => (colour.disabled = bg.s.value !== 'colour'));
    this.pictureNote = h('span', { class: 'hint', 'data-testid': 'export-picture-note' });
    this.picture = h('fieldset', { class: 'export-picture', 'data-testid': 'export-picture' },
      h('legend', {}, 'Picture ', this.pictureNote),
      h('div', { class: 'row' },
        num('width', 'Width (px)', '640', { min: MIN_DRAW_PX, max: MAX_DRAW_PX, step: 2 }),
        num('height', 'Height (px)', '360', { min: MIN_DRAW_PX, max: MAX_DRAW_PX, step: 2 }),
        bg.wrap, colour,
        select('camera', 'Camera (video, preview)', [['follow', 'follows (mean speed)'], ['fixed', 'fixed']]).wrap));
    this.el = h('div', { class: 'export-settings' },
      h('div', { class: 'row' },
        num('fps', 'Frames / s', '30', { min: 1, max: MAX_EXPORT_FPS, step: 'any' }),
        num('seconds', 'Trial (s)', '4', { min: 0.1, max: MAX_TIMELINE_SECONDS, step: 'any' }),
        h('label', { class: 'check' }, this.inPlace, ' in place (remove the travel)')),
      h('label', { class: 'field wide' }, h('span', { text: 'Format' }), this.format),
      this.picture);
    this.format.addEventListener('change', () => this.showPicture());
    this.showPicture();
    this.strobeEl = h('div', { class: 'row' },
      num('strobe-count', 'Copies', '8', { min: 1, max: MAX_STROBE_COPIES, step: 1 }),
      num('strobe-interval', 'Every (s)', '', { min: MIN_STROBE_INTERVAL, max: MAX_STROBE_INTERVAL, step: 'any', placeholder: 'spread' }));
  }

  /** Marks video choices this browser cannot encode as unavailable (listed, not selectable). */
  markVideo(support: Map<string, boolean>): void {
    for (const o of this.format.options) {
      const ok = support.get(o.value), label = VIDEO_CHOICES.find((v) => v.id === o.value)?.label;
      if (ok === undefined || !label) continue;
      o.disabled = !ok;
      o.textContent = ok ? videoLabel(label) : `${label}: not available in this browser`;
    }
  }

  /** Sends a change of any field to `fn`. */
  onChange(fn: (key: string) => void): void {
    for (const [key, el] of Object.entries(this.inputs)) el.addEventListener('change', () => fn(key));
    this.inPlace.addEventListener('change', () => fn('in-place'));
  }

  /** Whether the chosen format draws the creature (a drawn registry format, or video). */
  draws(): boolean {
    return EXPORT_FORMATS.get(this.format.value)?.drawn === true || VIDEO_CHOICES.some((c) => c.id === this.format.value);
  }

  /** Greys out the picture's fields for a format that draws nothing (they still set the strobe). */
  private showPicture(): void {
    const draws = this.draws();
    this.picture.classList.toggle('unused', !draws);
    this.picture.dataset.used = String(draws);
    this.pictureNote.textContent = draws ? '' : `(not used by ${EXPORT_FORMATS.get(this.format.value)?.id.toUpperCase() ?? 'this format'}, which draws nothing; the strobe below uses it)`;
  }

  /** The settings, or a JobFailed naming the bad field; the picture is checked when `picture`
   *  (by default: when the chosen format draws). */
  settings(picture = this.draws()): Settings {
    const r = this.read(picture);
    if (!r.ok) throw new JobFailed({ message: r.message, field: r.field });
    return r.value;
  }

  /** Lengthens the trial the scrubber covers to reach `t` s (a found cycle ending after it). */
  lengthenTrial(t: number): void {
    this.inputs.seconds.value = String(Math.ceil(t * 10) / 10);
  }

  read(picture = this.draws()): Read {
    const v = (k: string) => this.inputs[k].value.trim();
    // `above` makes the lower end open: (min, max], said so in the message.
    const number = (k: string, label: string, min: number, max: number, integer = false, above = false): number | string => {
      const x = Number(v(k));
      if (v(k) === '') return `${label}: required, ${integer ? 'a whole number' : 'a number'} in ${above ? '(' : '['}${min}, ${max}]`;
      if (!Number.isFinite(x) || (above ? x <= min : x < min) || x > max || (integer && !Number.isInteger(x))) {
        return `${label}: must be ${integer ? 'a whole number' : 'a number'} in ${above ? '(' : '['}${min}, ${max}] (got "${v(k)}")`;
      }
      return x;
    };
    const fps = number('fps', 'frames / s', 0, MAX_EXPORT_FPS, false, true);
    if (typeof fps === 'string') return { ok: false, field: 'fps', message: fps };
    const seconds = number('seconds', 'trial', 0.1, MAX_TIMELINE_SECONDS);
    if (typeof seconds === 'string') return { ok: false, field: 'seconds', message: seconds };
    const px = (k: string) => (v(k) === '' ? NaN : Number(v(k)));
    const background = v('background') === 'transparent' ? null : v('bg-colour');
    const draw = { width: px('width'), height: px('height'), background };
    const empty = (['width', 'height'] as const).find((k) => v(k) === '');
    if (picture && empty) return { ok: false, field: empty, message: `${empty}: required, a whole number of pixels` };
    const bad = picture ? checkDraw(draw) : null;
    if (bad) return { ok: false, field: bad.slice(0, bad.indexOf(':')), message: bad };
    const count = number('strobe-count', 'copies', 1, MAX_STROBE_COPIES, true);
    if (typeof count === 'string') return { ok: false, field: 'strobe-count', message: count };
    let interval: number | null = null;
    if (v('strobe-interval') !== '') {
      const i = number('strobe-interval', 'strobe interval', MIN_STROBE_INTERVAL, MAX_STROBE_INTERVAL);
      if (typeof i === 'string') return { ok: false, field: 'strobe-interval', message: i };
      interval = i;
    }
    return { ok: true, value: { fps, seconds, draw, camera: v('camera') as CameraMode, inPlace: this.inPlace.checked,
      format: this.format.value, strobeCount: count, strobeInterval: interval } };
  }
}
