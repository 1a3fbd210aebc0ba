// The Export panel draws sampled frames, not the screen: a frame's pose put back into a sim state
// (frame-draw.ts) has the very link origins, angles and joint points of the sampled table.
import { describe, expect, it } from 'vitest';
import { removeTravel } from '../../src/export/cycle.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { DEFAULT_DRAW } from '../../src/export/registry.ts';
import { FrameDrawer } from '../../src/ui/export/frame-draw.ts';
import { scene } from '../export/files.ts';

describe('FrameDrawer.pose', () => {
  for (const [creature, gait] of [['cheetah', 'cheetah-bound'], ['biped', 'biped-walk'], ['snake', 'snake-wriggle']]) {
    it(`${gait}: every link and joint where the table has it (in place too)`, () => {
      const s = scene(creature, gait);
      for (const inPlace of [false, true]) {
        const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 10, from: 0.5, to: 2.5 });
        if (inPlace) removeTravel(t);
        const d = new FrameDrawer(s.creature, t, DEFAULT_DRAW);
        const nL = t.linkNames.length, nJ = t.jointNames.length;
        let worst = 0;
        for (let k = 0; k < t.count; k++) {
          const st = d.pose(k);
          s.creature.links.forEach((l, i) => {
            const b = d.model.linkBody.get(l.name)!, at = k * nL + i;
            worst = Math.max(worst, Math.abs(st.q[0] + st.ox[b] - t.originX[at]), Math.abs(st.q[1] + st.oy[b] - t.originY[at]), Math.abs(st.angle[b] - t.angle[at]));
          });
          s.creature.joints.forEach((j, q) => {
            const b = d.model.jointBody.get(j.name)!, at = k * nJ + q;
            worst = Math.max(worst, Math.abs(st.q[0] + st.px[b] - t.pivotX[at]), Math.abs(st.q[1] + st.py[b] - t.pivotY[at]));
          });
        }
        expect(worst).toBeLessThan(1e-9);
      }
    });
  }
});
