// src/ui has no import cycle, not even through `import type`: each part of the app can be read
// (and changed) knowing only what it imports. A cycle here fails with the files that form it.
import { existsSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { read, rel, uiFiles } from './ui-source.ts';

// import … from '…', import type … from '…', export … from '…', import '…', import('…')
const SPEC = /(?:\bfrom\s*|\bimport\s*\(?\s*)['"](\.{1,2}\/[^'"]+)['"]/g;
// new Worker(new URL('…', import.meta.url)): a worker is its own entry point (its own bundle), so the
// file that starts it does not import it; the worker importing its client's code is no cycle.
const WORKER = /new URL\(\s*['"](\.{1,2}\/[^'"]+)['"]/g;

const resolved = (file: string, text: string, re: RegExp) => [...new Set([...text.matchAll(re)].map((m) => resolve(dirname(file), m[1])))];

/** Relative imports of a file (type-only ones too), resolved to absolute paths. */
export const importsOf = (file: string, text = read(file)): string[] => resolved(file, text, SPEC);
/** Worker files a file starts by URL. */
export const workersOf = (file: string, text = read(file)): string[] => resolved(file, text, WORKER);

/** Every elementary cycle's first sighting by depth-first search, each as the files along it. */
export function findCycles(graph: Map<string, string[]>): string[][] {
  const state = new Map<string, 'open' | 'done'>();
  const stack: string[] = [];
  const cycles: string[][] = [];
  const visit = (n: string) => {
    state.set(n, 'open');
    stack.push(n);
    for (const m of graph.get(n) ?? []) {
      if (state.get(m) === 'open') cycles.push([...stack.slice(stack.indexOf(m)), m]);
      else if (!state.has(m)) visit(m);
    }
    stack.pop();
    state.set(n, 'done');
  };
  for (const n of graph.keys()) if (!state.has(n)) visit(n);
  return cycles;
}

describe('src/ui import graph', () => {
  it('finds a cycle when there is one (the check can fail)', () => {
    const g = new Map([['a', ['b']], ['b', ['c']], ['c', ['a']], ['d', ['a']]]);
    expect(findCycles(g)).toEqual([['a', 'b', 'c', 'a']]);
    expect(importsOf('/x/ui/a.ts', "import type { T } from '../b.ts';\nexport { u } from './c.ts';\nnew Worker(new URL('./w.ts', import.meta.url));"))
      .toEqual(['/x/b.ts', '/x/ui/c.ts']);
  });

  it('has no cycle, type-only imports included', () => {
    const files = uiFiles();
    const inUi = new Set(files);
    const graph = new Map(files.map((f) => [f, importsOf(f).filter((t) => inUi.has(t))]));
    // A stylesheet a module imports is no edge of the graph, but it must exist.
    const missing = files.flatMap((f) => [...importsOf(f), ...workersOf(f)].filter((t) => t.includes('/src/ui/') && !inUi.has(t) && !(t.endsWith('.css') && existsSync(t))).map((t) => `${rel(f)} → ${rel(t)}`));
    expect(missing, 'imports of src/ui files that do not exist').toEqual([]);
    expect(findCycles(graph).map((c) => c.map(rel).join(' → '))).toEqual([]);
  });
});
