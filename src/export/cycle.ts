// One seamless cycle (issue 11, item 2). A periodic gait is found with the analysis' own period
// detection (a Poincaré section at each wrap of the pose graph, paper §5); the loop starts at the
// first section sample from which the motion repeats (the transient over), and spans n control
// cycles, n a multiple of the period chosen so that n cycles last a whole number of frames at the
// export's fps (Luxo's 0.36-s hop is 10.8 frames at 30 fps; 5 hops are 54). Its last frame is then
// the first one again, and a player that shows frames 0 … N−1 on repeat never jumps. The travel
// per loop is kept (the toy walks off) or removed (in place): see removeTravel. A gait with no
// period (chaos, or a motion still settling) is reported as such; the caller exports a chosen span.
import { sectionTolerance } from '../analysis/bifurcation.ts';
import { detectPeriod } from '../analysis/periodicity.ts';
import { poincareSection } from '../analysis/poincare.ts';
import { MAX_SECTION_SECONDS, MIN_KEPT_CYCLES } from '../analysis/trust.ts';
import { MAX_LOOP_CYCLES } from '../limits.ts';
import type { Controller, Model } from '../sim/index.ts';
import type { FrameTable } from './frames.ts';
import { bestLoopStart } from './loop-phase.ts';

/** Control cycles of the section by default, as the trust verdict's (the first half only settles,
 *  for the detection); fewer for a slow gait (at most MAX_SECTION_SECONDS simulated). */
export const EXPORT_SECTION_CYCLES = 120;
/** A loop of n cycles is accepted once n·(cycle time) is this close to a whole number of frames (in
 *  frames: 1 % of a frame is 0.33 ms at 30 fps, a fraction of a millimetre at walking speeds). */
export const LOOP_FRAME_SLACK = 0.01;
/** The steady part starts where each section sample's pose matches the one a period later within
 *  a tenth of the loop targets (1 mm, 0.5°): the root's height within STEADY_POSITION, every
 *  angle within STEADY_ANGLE; its rates only within detection's 1 % (floors: sectionTolerance): a
 *  rate right at an impact wobbles by a few mrad/s for ever on some gaits, invisible in a loop. */
export const STEADY_POSITION = 1e-4; // m
export const STEADY_ANGLE = 1e-3; // rad (0.057°)
const DETECT_REL_TOL = 1e-2;

export type CycleResult =
  | {
    found: true;
    period: number; // control cycles per period (1: the gait's own, 2: a limp, …)
    cycles: number; // control cycles in the loop, a multiple of `period`
    startCycle: number; // the section sample (control cycle) the steady part starts at
    from: number; // s, exact simulated time of the loop's first frame
    to: number; // s, from + frames/fps: the loop's last frame, the first one again
    frames: number; // frame intervals in the loop (the file has frames + 1 frames)
    seconds: number; // s, the n cycles' length as simulated
    mismatch: number; // s, |frames/fps − seconds|: how far the last frame is from the cycles' end
    /** When no n ≤ MAX_LOOP_CYCLES fits within LOOP_FRAME_SLACK: the frame rate at which this loop
     *  is a whole number of frames (frames/seconds), else null. */
    closingFps: number | null;
    /** s, how far after the section sample the loop starts: 0 when it fits; otherwise the start
     *  within the next control cycle with the smallest loop error (loop-phase.ts). */
    shift?: number;
    /** Starts tried for that choice (absent when the loop fits), and the loop error measured there
     *  (what loopError gives for the exported frames). */
    phases?: number;
    measured?: { position: number; angleDeg: number };
  }
  | { found: false; reason: string; cycles: number };

export interface CycleOptions {
  dt?: number;
  /** Control cycles to simulate for the detection, default EXPORT_SECTION_CYCLES. */
  cycles?: number;
}

/** The frame-rate-free part of a cycle: the period and where the steady part starts (its section
 *  times), or why there is none. One per gait, reusable at any fps (loopAt). */
export type SteadyCycle =
  | { found: true; period: number; start: number; times: number[]; cycles: number; dt: number }
  | { found: false; reason: string; cycles: number };

/** Finds the steady cycle of `ctrl` on `model` and the span of a seamless loop at `fps`. */
export function findCycle(model: Model, ctrl: Controller, fps: number, o: CycleOptions = {}): CycleResult {
  return loopAt(model, ctrl, steadyCycle(model, ctrl, o), fps);
}

/** The period of `ctrl` on `model` and the section sample its steady part starts at. */
export function steadyCycle(model: Model, ctrl: Controller, o: CycleOptions = {}): SteadyCycle {
  let gaitPeriod = 0;
  for (let k = 0; k < ctrl.nState; k++) gaitPeriod += ctrl.durations[k];
  const cycles = Math.min(o.cycles ?? EXPORT_SECTION_CYCLES, Math.floor(MAX_SECTION_SECONDS / gaitPeriod));
  const transient = Math.floor(cycles / 2);
  if (cycles - transient < MIN_KEPT_CYCLES) {
    return { found: false, cycles, reason: `the gait's cycle (${gaitPeriod} s) is too long to check for a period (fewer than ${MIN_KEPT_CYCLES} cycles in ${MAX_SECTION_SECONDS} s)` };
  }
  const dt = o.dt ?? model.dt;
  const sec = poincareSection(model, ctrl, cycles, [], { dt });
  if (sec.failed) return { found: false, cycles, reason: `the trial failed: ${sec.reason}` };
  const floor = sectionTolerance(model.nDof);
  const kept = sec.states.slice(transient);
  const maxPeriod = Math.max(1, Math.min(16, Math.floor(kept.length / 3)));
  const p = detectPeriod(kept, { maxPeriod, tail: kept.length, absTol: floor }).period;
  if (p === null) {
    return { found: false, cycles, reason: `no period found in ${kept.length} control cycles after ${transient} settling ones: the gait is chaotic or still settling` };
  }
  const times = sec.times;
  // A gait with a lasting sub-millimetre wobble never matches the STEADY_* tolerances for good: then
  // ten times them (the loop targets themselves), and failing that the latest cycle that leaves a
  // period after it (the loop error says how well that closes).
  let start = steadyStart(sec.states, p, floor, model.nDof - 1, 1);
  if (start > times.length / 2) start = steadyStart(sec.states, p, floor, model.nDof - 1, 10);
  start = Math.min(start, times.length - 1 - p);
  return { found: true, period: p, start, times, cycles, dt };
}

/** The loop at `fps` in a steady cycle: n cycles, n a multiple of the period, that last a whole
 *  number of frames; if none does, the start within one control cycle that closes best. */
export function loopAt(model: Model, ctrl: Controller, st: SteadyCycle, fps: number): CycleResult {
  if (!st.found) return st;
  const { period: p, start, times, cycles, dt } = st;
  let best: { n: number; frames: number; mismatch: number } | null = null;
  for (let n = p; n <= MAX_LOOP_CYCLES && start + n < times.length; n += p) {
    const seconds = times[start + n] - times[start];
    const frames = Math.round(seconds * fps);
    const mismatch = Math.abs(frames / fps - seconds);
    if (frames >= 1 && (!best || mismatch < best.mismatch - 1e-12)) best = { n, frames, mismatch };
    if (best && best.mismatch * fps <= LOOP_FRAME_SLACK) break;
  }
  if (!best) return { found: false, cycles, reason: `period ${p} found, but the steady part (from cycle ${start}) is too short for one loop at ${fps} fps` };
  const seconds = times[start + best.n] - times[start];
  const fits = best.mismatch * fps <= LOOP_FRAME_SLACK;
  let from = times[start], shift = 0, phases: number | undefined, measured: { position: number; angleDeg: number } | undefined;
  if (!fits) {
    const s0 = Math.round(times[start] / dt), s1 = Math.round(times[start + 1] / dt);
    const b = bestLoopStart(model, ctrl, s0, Math.max(1, s1 - s0), best.frames, fps, dt);
    if (b) {
      from = b.from;
      shift = b.from - times[start];
      phases = b.candidates;
      measured = { position: b.position, angleDeg: b.angleDeg };
    }
  }
  return { found: true, period: p, cycles: best.n, startCycle: start, from, to: from + best.frames / fps, frames: best.frames,
    seconds, mismatch: best.mismatch, closingFps: fits ? null : best.frames / seconds, shift, phases, measured };
}

/** The first section sample from which every sample equals the one p later (STEADY_* × scale). */
function steadyStart(states: Float64Array[], p: number, floor: ArrayLike<number>, poseDims: number, scale: number): number {
  const n = states.length, dims = states[0].length;
  const tol = new Float64Array(dims);
  for (let d = 0; d < dims; d++) {
    let big = 0;
    for (let k = Math.floor(n / 2); k < n; k++) big = Math.max(big, Math.abs(states[k][d]));
    tol[d] = scale * (d === 0 ? STEADY_POSITION : d < poseDims ? STEADY_ANGLE : Math.max(DETECT_REL_TOL * big, floor[d]));
  }
  for (let k = n - 1 - p; k >= 0; k--) {
    for (let d = 0; d < dims; d++) if (Math.abs(states[k][d] - states[k + p][d]) > tol[d]) return k + 1;
  }
  return 0;
}

export interface LoopError {
  position: number; // m, largest distance of a link's frame origin in the last frame from the first's, the travel aside
  angleDeg: number; // °, largest difference of a link's world angle
  travel: number; // m, the root's horizontal travel from the first frame to the last
}

/** How far the last frame is from the first: the jump a looping player shows (travel aside). */
export function loopError(t: FrameTable): LoopError {
  const nL = t.linkNames.length, last = (t.count - 1) * nL;
  const travel = t.originX[last + t.rootLink] - t.originX[t.rootLink];
  let position = 0, angle = 0;
  for (let i = 0; i < nL; i++) {
    position = Math.max(position, Math.hypot(t.originX[last + i] - t.originX[i] - travel, t.originY[last + i] - t.originY[i]));
    angle = Math.max(angle, Math.abs(t.angle[last + i] - t.angle[i]));
  }
  return { position, angleDeg: (angle * 180) / Math.PI, travel };
}

/** In place: the root's horizontal travel over the table removed linearly in the frame index, so
 *  the last frame's root x equals the first's and the loop stays on the spot (a game sprite); the
 *  surge within the cycle stays. Every x (origins, centres of mass, joint points) moves by the same
 *  shift, recorded per frame in shiftX. Returns the table, changed. */
export function removeTravel(t: FrameTable): FrameTable {
  if (t.count < 2) return t;
  const nL = t.linkNames.length, nJ = t.jointNames.length, last = t.count - 1;
  const travel = t.originX[last * nL + t.rootLink] - t.originX[t.rootLink];
  for (let k = 0; k <= last; k++) {
    const shift = (travel * k) / last;
    t.shiftX[k] += shift;
    for (let i = 0; i < nL; i++) {
      t.originX[k * nL + i] -= shift;
      t.comX[k * nL + i] -= shift;
    }
    for (let j = 0; j < nJ; j++) t.pivotX[k * nJ + j] -= shift;
  }
  return t;
}
