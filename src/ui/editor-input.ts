// What the pose-graph editor accepts from a number field, kept apart from the DOM so it can be
// tested in Node: a value is clamped into its range (and the field then shows what was applied),
// an empty or non-numeric field is refused (the old value comes back), and each state's duration
// lies between a floor of max(1 ms, 10 steps) and a ceiling of 10 s.
import type { CreatureFile, GaitFile, TransitionEvent } from '../formats/types.ts';

export type Parsed = { ok: true; value: number; clamped: boolean } | { ok: false };

/** A number typed into a field, clamped into [min, max]; empty, blank or not a number is refused. */
export function parseField(raw: string, min: number, max: number): Parsed {
  if (raw.trim() === '') return { ok: false };
  const v = Number(raw);
  if (!Number.isFinite(v)) return { ok: false };
  const c = Math.min(max, Math.max(min, v));
  return { ok: true, value: c, clamped: c !== v };
}

/** A state's duration (or timeout) may not be shorter than 10 steps (nor 1 ms), nor longer than 10 s. */
export const MAX_STATE_SECONDS = 10;
export function durationLimits(creature: CreatureFile): [number, number] {
  return [Math.max(1e-3, 10 * creature.simulation.dt), MAX_STATE_SECONDS];
}

/** Period T scaled to `T` seconds: every duration keeps its share, within the limits. */
export function scaleDurations(durations: readonly number[], T: number, [lo, hi]: [number, number]): { durations: number[]; clamped: boolean } {
  const old = durations.reduce((a, b) => a + b, 0);
  let clamped = false;
  const out = durations.map((x) => {
    const v = Math.round(((x * T) / old) * 1e6) / 1e6;
    const c = Math.min(hi, Math.max(lo, v));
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
