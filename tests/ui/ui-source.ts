// The app's source files, read for the structure tests (import graph, function length).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const UI = join(ROOT, 'src/ui');

/** Every .ts file under src/ui, as absolute paths. */
export function uiFiles(dir = UI): string[] {
  return readdirSync(dir).sort().flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? uiFiles(p) : p.endsWith('.ts') ? [p] : [];
  });
}

export const rel = (p: string): string => relative(ROOT, p);
export const read = (p: string): string => readFileSync(p, 'utf8');
