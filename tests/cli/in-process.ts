// Helpers of the CLI safety tests: run `windup` in this process (fast: no tsx start-up per call),
// make variants of shipped files, and read a CSV back as RFC 4180 says.
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect } from 'vitest';
import { main } from '../../src/cli/main.ts';
import { csvParseRows } from 'd3';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const LUXO = join(ROOT, 'public/creatures/luxo.json');
export const HOP = join(ROOT, 'public/gaits/luxo-hop.json');

export interface Run { code: number; out: string[]; err: string[] }

/** `windup …argv` in-process: its exit code and what it printed on stdout and stderr (progress
 *  lines, written straight to process.stderr, are not captured). */
export async function windup(...argv: string[]): Promise<Run> {
  const out: string[] = [], err: string[] = [];
  const code = await main(argv, { out: (l) => out.push(l), err: (l) => err.push(l) });
  return { code, out, err };
}

/** Exit 2, exactly one line on stderr that contains `message`, nothing on stdout. */
export function expectUserError(r: Run, message: string): void {
  expect(r.code, r.err.join('\n')).toBe(2);
  expect(r.out).toEqual([]);
  expect(r.err).toHaveLength(1);
  expect(r.err[0].split('\n')).toHaveLength(1);
  expect(r.err[0]).toContain(message);
}

export const tempDir = (name: string) => mkdtempSync(join(tmpdir(), `windup-${name}-`));

/** A copy of a JSON file with one change, written to `path`. */
export function variant(file: string, path: string, edit: (json: any) => void): string {
  const json = JSON.parse(readFileSync(file, 'utf8'));
  edit(json);
  writeFileSync(path, JSON.stringify(json, null, 2));
  return path;
}

/** Luxo and its hop with joint A2 renamed `name` (and the creature renamed `creatureName`). */
export function renamedLuxo(dir: string, name: string, creatureName = 'Luxo'): { creature: string; gait: string } {
  const creature = variant(LUXO, join(dir, 'luxo-renamed.json'), (c) => {
    c.name = creatureName;
    for (const j of c.joints) if (j.name === 'A2') j.name = name;
    if (c.initial?.jointDeg && 'A2' in c.initial.jointDeg) {
      c.initial.jointDeg[name] = c.initial.jointDeg.A2;
      delete c.initial.jointDeg.A2;
    }
  });
  const gait = variant(HOP, join(dir, 'hop-renamed.json'), (g) => {
    g.creature = creatureName;
    for (const p of g.poses) {
      p[name] = p.A2;
      delete p.A2;
    }
  });
  return { creature, gait };
}

/** CSV read back by a real RFC 4180 reader (d3-dsv's, which the app already ships), row by row. */
export function readCsv(text: string): string[][] {
  return csvParseRows(text);
}
