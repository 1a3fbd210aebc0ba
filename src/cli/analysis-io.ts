// Shared plumbing of the analysis commands: load the creature and gait, name the outputs in the
// --out folder (default the current directory), and write them all or none (safe-write.ts).
import path from 'node:path';
import type { Files } from '../analysis/parameter-path.ts';
import { csvTable } from '../formats/csv.ts';
import { probeWritable, writeFilesSafe, type OutputFile } from './safe-write.ts';
import { parseCreatureText, parseGaitText } from '../formats/index.ts';
import { readInputText } from './read-input.ts';
import { loadCreature, loadGait, unwrap } from './simulate.ts';

export function loadFiles(creatureFile: string, gaitFile: string): Files {
  const creature = loadCreature(creatureFile, '--creature');
  return { creature, gait: loadGait(gaitFile, creature, '--gait') };
}

/** The files parsed from their text; `creatureName`, `gaitName` prefix any problem (as loadFiles does). */
export function filesFromText(creatureText: string, gaitText: string, creatureName: string, gaitName: string): Files {
  const creature = unwrap(creatureName, parseCreatureText(creatureText));
  return { creature, gait: unwrap(gaitName, parseGaitText(gaitText, creature)) };
}

/** loadFiles, also returning the texts read (a shard file records them and hashes them). */
export function loadFilesText(creatureFile: string, gaitFile: string): { files: Files; text: { creature: string; gait: string } } {
  // Read and checked in loadFiles' order, so the first problem reported is the same.
  const creatureText = readInputText(creatureFile, '--creature');
  const creature = unwrap(creatureFile, parseCreatureText(creatureText));
  const gaitText = readInputText(gaitFile, '--gait');
  return { files: { creature, gait: unwrap(gaitFile, parseGaitText(gaitText, creature)) }, text: { creature: creatureText, gait: gaitText } };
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
