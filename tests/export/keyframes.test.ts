// Keyframe data: the JSON holds the whole table with its units; the CSV is RFC 4180 with names as
// data, its numbers reading back to the table's exactly.
import { describe, expect, it } from 'vitest';
import { sampleFrames } from '../../src/export/frames.ts';
import { FRAMES_FORMAT, framesCsv, framesJson } from '../../src/export/keyframes.ts';
import { readCsv } from '../cli/in-process.ts';
import { scene } from './files.ts';

describe('keyframe data', () => {
  const s = scene('cheetah', 'cheetah-bound'); // has passive joints (no target)
  const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 24, from: 0.25, to: 1.25 });

  it('JSON: the table frame by frame, units in the header', () => {
    const j = JSON.parse(framesJson(t, { creature: s.creature.name }));
    expect(j.format).toBe(FRAMES_FORMAT);
    expect(j.creature).toBe(s.creature.name);
    expect(j.fps).toBe(24);
    expect(j.frameTime).toBe(1 / 24);
    expect(j.units.x).toBe('m');
    expect(j.units.angle).toBe('rad');
    expect(j.count).toBe(25);
    expect(j.frames).toHaveLength(25);
    expect(j.links.map((l: { name: string }) => l.name)).toEqual(t.linkNames);
    const nL = t.linkNames.length, nJ = t.jointNames.length;
    for (const k of [0, 12, 24]) {
      const f = j.frames[k];
      expect(f.t).toBe(t.time[k]);
      for (let i = 0; i < nL; i++) expect(f.links[i]).toEqual([t.originX[k * nL + i], t.originY[k * nL + i], t.angle[k * nL + i], t.comX[k * nL + i], t.comY[k * nL + i]]);
      for (let q = 0; q < nJ; q++) {
        expect(f.joints[q][0]).toBe(t.jointAngle[k * nJ + q]);
        expect(f.joints[q][1]).toBe(t.jointActuated[q] ? t.jointTarget[k * nJ + q] : null);
      }
    }
    expect(t.jointActuated.some((a) => !a)).toBe(true);
  });

  it('CSV: one row per frame, every number reading back exactly', () => {
    const rows = readCsv(framesCsv(t));
    expect(rows).toHaveLength(t.count + 1);
    const nL = t.linkNames.length;
    const col = rows[0].indexOf(`${t.linkNames[1]}.y`);
    for (let k = 0; k < t.count; k++) {
      expect(Number(rows[k + 1][0])).toBe(t.time[k]);
      expect(Number(rows[k + 1][col])).toBe(t.comY[k * nL + 1]);
    }
    const passive = t.jointActuated.indexOf(false);
    expect(rows[1][rows[0].indexOf(`${t.jointNames[passive]}.target`)]).toBe('');
  });
});
