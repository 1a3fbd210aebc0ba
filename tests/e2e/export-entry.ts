// Bundled into a page by export-formats.test.ts: a shipped gait's drawn exports made in the
// browser from the same files, to compare byte for byte with Node's.
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { EXPORT_FORMATS, type DrawOptions } from '../../src/export/registry.ts';
import { compile, compileGait } from '../../src/sim/index.ts';

export function drawnExports(creatureText: string, gaitText: string, to: number, draw: DrawOptions): Record<string, number[]> {
  const c = parseCreatureText(creatureText);
  if (!c.ok) throw new Error(c.errors.join('; '));
  const g = parseGaitText(gaitText, c.value);
  if (!g.ok) throw new Error(g.errors.join('; '));
  const model = compile(c.value);
  const table = sampleFrames(c.value, model, compileGait(model, g.value), { fps: 30, from: 0, to });
  const out: Record<string, number[]> = {};
  for (const id of ['lottie', 'svg', 'gif', 'sprites']) {
    const data = EXPORT_FORMATS.get(id)!.encode({ creature: c.value, table, meta: {}, draw });
    out[id] = Array.from(typeof data === 'string' ? new TextEncoder().encode(data) : data);
  }
  return out;
}
