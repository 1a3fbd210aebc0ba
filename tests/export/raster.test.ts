// The raster formats read back by real decoders in Node: the sprite sheet's PNG by pngjs, the GIF
// by omggif. At several frames every link is drawn in its colour where the frame table (mapped
// through the export's camera) puts its middle, the sky is the background and the ground band the
// ground's colour; the atlas describes the sheet; the GIF has one frame per frame with GIF delays
// that keep the total exact; the same input gives the same bytes.
import { GifReader } from 'omggif';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { FRAGILE_COLOUR, GROUND_FILL, LINK_COLOUR, exportCamera, jointRadius, parseHexColour, rodWidth, type DrawOptions } from '../../src/export/draw-style.ts';
import { gifDelays } from '../../src/export/gif.ts';
import { EXPORT_FORMATS } from '../../src/export/registry.ts';
import type { CreatureFile } from '../../src/formats/types.ts';
import type { FrameTable } from '../../src/export/frames.ts';
import { expectedEnds, tableOf } from './drawn.ts';

type Pixel = (x: number, y: number) => [number, number, number, number];
const segDist = (p: [number, number], a: [number, number], b: [number, number]) => {
  const dx = b[0] - a[0], dy = b[1] - a[1], L2 = dx * dx + dy * dy;
  const s = L2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2)) : 0;
  return Math.hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy);
};

/** Checks frame k of a decoded picture: each link's middle (where nothing drawn later covers it)
 *  has the link's colour exactly; returns how many links were checked. */
function checkFrame(px: Pixel, t: FrameTable, c: CreatureFile, draw: DrawOptions, k: number): number {
  const ends = expectedEnds(t, c, draw, k), cam = exportCamera(t, c, draw);
  const clear = rodWidth(cam.scale) / 2 + 2, dot = jointRadius(cam.scale) + 3;
  let checked = 0;
  ends.links.forEach((l, i) => {
    const mid: [number, number] = [(l.origin[0] + l.tip[0]) / 2, (l.origin[1] + l.tip[1]) / 2];
    const covered = ends.links.some((o, j) => j > i && segDist(mid, o.origin, o.tip) < clear + (c.links[j].height ?? 0) * cam.scale / 2)
      || ends.joints.some((p) => Math.hypot(mid[0] - p[0], mid[1] - p[1]) < dot);
    if (covered) return;
    const want = parseHexColour(c.links[i].fragile ? FRAGILE_COLOUR : LINK_COLOUR)!;
    expect(px(Math.floor(mid[0]), Math.floor(mid[1])).slice(0, 3), `frame ${k}, link ${t.linkNames[i]} at (${mid[0].toFixed(1)}, ${mid[1].toFixed(1)})`).toEqual(want);
    checked++;
  });
  return checked;
}

const CASES = [
  { creature: 'cheetah', gait: 'cheetah-bound', from: 1, to: 2, inPlace: false, draw: { width: 320, height: 180, background: '#ffffff' } },
  { creature: 'luxo', gait: 'luxo-hop', from: 0, to: 1, inPlace: true, draw: { width: 200, height: 160, background: null } },
  { creature: 'snake', gait: 'snake-wriggle', from: 0.5, to: 1.5, inPlace: false, draw: { width: 256, height: 128, background: '#204060' } },
];
const FRAMES = [0, 9, 21, 30];

describe('sprite sheet (pngjs) and GIF (omggif)', () => {
  it.each(CASES)('sprites of $gait: the atlas describes the sheet and each cell shows its frame', ({ creature, gait, from, to, inPlace, draw }) => {
    const { table, creature: c } = tableOf(creature, gait, 30, from, to, inPlace);
    const parts = EXPORT_FORMATS.get('sprites')!.parts!({ creature: c, table, meta: {}, draw }, `out/${gait}-sheet`);
    expect(parts.map((p) => p.suffix)).toEqual(['.png', '.json']);
    const png = PNG.sync.read(Buffer.from(parts[0].data as Uint8Array));
    const atlas = JSON.parse(parts[1].data as string);
    expect(atlas.meta.image).toBe(`${gait}-sheet.png`);
    expect(atlas.meta.size).toEqual({ w: png.width, h: png.height });
    const names = Object.keys(atlas.frames);
    expect(names).toHaveLength(table.count);
    expect(atlas.animations[c.name]).toEqual(names);
    const px = (ox: number, oy: number): Pixel => (x, y) => {
      const o = ((oy + y) * png.width + ox + x) * 4;
      return [png.data[o], png.data[o + 1], png.data[o + 2], png.data[o + 3]];
    };
    const cells = new Set<string>();
    for (const n of names) {
      const f = atlas.frames[n];
      expect(f).toMatchObject({ rotated: false, trimmed: false, sourceSize: { w: draw.width, h: draw.height }, spriteSourceSize: { x: 0, y: 0, w: draw.width, h: draw.height } });
      expect(f.frame.x + f.frame.w).toBeLessThanOrEqual(png.width);
      expect(f.frame.y + f.frame.h).toBeLessThanOrEqual(png.height);
      cells.add(`${f.frame.x},${f.frame.y}`);
    }
    expect(cells.size).toBe(names.length);
    let checked = 0;
    for (const k of FRAMES) {
      const { x, y } = atlas.frames[names[k]].frame;
      checked += checkFrame(px(x, y), table, c, draw, k);
      const sky = px(x, y)(1, 1), ground = px(x, y)(2, draw.height - 2);
      expect(sky).toEqual(draw.background ? [...parseHexColour(draw.background)!, 255] : [0, 0, 0, 0]);
      expect(ground).toEqual([...parseHexColour(GROUND_FILL)!, 255]);
    }
    expect(checked).toBeGreaterThanOrEqual(FRAMES.length * 2);
  });

  it.each(CASES)('GIF of $gait: one frame per frame, delays in 1/100 s that keep the total, each frame drawn where the table says', ({ creature, gait, from, to, inPlace, draw }) => {
    const { table, creature: c } = tableOf(creature, gait, 30, from, to, inPlace);
    const bytes = EXPORT_FORMATS.get('gif')!.encode({ creature: c, table, meta: {}, draw }) as Uint8Array;
    const gif = new GifReader(Buffer.from(bytes));
    expect([gif.width, gif.height, gif.numFrames()]).toEqual([draw.width, draw.height, table.count]);
    expect(gif.loopCount()).toBe(0);
    const delays = Array.from({ length: gif.numFrames() }, (_, i) => gif.frameInfo(i).delay);
    expect(delays).toEqual(gifDelays(table.count, 30));
    expect(new Set(delays)).toEqual(new Set([3, 4])); // 30 fps: 3.33 hundredths
    expect(delays.reduce((a, b) => a + b, 0)).toBe(Math.round((100 * table.count) / 30));
    let checked = 0;
    const rgba = new Uint8Array(draw.width * draw.height * 4);
    for (const k of FRAMES) {
      gif.decodeAndBlitFrameRGBA(k, rgba);
      checked += checkFrame((x, y) => { const o = (y * draw.width + x) * 4; return [rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]]; }, table, c, draw, k);
      expect(Array.from(rgba.subarray((draw.width + 1) * 4, (draw.width + 1) * 4 + 4))).toEqual(draw.background ? [...parseHexColour(draw.background)!, 255] : [0, 0, 0, 0]);
    }
    expect(checked).toBeGreaterThanOrEqual(FRAMES.length * 2);
  });

  it('a seamless loop leaves out its closing frame; the same input gives the same bytes', () => {
    const { table, creature: c } = tableOf('luxo', 'luxo-hop', 30, 0, 0.5);
    const draw = { width: 96, height: 64, background: '#ffffff' };
    const enc = (id: string, loop: boolean) => EXPORT_FORMATS.get(id)!.encode({ creature: c, table, meta: {}, draw, loop }) as Uint8Array;
    expect(new GifReader(Buffer.from(enc('gif', true))).numFrames()).toBe(table.count - 1);
    expect(Object.keys(JSON.parse(EXPORT_FORMATS.get('sprites')!.parts!({ creature: c, table, meta: {}, draw, loop: true }, 's')[1].data as string).frames)).toHaveLength(table.count - 1);
    expect(Buffer.from(enc('gif', false)).equals(Buffer.from(enc('gif', false)))).toBe(true);
    expect(Buffer.from(enc('sprites', false)).equals(Buffer.from(enc('sprites', false)))).toBe(true);
  });

  it('gif delays: exact rates stay exact, others alternate, none under 2/100 s', () => {
    expect(gifDelays(4, 25)).toEqual([4, 4, 4, 4]);
    expect(gifDelays(6, 30)).toEqual([3, 4, 3, 3, 4, 3]);
    expect(gifDelays(5, 50)).toEqual([2, 2, 2, 2, 2]);
    expect(gifDelays(3, 24).reduce((a, b) => a + b)).toBe(13);
  });

  it('Lottie: a 1-s loop of the 7-link cheetah is under 100 kB', () => {
    const { table, creature: c } = tableOf('cheetah', 'cheetah-bound', 30, 2, 3, true);
    expect(c.links).toHaveLength(7);
    const json = EXPORT_FORMATS.get('lottie')!.encode({ creature: c, table, meta: {}, draw: { width: 640, height: 360, background: '#ffffff' } }) as string;
    expect(json.length).toBeLessThan(100_000);
  });
});
