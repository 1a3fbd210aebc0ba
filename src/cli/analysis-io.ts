// Shared plumbing of the analysis commands: load the creature and gait, name the outputs in the
// --out folder (default the current directory), and write them all or none (safe-write.ts).
import path from 'node:path';
import type { Files } from '../analysis/parameter-path.ts';
import { csvTable } from '../formats/csv.ts';
import { probeWritable, writeFilesSafe, type OutputFile } from './safe-write.ts';
import { loadCreature, loadGait } from './simulate.ts';

export function loadFiles(creatureFile: string, gaitFile: string): Files {
  const creature = loadCreature(creatureFile, '--creature');
  return { creature, gait: loadGait(gaitFile, creature, '--gait') };
}

/** Where a command writes when --out is not given: the folder it is run from. */
export const DEFAULT_OUT_DIR = '.';

/** The --out folder; it is made (with its parents) when the files are written. */
export function outputDir(dir: string | undefined): string {
  return dir ?? DEFAULT_OUT_DIR;
}

/** A CSV file's text: RFC 4180 fields (names are data: "knee, left" stays one column). */
export function csvText(header: readonly string[], rows: readonly (readonly (string | number | null)[])[]): string {
  return csvTable(header, rows);
}

export function outPath(dir: string, name: string): string {
  return path.join(dir, name);
}

/** Writes a command's outputs as one transaction; returns their paths for the summary. */
export function writeOutputs(files: readonly OutputFile[]): string[] {
  writeFilesSafe(files);
  return files.map((f) => f.path);
}

/** Fails before the work if any output in `dir` could not be written (probeWritable). */
export function probeOutputs(dir: string, names: readonly string[]): void {
  for (const n of names) probeWritable(path.join(dir, n));
}
