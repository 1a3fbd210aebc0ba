// The cyclic pose control graph (paper §2): a ring of n poses with timed transitions.
// `hold` keeps state k's pose for its duration (step changes of the target); `linear` moves the
// target from pose k towards pose k+1 over state k's duration. Open loop: time alone decides,
// unless a state ends on a contact event (paper §6's sensor-driven transitions): then a touchdown
// or lift-off of a named contact ends it, or its duration as a timeout, whichever comes first.
import type { GaitFile, TransitionEvent } from '../formats/types.ts';
import { MAX_STATES_PER_STEP } from '../limits.ts';
import type { Model } from './model.ts';
import type { State } from './state.ts';

const DEG = Math.PI / 180;
const MAX_ENTERED = MAX_STATES_PER_STEP; // a private copy: an imported binding is loaded from its cell and checked at every use

export interface Controller {
  readonly nState: number;
  readonly nAct: number;
  readonly linear: boolean;
  readonly poses: Float64Array; // rad, (nState·nAct) pose k, actuated joint i at k·nAct + i
  readonly durations: Float64Array; // s, (nState) the timeout of a state that ends on an event
  readonly hasEvents: boolean; // false: the timed controller, untouched by any of the below
  readonly eventKind: Uint8Array; // (nState) EVENT_NONE | EVENT_TOUCHDOWN | EVENT_LIFTOFF
  readonly eventFirst: Int32Array; // (nState) first model contact index watched
  readonly eventCount: Int32Array; // (nState) contacts watched (a link's contacts are consecutive)
}

const NONE = 0, TOUCHDOWN = 1, LIFTOFF = 2; // private copies for the step, as MAX_ENTERED
export const EVENT_NONE = NONE;
export const EVENT_TOUCHDOWN = TOUCHDOWN;
export const EVENT_LIFTOFF = LIFTOFF;

/** Builds a controller from pose angles in radians (model.actNames order), durations and, per
 *  state, the event that ends it (null or absent: timed). Throws on an event naming a link or
 *  contact the model lacks (files are validated first; this guards searches and tests). */
export function makeController(model: Model, poses: Float64Array, durations: Float64Array, linear: boolean,
  events?: readonly (TransitionEvent | null)[]): Controller {
  const nState = durations.length;
  if (poses.length !== nState * model.nAct) throw new Error('makeController: poses length must be nState·nAct');
  const eventKind = new Uint8Array(nState), eventFirst = new Int32Array(nState), eventCount = new Int32Array(nState);
  let hasEvents = false;
  if (events) {
    if (events.length !== nState) throw new Error('makeController: events length must be nState');
    for (let k = 0; k < nState; k++) {
      const ev = events[k];
      if (!ev) continue;
      const [first, count] = contactRange(model, ev);
      eventKind[k] = ev.on === 'touchdown' ? EVENT_TOUCHDOWN : EVENT_LIFTOFF;
      eventFirst[k] = first;
      eventCount[k] = count;
      hasEvents = true;
    }
  }
  return Object.freeze({ nState, nAct: model.nAct, linear, poses, durations, hasEvents, eventKind, eventFirst, eventCount });
}

/** [first, count] of the model contacts an event watches: one contact, or all of the link's. */
export function contactRange(model: Model, ev: TransitionEvent): [number, number] {
  const b = model.linkBody.get(ev.link);
  if (b === undefined) throw new Error(`event: no link named "${ev.link}"`);
  let first = -1, count = 0;
  for (let i = 0; i < model.nContact; i++) {
    if (model.contactBody[i] !== b) continue;
    if (first < 0) first = i;
    count++;
  }
  if (count === 0) throw new Error(`event: link "${ev.link}" has no contacts`);
  if (ev.contact === undefined) return [first, count];
  if (!(ev.contact >= 0 && ev.contact < count)) throw new Error(`event: link "${ev.link}" has no contact ${ev.contact}`);
  return [first + ev.contact, 1];
}

/**
 * Builds a controller from pose angles in degrees (state k, actuated joint i at k·nAct + i, in
 * model.actNames order). Searches use this too, so that a gait they write to a file (in degrees)
 * compiles back to bit-identical radians and reproduces its recorded score exactly.
 */
export function controllerFromDegrees(model: Model, posesDeg: ArrayLike<number>, durations: ArrayLike<number>, linear: boolean,
  events?: readonly (TransitionEvent | null)[]): Controller {
  const poses = new Float64Array(posesDeg.length);
  for (let i = 0; i < poses.length; i++) poses[i] = posesDeg[i] * DEG;
  return makeController(model, poses, Float64Array.from(durations), linear, events);
}

/** Compiles a validated gait file for a model (pose angles are degrees in files). */
export function compileGait(model: Model, gait: GaitFile): Controller {
  const nState = gait.poses.length;
  const deg = new Float64Array(nState * model.nAct);
  for (let k = 0; k < nState; k++) {
    const pose = gait.poses[k];
    for (let i = 0; i < model.nAct; i++) {
      // Own keys only: a joint named "constructor" must not read Object.prototype.constructor.
      const name = model.actNames[i];
      const v = Object.hasOwn(pose, name) ? pose[name] : undefined;
      if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`compileGait: poses[${k}] has no angle for joint "${name}"`);
      deg[k * model.nAct + i] = v;
    }
  }
  return controllerFromDegrees(model, deg, gait.durations, gait.interpolation === 'linear', gait.events);
}

/** Writes the clamped desired angle of every actuated joint at the state's current time. */
export function updateTargets(m: Model, s: State, ctrl: Controller): void {
  const nAct = ctrl.nAct;
  const k = s.ctrlIndex;
  const base = k * nAct;
  const next = (k + 1 === ctrl.nState ? 0 : k + 1) * nAct; // not %: an integer division every step
  const alpha = ctrl.linear ? s.ctrlTime / ctrl.durations[k] : 0;
  const poses = ctrl.poses, target = s.target, actBody = m.actBody, lo = m.rangeMin, hi = m.rangeMax;
  for (let i = 0; i < nAct; i++) {
    const b = actBody[i];
    let th = poses[base + i];
    if (alpha !== 0) th += (poses[next + i] - th) * alpha;
    // The actuator's range bounds the target whatever the pose says (files are validated, but
    // search and sweeps may propose anything).
    if (th < lo[b]) th = lo[b];
    else if (th > hi[b]) th = hi[b];
    target[b] = th;
  }
}

/** Advances the controller clock by dt, moving round the ring when a state's time is up or, for a
 *  state that ends on an event, when its contact edge happened in this step. Runs after the step's
 *  contacts were updated (step.ts: at the end of integrate), so the new state's targets apply
 *  from the next step on. */
export function advanceController(s: State, ctrl: Controller, dt: number): void {
  if (ctrl.hasEvents && eventEdge(s, ctrl)) return;
  let t = s.ctrlTime + dt;
  let k = s.ctrlIndex;
  // A tolerance of a millionth of a step keeps durations that are whole multiples of dt exact
  // despite rounding in the running sum. Bounded: durations of 0, negative or far below dt (never
  // in a validated gait) would otherwise spin here for ever; the trial sees ctrlOverrun and fails.
  let entered = 0;
  while (t >= ctrl.durations[k] - dt * 1e-6) {
    if (++entered > MAX_ENTERED) {
      s.ctrlOverrun++;
      t = 0;
      break;
    }
    t -= ctrl.durations[k];
    if (++k === ctrl.nState) {
      k = 0;
      s.ctrlCycles++;
    }
    if (t < 0) t = 0;
  }
  s.ctrlTime = t;
  s.ctrlIndex = k;
}

/** The event of the current state, checked against the previous step's contacts: on an edge the
 *  next state is entered with its clock at 0 and true is returned. Edges of the step in which a
 *  state was entered are not its own (they were compared before it began), so an event counts
 *  only after entry. The contact copy is refreshed here, every step, whatever the state. */
function eventEdge(s: State, ctrl: Controller): boolean {
  const on = s.contactOn, prev = s.contactPrev;
  const k = s.ctrlIndex;
  const kind = ctrl.eventKind[k];
  let fired = false;
  if (kind !== NONE && s.contactPrevStep === s.steps - 1) {
    const end = ctrl.eventFirst[k] + ctrl.eventCount[k];
    for (let i = ctrl.eventFirst[k]; i < end; i++) {
      if (kind === TOUCHDOWN ? prev[i] === 0 && on[i] === 1 : prev[i] === 1 && on[i] === 0) { fired = true; break; }
    }
  }
  prev.set(on);
  s.contactPrevStep = s.steps;
  if (fired) {
    if (k + 1 === ctrl.nState) {
      s.ctrlIndex = 0;
      s.ctrlCycles++;
    } else s.ctrlIndex = k + 1;
    s.ctrlTime = 0;
  }
  return fired;
}
