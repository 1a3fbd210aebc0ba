// The Export panel's jobs (export-jobs.ts, run in the export worker) make the CLI's bytes for the
// drawn formats: a found cycle's `loop` flag drops the closing frame as --cycle does, the sprite
// sheet comes back as its two parts with the atlas naming the PNG's file name, and a video's odd
// picture size is refused naming the field.
import { describe, expect, it } from 'vitest';
import { findCycle, removeTravel } from '../../src/export/cycle.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { EXPORT_FORMATS } from '../../src/export/registry.ts';
import { runExportJob } from '../../src/ui/export/export-jobs.ts';
import { videoSizeProblem } from '../../src/ui/export/exporter.ts';
import { scene } from '../export/files.ts';

const s = scene('luxo', 'luxo-hop');
const cyc = findCycle(s.model, s.ctrl, 30);
if (!cyc.found) throw new Error(cyc.reason);
const span = { fps: 30, from: cyc.from, to: cyc.to };
const draw = { width: 64, height: 48, background: '#ffffff' };
const core = () => removeTravel(sampleFrames(s.creature, s.model, s.ctrl, span));
const job = (format: string, loop: boolean) => runExportJob({ kind: 'encode', files: { creature: s.creature, gait: s.gait }, span, inPlace: true, format, draw, meta: {}, loop, base: 'dir/hop-loop' });

describe('export jobs: the drawn formats as the CLI makes them', () => {
  it('a loop leaves its closing frame out of Lottie and GIF (and keeps it without the flag)', () => {
    for (const id of ['lottie', 'gif']) {
      for (const loop of [true, false]) {
        const r = job(id, loop);
        if (r.kind !== 'encode') throw new Error(r.kind);
        expect(r.data, `${id} loop ${loop}`).toEqual(EXPORT_FORMATS.get(id)!.encode({ creature: s.creature, table: core(), meta: {}, draw, loop }));
      }
    }
    const lottie = (loop: boolean) => { const r = job('lottie', loop); return JSON.parse(r.kind === 'encode' ? r.data as string : ''); };
    expect(lottie(true).op - lottie(true).ip).toBe(cyc.frames);
    expect(lottie(false).op - lottie(false).ip).toBe(cyc.frames + 1);
  });

  it('the sprite sheet: both parts, the atlas naming the PNG by its file name, as the core makes them', () => {
    const r = job('sprites', true);
    if (r.kind !== 'encode') throw new Error(r.kind);
    const want = EXPORT_FORMATS.get('sprites')!.parts!({ creature: s.creature, table: core(), meta: {}, draw, loop: true }, 'hop-loop');
    expect(r.parts!.map((p) => [p.suffix, p.mime])).toEqual([['.png', 'image/png'], ['.json', 'application/json']]);
    expect(r.parts).toEqual(want);
    expect(r.data).toEqual(want[0].data);
    const atlas = JSON.parse(r.parts![1].data as string);
    expect(atlas.meta.image).toBe('hop-loop.png');
    expect(Object.keys(atlas.frames)).toHaveLength(cyc.frames);
  });

  it('a video needs an even picture: an odd width or height is refused, naming it', () => {
    expect(videoSizeProblem({ width: 640, height: 360 })).toBeNull();
    expect(videoSizeProblem({ width: 641, height: 360 })?.detail).toEqual({ field: 'width', message: 'width: a video needs an even number of pixels (4:2:0 colour; got 641)' });
    expect(videoSizeProblem({ width: 640, height: 361 })?.detail.field).toBe('height');
  });
});
