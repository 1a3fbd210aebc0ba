// Sprite sheet (issue 11 item 3): every frame drawn by the rasteriser into one PNG, in a grid (an
// 8-bit indexed PNG on the GIF's fixed palette, palette.ts: a quarter of RGBA's bytes to pack), and
// a JSON atlas in TexturePacker's "hash" layout, which Phaser (load.atlas) and PixiJS (Spritesheet,
// Assets.load) read: frames{name: {frame{x,y,w,h}, rotated, trimmed, spriteSourceSize, sourceSize,
// duration}}, animations{name: [frame names]} (PixiJS's animated sprite), meta{app, image, format,
// size, scale, frameRate}. Frames are untrimmed, in order, row by row; a seamless loop leaves out
// its last frame (the first again). Two files, the PNG and the atlas that names it, written together.
import { MAX_RASTER_PIXELS, MAX_SPRITE_SHEET_PIXELS, MAX_SPRITE_SHEET_PX } from '../limits.ts';
import type { CreatureFile } from '../formats/types.ts';
import { drawScene, shownFrames, type DrawOptions } from './draw-style.ts';
import { ExportError, type FrameTable } from './frames.ts';
import { encodePng } from './png.ts';
import { fixedPalette, Indexer } from './palette.ts';
import { backdropBytes, rasterFrames } from './raster.ts';

export interface SpriteGrid { columns: number; rows: number; width: number; height: number }

/** A near-square grid for `n` frames of w × h px; throws ExportError (`width`) past the limits. */
export function spriteGrid(n: number, w: number, h: number): SpriteGrid {
  const columns = Math.max(1, Math.min(n, Math.ceil(Math.sqrt((n * h) / w))));
  const rows = Math.ceil(n / columns), width = columns * w, height = rows * h;
  if (width > MAX_SPRITE_SHEET_PX || height > MAX_SPRITE_SHEET_PX || width * height > MAX_SPRITE_SHEET_PIXELS) {
    throw new ExportError(`width: ${n} frames of ${w} × ${h} px make a ${width} × ${height} px sheet; at most ${MAX_SPRITE_SHEET_PX} px a side and ${MAX_SPRITE_SHEET_PIXELS} px in all: lower --width/--height, --fps or the span`, 'width');
  }
  return { columns, rows, width, height };
}

/** Throws ExportError (`width`) when drawing `frames` pictures would pass MAX_RASTER_PIXELS. */
export function checkRasterBudget(frames: number, d: DrawOptions): void {
  if (frames * d.width * d.height > MAX_RASTER_PIXELS) {
    throw new ExportError(`width: ${frames} frames of ${d.width} × ${d.height} px are more than ${MAX_RASTER_PIXELS} pixels to draw; lower --width/--height, --fps or the span`, 'width');
  }
}

const frameName = (name: string, k: number) => `${name}-${String(k).padStart(4, '0')}`;

/** The sheet's PNG bytes and its atlas (JSON text naming `image`, the PNG's file name). */
export function spriteSheet(t: FrameTable, creature: CreatureFile, draw: DrawOptions, image: string, loop = false): { png: Uint8Array; atlas: string } {
  const n = shownFrames(t.count, loop);
  checkRasterBudget(n, draw);
  const g = spriteGrid(n, draw.width, draw.height);
  const sc = drawScene(t, creature, draw);
  const w = draw.width, h = draw.height, name = creature.name, frames: Record<string, unknown> = {}, names: string[] = [];
  const pal = fixedPalette(sc), indexer = new Indexer(pal), sheet = new Uint8Array(g.width * g.height);
  const base = new Uint8Array(w * h);
  indexer.index(backdropBytes(sc), w, [0, 0, w - 1, h - 1], base, w, 0, 0);
  rasterFrames(sc, n, (k, rgba, drawn) => {
    const x = (k % g.columns) * w, y = Math.floor(k / g.columns) * h;
    for (let r = 0; r < h; r++) sheet.set(base.subarray(r * w, (r + 1) * w), (y + r) * g.width + x);
    indexer.index(rgba, w, drawn, sheet, g.width, x, y);
    names.push(frameName(name, k));
    frames[frameName(name, k)] = { frame: { x, y, w, h }, rotated: false, trimmed: false, spriteSourceSize: { x: 0, y: 0, w, h }, sourceSize: { w, h }, duration: 1000 / t.fps };
  });
  const atlas = {
    frames,
    animations: { [name]: names },
    meta: { app: 'Windup', version: '1', image, format: 'RGBA8888', size: { w: g.width, h: g.height }, scale: '1', frameRate: t.fps, frameTimes: Array.from(t.time.subarray(0, n)) },
  };
  return { png: encodePng(g.width, g.height, sheet, pal), atlas: JSON.stringify(atlas, null, 1) + '\n' };
}
