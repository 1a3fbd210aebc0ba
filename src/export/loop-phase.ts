// Where a loop that no whole number of frames closes should start. When n control cycles last
// N + ε frames (ε ≠ 0), the loop's last frame is ε/fps off the cycle's end, and the jump a player
// shows is the motion over that time: large at a touchdown (cheetah-synth starting at its wrap:
// 0.87 ms, 1.43 mm / 1.61°), tiny in a slow phase. The same N frames may start anywhere in the
// steady part ("frame k is the state at from + k/fps" still holds; only `from` moves), so the
// start is chosen among the whole time steps of one control cycle after the steady start (every
// phase of the cycle is then tried once) for the smallest measured loop error. One extra trial up
// to the last candidate's last frame gives both ends of every candidate: no prediction, the very
// states sampleFrames will export (the same runTrial, the same step rule as frameSteps).
import { MAX_LOOP_PHASES } from '../limits.ts';
import { runTrial, type Controller, type Model, type State } from '../sim/index.ts';

/** The loop bound (1 mm, 0.5°): a loop error is scored by the larger of its two fractions
 *  of it, so the start chosen is the one with the widest margin on both; ≤ 1 means within it. */
export const LOOP_TARGET_POSITION = 1e-3; // m
export const LOOP_TARGET_ANGLE_DEG = 0.5; // °

export interface LoopStart {
  from: number; // s, the chosen start, a whole step (n·dt)
  candidates: number; // starts tried
  position: number; // m, its loop error as loopError measures the exported table
  angleDeg: number; // °
  score: number; // max(position / 1 mm, angle / 0.5°)
}

/** Tries the starts firstStep, firstStep + stride, … below firstStep + cycleSteps for a loop of
 *  `frames` frames at `fps`; null if the trial fails before the last one's end. */
export function bestLoopStart(model: Model, ctrl: Controller, firstStep: number, cycleSteps: number, frames: number, fps: number, dt: number): LoopStart | null {
  const stride = Math.max(1, Math.ceil(cycleSteps / MAX_LOOP_PHASES));
  const count = Math.max(1, Math.ceil(cycleSteps / stride));
  const first = new Float64Array(count), last = new Float64Array(count);
  for (let j = 0; j < count; j++) {
    const from = (firstStep + j * stride) * dt;
    // frameSteps' rule for frames 0 and N of the span {from, from + N/fps}.
    first[j] = Math.round(from / dt);
    last[j] = Math.round((from + frames / fps) / dt);
  }
  const nB = model.nBody;
  let root = 0;
  for (let b = 0; b < nB; b++) if (model.parent[b] === -1) root = b;
  const a = new Float64Array(count * nB * 3), z = new Float64Array(count * nB * 3);
  let ia = 0, iz = 0;
  const pose = (s: State, out: Float64Array, j: number) => {
    for (let b = 0; b < nB; b++) {
      const at = (j * nB + b) * 3;
      out[at] = s.q[0] + s.ox[b];
      out[at + 1] = s.q[1] + s.oy[b];
      out[at + 2] = s.angle[b];
    }
  };
  const end = last[count - 1];
  const r = runTrial(model, ctrl, {
    duration: end * dt, dt, traceEvery: 1,
    onSample: (s) => {
      while (ia < count && first[ia] === s.steps) pose(s, a, ia++);
      while (iz < count && last[iz] === s.steps) pose(s, z, iz++);
    },
  });
  if (r.failed || ia < count || iz < count) return null;
  let best: LoopStart | null = null;
  for (let j = 0; j < count; j++) {
    // loopError's measure: link origins with the root's horizontal travel taken out, world angles.
    const o = j * nB * 3, travel = z[o + root * 3] - a[o + root * 3];
    let position = 0, angle = 0;
    for (let b = 0; b < nB; b++) {
      const at = o + b * 3;
      position = Math.max(position, Math.hypot(z[at] - a[at] - travel, z[at + 1] - a[at + 1]));
      angle = Math.max(angle, Math.abs(z[at + 2] - a[at + 2]));
    }
    const angleDeg = (angle * 180) / Math.PI;
    const score = Math.max(position / LOOP_TARGET_POSITION, angleDeg / LOOP_TARGET_ANGLE_DEG);
    // Strictly better only: ties keep the earliest start (deterministic, nearest the section).
    if (!best || score < best.score) best = { from: (firstStep + j * stride) * dt, candidates: count, position, angleDeg, score };
  }
  return best;
}
