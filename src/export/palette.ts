// One fixed palette for the GIF and the sprite sheet's indexed PNG: the drawing's own colours and
// the blends between every pair of them (the anti-aliased edges), so nothing is quantised away by
// guesswork and the same frames give the same bytes. A transparent background is entry 0, taken
// by pixels less than half covered. Frames are indexed only where they differ from the backdrop.
import { drawingColours, type Rect } from './raster.ts';
import type { DrawScene } from './draw-style.ts';

export type RGB = [number, number, number];
/** Blend steps between two of the drawing's colours (levels 1/8 … 7/8). */
const BLEND_STEPS = 8;
const MAX_COLOURS = 256;

export interface Palette { colours: RGB[]; transparent: boolean }

export function fixedPalette(sc: DrawScene): Palette {
  const base = drawingColours(sc), transparent = sc.background === null;
  const out: RGB[] = transparent ? [[0, 0, 0]] : [];
  out.push(...base);
  for (let a = 0; a < base.length; a++) {
    for (let b = a + 1; b < base.length; b++) {
      for (let s = 1; s < BLEND_STEPS; s++) {
        const f = s / BLEND_STEPS;
        out.push(base[a].map((c, i) => Math.round(c + (base[b][i] - c) * f)) as RGB);
      }
    }
  }
  return { colours: out.slice(0, MAX_COLOURS), transparent };
}

/** Maps RGBA pixels onto a palette: the nearest colour (squared RGB distance), cached per colour. */
export class Indexer {
  private readonly cache = new Map<number, number>();
  constructor(private readonly pal: Palette) {}

  /** Indices of rectangle r of `rgba` (w px wide) into `out` at (x0, y0) of a picture `stride` px wide. */
  index(rgba: Uint8Array, w: number, r: Rect, out: Uint8Array, stride: number, x0: number, y0: number): void {
    const { colours, transparent } = this.pal, first = transparent ? 1 : 0;
    for (let y = r[1]; y <= r[3]; y++) {
      for (let x = r[0], o = (y * w + x) * 4, p = (y0 + y) * stride + x0 + x; x <= r[2]; x++, o += 4, p++) {
        if (transparent && rgba[o + 3] < 128) {
          out[p] = 0;
          continue;
        }
        const key = (rgba[o] << 16) | (rgba[o + 1] << 8) | rgba[o + 2];
        let best = this.cache.get(key);
        if (best === undefined) {
          let bestD = Infinity;
          best = first;
          for (let i = first; i < colours.length; i++) {
            const c = colours[i], dr = c[0] - rgba[o], dg = c[1] - rgba[o + 1], db = c[2] - rgba[o + 2], d = dr * dr + dg * dg + db * db;
            if (d < bestD) { bestD = d; best = i; }
          }
          this.cache.set(key, best);
        }
        out[p] = best;
      }
    }
  }
}
