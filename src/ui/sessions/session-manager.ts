// Which session this tab saves into, and saving it without ever overwriting another's. At start:
// the legacy entry is migrated, other tabs are asked which sessions they hold, and the tab takes
// its own session back after a reload (remembered per tab), else the newest readable one not held
// by another tab; when that one is held, the tab starts from a copy of it in a new session. A save
// writes only this tab's key, and only over what this tab wrote itself: an entry someone else
// wrote there (another tab, another version of the app) makes the tab move to a new session.
// DOM-free: storages and transport are passed in (tests use stubs).
import {
  listSessions, migrateLegacy, newSessionId, pruneSessions, rawEntry, readEntry, saveSession, sessionKey,
  type Listed, type SavedSession, type SaveResult, type SharedState, type StorageLike,
} from './autosave.ts';
import { TabPeers, type Transport } from './tab-peers.ts';

/** sessionStorage: survives a reload of this tab, not shared with other tabs. */
export interface TabStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

export const TAB_SESSION_KEY = 'windup.tab.session';
const PEER_WAIT_MS = 150; // how long a starting tab waits for the others to answer

export interface Started {
  /** The session restored (this tab's own, or the one it copied), or null: start afresh. */
  restored: SavedSession | null;
  /** Entries kept aside (damaged, newer, too large): to report once and offer. */
  kept: Extract<Listed, { ok: false }>[];
  /** Whether the restored session is held by another tab, so that this tab works on a copy. */
  copied: boolean;
}

export class SessionManager {
  private id: string;
  private readonly cache = new Map<string, { text: string; listed: Listed }>(); // entries validated, by key
  private written: string | null = null; // what this tab last wrote under its key (or read back at start)
  readonly peers: TabPeers;
  /** Another tab was seen (once per tab seen). */
  onPeer: () => void = () => {};
  /** The list of sessions may have changed. */
  onListChange: () => void = () => {};

  constructor(
    private readonly storage: StorageLike,
    private readonly tabStorage: TabStorage | null,
    transport: Transport | null,
    tab = newSessionId(),
  ) {
    this.id = newSessionId();
    this.peers = new TabPeers(tab, () => this.id, transport);
    this.peers.onPeer = () => this.onPeer();
    this.peers.onConflict = () => this.moveToNew();
    this.peers.onChange = () => this.onListChange();
  }

  get sessionId(): string {
    return this.id;
  }

  async start(waitMs = PEER_WAIT_MS): Promise<Started> {
    migrateLegacy(this.storage);
    const taken = await this.peers.start(waitMs);
    const list = listSessions(this.storage);
    const kept = list.filter((l): l is Extract<Listed, { ok: false }> => !l.ok);
    const readable = list.filter((l): l is Extract<Listed, { ok: true }> => l.ok);
    const mine = safe(() => this.tabStorage?.getItem(TAB_SESSION_KEY) ?? null);
    const own = readable.find((l) => l.session.id === mine && !taken.has(mine));
    const pick = own ?? readable[0];
    if (!pick) {
      this.claim(this.id, null);
      return { restored: null, kept, copied: false };
    }
    if (taken.has(pick.session.id)) {
      this.claim(newSessionId(), null);
      return { restored: pick.session, kept, copied: true };
    }
    this.claim(pick.session.id, rawEntry(this.storage, pick.key));
    return { restored: pick.session, kept, copied: false };
  }

  /** From now on this tab saves into a new session (a share link opened, a conflict); the old one stays. */
  moveToNew(): void {
    this.claim(newSessionId(), null);
    this.onListChange();
  }

  /** Saves this tab's session; never throws, never writes over an entry this tab did not write. */
  save(title: string, state: SharedState, ui?: Record<string, unknown>, now = new Date()): SaveResult {
    const there = rawEntry(this.storage, sessionKey(this.id));
    if (there !== null && there !== this.written) this.claim(newSessionId(), null);
    const created = rawEntry(this.storage, sessionKey(this.id)) === null;
    const r = saveSession(this.storage, this.id, title, state, ui, now);
    if (r.ok) {
      this.written = rawEntry(this.storage, sessionKey(this.id));
      // A new entry: beyond the limit the oldest go, but never a session an open tab holds.
      if (created) pruneSessions(this.storage, new Set([this.id, ...this.peers.taken()]));
      this.onListChange();
    }
    return r;
  }

  /** Every stored entry, newest first, with who holds it. */
  list(): (Listed & { holder: 'this tab' | 'another tab' | null })[] {
    const taken = this.peers.taken();
    return listSessions(this.storage, this.cache).map((l) => {
      const id = l.ok ? l.session.id : null;
      return { ...l, holder: id === this.id ? 'this tab' : id !== null && taken.has(id) ? 'another tab' : null };
    });
  }

  read(key: string): Listed {
    return readEntry(this.storage, key);
  }

  raw(key: string): string | null {
    return rawEntry(this.storage, key);
  }

  /** Removes an entry; never this tab's own session or one another tab holds. */
  discard(key: string): boolean {
    const l = readEntry(this.storage, key);
    if (l.ok && (l.session.id === this.id || this.peers.taken().has(l.session.id))) return false;
    try {
      this.storage.removeItem(key);
    } catch {
      return false;
    }
    this.onListChange();
    return true;
  }

  close(): void {
    this.peers.close();
  }

  private claim(id: string, written: string | null): void {
    const changed = id !== this.id;
    this.id = id;
    this.written = written;
    safe(() => this.tabStorage?.setItem(TAB_SESSION_KEY, id));
    if (changed) this.peers.moved();
  }
}

function safe<T>(fn: () => T): T | null {
  try {
    return fn();
  } catch {
    return null;
  }
}
