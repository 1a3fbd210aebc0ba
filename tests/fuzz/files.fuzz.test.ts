// Property: a mutated shipped creature or gait either loads (then it is within every limit, a
// short trial gives finite numbers or failed: true, and it round-trips through its serialiser) or
// is refused with a short list of one-line errors naming the field — never a throw or a hang.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCreatureText, parseGaitText, serialiseCreature, serialiseGait, type CreatureFile, type GaitFile } from '../../src/formats/index.ts';
import { compile, compileGait, runTrial, type TrialResult } from '../../src/sim/index.ts';
import { checkFileLimits, checkResult, checkTrial, deepEqual, Figures, guard, SIM_SECONDS, type Violation } from './checks.ts';
import { shippedPairs } from './corpus.ts';
import { judge, SEED } from './known.ts';
import { fileCaseArb, mutatePair, renameArb, type FileCase, type Op } from './mutate.ts';

const PAIRS = shippedPairs();
const RUNS = 300;
const RENAME_RUNS = 60;
const fig = new Figures('files');
const names = new Figures('names');
afterAll(() => { fig.print(); names.print(); });

/** Names a program treats specially; as joint or link names they are data like any other. */
const SPECIAL_NAMES = new Set(['__proto__', 'constructor', 'prototype', 'toString', 'hasOwnProperty', 'valueOf', 'a,b']);

function roundTrip(kind: 'creature' | 'gait', value: CreatureFile | GaitFile, creature?: CreatureFile): Violation[] {
  const r = guard(() => {
    const text = kind === 'creature' ? serialiseCreature(value as CreatureFile) : serialiseGait(value as GaitFile);
    return kind === 'creature' ? parseCreatureText(text) : parseGaitText(text, creature);
  });
  if ('violation' in r) return [r.violation];
  if (!r.value.ok) return [{ kind: 'round-trip', detail: `${kind} no longer loads: ${r.value.errors[0]}` }];
  return deepEqual(r.value.value, value) ? [] : [{ kind: 'round-trip', detail: `${kind} loads back different` }];
}

/** All checks of one case: the creature alone, then the gait against it (or alone when the
 *  creature is refused, as a gait file opened on its own), then the pair in a short trial. */
function checkPair(creatureText: string, gaitText: string, fig: Figures): Violation[] {
  const cr = guard(() => parseCreatureText(creatureText));
  if ('violation' in cr) return [cr.violation];
  const v = checkResult(cr.value);
  const creature = cr.value.ok ? cr.value.value : undefined;
  const gr = guard(() => parseGaitText(gaitText, creature));
  if ('violation' in gr) return [...v, gr.violation];
  v.push(...checkResult(gr.value));
  if (creature) v.push(...checkFileLimits('creature', creature, creatureText), ...roundTrip('creature', creature));
  if (gr.value.ok) v.push(...checkFileLimits('gait', gr.value.value, gaitText, creature?.simulation.dt), ...roundTrip('gait', gr.value.value, creature));
  if (creature && gr.value.ok) {
    fig.valid++;
    v.push(...checkTrial(creature, gr.value.value, fig));
  } else fig.rejected++;
  return v;
}

function fileCase(c: FileCase): Violation[] {
  fig.tried++;
  const m = mutatePair(PAIRS[c.pair], c);
  return checkPair(m.creatureText, m.gaitText, fig);
}

const loadPair = (creatureText: string, gaitText: string) => {
  const c = parseCreatureText(creatureText);
  const g = c.ok ? parseGaitText(gaitText, c.value) : undefined;
  return c.ok && g?.ok ? { creature: c.value, gait: g.value } : undefined;
};
const shortTrial = (p: { creature: CreatureFile; gait: GaitFile }): TrialResult => {
  const model = compile(p.creature);
  return runTrial(model, compileGait(model, p.gait), { duration: SIM_SECONDS });
};
const sameTrial = (a: TrialResult, b: TrialResult) =>
  Object.is(a.distance, b.distance) && Object.is(a.effort, b.effort) && a.steps === b.steps && a.failed === b.failed
  && a.work.length === b.work.length && a.work.every((w, i) => Object.is(w, b.work[i]));

/** Metamorphic: a joint or link renamed everywhere runs exactly as before (the baseline drops the
 *  same initial angle when the rename does). A name programs treat specially must be accepted. */
function renameCase(pair: number, op: Extract<Op, { kind: 'name' }>): Violation[] {
  names.tried++;
  const seed = PAIRS[pair];
  const list = (op.what === 'joint' ? seed.creature.joints : seed.creature.links) as { name: string }[];
  const original = list[op.sel % list.length].name;
  const renamed = guard(() => { const m = mutatePair(seed, { pair, target: 'creature', ops: [op], text: [] }); return loadPair(m.creatureText, m.gaitText); });
  if ('violation' in renamed) return [renamed.violation];
  if (!renamed.value) {
    names.rejected++;
    return SPECIAL_NAMES.has(op.name) && op.name !== original ? [{ kind: 'names-not-data', detail: `${op.what} named ${JSON.stringify(op.name)} refused` }] : [];
  }
  names.valid++;
  const m0 = mutatePair(seed, { pair, target: 'creature', ops: [{ ...op, name: original }], text: [] });
  const base = loadPair(m0.creatureText, m0.gaitText)!;
  const r = guard(() => [shortTrial(renamed.value!), shortTrial(base)] as const);
  if ('violation' in r) return [r.violation];
  names.simulated++;
  const [a, b] = r.value;
  return sameTrial(a, b) ? [] : [{ kind: 'names-not-data', detail: `${op.what} "${original}" renamed ${JSON.stringify(op.name)}: distance ${a.distance} (was ${b.distance}), failed ${a.failed} (was ${b.failed}) ${a.reason ?? ''}` }];
}

describe('fuzz: mutated creature and gait files', () => {
  it('every shipped pair passes every check unmutated (the checks are not too strict)', () => {
    for (const p of PAIRS) expect(checkPair(p.creatureText, p.gaitText, new Figures('seeds')), `${p.creatureName} + ${p.gaitName}`).toEqual([]);
  });

  it(`${RUNS} mutations load or are refused cleanly`, () => {
    fc.assert(fc.property(fileCaseArb(PAIRS.length), (c) => { const t0 = performance.now(); judge(fig, fileCase(c), t0); }), { seed: SEED, numRuns: RUNS });
    expect(fig.tried).toBeGreaterThanOrEqual(RUNS);
    // The mutations reach both outcomes: a fuzzer that only ever produced JSON errors would test nothing.
    expect(fig.valid).toBeGreaterThan(RUNS / 10);
    expect(fig.rejected).toBeGreaterThan(RUNS / 10);
  });

  it(`${RENAME_RUNS} renames of a joint or link (names are data) run exactly as before`, () => {
    fc.assert(fc.property(fc.nat({ max: PAIRS.length - 1 }), renameArb, (pair, op) => { const t0 = performance.now(); judge(names, renameCase(pair, op), t0); }),
      { seed: SEED, numRuns: RENAME_RUNS });
    expect(names.simulated).toBeGreaterThan(RENAME_RUNS / 3);
  });
});
