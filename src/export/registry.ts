// The export formats, one table shared by the CLI (`windup export`) and the app's Export panel, so
// that both write the same bytes for the same frames. A format encodes a sampled frame table (and
// the creature, for formats that draw it) into one file. Video needs the browser's WebCodecs and
// is not here: the CLI names it as browser-only.
import type { CreatureFile } from '../formats/types.ts';
import { framesBvh } from './bvh.ts';
import type { FrameTable } from './frames.ts';
import { framesCsv, framesJson } from './keyframes.ts';
import { strobeSvg } from './strobe.ts';

/** Drawing settings for the formats that draw the creature (ignored by the data formats). */
export interface DrawOptions {
  width: number; // px
  height: number; // px
  background: string | null; // CSS colour, or null for transparent
}

export const DEFAULT_DRAW: DrawOptions = { width: 640, height: 360, background: '#ffffff' };

export interface ExportInput {
  creature: CreatureFile;
  table: FrameTable;
  /** What the file records about its origin (creature, gait, in place, cycle); data formats only. */
  meta: Record<string, unknown>;
  draw: DrawOptions;
}

export interface ExportFormat {
  id: string;
  label: string; // shown in the app's format list
  ext: string; // file name extension, no dot
  mime: string;
  encode(input: ExportInput): string | Uint8Array;
}

const FORMAT_LIST: ExportFormat[] = [
  { id: 'bvh', label: 'BVH skeleton (Blender)', ext: 'bvh', mime: 'text/plain', encode: (i) => framesBvh(i.table) },
  { id: 'csv', label: 'Keyframes CSV (simulate --trace columns)', ext: 'csv', mime: 'text/csv', encode: (i) => framesCsv(i.table) },
  { id: 'json', label: 'Keyframes JSON (frame table)', ext: 'json', mime: 'application/json', encode: (i) => framesJson(i.table, i.meta) },
  // Every frame of the table is one copy: sample it at the copies' times (strobe.ts strobeSpan).
  { id: 'strobe-svg', label: 'Strobe / film strip SVG (copies along the path)', ext: 'svg', mime: 'image/svg+xml', encode: (i) => strobeSvg(i.creature, i.table, i.draw) },
];

/** Formats that need the browser (WebCodecs): the CLI refuses them with a line that says so. */
export const BROWSER_ONLY_FORMATS = ['webm', 'mp4'] as const;

export const EXPORT_FORMATS: ReadonlyMap<string, ExportFormat> = new Map(FORMAT_LIST.map((f) => [f.id, f]));
