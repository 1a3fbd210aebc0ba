// Property: whatever string is stored under the autosave key — random text, a real saved session
// cut short or with a character flipped, a session whose creature and gait are mutated or whose
// version, date or fields are wrong — loadSession never throws, gives null, a session within every
// limit (whose short trial is finite or failed), or one-line errors; and loading never changes
// what is stored. Written against today's API (src/ui/autosave.ts: loadSession(storage)); the
// autosave is being redesigned on another branch, and the coordinator adapts this file at merge
// (TODO at merge: the new load entry point and keys; if loading may move a damaged session aside,
// relax `unchanged` to `nothingLost` below).
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { AUTOSAVE_KEY, loadSession, saveSession, type StorageLike } from '../../src/ui/autosave.ts';
import { checkFileLimits, checkResult, checkTrial, classify, Figures, type Violation } from './checks.ts';
import { shippedPairs } from './corpus.ts';
import { judge, SEED } from './known.ts';
import { applyTextOp, fileCaseArb, mutatePair, textOpArb } from './mutate.ts';

const PAIRS = shippedPairs();
const RUNS = { random: 40, damaged: 60, mutated: 100 };
const LABEL = 'autosave: ';
const NOW = new Date('2026-12-15T12:00:00.000Z');
const fig = new Figures('autosave');
afterAll(() => fig.print());

/** A Map-backed Storage; `failing` makes every call throw, as a browser with storage disabled does. */
class MapStorage implements StorageLike {
  constructor(readonly map: Map<string, string>, readonly failing = false) {}
  getItem(key: string): string | null { if (this.failing) throw new Error('SecurityError: storage disabled'); return this.map.get(key) ?? null; }
  setItem(key: string, value: string): void { if (this.failing) throw new Error('SecurityError: storage disabled'); this.map.set(key, value); }
  removeItem(key: string): void { if (this.failing) throw new Error('SecurityError: storage disabled'); this.map.delete(key); }
}

const unchanged = (a: Map<string, string>, b: Map<string, string>) => a.size === b.size && [...a].every(([k, v]) => b.get(k) === v);
/** The weaker property for an autosave that moves a damaged session aside: no stored text is lost. */
export const nothingLost = (a: Map<string, string>, b: Map<string, string>) => [...a.values()].every((v) => [...b.values()].includes(v));

/** A real saved session of a shipped pair, as text. */
function savedText(pair: number, settings?: Record<string, unknown>): string {
  const s = new MapStorage(new Map());
  const p = PAIRS[pair];
  saveSession(s, { creature: p.creature as unknown as CreatureFile, gait: p.gait as unknown as GaitFile, settings }, { tab: 'creature' }, NOW);
  return s.map.get(AUTOSAVE_KEY)!;
}

function sessionCase(stored: string | null, failing = false): Violation[] {
  fig.tried++;
  const map = new Map<string, string>([['other.app.key', 'kept'], ['windup.session.v1.backup', 'kept too']]);
  if (stored !== null) map.set(AUTOSAVE_KEY, stored);
  const before = new Map(map);
  let r: ReturnType<typeof loadSession>;
  try {
    r = loadSession(new MapStorage(map, failing));
  } catch (err) {
    return [classify(err)];
  }
  const v: Violation[] = [];
  if (!unchanged(before, map)) v.push({ kind: 'storage-changed', detail: `keys before ${[...before.keys()]}, after ${[...map.keys()]}` });
  if (r === null) return stored === null ? v : [...v, { kind: 'error-format', detail: 'null for a stored entry' }];
  v.push(...checkResult(r, LABEL));
  if (!r.ok) { fig.rejected++; return v; }
  fig.valid++;
  const { creature, gait } = r.value.state;
  v.push(...checkFileLimits('creature', creature, null), ...checkFileLimits('gait', gait, null, creature.simulation.dt));
  v.push(...checkTrial(creature, gait, fig));
  return v;
}

const run = (arb: fc.Arbitrary<string>, numRuns: number) =>
  fc.assert(fc.property(arb, (s) => { const t0 = performance.now(); judge(fig, sessionCase(s), t0); }), { seed: SEED, numRuns });

describe('fuzz: stored sessions', () => {
  it('nothing stored, a real session, and storage that throws load cleanly', () => {
    expect(sessionCase(null)).toEqual([]);
    for (let i = 0; i < PAIRS.length; i++) expect(sessionCase(savedText(i, { seed: 7 }))).toEqual([]);
    expect(sessionCase(savedText(0), true)).toEqual([]);
  });

  it('the storage check can fail: it sees a session written over, and one moved aside', () => {
    const before = new Map([[AUTOSAVE_KEY, savedText(0)]]);
    const after = new Map(before);
    saveSession(new MapStorage(after), { creature: PAIRS[1].creature as unknown as CreatureFile, gait: PAIRS[1].gait as unknown as GaitFile }, undefined, NOW);
    expect(unchanged(before, after)).toBe(false);
    expect(nothingLost(before, after)).toBe(false);
    const aside = new Map([['windup.session.damaged', before.get(AUTOSAVE_KEY)!]]);
    expect(unchanged(before, aside)).toBe(false);
    expect(nothingLost(before, aside)).toBe(true);
  });

  it(`${RUNS.random} random stored strings`, () => {
    run(fc.oneof(fc.string({ maxLength: 300 }), fc.json({ maxDepth: 4 }), fc.constantFrom('null', '[]', '{}', '""', '1e400', '{"version":2}', '{"version":1e400}')), RUNS.random);
  });

  it(`${RUNS.damaged} real sessions cut short, flipped or with text inserted`, () => {
    const arb = fc.record({ pair: fc.nat({ max: PAIRS.length - 1 }), ops: fc.array(textOpArb, { minLength: 1, maxLength: 2 }) })
      .map(({ pair, ops }) => ops.reduce((t, o) => applyTextOp(t, o), savedText(pair)));
    run(arb, RUNS.damaged);
  });

  it(`${RUNS.mutated} sessions carrying mutated creatures and gaits, with wrong versions, dates and fields`, () => {
    const before = fig.valid;
    const good = { version: '1', savedAt: '"2026-12-15T12:00:00.000Z"', extra: '' };
    const envelope = fc.oneof({ weight: 2, arbitrary: fc.constant(good) }, {
      weight: 1,
      arbitrary: fc.record({
        version: fc.constantFrom('1', '2', '0', '"1"', 'null', '1.5', '1e400'),
        savedAt: fc.constantFrom(good.savedAt, '"yesterday"', '0', '""'),
        extra: fc.constantFrom('', ',"ui":[]', ',"ui":{"tab":"__proto__"}', ',"__proto__":{"polluted":1}', ',"state2":{}', ',"settings":1'),
      }),
    });
    const arb = fc.record({ c: fileCaseArb(PAIRS.length), e: envelope }).map(({ c, e: { version, savedAt, extra } }) => {
      const m = mutatePair(PAIRS[c.pair], c);
      return `{"version":${version},"savedAt":${savedAt},"state":{"creature":${m.creatureText},"gait":${m.gaitText},"settings":{"seed":1}}${extra}}`;
    });
    run(arb, RUNS.mutated);
    expect(fig.valid - before).toBeGreaterThan(RUNS.mutated / 10);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined(); // a stored "__proto__" pollutes nothing
  });
});
