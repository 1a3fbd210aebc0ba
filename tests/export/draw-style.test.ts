// The drawing settings' checks and the shared camera: every frame's links inside the picture.
import { describe, expect, it } from 'vitest';
import { checkDraw, exportCamera, parseHexColour } from '../../src/export/draw-style.ts';
import { expectedEnds, tableOf } from './drawn.ts';

describe('draw settings and camera', () => {
  it('colours and sizes are checked, naming the setting', () => {
    expect(parseHexColour('#fff')).toEqual([255, 255, 255]);
    expect(parseHexColour('#3F6FB5')).toEqual([63, 111, 181]);
    for (const bad of ['fff', '#ffff', 'red', '#12345g']) expect(parseHexColour(bad)).toBeNull();
    expect(checkDraw({ width: 640, height: 360, background: null })).toBeNull();
    expect(checkDraw({ width: 15, height: 360, background: null })).toMatch(/^width: /);
    expect(checkDraw({ width: 640, height: 100.5, background: null })).toMatch(/^height: /);
    expect(checkDraw({ width: 640, height: 360, background: 'blue' })).toMatch(/^background: /);
  });

  it.each([['cheetah', 'cheetah-bound', false], ['snake', 'snake-wriggle', true], ['luxo', 'luxo-hop', true]] as const)(
    'the camera keeps every frame of %s inside the picture, the ground line at 78 %% of the height', (c, g, inPlace) => {
      const { table, creature } = tableOf(c, g, 30, 0, 4, inPlace);
      for (const draw of [{ width: 640, height: 360, background: null }, { width: 100, height: 300, background: null }]) {
        const cam = exportCamera(table, creature, draw);
        expect(cam.groundY).toBeCloseTo(0.78 * draw.height, 9);
        let minX = Infinity, maxX = -Infinity, minY = Infinity;
        for (let k = 0; k < table.count; k++) {
          for (const l of expectedEnds(table, creature, draw, k).links) {
            for (const p of [l.origin, l.tip]) { minX = Math.min(minX, p[0]); maxX = Math.max(maxX, p[0]); minY = Math.min(minY, p[1]); }
          }
        }
        expect(minX).toBeGreaterThanOrEqual(0);
        expect(maxX).toBeLessThanOrEqual(draw.width);
        expect(minY).toBeGreaterThanOrEqual(0);
        // It fills the picture in at least one direction (within the 5 % margin).
        const margin = 0.05 * Math.min(draw.width, draw.height);
        expect(Math.max((maxX - minX) / (draw.width - 2 * margin), (cam.groundY - minY) / (cam.groundY - margin))).toBeGreaterThan(0.9);
      }
    });
});
