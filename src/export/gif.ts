// Animated GIF (issue 11 item 3) with gifenc: the rasteriser's frames mapped onto one fixed
// palette of the drawing's own colours and their blends (palette.ts).
// GIF delays are whole hundredths of a second: frame k lasts round(100(k+1)/fps) − round(100k/fps)
// of them, so the total stays exact where 1/fps is not a whole number of hundredths (30 fps:
// 3, 3, 4, 3, 3, 4 …). Browsers slow down any delay under 2/100 s, so a GIF is at most 50 fps.
// A transparent background is palette entry 0 (each frame replaces the last); it loops for ever.
import * as gifenc from 'gifenc';
import type { CreatureFile } from '../formats/types.ts';
import { drawScene, shownFrames, type DrawOptions } from './draw-style.ts';
import { ExportError, type FrameTable } from './frames.ts';
import { fixedPalette, Indexer } from './palette.ts';
import { backdropBytes, rasterFrames } from './raster.ts';
import { checkRasterBudget } from './sprites.ts';

// gifenc ships CommonJS for Node (its names under `default` when imported from ESM) and ESM for bundlers.
const gifModule = gifenc as typeof gifenc & { default?: typeof gifenc };
const GIFEncoder = gifModule.GIFEncoder ?? gifModule.default!.GIFEncoder;

export const GIF_MAX_FPS = 50;
/** Hundredths of a second frame k is shown, from the exact frame times (never under 2). */
export function gifDelays(frames: number, fps: number): number[] {
  const cs = (k: number) => Math.round((100 * k) / fps);
  return Array.from({ length: frames }, (_, k) => Math.max(2, cs(k + 1) - cs(k)));
}

/** The animated GIF of the table drawn at `draw`; `loop`: the table is one seamless cycle. */
export function framesGif(t: FrameTable, creature: CreatureFile, draw: DrawOptions, loop = false): Uint8Array {
  if (t.fps > GIF_MAX_FPS) throw new ExportError(`fps: a GIF shows at most ${GIF_MAX_FPS} frames per second (its delays are whole 1/100 s, and browsers slow down any under 2/100 s); got ${t.fps}`, 'fps');
  const n = shownFrames(t.count, loop);
  checkRasterBudget(n, draw);
  const sc = drawScene(t, creature, draw), pal = fixedPalette(sc), delays = gifDelays(n, t.fps), w = draw.width;
  const gif = GIFEncoder(), indexer = new Indexer(pal), index = new Uint8Array(w * draw.height);
  const whole: [number, number, number, number] = [0, 0, w - 1, draw.height - 1];
  indexer.index(backdropBytes(sc), w, whole, index, w, 0, 0);
  const base = index.slice();
  let prev: [number, number, number, number] = [0, 0, -1, -1];
  rasterFrames(sc, n, (k, rgba, drawn) => {
    for (let y = prev[1]; y <= prev[3]; y++) index.set(base.subarray(y * w + prev[0], y * w + prev[2] + 1), y * w + prev[0]);
    indexer.index(rgba, w, drawn, index, w, 0, 0);
    prev = [...drawn];
    gif.writeFrame(index, w, draw.height, { palette: k === 0 ? pal.colours : undefined, delay: delays[k] * 10, repeat: 0, transparent: pal.transparent, transparentIndex: 0, dispose: pal.transparent ? 2 : -1 });
  });
  gif.finish();
  return gif.bytes();
}
