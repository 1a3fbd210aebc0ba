// The Export panel's heavy work, as plain functions of plain data (so they run in the export
// worker, or in this thread where workers are unavailable): the trial sampled for the scrubber,
// the seamless cycle, a span's frame table, and a file in one of the registry's formats. Every
// frame comes from sampleFrames (the deterministic core), so the panel's CSV equals the CLI's.
import { findCycle, loopError, removeTravel, type CycleResult, type LoopError } from '../../export/cycle.ts';
import { ExportError, sampleFrames, type FrameSpan, type FrameTable } from '../../export/frames.ts';
import { EXPORT_FORMATS, type DrawOptions, type ExportPart } from '../../export/registry.ts';
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { compile, compileGait } from '../../sim/index.ts';

export interface Files { creature: CreatureFile; gait: GaitFile }

export type ExportJob =
  | { kind: 'timeline'; files: Files; fps: number; seconds: number }
  | { kind: 'cycle'; files: Files; fps: number }
  | { kind: 'span'; files: Files; span: FrameSpan; inPlace: boolean }
  | {
    kind: 'encode'; files: Files; span: FrameSpan; inPlace: boolean; format: string; draw: DrawOptions; meta: Record<string, unknown>;
    /** The span is one seamless cycle: looping formats leave its closing frame out (the CLI's --cycle). */
    loop: boolean;
    /** The file name without its extension: a several-file format's parts are named after it. */
    base: string;
  };

export type ExportReply =
  | { kind: 'timeline'; table: FrameTable }
  | { kind: 'cycle'; cycle: CycleResult }
  | { kind: 'span'; table: FrameTable; loop: LoopError }
  | { kind: 'encode'; data: string | Uint8Array; parts?: ExportPart[]; frames: number; loop: LoopError };

/** An export that failed, with the setting to blame (fps, from, to, strobe-count …) or null. */
export interface JobError { message: string; field: string | null }

function table(files: Files, span: FrameSpan, inPlace: boolean): FrameTable {
  const model = compile(files.creature);
  const t = sampleFrames(files.creature, model, compileGait(model, files.gait), span);
  return inPlace ? removeTravel(t) : t;
}

export function runExportJob(job: ExportJob): ExportReply {
  switch (job.kind) {
    case 'timeline':
      return { kind: 'timeline', table: table(job.files, { fps: job.fps, from: 0, to: job.seconds }, false) };
    case 'cycle': {
      const model = compile(job.files.creature);
      return { kind: 'cycle', cycle: findCycle(model, compileGait(model, job.files.gait), job.fps) };
    }
    case 'span': {
      const t = table(job.files, job.span, job.inPlace);
      return { kind: 'span', table: t, loop: loopError(t) };
    }
    case 'encode': {
      const format = EXPORT_FORMATS.get(job.format);
      if (!format) throw new ExportError(`format: ${job.format} is not one of ${[...EXPORT_FORMATS.keys()].join(', ')}`, 'format');
      const t = table(job.files, job.span, job.inPlace);
      const input = { creature: job.files.creature, table: t, meta: job.meta, draw: job.draw, loop: job.loop };
      const parts = format.parts?.(input, job.base);
      const data = parts ? parts[0].data : format.encode(input);
      return { kind: 'encode', data, parts, frames: t.count, loop: loopError(t) };
    }
  }
}

export function jobError(e: unknown): JobError {
  return { message: e instanceof Error ? e.message : String(e), field: e instanceof ExportError ? e.field : null };
}
