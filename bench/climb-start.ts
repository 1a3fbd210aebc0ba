// The start every benchmark climb shares: a shipped creature with the experiments' settings at
// dt = 1e-4 s (4-s trials, the single objective), and the best of 12 random gaits for a seed.
import { readFileSync } from 'node:fs';
import { parseCreatureText } from '../src/formats/index.ts';
import type { EvalJob } from '../src/search/evaluation.ts';
import { createInlineEvaluator } from '../src/search/evaluator.ts';
import { experimentSettings } from '../src/search/experiments.ts';
import { generateAndTest } from '../src/search/generate-and-test.ts';
import { makeSpace, type Space } from '../src/search/space.ts';
import { compile } from '../src/sim/index.ts';

export interface ClimbSetup { space: Space; single: EvalJob }

/** A shipped creature's search space and its single-objective job. */
export function climbSetup(name: string): ClimbSetup {
  const c = parseCreatureText(readFileSync(new URL(`../public/creatures/${name}.json`, import.meta.url), 'utf8'));
  if (!c.ok) throw new Error(name);
  const s = experimentSettings(c.value, 1, 1e-4);
  return { space: makeSpace(compile(c.value), s.space), single: { creature: c.value, space: s.space, trial: { ...s.trial, ensemble: undefined } } };
}

/** The best of 12 random gaits for `seed`: where a benchmark climb starts. */
export async function climbStart(setup: ClimbSetup, seed: number): Promise<Float64Array> {
  return (await generateAndTest(createInlineEvaluator(setup.single), setup.space, 12, 1, seed)).modes[0].x;
}
