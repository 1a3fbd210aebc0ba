// The frame table is the simulation itself: each frame equals the `simulate --trace` row of the
// step it samples, frame times follow the nearest-step rule, and the sampling is deterministic.
import { describe, expect, it } from 'vitest';
import { simulate } from '../../src/cli/simulate.ts';
import { ExportError, frameCount, frameSteps, sampleFrames } from '../../src/export/frames.ts';
import { csvFrame, csvHeader } from '../../src/export/keyframes.ts';
import { MAX_EXPORT_FRAMES } from '../../src/limits.ts';
import { scene } from './files.ts';

const luxo = scene('luxo', 'luxo-hop');

/** Every trace row of a trial (trace every step), by step. */
function traceRows(s: ReturnType<typeof scene>, duration: number): { header: string; rows: string[] } {
  let header = '';
  const rows: string[] = [];
  simulate(s.creature, s.gait, { duration, traceEvery: 1, trace: { header: (h) => (header = h), row: (r) => rows.push(r) } });
  return { header, rows };
}

describe('frames from the simulation', () => {
  it('equal the trace rows of the steps nearest from + k/fps (30 fps: 333.3 steps a frame)', () => {
    const t = sampleFrames(luxo.creature, luxo.model, luxo.ctrl, { fps: 30, from: 0.5, to: 1.5 });
    const { header, rows } = traceRows(luxo, 1.5);
    expect(t.count).toBe(31);
    expect(csvHeader(t)).toBe(header);
    for (let k = 0; k < t.count; k++) {
      const step = Math.round((0.5 + k / 30) / 1e-4);
      expect(t.step[k]).toBe(step);
      expect(t.time[k]).toBe(step * 1e-4);
      expect(Math.abs(t.time[k] - t.nominal[k])).toBeLessThanOrEqual(0.5e-4 + 1e-15);
      expect(csvFrame(t, k)).toBe(rows[step]);
    }
  });

  it('hit the frame times exactly when a frame is a whole number of steps (25 fps at 1e-4 s)', () => {
    const t = sampleFrames(luxo.creature, luxo.model, luxo.ctrl, { fps: 25, from: 0, to: 1 });
    expect(t.count).toBe(26);
    for (let k = 0; k < t.count; k++) expect(t.time[k]).toBeCloseTo(k / 25, 12);
  });

  it('place every joint point where both links say it is (kinematics, not the screen)', () => {
    const s = scene('cheetah', 'cheetah-bound');
    const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 24, from: 0, to: 2 });
    const nL = t.linkNames.length, nJ = t.jointNames.length;
    let worst = 0;
    for (let k = 0; k < t.count; k++) {
      for (let j = 0; j < nJ; j++) {
        for (const [link, [ax, ay]] of [[t.jointParent[j], t.parentAnchor[j]], [t.jointChild[j], t.childAnchor[j]]] as const) {
          const a = t.angle[k * nL + link];
          const x = t.originX[k * nL + link] + Math.cos(a) * ax - Math.sin(a) * ay;
          const y = t.originY[k * nL + link] + Math.sin(a) * ax + Math.cos(a) * ay;
          worst = Math.max(worst, Math.hypot(x - t.pivotX[k * nJ + j], y - t.pivotY[k * nJ + j]));
        }
        // The joint angle is the child's world angle minus the parent's.
        const d = t.angle[k * nL + t.jointChild[j]] - t.angle[k * nL + t.jointParent[j]] - t.jointAngle[k * nJ + j];
        expect(Math.abs(d)).toBeLessThan(1e-12);
      }
    }
    expect(worst).toBeLessThan(1e-9);
  });

  it('are the same to the bit when made again', () => {
    const a = sampleFrames(luxo.creature, luxo.model, luxo.ctrl, { fps: 60, from: 0, to: 0.5 });
    const b = sampleFrames(luxo.creature, luxo.model, luxo.ctrl, { fps: 60, from: 0, to: 0.5 });
    expect(Buffer.from(a.originX.buffer).equals(Buffer.from(b.originX.buffer))).toBe(true);
    expect(Buffer.from(a.jointTorque.buffer).equals(Buffer.from(b.jointTorque.buffer))).toBe(true);
  });

  it('count k = 0 … floor((to − from)·fps), a decimal span keeping its last frame', () => {
    expect(frameCount({ fps: 30, from: 0, to: 4 })).toBe(121);
    expect(frameCount({ fps: 30, from: 0, to: 0.1 })).toBe(4);
    expect(frameCount({ fps: 30, from: 1, to: 1 })).toBe(1);
    expect(Array.from(frameSteps({ fps: 30, from: 0, to: 0.1 }, 1e-4))).toEqual([0, 333, 667, 1000]);
  });

  it('refuse a bad span, naming the setting', () => {
    const bad = (fps: number, from: number, to: number, field: string) => {
      try {
        sampleFrames(luxo.creature, luxo.model, luxo.ctrl, { fps, from, to });
        expect.unreachable();
      } catch (e) {
        expect(e).toBeInstanceOf(ExportError);
        expect((e as ExportError).field).toBe(field);
      }
    };
    bad(0, 0, 1, 'fps');
    bad(NaN, 0, 1, 'fps');
    bad(20_000, 0, 1, 'fps'); // above MAX_EXPORT_FPS
    try {
      sampleFrames(luxo.creature, luxo.model, luxo.ctrl, { fps: 1000, from: 0, to: 1 }, 1e-2); // a frame shorter than a step
      expect.unreachable();
    } catch (e) {
      expect((e as ExportError).field).toBe('fps');
    }
    bad(30, -1, 1, 'from');
    bad(30, 2, 1, 'to');
    bad(30, 0, (MAX_EXPORT_FRAMES + 1) / 30, 'to');
  });
});
