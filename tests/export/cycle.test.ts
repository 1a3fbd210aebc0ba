// One seamless cycle: for the shipped periodic gaits the loop found closes (last frame = first
// within 1 mm and 0.5°, the bound), spans whole frames and a multiple of the period; in
// place, the root ends where it started; a loop no whole number of frames fits starts where it
// closes best; a chaotic gait is reported as having no cycle. (Every shipped gait: loop-shipped.test.ts.)
import { describe, expect, it } from 'vitest';
import { findCycle, loopAt, loopError, removeTravel, steadyCycle } from '../../src/export/cycle.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { scene } from './files.ts';

const FPS = 30;

describe('the seamless cycle', () => {
  for (const [creature, gait] of [['luxo', 'luxo-hop'], ['bounder', 'bounder-bound'], ['pogo', 'pogo-hop'], ['trotter', 'trotter-walk']]) {
    it(`${gait}: the loop's last frame is its first within 1 mm and 0.5°`, () => {
      const s = scene(creature, gait);
      const c = findCycle(s.model, s.ctrl, FPS);
      if (!c.found) throw new Error(c.reason);
      expect(c.cycles % c.period).toBe(0);
      expect(c.to - c.from).toBeCloseTo(c.frames / FPS, 12);
      // The loop's length as simulated is within 1 % of a frame of a whole number of frames.
      expect(c.mismatch * FPS).toBeLessThanOrEqual(0.01);
      const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: FPS, from: c.from, to: c.to });
      expect(t.count).toBe(c.frames + 1);
      const e = loopError(t);
      expect(e.position).toBeLessThanOrEqual(1e-3);
      expect(e.angleDeg).toBeLessThanOrEqual(0.5);
      expect(e.travel).toBeGreaterThan(0.01); // it walks off…
      removeTravel(t);
      const nL = t.linkNames.length, r = t.rootLink;
      expect(Math.abs(t.originX[(t.count - 1) * nL + r] - t.originX[r])).toBeLessThan(1e-12); // …or stays on the spot
      expect(loopError(t).position).toBeCloseTo(e.position, 9);
      expect(t.shiftX[t.count - 1]).toBeCloseTo(e.travel, 12);
    });
  }

  it('when no whole number of frames fits, the frame rate that closes the loop is given, and closes it', () => {
    const s = scene('inchworm', 'inchworm-crawl'); // period 7: 7 cycles are 85.07 frames at 24 fps, no multiple fits
    const c = findCycle(s.model, s.ctrl, 24);
    if (!c.found) throw new Error(c.reason);
    expect(c.closingFps).not.toBeNull();
    const fps = +c.closingFps!.toFixed(4);
    const d = findCycle(s.model, s.ctrl, fps);
    if (!d.found) throw new Error(d.reason);
    expect(d.closingFps).toBeNull();
    const e = loopError(sampleFrames(s.creature, s.model, s.ctrl, { fps, from: d.from, to: d.to }));
    expect(e.position).toBeLessThanOrEqual(1e-3);
    expect(e.angleDeg).toBeLessThanOrEqual(0.5);
  });

  it('when no whole number of frames fits, the loop starts where it closes best: cheetah-synth, period 5, its wrap a touchdown', () => {
    const s = scene('cheetah', 'cheetah-synth');
    const st = steadyCycle(s.model, s.ctrl);
    const c = loopAt(s.model, s.ctrl, st, FPS);
    if (!c.found || !st.found) throw new Error('no cycle');
    expect(c.closingFps).not.toBeNull(); // 45 cycles are 350.03 frames: no multiple of 5 ≤ 64 fits
    const at = (from: number) => loopError(sampleFrames(s.creature, s.model, s.ctrl, { fps: FPS, from, to: from + c.frames / FPS }));
    const section = at(st.times[c.startCycle]), chosen = at(c.from);
    expect(section.position).toBeGreaterThan(1e-3); // at the wrap the 0.87-ms mismatch is a visible jump…
    expect(Math.max(chosen.position / 1e-3, chosen.angleDeg / 0.5)).toBeLessThan(Math.max(section.position / 1e-3, section.angleDeg / 0.5));
    expect(chosen.position).toBeLessThanOrEqual(1e-3); // …the start chosen within the next cycle closes
    expect(chosen.angleDeg).toBeLessThanOrEqual(0.5);
    expect(c.phases).toBe(Math.round((st.times[c.startCycle + 1] - st.times[c.startCycle]) / s.model.dt)); // every step of that cycle tried
    expect(Math.abs(c.from / s.model.dt - Math.round(c.from / s.model.dt))).toBeLessThan(1e-6); // a whole step
    const again = loopAt(s.model, s.ctrl, st, FPS);
    expect(again.found && again.from).toBe(c.from); // deterministic
  }, 60_000);

  it('the loop error is a real measure: an arbitrary span of the hop does not close', () => {
    const s = scene('luxo', 'luxo-hop');
    const e = loopError(sampleFrames(s.creature, s.model, s.ctrl, { fps: FPS, from: 1, to: 1.3 }));
    expect(e.position).toBeGreaterThan(1e-3);
  });

  it('a chaotic gait has no cycle, and says why', () => {
    const s = scene('bounder', 'bounder-chaotic');
    const c = findCycle(s.model, s.ctrl, FPS);
    expect(c.found).toBe(false);
    if (!c.found) expect(c.reason).toMatch(/no period found/);
  });
});
