import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { SharedState } from '../../src/formats/share-link.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { LEGACY_KEY, rawEntry, saveSession, sessionKey } from '../../src/ui/sessions/autosave.ts';
import { SessionManager, TAB_SESSION_KEY, type TabStorage } from '../../src/ui/sessions/session-manager.ts';
import type { PeerMessage, Transport } from '../../src/ui/sessions/tab-peers.ts';
import { MemoryStorage } from './memory-storage.ts';

const read = (path: string) => JSON.parse(readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8'));
const LUXO: CreatureFile = read('creatures/luxo.json');
const HOP: GaitFile = read('gaits/luxo-hop.json');
const state = (a1: number): SharedState => ({ creature: LUXO, gait: { ...HOP, poses: HOP.poses.map((p) => ({ ...p, A1: a1 })) } });
const NOW = new Date('2026-12-12T14:30:00.000Z');

/** A broadcast channel between tabs of one test: a message reaches every other tab, asynchronously as in a browser. */
class Hub {
  private tabs: ((m: PeerMessage) => void)[] = [];
  /** While set, messages wait here (tabs that have not heard each other yet). */
  held: (() => void)[] | null = null;
  release(): void {
    const h = this.held ?? [];
    this.held = null;
    for (const f of h) f();
  }
  transport(): Transport {
    let me: ((m: PeerMessage) => void) | null = null;
    return {
      post: (m) => {
        for (const t of this.tabs) {
          if (t === me) continue;
          const deliver = () => queueMicrotask(() => t(structuredClone(m)));
          if (this.held) this.held.push(deliver);
          else deliver();
        }
      },
      listen: (fn) => { me = fn; this.tabs.push(fn); },
      close: () => { this.tabs = this.tabs.filter((t) => t !== me); },
    };
  }
}

class TabMemory implements TabStorage {
  readonly map = new Map<string, string>();
  getItem(k: string) { return this.map.get(k) ?? null; }
  setItem(k: string, v: string) { this.map.set(k, v); }
}

const a1Of = (storage: MemoryStorage, id: string) => (JSON.parse(rawEntry(storage, sessionKey(id))!) as { state: SharedState }).state.gait.poses[0].A1;

describe('SessionManager', () => {
  it('one tab: starts afresh, saves into its own key, and takes it back after a reload', async () => {
    const storage = new MemoryStorage(), tab = new TabMemory();
    const first = new SessionManager(storage, tab, null);
    expect(await first.start(0)).toEqual({ restored: null, kept: [], copied: false });
    expect(first.save('Luxo · hop', state(111), undefined, NOW).ok).toBe(true);
    const id = first.sessionId;
    expect(tab.getItem(TAB_SESSION_KEY)).toBe(id);
    first.close();

    const reloaded = new SessionManager(storage, tab, null);
    const s = await reloaded.start(0);
    expect(s.restored?.id).toBe(id);
    expect(s.restored?.state).toEqual(state(111));
    expect(reloaded.sessionId).toBe(id);
    reloaded.save('Luxo · hop (edited)', state(112), undefined, NOW);
    expect(a1Of(storage, id)).toBe(112);
    expect(storage.map.size).toBe(1); // the same session, not a new one per reload
  });

  it('two tabs: the second works on a copy in its own session; both sessions survive their edits', async () => {
    const storage = new MemoryStorage(), hub = new Hub();
    const a = new SessionManager(storage, new TabMemory(), hub.transport(), 'tab-a');
    await a.start(5);
    a.save('A', state(111), undefined, NOW);
    let seenByA = 0;
    a.onPeer = () => seenByA++;

    const b = new SessionManager(storage, new TabMemory(), hub.transport(), 'tab-b');
    const sb = await b.start(5);
    expect(sb.copied).toBe(true);
    expect(sb.restored?.state).toEqual(state(111)); // the newest work, as a copy
    expect(b.sessionId).not.toBe(a.sessionId);
    expect(seenByA).toBe(1);
    expect(b.peers.peers.get('tab-a')).toBe(a.sessionId);

    a.save('A', state(115), undefined, NOW);
    b.save('B', state(125), undefined, new Date(NOW.getTime() + 60_000));
    a.save('A', state(116), undefined, NOW);
    expect(a1Of(storage, a.sessionId)).toBe(116);
    expect(a1Of(storage, b.sessionId)).toBe(125);
    expect(b.list().map((l) => l.ok && [l.session.title, l.holder])).toEqual([['B', 'this tab'], ['A', 'another tab']]);
    // A tab never discards a session that is open.
    expect(b.discard(sessionKey(a.sessionId))).toBe(false);
  });

  it('two tabs claiming one session (started together): the one with the larger id moves, nothing is overwritten', async () => {
    const storage = new MemoryStorage(), hub = new Hub();
    saveSession(storage, 'shared', 'S', state(111), undefined, NOW);
    const ta = new TabMemory(), tb = new TabMemory();
    ta.setItem(TAB_SESSION_KEY, 'shared');
    tb.setItem(TAB_SESSION_KEY, 'shared');
    const a = new SessionManager(storage, ta, hub.transport(), 'tab-a');
    const b = new SessionManager(storage, tb, hub.transport(), 'tab-b');
    hub.held = [];
    await Promise.all([a.start(0), b.start(0)]); // neither has heard the other yet
    expect(a.sessionId).toBe('shared');
    expect(b.sessionId).toBe('shared');
    hub.release(); // now they do
    await new Promise((r) => setTimeout(r, 5));
    expect(a.sessionId).toBe('shared');
    expect(b.sessionId).not.toBe('shared');
    a.save('A', state(112), undefined, NOW);
    b.save('B', state(113), undefined, NOW);
    expect([a1Of(storage, 'shared'), a1Of(storage, b.sessionId)]).toEqual([112, 113]);
  });

  it('an entry someone else wrote under this tab’s key is not written over: the tab moves to a new session', async () => {
    const storage = new MemoryStorage();
    const m = new SessionManager(storage, new TabMemory(), null);
    await m.start(0);
    m.save('A', state(111), undefined, NOW);
    const id = m.sessionId;
    const foreign = JSON.stringify({ version: 3, id, savedAt: NOW.toISOString(), title: 'from a newer Windup' });
    storage.setItem(sessionKey(id), foreign);
    m.save('A', state(112), undefined, NOW);
    expect(storage.getItem(sessionKey(id))).toBe(foreign);
    expect(m.sessionId).not.toBe(id);
    expect(a1Of(storage, m.sessionId)).toBe(112);
  });

  it('damaged entries are kept aside at start, and the newest readable session is restored', async () => {
    const storage = new MemoryStorage();
    storage.setItem(LEGACY_KEY, '{"version": 1, "state": {');
    storage.setItem(sessionKey('newer'), JSON.stringify({ version: 7, id: 'newer', savedAt: new Date(NOW.getTime() + 1e6).toISOString(), title: 'T' }));
    saveSession(storage, 'ok', 'Luxo · hop', state(111), undefined, NOW);
    const m = new SessionManager(storage, new TabMemory(), null);
    const s = await m.start(0);
    expect(s.restored?.id).toBe('ok');
    expect(s.kept.map((k) => k.key).sort()).toEqual([LEGACY_KEY, sessionKey('newer')]);
    const before = { legacy: storage.getItem(LEGACY_KEY), newer: storage.getItem(sessionKey('newer')) };
    for (let i = 0; i < 10; i++) m.save('Luxo · hop (edited)', state(100 + i), undefined, NOW);
    expect({ legacy: storage.getItem(LEGACY_KEY), newer: storage.getItem(sessionKey('newer')) }).toEqual(before);
    expect(m.discard(LEGACY_KEY)).toBe(true);
    expect(storage.getItem(LEGACY_KEY)).toBeNull();
  });

  it('a valid legacy session is migrated and restored', async () => {
    const storage = new MemoryStorage();
    storage.setItem(LEGACY_KEY, JSON.stringify({ version: 1, savedAt: NOW.toISOString(), state: state(120) }));
    const m = new SessionManager(storage, new TabMemory(), null);
    const s = await m.start(0);
    expect(s.restored?.state).toEqual(state(120));
    expect(storage.getItem(LEGACY_KEY)).toBeNull();
    expect([...storage.map.keys()]).toEqual([sessionKey(m.sessionId)]);
  });

  it('moving to a new session (a share link) keeps the old one', async () => {
    const storage = new MemoryStorage();
    const m = new SessionManager(storage, new TabMemory(), null);
    await m.start(0);
    m.save('A', state(111), undefined, NOW);
    const old = m.sessionId;
    m.moveToNew();
    m.save('Link', state(130), undefined, NOW);
    expect(a1Of(storage, old)).toBe(111);
    expect(a1Of(storage, m.sessionId)).toBe(130);
  });
});
