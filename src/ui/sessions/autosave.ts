// The session autosave: the last few sessions (creature, gait and settings — the state a share
// link carries — plus free-form UI state), each under its own key in a Storage (localStorage in
// the app). DOM-free: the storage is passed in, so this runs under Node with a stub.
//
// Keys: `windup.session.v2.<id>`, one per session; a tab writes only its own id, so two tabs never
// overwrite each other. The old single entry `windup.session.v1` is migrated into the scheme.
// Saving never validates (an autosave must not lose work in progress) and never throws; reading
// validates like files. An entry that cannot be read (damaged, of a newer version, too large) is
// kept aside: never written over and never pruned, until the user downloads or discards it.
import { oneLine } from '../../formats/issues.ts';
import { parseSharedState, type SharedState } from '../../formats/share-link.ts';
import { MAX_PROBLEMS_SHOWN, MAX_SAVED_SESSIONS, MAX_SESSION_BYTES } from '../../limits.ts';

export type { SharedState };

export interface StorageLike {
  readonly length: number;
  key(index: number): string | null;
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

export interface SavedSession {
  version: 2;
  id: string;
  savedAt: string; // ISO 8601
  title: string; // "Luxo · hop (edited)"
  state: SharedState;
  ui?: Record<string, unknown>;
}

/** One stored entry: a session that reads back, or one kept aside with what is wrong with it. */
export type Listed =
  | { key: string; ok: true; session: SavedSession; chars: number }
  | { key: string; ok: false; errors: string[]; chars: number; savedAt?: string; title?: string };

export const SESSION_PREFIX = 'windup.session.v2.';
export const LEGACY_KEY = 'windup.session.v1';
export const SESSION_VERSION = 2;
const ANY_SESSION = /^windup\.session\./;
const TAG = 'autosave';
const MAX_TITLE = 120; // characters of a title kept

export const sessionKey = (id: string) => SESSION_PREFIX + id;

/** As a file's problems are shown: one line each (a parser message may quote a line break), the
 *  first MAX_PROBLEMS_SHOWN, then "… and K more problems". */
function capped(errors: string[]): string[] {
  const lines = errors.slice(0, MAX_PROBLEMS_SHOWN).map(oneLine);
  const more = errors.length - lines.length;
  return more > 0 ? [...lines, `${TAG}: … and ${more} more problem${more === 1 ? '' : 's'}`] : lines;
}

/** A fresh session id: short, random, safe in a storage key. */
export function newSessionId(): string {
  const bytes = new Uint8Array(9);
  crypto.getRandomValues(bytes);
  return Array.from(bytes, (b) => b.toString(36).padStart(2, '0')).join('');
}

export type SaveResult = { ok: true; chars: number } | { ok: false; kind: 'size' | 'quota' | 'other'; error: string };

/** Writes the session under its id. Refuses an entry over MAX_SESSION_BYTES; never throws. */
export function saveSession(
  storage: StorageLike, id: string, title: string, state: SharedState, ui?: Record<string, unknown>, now = new Date(),
): SaveResult {
  let text: string;
  try {
    const session: SavedSession = { version: SESSION_VERSION, id, savedAt: now.toISOString(), title: title.slice(0, MAX_TITLE), state: pick(state) };
    if (ui !== undefined) session.ui = ui;
    text = JSON.stringify(session);
  } catch (err) {
    return { ok: false, kind: 'other', error: `${TAG}: cannot save the session (${message(err)})` };
  }
  // Characters, not bytes: what localStorage counts against its quota (UTF-16 code units).
  if (text.length > MAX_SESSION_BYTES)
    return { ok: false, kind: 'size', error: `${TAG}: the session (${kB(text.length)}) is over the ${kB(MAX_SESSION_BYTES)} limit and was not saved; export it from Files` };
  try {
    storage.setItem(sessionKey(id), text);
    return { ok: true, chars: text.length };
  } catch (err) {
    if (isQuotaError(err))
      return { ok: false, kind: 'quota', error: `${TAG}: storage is full; the session (${kB(text.length)}) was not saved` };
    return { ok: false, kind: 'other', error: `${TAG}: cannot save the session (${message(err)})` };
  }
}

/** Every stored session entry (current and legacy scheme), readable ones newest first, then the rest. */
export function listSessions(storage: StorageLike, cache?: Map<string, { text: string; listed: Listed }>): Listed[] {
  const out: Listed[] = [];
  const keys = sessionKeys(storage);
  for (const key of keys) {
    if (!cache) { out.push(readEntry(storage, key)); continue; }
    // An entry whose text has not changed is not validated again (a list is redrawn on every save).
    const text = rawEntry(storage, key);
    const hit = cache.get(key);
    if (hit && text !== null && hit.text === text) { out.push(hit.listed); continue; }
    const listed = text === null ? readEntry(storage, key) : parseEntry(key, text);
    if (text !== null) cache.set(key, { text, listed });
    out.push(listed);
  }
  if (cache) for (const k of [...cache.keys()]) if (!keys.includes(k)) cache.delete(k);
  const time = (l: Listed) => Date.parse((l.ok ? l.session.savedAt : l.savedAt) ?? '') || 0;
  return out.sort((a, b) => Number(b.ok) - Number(a.ok) || time(b) - time(a) || (a.key < b.key ? -1 : 1));
}

/** The entry under `key`, validated. */
export function readEntry(storage: StorageLike, key: string): Listed {
  let text: string | null;
  try {
    text = storage.getItem(key);
  } catch (err) {
    return { key, ok: false, errors: [`${TAG}: cannot read storage (${message(err)})`], chars: 0 };
  }
  if (text === null) return { key, ok: false, errors: [`${TAG}: the session is gone`], chars: 0 };
  return parseEntry(key, text);
}

/** The stored text as it is, for "download it" (null when it is gone or unreadable). */
export function rawEntry(storage: StorageLike, key: string): string | null {
  try {
    return storage.getItem(key);
  } catch {
    return null;
  }
}

/** Validates one entry's text. A legacy (v1) entry is read into the current shape, id from its key. */
export function parseEntry(key: string, text: string): Listed {
  const chars = text.length;
  const fail = (errors: string[], extra: { savedAt?: string; title?: string } = {}): Listed => ({ key, ok: false, errors: capped(errors), chars, ...extra });
  // Not parsed at all beyond the limit: a huge entry could take the tab's memory with it.
  if (chars > MAX_SESSION_BYTES) return fail([`${TAG}: the saved session is ${kB(chars)}, over the ${kB(MAX_SESSION_BYTES)} limit`]);
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (err) {
    return fail([`${TAG}: the saved session is damaged (not JSON: ${message(err)})`]);
  }
  if (!isObject(json)) return fail([`${TAG}: the saved session is damaged (expected an object)`]);

  const legacy = key === LEGACY_KEY;
  const expected = legacy ? 1 : SESSION_VERSION;
  const { version, savedAt, state, ui } = json;
  const shown = { savedAt: typeof savedAt === 'string' ? savedAt : undefined, title: typeof json.title === 'string' ? json.title.slice(0, MAX_TITLE) : undefined };
  if (typeof version === 'number' && Number.isInteger(version) && version > expected)
    return fail([`${TAG}: the saved session is version ${version}, newer than this app reads (${expected})`], shown);

  const errors: string[] = [];
  if (version !== expected) errors.push(`${TAG}: version: expected ${expected}, got ${JSON.stringify(version) ?? 'nothing'}`);
  if (typeof savedAt !== 'string' || Number.isNaN(Date.parse(savedAt)))
    errors.push(`${TAG}: savedAt: expected an ISO date, got ${short(savedAt)}`);
  const id = legacy ? 'v1' : key.slice(SESSION_PREFIX.length);
  if (!legacy) {
    if (json.id !== id) errors.push(`${TAG}: id: expected "${id}" (its key), got ${short(json.id)}`);
    if (typeof json.title !== 'string') errors.push(`${TAG}: title: expected a string, got ${short(json.title)}`);
  }
  if (ui !== undefined && !isObject(ui)) errors.push(`${TAG}: ui: expected an object`);
  const fields = legacy ? ['version', 'savedAt', 'state', 'ui'] : ['version', 'id', 'savedAt', 'title', 'state', 'ui'];
  for (const k of Object.keys(json)) if (!fields.includes(k)) errors.push(`${TAG}: ${k.slice(0, 40)}: unknown field`);

  let shared: SharedState | undefined;
  if (state === undefined) errors.push(`${TAG}: state: required`);
  else if (!isObject(state)) errors.push(`${TAG}: state: expected an object`);
  else {
    // The state is stored without a version of its own: the session's version covers it.
    if (Object.hasOwn(state, 'v')) errors.push(`${TAG}: state.v: unknown field`);
    const r = parseSharedState({ ...state, v: 1 }, TAG);
    if (r.ok) shared = r.value;
    else errors.push(...r.errors);
  }
  if (errors.length > 0 || !shared) return fail(errors, shown);
  const title = legacy ? titleOf(shared) : (json.title as string).slice(0, MAX_TITLE);
  const session: SavedSession = { version: SESSION_VERSION, id, savedAt: savedAt as string, title, state: shared };
  if (ui !== undefined) session.ui = ui as Record<string, unknown>;
  return { key, ok: true, session, chars };
}

/**
 * Moves a readable `windup.session.v1` entry into the current scheme under a new id: written, read
 * back equal, and only then removed. A damaged legacy entry stays where it is (kept aside).
 * Returns the new id, or null when there was nothing to migrate or the copy failed (nothing lost).
 */
export function migrateLegacy(storage: StorageLike, id = newSessionId()): string | null {
  const old = readEntry(storage, LEGACY_KEY);
  if (!old.ok) return null;
  const { session } = old;
  const r = saveSession(storage, id, session.title, session.state, session.ui, new Date(session.savedAt));
  if (!r.ok) return null;
  const back = readEntry(storage, sessionKey(id));
  if (!back.ok || JSON.stringify(back.session.state) !== JSON.stringify(session.state)) {
    discardSession(storage, sessionKey(id));
    return null;
  }
  discardSession(storage, LEGACY_KEY);
  return id;
}

/**
 * Keeps at most MAX_SAVED_SESSIONS readable sessions: removes the oldest beyond that, never one in
 * `keep` (this tab's and other open tabs' sessions) and never an entry kept aside. Returns the keys removed.
 */
export function pruneSessions(storage: StorageLike, keep: ReadonlySet<string>, max = MAX_SAVED_SESSIONS): string[] {
  const readable = listSessions(storage).filter((l) => l.ok);
  const removed: string[] = [];
  let count = readable.length;
  for (let i = readable.length - 1; i >= 0 && count > max; i--) {
    const l = readable[i];
    if (!l.ok || keep.has(l.session.id)) continue;
    discardSession(storage, l.key);
    removed.push(l.key);
    count--;
  }
  return removed;
}

export function discardSession(storage: StorageLike, key: string): void {
  try {
    storage.removeItem(key);
  } catch {
    // Nothing to do: storage that cannot be written has nothing of ours to remove.
  }
}

/** A session's default title: "Luxo · hop" from the creature and the gait's description. */
export function titleOf(state: SharedState, gaitLabel?: string): string {
  const gait = gaitLabel ?? state.gait.description?.split(/[.\n]/)[0]?.slice(0, 40) ?? 'gait';
  return `${state.creature.name} · ${gait}`.slice(0, MAX_TITLE);
}

/** A Storage held in memory (where the browser refuses localStorage; and for tests). */
export function memoryStorage(): StorageLike & { readonly map: Map<string, string> } {
  const map = new Map<string, string>();
  return {
    map,
    get length() { return map.size; },
    key: (i) => [...map.keys()][i] ?? null,
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => void map.set(k, String(v)),
    removeItem: (k) => void map.delete(k),
  };
}

function sessionKeys(storage: StorageLike): string[] {
  const keys: string[] = [];
  try {
    for (let i = 0; i < storage.length; i++) {
      const k = storage.key(i);
      if (k !== null && ANY_SESSION.test(k)) keys.push(k);
    }
  } catch {
    // Unreadable storage lists nothing; saving reports its own error.
  }
  return keys;
}

/** Only the state's own fields, so that a caller's extra properties do not make the entry unloadable. */
function pick(state: SharedState): SharedState {
  const s: SharedState = { creature: state.creature, gait: state.gait };
  if (state.settings !== undefined) s.settings = state.settings;
  return s;
}

// Browsers differ: Chrome and Safari throw a DOMException named QuotaExceededError (code 22),
// old Firefox NS_ERROR_DOM_QUOTA_REACHED (code 1014).
function isQuotaError(err: unknown): boolean {
  if (typeof err !== 'object' || err === null) return false;
  const { name, code } = err as { name?: unknown; code?: unknown };
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED' || code === 22 || code === 1014;
}

const kB = (chars: number) => `${Math.ceil(chars / 1024)} kB`;
const short = (x: unknown) => (JSON.stringify(x) ?? 'nothing').slice(0, 60);
const message = (err: unknown): string => (err instanceof Error ? err.message : String(err));
const isObject = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);
