// Shipped creatures and gaits for the export tests, parsed and compiled.
import { readFileSync } from 'node:fs';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { compile, compileGait, type Controller, type Model } from '../../src/sim/index.ts';

const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');

export interface Scene { creature: CreatureFile; gait: GaitFile; model: Model; ctrl: Controller }

export function scene(creatureFile: string, gaitFile: string): Scene {
  const c = parseCreatureText(read(`creatures/${creatureFile}.json`));
  if (!c.ok) throw new Error(c.errors.join('; '));
  const g = parseGaitText(read(`gaits/${gaitFile}.json`), c.value);
  if (!g.ok) throw new Error(g.errors.join('; '));
  const model = compile(c.value);
  return { creature: c.value, gait: g.value, model, ctrl: compileGait(model, g.value) };
}
