// The pose-graph editor: the ring (pose-graph.ts), the selected state's joint angles as sliders
// and number fields bounded by each joint's range, its duration, how it ends (timed, or on a
// contact event with the duration as timeout), add / remove / reorder states, hold / linear and
// the period T (which scales every duration). All edits go through the store. Typed numbers are
// clamped (the field and slider then show what was applied), empty ones refused, and stored rounded
// to what the field shows (editor-input.ts); a search's full-precision number is shown dashed, "≈".
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { EDITOR_ANGLE_DECIMALS, EDITOR_MIN_DURATION_STEPS } from '../../limits.ts';
import { h } from '../app/dom.ts';
import { durationLimits, NUDGE_DEG, NUDGE_LARGE_DEG, eventFromKey, eventKey, eventLabel, eventOptions, parseAngle, parseDurationMs, parseField, scaleDurations, setEvent, setEvents, showAngle, showMs, type Shown } from './editor-input.ts';
import { drawPoseGraph } from './pose-graph.ts';
import type { Store } from '../app/store.ts';

const ms = (s: number) => showMs(s).text;
const FULL_NOTE = 'shown rounded; the gait keeps the search\'s full-precision value so that its recorded score replays exactly (editing it stores the rounded number)';

/** Puts a stored number into a field: its text, and (when rounded) a dashed border and the full value as a tooltip. */
function showIn(field: HTMLInputElement, shown: Shown, full: number, unit: string, focused: boolean): void {
  if (!focused && field.value !== shown.text) field.value = shown.text;
  field.classList.toggle('approx', !shown.exact);
  field.title = shown.exact ? '' : `≈ ${full}${unit}: ${FULL_NOTE}`;
}

export class PoseEditor {
  selected = 0;
  private readonly svg: SVGSVGElement;
  private readonly joints: HTMLDivElement;
  private readonly interp: HTMLSelectElement;
  private readonly period: HTMLInputElement;
  private readonly duration: HTMLInputElement;
  private readonly title: HTMLHeadingElement;
  private readonly remove: HTMLButtonElement;
  private readonly end: HTMLSelectElement;
  private readonly durationLabel: HTMLSpanElement;
  private readonly message: HTMLParagraphElement;
  private readonly note: HTMLParagraphElement;
  private jointKey = '';
  private endKey = '';

  constructor(root: HTMLElement, private readonly store: Store, private readonly onSelect: (k: number) => void) {
    this.svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    this.svg.setAttribute('data-testid', 'pose-graph');
    this.svg.setAttribute('role', 'group');
    this.svg.setAttribute('aria-label', 'Pose control graph: states in a ring, durations on the arrows');
    this.svg.classList.add('pose-graph');
    this.interp = h('select', { id: 'interpolation', 'aria-label': 'Interpolation between poses' },
      h('option', { value: 'hold', text: 'hold' }), h('option', { value: 'linear', text: 'linear' }));
    this.period = h('input', { id: 'period', type: 'number', step: 'any', 'aria-label': 'Period T in ms' });
    this.duration = h('input', { id: 'state-duration', type: 'number', step: 'any', 'aria-label': 'Selected state duration in ms' });
    this.end = h('select', { id: 'state-end', 'aria-label': 'How the selected state ends' });
    this.durationLabel = h('span', { text: 'Duration (ms)' });
    this.message = h('p', { class: 'editor-message', role: 'status', 'aria-live': 'polite', 'data-testid': 'editor-message' });
    this.note = h('p', { class: 'hint precision-note', 'data-testid': 'precision-note', hidden: true,
      text: 'Dashed: a search\'s full-precision number, shown rounded (hover for all digits). The gait keeps it, so its score replays exactly; an edit stores the rounded number.' });
    const btn = (text: string, label: string, fn: () => void) => {
      const b = h('button', { type: 'button', 'aria-label': label, title: label, text });
      b.addEventListener('click', fn);
      return b;
    };
    this.remove = btn('Remove', 'Remove the selected state', () => this.removeState());
    this.title = h('h3', { text: 'State 1' });
    this.joints = h('div', { class: 'joints' });
    const side = h('div', { class: 'pose-side' },
      h('div', { class: 'row' },
        h('label', { class: 'field' }, h('span', { text: 'Interpolation' }), this.interp),
        h('label', { class: 'field' }, h('span', { text: 'Period T (ms)' }), this.period)),
      h('div', { class: 'row' },
        btn('Add', 'Add a state after the selected one (a copy of it)', () => this.addState()),
        this.remove,
        btn('◀', 'Move the selected state earlier', () => this.move(-1)),
        btn('▶', 'Move the selected state later', () => this.move(1))),
      this.title,
      h('div', { class: 'row' },
        h('label', { class: 'field' }, this.durationLabel, this.duration),
        h('label', { class: 'field' }, h('span', { text: 'Ends' }), this.end)),
      this.message,
      this.joints,
      this.note);
    root.append(h('div', { class: 'pose-editor' }, this.svg, side));

    this.interp.addEventListener('change', () => store.edit('interpolation', (d) => (d.gait.interpolation = this.interp.value as 'hold' | 'linear')));
    this.period.addEventListener('change', () => {
      const limits = durationLimits(store.doc.creature);
      const n = store.doc.gait.durations.length;
      const p = parseField(this.period.value, limits[0] * n * 1000, limits[1] * n * 1000);
      const T = () => ms(store.doc.gait.durations.reduce((a, b) => a + b, 0));
      if (!p.ok) return this.refuse(this.period, 'Period T: enter a number of milliseconds', T());
      const scaled = scaleDurations(store.doc.gait.durations, p.value / 1000, limits);
      if (scaled.durations.some((x, k) => x !== store.doc.gait.durations[k])) store.edit('period', (d) => (d.gait.durations = scaled.durations));
      this.period.value = T();
      this.say(p.clamped || scaled.clamped ? `Period T set to ${this.period.value} ms: each state lasts ${ms(limits[0])}…${ms(limits[1])} ms` : '');
    });
    this.duration.addEventListener('change', () => {
      const [lo, hi] = durationLimits(store.doc.creature);
      const p = parseDurationMs(this.duration.value, [lo, hi]);
      if (!p.ok) return this.refuse(this.duration, 'Duration: enter a number of milliseconds', ms(store.doc.gait.durations[this.selected]));
      const v = p.value, k = this.selected;
      if (store.doc.gait.durations[k] !== v) store.edit('duration', (d) => (d.gait.durations[k] = v));
      this.duration.value = ms(v);
      this.say(p.clamped ? `Duration set to ${this.duration.value} ms (allowed ${ms(lo)}…${ms(hi)} ms: at least ${EDITOR_MIN_DURATION_STEPS} time steps, at most ${hi} s)` : '');
    });
    this.end.addEventListener('change', () => {
      const k = this.selected, ev = eventFromKey(this.end.value);
      store.edit('state end', (d) => setEvent(d.gait, k, ev));
    });
    store.subscribe(() => this.update());
    this.update();
  }

  select(k: number): void {
    this.selected = Math.max(0, Math.min(k, this.store.doc.gait.poses.length - 1));
    this.say('');
    this.update();
    this.onSelect(this.selected);
  }

  /** A field that was refused gets its value back and a short message. */
  private refuse(field: HTMLInputElement, message: string, kept: string): void {
    field.value = kept;
    this.say(`${message}; kept ${kept}.`);
  }

  private say(text: string): void {
    this.message.textContent = text;
  }

  private addState(): void {
    const k = this.selected;
    this.store.edit('add state', (d) => {
      d.gait.poses.splice(k + 1, 0, { ...d.gait.poses[k] });
      d.gait.durations.splice(k + 1, 0, d.gait.durations[k]);
      if (d.gait.events) { const ev = [...d.gait.events]; ev.splice(k + 1, 0, ev[k]); setEvents(d.gait, ev); }
    });
    this.select(k + 1);
  }

  private removeState(): void {
    const k = this.selected;
    if (this.store.doc.gait.poses.length <= 1) return;
    this.store.edit('remove state', (d) => {
      d.gait.poses.splice(k, 1);
      d.gait.durations.splice(k, 1);
      if (d.gait.events) { const ev = [...d.gait.events]; ev.splice(k, 1); setEvents(d.gait, ev); }
    });
    this.select(Math.min(k, this.store.doc.gait.poses.length - 1));
  }

  private move(dir: number): void {
    const n = this.store.doc.gait.poses.length, k = this.selected, j = (k + dir + n) % n;
    if (n < 2) return;
    this.store.edit('reorder states', (d) => {
      [d.gait.poses[k], d.gait.poses[j]] = [d.gait.poses[j], d.gait.poses[k]];
      [d.gait.durations[k], d.gait.durations[j]] = [d.gait.durations[j], d.gait.durations[k]];
      if (d.gait.events) [d.gait.events[k], d.gait.events[j]] = [d.gait.events[j], d.gait.events[k]];
    });
    this.select(j);
  }

  private update(): void {
    const { creature, gait } = this.store.doc;
    if (this.selected >= gait.poses.length) this.selected = gait.poses.length - 1;
    const k = this.selected;
    drawPoseGraph(this.svg, gait, k, (i) => this.select(i));
    this.interp.value = gait.interpolation;
    const T = gait.durations.reduce((a, b) => a + b, 0);
    const focus = document.activeElement;
    const t = showMs(T), d = showMs(gait.durations[k]);
    showIn(this.period, t, T * 1000, ' ms', focus === this.period);
    showIn(this.duration, d, gait.durations[k] * 1000, ' ms', focus === this.duration);
    this.title.textContent = `State ${k + 1} of ${gait.poses.length}`;
    this.remove.disabled = gait.poses.length <= 1;
    const [lo, hi] = durationLimits(creature);
    this.duration.min = ms(lo);
    this.duration.max = ms(hi);
    this.period.min = ms(lo * gait.durations.length);
    this.period.max = ms(hi * gait.durations.length);
    this.updateEnd(creature, gait, k);
    const anglesExact = this.updateJoints(creature, k);
    this.note.hidden = anglesExact && t.exact && d.exact;
  }

  private updateEnd(creature: CreatureFile, gait: GaitFile, k: number): void {
    const groups = eventOptions(creature);
    const key = groups.map((g) => g.events.map(eventKey).join(',')).join(';');
    if (key !== this.endKey) {
      this.endKey = key;
      this.end.replaceChildren(h('option', { value: '', text: 'timed: after its duration' }),
        ...groups.map((g) => {
          const og = h('optgroup', { label: g.group });
          og.append(...g.events.map((ev) => h('option', { value: eventKey(ev), text: eventLabel(ev) })));
          return og;
        }));
    }
    const ev = gait.events?.[k] ?? null;
    this.end.value = eventKey(ev);
    this.durationLabel.textContent = ev ? 'Timeout (ms)' : 'Duration (ms)';
    this.duration.setAttribute('aria-label', ev ? 'Selected state timeout in ms' : 'Selected state duration in ms');
  }

  /** The selected state's angles into the sliders and fields; false when one is shown rounded. */
  private updateJoints(creature: CreatureFile, k: number): boolean {
    const actuated = creature.joints.filter((j) => j.actuator);
    const key = actuated.map((j) => `${j.name}:${j.actuator!.minDeg}:${j.actuator!.maxDeg}`).join('|');
    if (key !== this.jointKey) {
      this.jointKey = key;
      this.joints.replaceChildren(...actuated.map((j) => this.jointRow(j.name, j.actuator!.minDeg, j.actuator!.maxDeg)));
    }
    const pose = this.store.doc.gait.poses[k];
    let exact = true;
    for (const row of this.joints.children) {
      const name = (row as HTMLElement).dataset.joint!;
      const [slider, num] = row.querySelectorAll('input');
      const shown = showAngle(pose[name]);
      if (slider.value !== shown.text) slider.value = shown.text;
      showIn(num, shown, pose[name], '°', document.activeElement === num);
      exact &&= shown.exact;
    }
    return exact;
  }

  private jointRow(name: string, min: number, max: number): HTMLElement {
    const id = `joint-${name}`;
    // The slider's step is what a field shows (0.01°), so the two always agree; its arrow keys
    // still move by NUDGE_DEG (Shift: NUDGE_LARGE_DEG), like the live view's nudges.
    const step = 10 ** -EDITOR_ANGLE_DECIMALS;
    const slider = h('input', { type: 'range', id, min, max, step, 'data-testid': 'joint-slider', 'aria-label': `${name} angle (deg)` });
    const num = h('input', { type: 'number', min, max, step: 'any', 'aria-label': `${name} angle in degrees`, 'data-testid': 'joint-field' });
    const set = (raw: string, merge: boolean) => {
      const p = parseAngle(raw, min, max);
      if (!p.ok) return this.refuse(num, `${name}: enter a number of degrees`, showAngle(this.store.doc.gait.poses[this.selected][name]).text);
      const k = this.selected, v = p.value;
      if (this.store.doc.gait.poses[k][name] !== v)
        this.store.edit(`${name} angle`, (d) => (d.gait.poses[k][name] = v), merge ? `angle:${k}:${name}` : undefined);
      // The field and the slider show what was applied, also while the field has the focus.
      num.value = slider.value = showAngle(v).text;
      this.say(p.clamped ? `${name} set to ${num.value}° (its range is ${min}…${max}°)` : '');
    };
    slider.addEventListener('input', () => set(slider.value, true));
    slider.addEventListener('keydown', (e) => {
      const dir = e.key === 'ArrowUp' || e.key === 'ArrowRight' ? 1 : e.key === 'ArrowDown' || e.key === 'ArrowLeft' ? -1 : 0;
      if (!dir) return;
      e.preventDefault();
      set(String(this.store.doc.gait.poses[this.selected][name] + dir * (e.shiftKey ? NUDGE_LARGE_DEG : NUDGE_DEG)), true);
    });
    num.addEventListener('change', () => set(num.value, false));
    return h('div', { class: 'joint', 'data-joint': name },
      h('label', { for: id, text: name }), slider, num, h('span', { class: 'range', text: `${min}…${max}°` }));
  }
}
