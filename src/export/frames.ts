// Frames from the simulation, not the screen (issue 11, item 1): a trial sampled at an exact
// frame rate into a per-frame table of every link's world transform and every joint's angle.
// Pure TS (no DOM, no Node): the app, a worker and the CLI share it, so an export is the same bit
// for bit wherever it is made.
//
// The frame-time rule. Frame k is meant for t_k = from + k/fps, but the simulator only has states
// at whole steps n·dt. Frame k is the state at the step nearest t_k, n_k = round(t_k / dt) (ties
// up), and the table records that step's exact simulated time n_k·dt (the `t` of a `simulate
// --trace` row), never t_k itself: at 30 fps and dt 1e-4 s frame 1 is step 333, t = 0.0333 s. The
// error |t_k − n_k·dt| is at most dt/2 and does not accumulate (t_k is computed, not summed). A
// frame rate whose frame interval is a whole number of steps (25 fps at 1e-4 s) makes every frame
// exact. The trial is `runTrial` itself, sampled at every step, so a frame is the very state a
// trace row shows (after the forward stage: targets and torques are those applied next).
import { MAX_EXPORT_FPS, MAX_EXPORT_FRAMES, MAX_EXPORT_VALUES, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS } from '../limits.ts';
import type { CreatureFile } from '../formats/types.ts';
import { JOINT_ACTUATED, runTrial, type Controller, type Model, type State } from '../sim/index.ts';

/** A frame count is floor((to − from)·fps) + 1: this slack (in frames) keeps a decimal span such as
 *  0.1 s at 30 fps (2.9999999999999996 frames in floating point) from losing its last frame. */
const FRAME_SLACK = 1e-9;

/** An export that cannot be made from these inputs (bad span, a trial that blows up): its message
 *  names the setting (`fps`, `from`, `to`) or says what failed. */
export class ExportError extends Error {
  constructor(message: string, readonly field: string | null = null) {
    super(message);
    this.name = 'ExportError';
  }
}

export interface FrameSpan {
  fps: number; // frames per second, > 0
  from: number; // s, ≥ 0
  to: number; // s, ≥ from
}

/** The per-frame table. Link arrays are frame-major, `[k·links + i]`, links and joints in the
 *  creature file's order (the trace's). Positions are world metres, angles radians. */
export interface FrameTable {
  fps: number;
  from: number;
  to: number;
  dt: number;
  count: number;
  linkNames: string[];
  jointNames: string[];
  /** Per link: the parent link's index in linkNames (−1 for the root), its length, and the joint
   *  whose child it is (index in jointNames, −1 for the root). */
  linkParent: number[];
  linkLength: number[];
  linkJoint: number[];
  rootLink: number;
  /** Per joint: actuated (false: passive), parent and child link indices, anchors (link frames). */
  jointActuated: boolean[];
  jointParent: number[];
  jointChild: number[];
  parentAnchor: [number, number][];
  childAnchor: [number, number][];
  /** Per frame: from + k/fps, the step sampled, and its exact simulated time. */
  nominal: Float64Array;
  step: Float64Array;
  time: Float64Array;
  /** Per frame and link: the link frame's origin (its proximal end), world angle, centre of mass. */
  originX: Float64Array;
  originY: Float64Array;
  angle: Float64Array;
  comX: Float64Array;
  comY: Float64Array;
  /** Per frame and joint: the joint point (world), angle (child minus parent), clamped target (NaN
   *  for a passive joint), torque applied over the following step. */
  pivotX: Float64Array;
  pivotY: Float64Array;
  jointAngle: Float64Array;
  jointTarget: Float64Array;
  jointTorque: Float64Array;
  /** Horizontal shift removed from every x of frame k (0 unless made in place, cycle.ts). */
  shiftX: Float64Array;
}

/** Frames of a span: k = 0 … floor((to − from)·fps). Throws ExportError naming the bad setting. */
export function frameCount(span: FrameSpan): number {
  checkSpan(span);
  return Math.floor((span.to - span.from) * span.fps + FRAME_SLACK) + 1;
}

/** The step each frame samples: round((from + k/fps) / dt). */
export function frameSteps(span: FrameSpan, dt: number): Float64Array {
  const n = frameCount(span);
  const steps = new Float64Array(n);
  for (let k = 0; k < n; k++) steps[k] = Math.round((span.from + k / span.fps) / dt);
  return steps;
}

function checkSpan({ fps, from, to }: FrameSpan): void {
  if (!(Number.isFinite(fps) && fps > 0 && fps <= MAX_EXPORT_FPS)) throw new ExportError(`fps: must be a number > 0 and ≤ ${MAX_EXPORT_FPS} (got ${fps})`, 'fps');
  if (!(Number.isFinite(from) && from >= 0 && from <= MAX_TRIAL_SECONDS)) throw new ExportError(`from: must be a time in [0, ${MAX_TRIAL_SECONDS}] s (got ${from})`, 'from');
  if (!(Number.isFinite(to) && to >= from && to <= MAX_TRIAL_SECONDS)) throw new ExportError(`to: must be a time in [from, ${MAX_TRIAL_SECONDS}] s (got ${to} with from ${from})`, 'to');
  const frames = Math.floor((to - from) * fps + FRAME_SLACK) + 1;
  if (frames > MAX_EXPORT_FRAMES) throw new ExportError(`to: ${to - from} s at ${fps} fps is ${frames} frames; at most ${MAX_EXPORT_FRAMES} per export`, 'to');
}

/** Samples the trial of `ctrl` on `model` (compiled from `creature`) at the span's frames. */
export function sampleFrames(creature: CreatureFile, model: Model, ctrl: Controller | null, span: FrameSpan, dt = model.dt): FrameTable {
  const steps = frameSteps(span, dt);
  if (1 / span.fps < dt * (1 - 1e-12)) throw new ExportError(`fps: ${span.fps} fps is more than one frame per time step (dt ${dt} s); at most ${1 / dt} fps`, 'fps');
  const last = steps[steps.length - 1];
  if (last > MAX_TRIAL_STEPS) throw new ExportError(`to: ${span.to} s at dt ${dt} s is ${last} steps; at most ${MAX_TRIAL_STEPS} per trial`, 'to');
  const t = emptyTable(creature, model, span, dt, steps.length);
  if (t.count * 5 * (t.linkNames.length + t.jointNames.length) > MAX_EXPORT_VALUES) {
    throw new ExportError(`to: ${t.count} frames of ${t.linkNames.length} links are more than ${MAX_EXPORT_VALUES} numbers; shorten the span or lower the fps`, 'to');
  }
  t.step.set(steps);
  const linkBody = creature.links.map((l) => model.linkBody.get(l.name)!);
  const jointBody = creature.joints.map((j) => model.jointBody.get(j.name)!);
  const nL = linkBody.length, nJ = jointBody.length;
  let k = 0;
  const record = (s: State) => {
    // Several frames may fall on one step only for a rate near 1/dt; each gets the state.
    while (k < t.count && steps[k] === s.steps) {
      t.time[k] = s.t;
      const x0 = s.q[0], y0 = s.q[1];
      for (let i = 0; i < nL; i++) {
        const b = linkBody[i], at = k * nL + i;
        t.originX[at] = x0 + s.ox[b];
        t.originY[at] = y0 + s.oy[b];
        t.angle[at] = s.angle[b];
        t.comX[at] = x0 + s.cx[b];
        t.comY[at] = y0 + s.cy[b];
      }
      for (let j = 0; j < nJ; j++) {
        const b = jointBody[j], at = k * nJ + j;
        t.pivotX[at] = x0 + s.px[b];
        t.pivotY[at] = y0 + s.py[b];
        t.jointAngle[at] = s.q[2 + b];
        t.jointTarget[at] = model.jointType[b] === JOINT_ACTUATED ? s.target[b] : NaN;
        t.jointTorque[at] = s.torque[b];
      }
      k++;
    }
  };
  const r = runTrial(model, ctrl, { duration: last * dt, dt, traceEvery: 1, onSample: (s) => { if (s.steps >= steps[k]) record(s); } });
  if (r.failed || k < t.count) {
    const at = k < t.count ? ` before frame ${k} (t = ${(steps[k] * dt).toFixed(4)} s)` : '';
    throw new ExportError(`the trial failed${at}: ${r.reason ?? 'stopped early'}`);
  }
  return t;
}

function emptyTable(creature: CreatureFile, model: Model, span: FrameSpan, dt: number, count: number): FrameTable {
  const linkNames = creature.links.map((l) => l.name);
  const jointNames = creature.joints.map((j) => j.name);
  const linkIndex = new Map(linkNames.map((n, i) => [n, i]));
  const jointOfChild = new Map(creature.joints.map((j, i) => [j.child, i]));
  const nL = linkNames.length, nJ = jointNames.length;
  const f = (n: number) => new Float64Array(n);
  return {
    fps: span.fps, from: span.from, to: span.to, dt, count, linkNames, jointNames,
    linkParent: creature.links.map((l) => {
      const j = jointOfChild.get(l.name);
      return j === undefined ? -1 : linkIndex.get(creature.joints[j].parent)!;
    }),
    linkLength: creature.links.map((l) => l.length),
    linkJoint: creature.links.map((l) => jointOfChild.get(l.name) ?? -1),
    rootLink: linkIndex.get(creature.root)!,
    jointActuated: creature.joints.map((j) => model.jointType[model.jointBody.get(j.name)!] === JOINT_ACTUATED),
    jointParent: creature.joints.map((j) => linkIndex.get(j.parent)!),
    jointChild: creature.joints.map((j) => linkIndex.get(j.child)!),
    parentAnchor: creature.joints.map((j) => [j.parentAnchor[0], j.parentAnchor[1]]),
    childAnchor: creature.joints.map((j) => (j.childAnchor ? [j.childAnchor[0], j.childAnchor[1]] : [0, 0])),
    nominal: Float64Array.from({ length: count }, (_, k) => span.from + k / span.fps),
    step: f(count), time: f(count),
    originX: f(count * nL), originY: f(count * nL), angle: f(count * nL), comX: f(count * nL), comY: f(count * nL),
    pivotX: f(count * nJ), pivotY: f(count * nJ), jointAngle: f(count * nJ), jointTarget: f(count * nJ), jointTorque: f(count * nJ),
    shiftX: f(count),
  };
}
