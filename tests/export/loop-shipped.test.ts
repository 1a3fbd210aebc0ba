// The loop test: for every shipped gait that has a period, at 30, 24 and 60 fps, the
// exported cycle's first and last frames agree within 1 mm and 0.5° (loopError of the frames
// sampleFrames exports, not of the search's own figures). The gaits are the ones the app ships
// (public/creatures/index.json); the one made chaotic on purpose must report no cycle instead.
// The period is found once per gait (steadyCycle) and reused at the three frame rates.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loopAt, loopError, steadyCycle } from '../../src/export/cycle.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { scene } from './files.ts';

const index = JSON.parse(readFileSync(new URL('../../public/creatures/index.json', import.meta.url), 'utf8')) as { creatures: { file: string; gaits: string[] }[] };
const shipped = index.creatures.flatMap((c) => c.gaits.map((g) => [c.file.replace(/\.json$/, ''), g.replace(/\.json$/, '')] as const));
/** The shipped example of chaos (docs/analysis.md: verdict chaotic, no period). */
const CHAOTIC = new Set(['bounder-chaotic']);

describe('every shipped periodic gait loops seamlessly (issue 11)', () => {
  it('the shipped list is the app\'s, and has periodic gaits of every creature', () => {
    expect(shipped.length).toBeGreaterThanOrEqual(14);
    expect(new Set(shipped.map(([c]) => c)).size).toBe(index.creatures.length);
  });

  for (const [creature, gait] of shipped) {
    it(`${gait}: ${CHAOTIC.has(gait) ? 'no cycle, and says so' : 'last frame = first within 1 mm and 0.5° at 30, 24 and 60 fps'}`, () => {
      const s = scene(creature, gait);
      const st = steadyCycle(s.model, s.ctrl);
      for (const fps of [30, 24, 60]) {
        const c = loopAt(s.model, s.ctrl, st, fps);
        if (CHAOTIC.has(gait)) {
          expect(c.found).toBe(false);
          if (!c.found) expect(c.reason).toMatch(/no period found/);
          continue;
        }
        if (!c.found) throw new Error(`${gait} at ${fps} fps: ${c.reason}`);
        const t = sampleFrames(s.creature, s.model, s.ctrl, { fps, from: c.from, to: c.to });
        expect(t.count).toBe(c.frames + 1);
        const e = loopError(t);
        expect(e.position, `${gait} at ${fps} fps: position`).toBeLessThanOrEqual(1e-3);
        expect(e.angleDeg, `${gait} at ${fps} fps: angle`).toBeLessThanOrEqual(0.5);
        if (!st.found) throw new Error('found a loop without a period');
        const cycle = st.times[c.startCycle + 1] - st.times[c.startCycle];
        expect(c.shift).toBeGreaterThanOrEqual(-st.dt / 2); // from the section sample on…
        expect(c.shift).toBeLessThan(cycle); // …within one control cycle
        if (c.closingFps === null) expect(c.shift).toBe(0); // a loop that fits starts at the section, as before
        else {
          // The search measured what is exported: the same states, the same step rule.
          expect(c.measured!.position).toBeCloseTo(e.position, 12);
          expect(c.measured!.angleDeg).toBeCloseTo(e.angleDeg, 9);
        }
      }
    }, 120_000);
  }
});
