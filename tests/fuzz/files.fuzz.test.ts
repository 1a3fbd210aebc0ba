// Property: a mutated shipped creature or gait either loads (then it is within every limit, a
// short trial gives finite numbers or failed: true, and it round-trips through its serialiser) or
// is refused with a short list of one-line errors naming the field — never a throw or a hang.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCreatureText, parseGaitText, serialiseCreature, serialiseGait, type CreatureFile, type GaitFile } from '../../src/formats/index.ts';
import { checkFileLimits, checkResult, checkTrial, deepEqual, Figures, guard, type Violation } from './checks.ts';
import { shippedPairs } from './corpus.ts';
import { judge, SEED } from './known.ts';
import { fileCaseArb, mutatePair, type FileCase } from './mutate.ts';

const PAIRS = shippedPairs();
const RUNS = 300;
const fig = new Figures('files');
afterAll(() => fig.print());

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
});
