// Property: whatever text is stored as a session — random text, a real saved session cut short or
// with a character flipped, a session whose creature and gait are mutated or whose version, date or
// fields are wrong, under the current key scheme or the legacy v1 key — starting the app's session
// manager (migration, listing, choosing the session to restore) never throws, restores nothing or a
// session within every limit (whose short trial is finite or failed), lists anything else as kept
// aside with one-line errors, and loses no stored text (a legacy entry may move to a new key).
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { LEGACY_KEY, saveSession, sessionKey } from '../../src/ui/sessions/autosave.ts';
import { SessionManager } from '../../src/ui/sessions/session-manager.ts';
import { MemoryStorage } from '../ui/memory-storage.ts';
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

/** A MemoryStorage whose every call throws when `failing`, as a browser with storage disabled does. */
class FailingStorage extends MemoryStorage {
  override getItem(): string | null { throw new Error('SecurityError: storage disabled'); }
  override setItem(): void { throw new Error('SecurityError: storage disabled'); }
  override removeItem(): void { throw new Error('SecurityError: storage disabled'); }
}

const FUZZ_ID = 'fuzz0000session';
const unchanged = (a: Map<string, string>, b: Map<string, string>) => a.size === b.size && [...a].every(([k, v]) => b.get(k) === v);
/** The weaker property for an autosave that moves a damaged session aside: no stored text is lost. */
export const nothingLost = (a: Map<string, string>, b: Map<string, string>) => [...a.values()].every((v) => [...b.values()].includes(v));

/** A real saved session of a shipped pair, as text. */
function savedText(pair: number, settings?: Record<string, unknown>): string {
  const s = new MemoryStorage();
  const p = PAIRS[pair];
  saveSession(s, FUZZ_ID, 'fuzz', { creature: p.creature as unknown as CreatureFile, gait: p.gait as unknown as GaitFile, settings }, { tab: 'creature' }, NOW);
  return s.map.get(sessionKey(FUZZ_ID))!;
}

/** A legacy entry that moved: gone from its key, and its state is under a current-scheme key. */
function migrated(before: Map<string, string>, after: Map<string, string>): boolean {
  const old = before.get(LEGACY_KEY);
  if (old === undefined || after.has(LEGACY_KEY)) return false;
  const rest = new Map([...before].filter(([k]) => k !== LEGACY_KEY));
  const state = JSON.stringify((JSON.parse(old) as { state: unknown }).state);
  return nothingLost(rest, after) && [...after].some(([k, v]) => k.startsWith('windup.session.v2.') && JSON.stringify((JSON.parse(v) as { state: unknown }).state) === state);
}

async function sessionCase(stored: string | null, legacy = false, failing = false): Promise<Violation[]> {
  fig.tried++;
  const storage = failing ? new FailingStorage() : new MemoryStorage();
  storage.map.set('other.app.key', 'kept');
  if (stored !== null) storage.map.set(legacy ? LEGACY_KEY : sessionKey(FUZZ_ID), stored);
  const before = new Map(storage.map);
  let started: Awaited<ReturnType<SessionManager['start']>>;
  try {
    started = await new SessionManager(storage, null, null).start(0);
  } catch (err) {
    return [classify(err)];
  }
  const v: Violation[] = [];
  if (!nothingLost(before, storage.map) && !migrated(before, storage.map)) v.push({ kind: 'storage-changed', detail: `keys before ${[...before.keys()]}, after ${[...storage.map.keys()]}` });
  for (const k of started.kept) v.push(...checkResult({ ok: false, errors: k.errors }, LABEL));
  if (started.restored === null) {
    if (stored !== null && !failing && started.kept.length === 0) v.push({ kind: 'error-format', detail: 'a stored entry neither restored nor kept aside' });
    if (stored !== null) fig.rejected++;
    return v;
  }
  fig.valid++;
  const { creature, gait } = started.restored.state;
  v.push(...checkFileLimits('creature', creature, null), ...checkFileLimits('gait', gait, null, creature.simulation.dt));
  v.push(...checkTrial(creature, gait, fig));
  return v;
}

const run = (arb: fc.Arbitrary<{ text: string; legacy: boolean }>, numRuns: number) =>
  fc.assert(fc.asyncProperty(arb, async ({ text, legacy }) => { const t0 = performance.now(); judge(fig, await sessionCase(text, legacy), t0); }), { seed: SEED, numRuns });
const anyKey = fc.boolean();

describe('fuzz: stored sessions', () => {
  it('nothing stored, a real session (current and legacy key), and storage that throws load cleanly', async () => {
    expect(await sessionCase(null)).toEqual([]);
    for (let i = 0; i < PAIRS.length; i++) expect(await sessionCase(savedText(i, { seed: 7 }))).toEqual([]);
    const legacy = JSON.parse(savedText(0));
    delete legacy.id; delete legacy.title; legacy.version = 1;
    expect(await sessionCase(JSON.stringify(legacy), true)).toEqual([]);
    expect(await sessionCase(savedText(0), false, true)).toEqual([]);
  });

  it('the storage check can fail: it sees a session written over, and one moved aside', () => {
    const before = new Map([[sessionKey(FUZZ_ID), savedText(0)]]);
    const after = new MemoryStorage();
    for (const [k, v] of before) after.map.set(k, v);
    saveSession(after, FUZZ_ID, 'other', { creature: PAIRS[1].creature as unknown as CreatureFile, gait: PAIRS[1].gait as unknown as GaitFile }, undefined, NOW);
    expect(nothingLost(before, after.map)).toBe(false);
    const aside = new Map([['windup.session.damaged', before.get(sessionKey(FUZZ_ID))!]]);
    expect(nothingLost(before, aside)).toBe(true);
  });

  it(`${RUNS.random} random stored strings`, async () => {
    const text = fc.oneof(fc.string({ maxLength: 300 }), fc.json({ maxDepth: 4 }), fc.constantFrom('null', '[]', '{}', '""', '1e400', '{"version":2}', '{"version":1e400}'));
    await run(fc.record({ text, legacy: anyKey }), RUNS.random);
  });

  it(`${RUNS.damaged} real sessions cut short, flipped or with text inserted`, async () => {
    const arb = fc.record({ pair: fc.nat({ max: PAIRS.length - 1 }), ops: fc.array(textOpArb, { minLength: 1, maxLength: 2 }) })
      .map(({ pair, ops }) => ({ text: ops.reduce((t, o) => applyTextOp(t, o), savedText(pair)), legacy: false }));
    await run(arb, RUNS.damaged);
  });

  it(`${RUNS.mutated} sessions carrying mutated creatures and gaits, with wrong versions, dates and fields`, async () => {
    const before = fig.valid;
    const good = { version: '2', savedAt: '"2026-12-15T12:00:00.000Z"', extra: '' };
    const envelope = fc.oneof({ weight: 2, arbitrary: fc.constant(good) }, {
      weight: 1,
      arbitrary: fc.record({
        version: fc.constantFrom('1', '2', '3', '0', '"2"', 'null', '1.5', '1e400'),
        savedAt: fc.constantFrom(good.savedAt, '"yesterday"', '0', '""'),
        extra: fc.constantFrom('', ',"ui":[]', ',"ui":{"tab":"__proto__"}', ',"__proto__":{"polluted":1}', ',"state2":{}', ',"settings":1'),
      }),
    });
    const arb = fc.record({ c: fileCaseArb(PAIRS.length), e: envelope }).map(({ c, e: { version, savedAt, extra } }) => {
      const m = mutatePair(PAIRS[c.pair], c);
      return { text: `{"version":${version},"id":"${FUZZ_ID}","savedAt":${savedAt},"title":"fuzz","state":{"creature":${m.creatureText},"gait":${m.gaitText},"settings":{"seed":1}}${extra}}`, legacy: false };
    });
    await run(arb, RUNS.mutated);
    expect(fig.valid - before).toBeGreaterThan(RUNS.mutated / 10);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined(); // a stored "__proto__" pollutes nothing
  });
});
