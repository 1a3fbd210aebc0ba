// The export formats, one table shared by the CLI (`windup export`) and the app's Export panel, so
// that both write the same bytes for the same frames. A format encodes a sampled frame table (and
// the creature, for formats that draw it) into one file, or, for the sprite sheet, into several
// named parts written together (`parts`). Video needs the browser's WebCodecs and is not here: the
// CLI names it as browser-only.
import type { CreatureFile } from '../formats/types.ts';
import { framesBvh } from './bvh.ts';
import type { FrameTable } from './frames.ts';
import { framesCsv, framesJson } from './keyframes.ts';
import { strobeSvg } from './strobe.ts';
import type { DrawOptions } from './draw-style.ts';
import { framesGif } from './gif.ts';
import { framesLottie } from './lottie.ts';
import { spriteSheet } from './sprites.ts';
import { framesSvg } from './svg-anim.ts';

export type { DrawOptions } from './draw-style.ts';

export const DEFAULT_DRAW: DrawOptions = { width: 640, height: 360, background: '#ffffff' };

export interface ExportInput {
  creature: CreatureFile;
  table: FrameTable;
  /** What the file records about its origin (creature, gait, in place, cycle); data formats only. */
  meta: Record<string, unknown>;
  draw: DrawOptions;
  /** The table is one seamless cycle (its last frame is its first again): looping formats (Lottie,
   *  sprites, GIF) leave the last frame out so that it does not show twice at the wrap. */
  loop?: boolean;
}

/** One file of a several-file format: its name is the output's base name + `suffix`. */
export interface ExportPart {
  suffix: string; // e.g. '.png', '.json'
  mime: string;
  data: string | Uint8Array;
}

export interface ExportFormat {
  id: string;
  label: string; // shown in the app's format list
  ext: string; // file name extension, no dot
  mime: string;
  /** Draws the creature (uses `draw`; a bad size or colour is the caller's to check: checkDraw). */
  drawn?: boolean;
  /** The file; for a several-file format, its main part (the sprite sheet's PNG). */
  encode(input: ExportInput): string | Uint8Array;
  /** A several-file format: every part, written all or none; `base` is the output path or name
   *  without its extension (the atlas names the PNG by base + '.png', its file name only). */
  parts?(input: ExportInput, base: string): ExportPart[];
}

const fileName = (base: string) => base.split(/[\\/]/).pop()!;

function spriteParts(i: ExportInput, base: string): ExportPart[] {
  const { png, atlas } = spriteSheet(i.table, i.creature, i.draw, `${fileName(base)}.png`, i.loop);
  return [{ suffix: '.png', mime: 'image/png', data: png }, { suffix: '.json', mime: 'application/json', data: atlas }];
}

const FORMAT_LIST: ExportFormat[] = [
  { id: 'bvh', label: 'BVH skeleton (Blender)', ext: 'bvh', mime: 'text/plain', encode: (i) => framesBvh(i.table) },
  { id: 'csv', label: 'Keyframes CSV (simulate --trace columns)', ext: 'csv', mime: 'text/csv', encode: (i) => framesCsv(i.table) },
  { id: 'json', label: 'Keyframes JSON (frame table)', ext: 'json', mime: 'application/json', encode: (i) => framesJson(i.table, i.meta) },
  { id: 'lottie', label: 'Lottie JSON (After Effects, web players)', ext: 'json', mime: 'application/json', drawn: true, encode: (i) => framesLottie(i.table, i.creature, i.draw, i.loop) },
  { id: 'svg', label: 'Animated SVG (plays in a browser)', ext: 'svg', mime: 'image/svg+xml', drawn: true, encode: (i) => framesSvg(i.table, i.creature, i.draw) },
  { id: 'gif', label: 'Animated GIF', ext: 'gif', mime: 'image/gif', drawn: true, encode: (i) => framesGif(i.table, i.creature, i.draw, i.loop) },
  {
    id: 'sprites', label: 'Sprite sheet PNG + JSON atlas (Phaser, PixiJS)', ext: 'png', mime: 'image/png', drawn: true,
    encode: (i) => spriteParts(i, i.creature.name)[0].data, parts: spriteParts,
  },
  // Every frame of the table is one copy: sample it at the copies' times (strobe.ts strobeSpan).
  { id: 'strobe-svg', label: 'Strobe / film strip SVG (copies along the path)', ext: 'svg', mime: 'image/svg+xml', encode: (i) => strobeSvg(i.creature, i.table, i.draw) },
];

/** Formats that need the browser (WebCodecs): the CLI refuses them with a line that says so. */
export const BROWSER_ONLY_FORMATS = ['webm', 'mp4'] as const;

export const EXPORT_FORMATS: ReadonlyMap<string, ExportFormat> = new Map(FORMAT_LIST.map((f) => [f.id, f]));
