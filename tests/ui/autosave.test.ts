import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { SharedState } from '../../src/formats/share-link.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { MAX_SAVED_SESSIONS, MAX_SESSION_BYTES } from '../../src/limits.ts';
import {
  discardSession, LEGACY_KEY, listSessions, migrateLegacy, parseEntry, pruneSessions, rawEntry, readEntry, saveSession,
  SESSION_PREFIX, sessionKey, type StorageLike,
} from '../../src/ui/sessions/autosave.ts';
import { MemoryStorage } from './memory-storage.ts';

const read = (path: string) => JSON.parse(readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8'));
const LUXO: CreatureFile = read('creatures/luxo.json');
const HOP: GaitFile = read('gaits/luxo-hop.json');
const STATE: SharedState = { creature: LUXO, gait: HOP, settings: { seed: 7, optimiser: { trials: 100 } } };
const NOW = new Date('2026-12-12T14:30:00.000Z');
const at = (minutes: number) => new Date(NOW.getTime() + minutes * 60_000);

describe('autosave: sessions under their own keys', () => {
  it('lists nothing when nothing is saved', () => {
    expect(listSessions(new MemoryStorage())).toEqual([]);
  });

  it('saves and reads back exactly, under windup.session.v2.<id>, with its title and time', () => {
    const storage = new MemoryStorage();
    const ui = { tab: 'search', zoom: 1.5, panels: ['charts'] };
    const r = saveSession(storage, 'abc', 'Luxo · hop', STATE, ui, NOW);
    expect(r.ok).toBe(true);
    expect([...storage.map.keys()]).toEqual(['windup.session.v2.abc']);
    expect(sessionKey('abc')).toBe(SESSION_PREFIX + 'abc');
    expect(readEntry(storage, sessionKey('abc'))).toEqual({
      key: 'windup.session.v2.abc', ok: true, chars: storage.getItem('windup.session.v2.abc')!.length,
      session: { version: 2, id: 'abc', savedAt: '2026-12-12T14:30:00.000Z', title: 'Luxo · hop', state: STATE, ui },
    });
  });

  it('lists readable sessions newest first, then the entries kept aside', () => {
    const storage = new MemoryStorage();
    saveSession(storage, 'old', 'Luxo · hop', STATE, undefined, at(0));
    saveSession(storage, 'new', 'Luxo · hop (edited)', STATE, undefined, at(5));
    storage.setItem(sessionKey('bad'), '{"version":2,"id":"bad"');
    saveSession(storage, 'mid', 'Luxo · hop', STATE, undefined, at(2));
    storage.setItem('unrelated', 'x');
    const list = listSessions(storage);
    expect(list.map((l) => [l.key.slice(SESSION_PREFIX.length), l.ok])).toEqual([['new', true], ['mid', true], ['old', true], ['bad', false]]);
  });

  it('refuses to save a session over MAX_SESSION_BYTES, and leaves the old one', () => {
    const storage = new MemoryStorage();
    saveSession(storage, 'a', 'Luxo · hop', STATE, undefined, NOW);
    const before = storage.snapshot();
    const big = { ...STATE, gait: { ...HOP, description: 'x'.repeat(MAX_SESSION_BYTES) } };
    const r = saveSession(storage, 'a', 'Luxo · hop', big, undefined, at(1));
    expect(r).toEqual({ ok: false, kind: 'size', error: expect.stringMatching(/^autosave: the session \(\d+ kB\) is over the 4096 kB limit and was not saved/) });
    expect(storage.snapshot()).toEqual(before);
  });

  it('reports a full storage instead of throwing', () => {
    const storage = new MemoryStorage(500);
    const r = saveSession(storage, 'a', 't', STATE, undefined, NOW);
    expect(r).toEqual({ ok: false, kind: 'quota', error: expect.stringMatching(/^autosave: storage is full; the session \(\d+ kB\) was not saved$/) });
    expect(listSessions(storage)).toEqual([]);
  });

  it('reports other storage failures and unserialisable state instead of throwing', () => {
    const broken: StorageLike = {
      get length(): number { throw new Error('access denied'); },
      key: () => { throw new Error('access denied'); },
      getItem: () => { throw new Error('access denied'); },
      setItem: () => { throw new Error('access denied'); },
      removeItem: () => { throw new Error('access denied'); },
    };
    expect(saveSession(broken, 'a', 't', STATE, undefined, NOW)).toEqual({ ok: false, kind: 'other', error: 'autosave: cannot save the session (access denied)' });
    expect(listSessions(broken)).toEqual([]);
    expect(readEntry(broken, sessionKey('a'))).toMatchObject({ ok: false, errors: ['autosave: cannot read storage (access denied)'] });
    expect(() => discardSession(broken, sessionKey('a'))).not.toThrow();
    const cyclic: Record<string, unknown> = {};
    cyclic.self = cyclic;
    const r = saveSession(new MemoryStorage(), 'a', 't', STATE, cyclic, NOW);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/^autosave: cannot save the session \(/);
  });
});

describe('autosave: damaged, wrong, newer and over-size entries are kept aside', () => {
  const key = sessionKey('k1');
  const good = () => JSON.parse(JSON.stringify({ version: 2, id: 'k1', savedAt: NOW.toISOString(), title: 'Luxo · hop', state: STATE }));
  const cases: [string, string, RegExp][] = [
    ['truncated JSON', JSON.stringify(good()).slice(0, 300), /^autosave: the saved session is damaged \(not JSON: /],
    ['not an object', '[1]', /^autosave: the saved session is damaged \(expected an object\)$/],
    ['a newer version', JSON.stringify({ ...good(), version: 3, future: true }), /^autosave: the saved session is version 3, newer than this app reads \(2\)$/],
    ['wrong types', JSON.stringify({ ...good(), savedAt: 'yesterday', title: 4, ui: 3, more: true }), /^autosave: savedAt: expected an ISO date, got "yesterday"$/],
    ['a creature of the wrong type', JSON.stringify({ ...good(), state: { creature: 5, gait: HOP } }), /^autosave: creature/],
    ['a state without a gait', JSON.stringify({ ...good(), state: { creature: LUXO } }), /^autosave: gait: required$/],
    ['an invalid creature', JSON.stringify({ ...good(), state: { ...STATE, creature: { ...LUXO, joints: [{ ...LUXO.joints[0], actuator: { ...LUXO.joints[0].actuator, kp: -1 } }, ...LUXO.joints.slice(1)] } } }), /kp: must be ≥ 0/],
    ['an id that is not its key', JSON.stringify({ ...good(), id: 'other' }), /^autosave: id: expected "k1" \(its key\), got "other"$/],
    ['an over-size entry', JSON.stringify({ ...good(), title: 'x'.repeat(MAX_SESSION_BYTES) }), /^autosave: the saved session is \d+ kB, over the 4096 kB limit$/],
  ];
  for (const [name, text, error] of cases) {
    it(`${name}: reported, listed, never written over by saves, removed only when discarded`, () => {
      const storage = new MemoryStorage();
      storage.setItem(key, text);
      const l = readEntry(storage, key);
      expect(l.ok).toBe(false);
      if (!l.ok) expect(l.errors[0]).toMatch(error);
      expect(listSessions(storage).map((x) => x.ok)).toEqual([false]);
      // Pruning never takes an entry kept aside, even beyond the limit of sessions.
      for (let i = 0; i < MAX_SAVED_SESSIONS + 2; i++) saveSession(storage, `s${i}`, 't', STATE, undefined, at(i));
      pruneSessions(storage, new Set());
      expect(rawEntry(storage, key)).toBe(text);
      expect(listSessions(storage).filter((x) => x.ok)).toHaveLength(MAX_SAVED_SESSIONS);
      discardSession(storage, key);
      expect(rawEntry(storage, key)).toBeNull();
    });
  }

  it('keeps what it can show of a newer session (its title and time)', () => {
    const l = parseEntry(key, JSON.stringify({ ...good(), version: 9 }));
    expect(l).toMatchObject({ ok: false, title: 'Luxo · hop', savedAt: NOW.toISOString() });
  });
});

describe('autosave: the legacy windup.session.v1 entry', () => {
  const legacy = (x: object) => JSON.stringify({ version: 1, savedAt: NOW.toISOString(), state: STATE, ...x });

  it('is migrated without loss: written under a new key, read back equal, then removed', () => {
    const storage = new MemoryStorage();
    storage.setItem(LEGACY_KEY, legacy({ ui: { tab: 'files' } }));
    const id = migrateLegacy(storage, 'mig');
    expect(id).toBe('mig');
    expect(storage.getItem(LEGACY_KEY)).toBeNull();
    expect(readEntry(storage, sessionKey('mig'))).toMatchObject({
      ok: true, session: { version: 2, id: 'mig', savedAt: NOW.toISOString(), title: 'Luxo · ' + HOP.description!.split(/[.\n]/)[0].slice(0, 40), state: STATE, ui: { tab: 'files' } },
    });
    expect(migrateLegacy(storage)).toBeNull(); // nothing left to migrate
  });

  it('stays where it is when damaged, listed as kept aside', () => {
    const storage = new MemoryStorage();
    storage.setItem(LEGACY_KEY, '{"version": 1, "state": {');
    expect(migrateLegacy(storage)).toBeNull();
    expect(storage.getItem(LEGACY_KEY)).toBe('{"version": 1, "state": {');
    expect(listSessions(storage)).toMatchObject([{ key: LEGACY_KEY, ok: false }]);
  });

  it('stays where it is when the copy cannot be written (storage full)', () => {
    const text = legacy({});
    const storage = new MemoryStorage(text.length + 100);
    storage.setItem(LEGACY_KEY, text);
    expect(migrateLegacy(storage)).toBeNull();
    expect(storage.snapshot()).toEqual({ [LEGACY_KEY]: text });
  });
});

describe('autosave: pruning', () => {
  it('keeps the newest MAX_SAVED_SESSIONS, never one held by an open tab', () => {
    const storage = new MemoryStorage();
    for (let i = 0; i < MAX_SAVED_SESSIONS + 3; i++) saveSession(storage, `s${i}`, 't', STATE, undefined, at(i));
    const removed = pruneSessions(storage, new Set(['s0']));
    expect(removed.map((k) => k.slice(SESSION_PREFIX.length)).sort()).toEqual(['s1', 's2', 's3']);
    expect(listSessions(storage).map((l) => l.ok && l.session.id)).toEqual(['s7', 's6', 's5', 's4', 's0']);
  });
});
