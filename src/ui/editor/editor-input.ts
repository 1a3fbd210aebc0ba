// What the pose-graph editor accepts from a number field, kept apart from the DOM so it can be
// tested in Node: a value is clamped into its range (and the field then shows what was applied),
// an empty or non-numeric field is refused (the old value comes back), and each state's duration
// lies between a floor of a few time steps (EDITOR_MIN_DURATION_STEPS, and EDITOR_MIN_DURATION)
// and a ceiling of EDITOR_MAX_DURATION. What a person types is stored rounded to what a field
// shows (0.01° and 0.01 ms), so a field always shows exactly the stored number; a search's gait
// keeps its full precision (its recorded score replays bit for bit) and its fields say "≈".
import type { CreatureFile, GaitFile, TransitionEvent } from '../../formats/types.ts';
import { EDITOR_ANGLE_DECIMALS, EDITOR_MAX_DURATION, EDITOR_MIN_DURATION, EDITOR_MIN_DURATION_STEPS, EDITOR_MS_DECIMALS } from '../../limits.ts';

/** Keys (not limits, so not in src/limits.ts): a nudge of the selected joint, deg (Shift: the large
 *  one), and the velocity change of an arrow-key push on the live view, m/s (about what a 60-px
 *  drag gives a Luxo-sized toy). */
export const NUDGE_DEG = 1;
export const NUDGE_LARGE_DEG = 10;
export const KEY_PUSH_SPEED = 0.3;

export type Parsed = { ok: true; value: number; clamped: boolean } | { ok: false };

/** A number typed into a field, clamped into [min, max]; empty, blank or not a number is refused. */
export function parseField(raw: string, min: number, max: number): Parsed {
  if (raw.trim() === '') return { ok: false };
  const v = Number(raw);
  if (!Number.isFinite(v)) return { ok: false };
  const c = Math.min(max, Math.max(min, v));
  return { ok: true, value: c, clamped: c !== v };
}

/** v to d decimals: an integer over a power of ten, so the result is the double nearest the decimal
 *  (the one its literal would give) and String() prints exactly that decimal. */
export const roundTo = (v: number, d: number): number => Math.round(v * 10 ** d) / 10 ** d;

/** An angle a person set (typed, dragged, nudged), as stored: 0.01°. */
export const userAngle = (deg: number): number => roundTo(deg, EDITOR_ANGLE_DECIMALS);
/** A duration a person typed, in ms, as stored in seconds: 0.01 ms = 1e-5 s. */
export const userSeconds = (ms: number): number => roundTo(ms / 1000, EDITOR_MS_DECIMALS + 3);

/** How a stored number is shown in its field: the text, and whether it is exactly the stored value
 *  (reading the text back gives the same double); not exact only for a search's full-precision gait. */
export interface Shown { text: string; exact: boolean }
export function showAngle(deg: number): Shown {
  const r = userAngle(deg);
  return { text: String(r), exact: r === deg };
}
export function showMs(seconds: number): Shown {
  const text = String(roundTo(seconds * 1000, EDITOR_MS_DECIMALS));
  return { text, exact: userSeconds(Number(text)) === seconds };
}

/** An angle typed into a field: clamped into [min, max] and rounded to 0.01° (rounding never leaves
 *  the range: the joint ranges are whole degrees in practice, and the clamp is applied again). */
export function parseAngle(raw: string, min: number, max: number): Parsed {
  const p = parseField(raw, min, max);
  if (!p.ok) return p;
  return { ok: true, value: Math.min(max, Math.max(min, userAngle(p.value))), clamped: p.clamped };
}

/** A state's duration (or timeout), s: at least EDITOR_MIN_DURATION_STEPS steps and
 *  EDITOR_MIN_DURATION (rounded up to the 0.01 ms a field shows), at most EDITOR_MAX_DURATION.
 *  Both lie inside a file's MIN_DURATION…MAX_DURATION, and the floor is ≥ one step. */
export function durationLimits(creature: CreatureFile): [number, number] {
  const floor = Math.max(EDITOR_MIN_DURATION, EDITOR_MIN_DURATION_STEPS * creature.simulation.dt);
  const q = 10 ** (EDITOR_MS_DECIMALS + 3);
  return [Math.ceil(floor * q - 1e-6) / q, EDITOR_MAX_DURATION];
}

/** A duration typed in ms, clamped into the limits and stored rounded to 0.01 ms. */
export function parseDurationMs(raw: string, [lo, hi]: [number, number]): Parsed {
  const p = parseField(raw, lo * 1000, hi * 1000);
  if (!p.ok) return p;
  return { ok: true, value: Math.min(hi, Math.max(lo, userSeconds(p.value))), clamped: p.clamped };
}

/** Period T scaled to `T` seconds: every duration keeps its share, in whole 0.01 ms, within the
 *  limits. The roundings are shared out (largest remainders first) so that the durations add up
 *  to T exactly as typed (to 0.01 ms) unless a limit clamps one. */
export function scaleDurations(durations: readonly number[], T: number, [lo, hi]: [number, number]): { durations: number[]; clamped: boolean } {
  const unit = 10 ** (EDITOR_MS_DECIMALS + 3); // steps of 0.01 ms per second
  const old = durations.reduce((a, b) => a + b, 0);
  const target = Math.round(T * unit);
  const ideal = durations.map((x) => (x * target) / old);
  const units = ideal.map((v) => Math.floor(v + 1e-9));
  let left = target - units.reduce((a, b) => a + b, 0);
  for (const i of ideal.map((v, i) => i).sort((a, b) => (ideal[b] - units[b]) - (ideal[a] - units[a]) || a - b)) {
    if (left <= 0) break;
    units[i]++;
    left--;
  }
  let clamped = false;
  const out = units.map((n) => {
    const v = n / unit, c = Math.min(hi, Math.max(lo, v));
    if (c !== v) clamped = true;
    return c;
  });
  return { durations: out, clamped };
}

// ---- event transitions in the editor ----

/** The events a state of this creature can end on: touchdown and lift-off of every link with
 *  contacts, any of them and (for links with several) each one. */
export function eventOptions(creature: CreatureFile): { group: string; events: TransitionEvent[] }[] {
  const out: { group: string; events: TransitionEvent[] }[] = [];
  for (const l of creature.links) {
    const n = (l.contacts ?? []).length;
    if (n === 0) continue;
    const events: TransitionEvent[] = [];
    for (const on of ['touchdown', 'liftoff'] as const) {
      events.push({ on, link: l.name });
      if (n > 1) for (let i = 0; i < n; i++) events.push({ on, link: l.name, contact: i });
    }
    out.push({ group: l.name, events });
  }
  return out;
}

export const eventKey = (ev: TransitionEvent | null | undefined): string =>
  ev ? `${ev.on}|${ev.link}|${ev.contact ?? ''}` : '';

export function eventFromKey(key: string): TransitionEvent | null {
  if (!key) return null;
  const [on, link, contact] = key.split('|');
  const ev: TransitionEvent = { on: on as TransitionEvent['on'], link };
  if (contact !== '') ev.contact = Number(contact);
  return ev;
}

/** "touchdown of base", "lift-off of base contact 1". */
export function eventLabel(ev: TransitionEvent): string {
  return `${ev.on === 'touchdown' ? 'touchdown' : 'lift-off'} of ${ev.link}${ev.contact === undefined ? '' : ` contact ${ev.contact}`}`;
}

/** The short label drawn on the ring: ↓ for a touchdown, ↑ for a lift-off. */
export function eventShort(ev: TransitionEvent): string {
  return `${ev.on === 'touchdown' ? '↓' : '↑'}${ev.link}${ev.contact === undefined ? '' : `#${ev.contact}`}`;
}

/** Sets state k's event on a draft gait, keeping the version tag honest: /2 with `events` when
 *  any state has one, /1 without the field when none does. */
export function setEvent(g: GaitFile, k: number, ev: TransitionEvent | null): void {
  const events = g.events ? [...g.events] : g.poses.map(() => null);
  events[k] = ev;
  setEvents(g, events);
}

export function setEvents(g: GaitFile, events: (TransitionEvent | null)[]): void {
  if (events.some((e) => e)) {
    g.format = 'windup-gait/2';
    g.events = events;
  } else {
    g.format = 'windup-gait/1';
    delete g.events;
  }
}
