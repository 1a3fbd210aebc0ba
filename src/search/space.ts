// The parameter space of a gait search (synthesis issue, item 3): the angles of the n poses, each
// within its joint's actuator range (degrees, as in files), and optionally the period T (all
// states T/n) or every state's duration. With event transitions (issue 8 item 3), one more
// parameter per state says which event ends it: a categorical choice stored as a number in
// [0, nChoices) and floored, so every optimiser works on it unchanged; the durations are then
// the timeouts. A point is a Float64Array in that order.
import { getOwn } from '../formats/own.ts';
import { GAIT_FORMAT, GAIT_FORMAT_EVENTS, type GaitFile, type Interpolation, type TransitionEvent } from '../formats/types.ts';
import { updateKinematics } from '../sim/kinematics.ts';
import type { Model } from '../sim/model.ts';
import { createState } from '../sim/state.ts';

export type Timing = 'fixed' | 'period' | 'durations';
export type Transitions = 'timed' | 'events';

export interface SpaceSpec {
  nState: number; // poses in the ring
  interpolation: Interpolation;
  duration: number; // s, each state's duration when timing is fixed; the start otherwise
  timing: Timing;
  /** s, bounds of one state's duration when timing is searched, default [duration/2, 2·duration]. */
  durationRange?: [number, number];
  /** timed (default): durations alone; events: each state may also end on a foot's contact event. */
  transitions?: Transitions;
}

export interface Space {
  readonly spec: SpaceSpec;
  readonly nAct: number;
  readonly actNames: readonly string[];
  readonly size: number;
  readonly lower: Float64Array; // deg or s
  readonly upper: Float64Array;
  readonly labels: readonly string[]; // `poses[k].A1`, `period`, `durations[k]`, `events[k]`
  /** The choices of an `events[k]` parameter: index 0 is timed (null). Empty for timed spaces. */
  readonly eventChoices: readonly (TransitionEvent | null)[];
}

const RAD = 180 / Math.PI;

export function makeSpace(model: Model, spec: SpaceSpec): Space {
  const labels: string[] = [];
  const lower: number[] = [], upper: number[] = [];
  for (let k = 0; k < spec.nState; k++) {
    for (let i = 0; i < model.nAct; i++) {
      const b = model.actBody[i];
      labels.push(`poses[${k}].${model.actNames[i]}`);
      // Degrees as the file states them: rad → deg here is exact enough for bounds, and the
      // search clamps to these, so a point never leaves the file's range.
      lower.push(roundDeg(model.rangeMin[b] * RAD));
      upper.push(roundDeg(model.rangeMax[b] * RAD));
    }
  }
  const [dLo, dHi] = spec.durationRange ?? [spec.duration / 2, spec.duration * 2];
  if (spec.timing === 'period') {
    labels.push('period');
    lower.push(dLo * spec.nState);
    upper.push(dHi * spec.nState);
  } else if (spec.timing === 'durations') {
    for (let k = 0; k < spec.nState; k++) {
      labels.push(`durations[${k}]`);
      lower.push(dLo);
      upper.push(dHi);
    }
  }
  const eventChoices = spec.transitions === 'events' ? [null, ...footEvents(model)] : [];
  if (eventChoices.length > 0) {
    for (let k = 0; k < spec.nState; k++) {
      labels.push(`events[${k}]`);
      lower.push(0);
      upper.push(eventChoices.length);
    }
  }
  return Object.freeze({ spec, nAct: model.nAct, actNames: model.actNames, size: labels.length,
    lower: Float64Array.from(lower), upper: Float64Array.from(upper), labels, eventChoices });
}

/** Feet: links not marked fragile with a contact point within 5 mm of the lowest such point in the
 *  initial pose (what the creature lands and stands on: Luxo's base, the bounder's and cheetah's
 *  shins; creatures may start a little above the ground). Each gives two choices, touchdown and
 *  lift-off of any of its contacts, in link order. */
export function footEvents(model: Model): TransitionEvent[] {
  const s = createState(model);
  updateKinematics(model, s);
  const height = new Float64Array(model.nContact);
  let lowest = Infinity;
  for (let i = 0; i < model.nContact; i++) {
    const b = model.contactBody[i];
    height[i] = s.q[1] + s.oy[b] + s.sinA[b] * model.contactX[i] + s.cosA[b] * model.contactY[i];
    if (model.fragile[b] === 0) lowest = Math.min(lowest, height[i]);
  }
  const feet: string[] = [];
  for (let i = 0; i < model.nContact; i++) {
    const name = model.linkNames[model.contactBody[i]];
    if (model.fragile[model.contactBody[i]] === 0 && height[i] < lowest + 5e-3 && !feet.includes(name)) feet.push(name);
  }
  return feet.flatMap((link) => [{ on: 'touchdown' as const, link }, { on: 'liftoff' as const, link }]);
}

/** The event of a categorical value: floored, and the top of the range counts as the last choice. */
function eventChoice(space: Space, v: number): TransitionEvent | null {
  const n = space.eventChoices.length;
  const i = Math.floor(v);
  return space.eventChoices[i < 0 ? 0 : i >= n ? n - 1 : i];
}

/** Ranges come from files in whole or decimal degrees; undo the deg → rad → deg rounding. */
function roundDeg(v: number): number {
  return Math.round(v * 1e9) / 1e9;
}

/** The pose angles (deg), per-state durations (s) and, with event transitions, the event ending
 *  each state (null: timed) of a point. `events` is absent in timed spaces. */
export function decode(space: Space, x: ArrayLike<number>): { posesDeg: Float64Array; durations: Float64Array; events?: (TransitionEvent | null)[] } {
  const nPose = space.spec.nState * space.nAct;
  const posesDeg = Float64Array.from({ length: nPose }, (_, i) => x[i]);
  const durations = new Float64Array(space.spec.nState);
  if (space.spec.timing === 'period') durations.fill(x[nPose] / space.spec.nState);
  else if (space.spec.timing === 'durations') for (let k = 0; k < durations.length; k++) durations[k] = x[nPose + k];
  else durations.fill(space.spec.duration);
  if (space.eventChoices.length === 0) return { posesDeg, durations };
  const first = space.size - space.spec.nState;
  const events = Array.from({ length: space.spec.nState }, (_, k) => eventChoice(space, x[first + k]));
  return { posesDeg, durations, events };
}

export function randomPoint(space: Space, rng: () => number): Float64Array {
  const x = new Float64Array(space.size);
  for (let i = 0; i < space.size; i++) x[i] = space.lower[i] + (space.upper[i] - space.lower[i]) * rng();
  // Searched timing starts at the given duration; only poses are drawn at random.
  const nPose = space.spec.nState * space.nAct;
  if (space.spec.timing === 'period') x[nPose] = space.spec.duration * space.spec.nState;
  else if (space.spec.timing === 'durations') for (let k = 0; k < space.spec.nState; k++) x[nPose + k] = space.spec.duration;
  return x;
}

export function clampToSpace(space: Space, x: Float64Array): Float64Array {
  for (let i = 0; i < space.size; i++) x[i] = Math.min(space.upper[i], Math.max(space.lower[i], x[i]));
  return x;
}

/** The gait file of a point (angles and durations exactly as searched, so it reproduces its score). */
/** A point whose events are all timed is written as a timed /1 file (it runs bit-identically). */
export function toGaitFile(space: Space, creatureName: string, x: ArrayLike<number>, extra: Partial<GaitFile> = {}): GaitFile {
  const { posesDeg, durations, events } = decode(space, x);
  const poses = Array.from({ length: space.spec.nState }, (_, k) =>
    Object.fromEntries(space.actNames.map((name, i) => [name, posesDeg[k * space.nAct + i]])));
  const g: GaitFile = { format: GAIT_FORMAT, creature: creatureName, ...extra, interpolation: space.spec.interpolation,
    poses, durations: Array.from(durations) };
  if (events?.some((ev) => ev)) {
    g.format = GAIT_FORMAT_EVENTS;
    g.events = events.map((ev) => (ev ? { ...ev } : null));
  } else {
    g.format = GAIT_FORMAT;
    delete g.events;
  }
  return g;
}

/** A point from a gait file with the space's shape (for starting a search from a shipped gait). */
export function fromGaitFile(space: Space, gait: GaitFile): Float64Array {
  const x = new Float64Array(space.size);
  gait.poses.forEach((pose, k) => space.actNames.forEach((name, i) => (x[k * space.nAct + i] = getOwn(pose, name) ?? NaN)));
  const nPose = space.spec.nState * space.nAct;
  if (space.spec.timing === 'period') x[nPose] = gait.durations.reduce((a, b) => a + b, 0);
  else if (space.spec.timing === 'durations') gait.durations.forEach((d, k) => (x[nPose + k] = d));
  if (space.eventChoices.length > 0) {
    // An event on one contact of a foot starts as the same event on any of that foot's contacts;
    // an event the space does not offer at all (not a foot) starts as timed. The centre of the
    // choice's unit interval keeps it away from the floor's edges.
    const first = space.size - space.spec.nState;
    for (let k = 0; k < space.spec.nState; k++) {
      const ev = gait.events?.[k] ?? null;
      const i = ev ? space.eventChoices.findIndex((c) => c !== null && c.on === ev.on && c.link === ev.link) : 0;
      x[first + k] = Math.max(0, i) + 0.5;
    }
  }
  return x;
}
