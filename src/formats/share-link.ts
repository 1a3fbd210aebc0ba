// Share links (DESIGN §4): a creature and its gait, plus free-form settings, compressed into the
// URL fragment. Loading a link validates it like a file; a damaged or hostile link gives errors,
// never an exception. Pure: runs in browsers and in Node ≥ 20.12 (CompressionStream 'deflate-raw').
//
// Fragment: `w1.` + base64url(deflate-raw(utf8(json)) ‖ crc32(utf8(json)) as 4 bytes, big-endian),
// where json = {"v":1,"creature":…,"gait":…,"settings"?:…}. The CRC is there because raw deflate
// has no checksum of its own: without it a changed character can decode to a different, valid
// creature. base64url has no padding and must be canonical (unused trailing bits zero), so two
// different fragments never stand for the same link.
import { MAX_JSON_DEPTH, MAX_SHARE_BYTES } from '../limits.ts';
import { depthError, freeFormIssues } from './bounds.ts';
import { creatureIssues } from './creature-file.ts';
import { gaitIssues } from './gait-file.ts';
import { jsonTextDepth } from './depth.ts';
import { append, formatPath, isObject, prefixed, toResult, type Issue } from './issues.ts';
import type { CreatureFile, GaitFile, Result } from './types.ts';

export interface SharedState {
  creature: CreatureFile;
  gait: GaitFile;
  /** Seed, optimiser settings and the like: free-form JSON, carried as it is. */
  settings?: Record<string, unknown>;
}

export const SHARE_VERSION = 1;
/** Decompressed payloads over this many bytes are refused (a decompression bomb guard). */
export const SHARE_MAX_BYTES = MAX_SHARE_BYTES;

const PREFIX = `w${SHARE_VERSION}.`;
const TAG = 'share link';

/** The fragment for `state`, without '#': `w1.<base64url>`. Rejects (throws) when the creature or
 *  gait does not validate, or the payload is over SHARE_MAX_BYTES: such a link could not be opened. */
export async function encodeShare(state: SharedState): Promise<string> {
  const checked = parseSharedState({ v: SHARE_VERSION, creature: state.creature, gait: state.gait, settings: state.settings }, TAG);
  if (!checked.ok) throw new Error(`cannot share an invalid state:\n${checked.errors.join('\n')}`);
  const payload: Record<string, unknown> = { v: SHARE_VERSION, creature: state.creature, gait: state.gait };
  if (state.settings !== undefined) payload.settings = state.settings;
  return packShareText(JSON.stringify(payload));
}

/** `base` with its fragment (if any) replaced by the share fragment of `state`. */
export async function shareUrl(base: string, state: SharedState): Promise<string> {
  const hash = base.indexOf('#');
  return `${hash < 0 ? base : base.slice(0, hash)}#${await encodeShare(state)}`;
}

/** Reads a fragment, with or without its leading '#' (a whole URL is accepted too). Never throws. */
export async function decodeShare(fragment: string): Promise<Result<SharedState>> {
  try {
    const text = await unpackShareText(String(fragment));
    if (!text.ok) return text;
    // Measured on the text, before JSON.parse builds a value thousands deep.
    const deep = jsonTextDepth(text.value, MAX_JSON_DEPTH);
    if (deep) return fail(`${TAG}: ${formatPath(deep)}…: nested deeper than ${MAX_JSON_DEPTH}`);
    let json: unknown;
    try {
      json = JSON.parse(text.value);
    } catch {
      return fail(`${TAG}: damaged (not JSON)`);
    }
    return parseSharedState(json, TAG);
  } catch (err) {
    // Not expected; but a link must never crash the page that opens it.
    return fail(`${TAG}: damaged (${err instanceof Error ? err.message : String(err)})`);
  }
}

/** Validates parsed JSON of the shape {v, creature, gait, settings?}; errors start with `label: `.
 *  The creature is checked like a file, the gait like a file against that creature, the settings
 *  as free-form JSON (depth, string lengths); at most MAX_PROBLEMS_SHOWN lines, as for a file. On
 *  success the value holds clones (no `v`). Shared with the autosave, which stores the same state. */
export function parseSharedState(input: unknown, label: string): Result<SharedState> {
  if (!isObject(input)) return fail(`${label}: expected an object {v, creature, gait, settings?}, got ${kindOf(input)}`);
  // Before anything walks it: a value nested thousands deep would overflow structuredClone.
  const deep = depthError(input);
  if (deep) return fail(`${label}: ${deep}`);
  const issues: Issue[] = [];
  const v = input.v;
  if (v === undefined) issues.push({ path: ['v'], message: 'required' });
  else if (typeof v !== 'number' || !Number.isInteger(v) || v < 1) issues.push({ path: ['v'], message: `expected ${SHARE_VERSION}, got ${clip(JSON.stringify(v))}` });
  else if (v > SHARE_VERSION) return fail(`${label}: version ${v} is newer than this app reads (${SHARE_VERSION})`);
  for (const key of Object.keys(input))
    if (!['v', 'creature', 'gait', 'settings'].includes(key)) issues.push({ path: [key], message: 'unknown field' });

  let creature: CreatureFile | undefined;
  if (input.creature === undefined) issues.push({ path: ['creature'], message: 'required' });
  else {
    const c = creatureIssues(input.creature);
    if (c.length === 0) creature = input.creature as CreatureFile;
    else append(issues, prefixed(['creature'], c));
  }
  // Against the creature when it is valid; alone otherwise, so its own errors still show.
  if (input.gait === undefined) issues.push({ path: ['gait'], message: 'required' });
  else append(issues, prefixed(['gait'], gaitIssues(input.gait, creature)));
  const settings = input.settings;
  if (settings !== undefined && !isObject(settings)) issues.push({ path: ['settings'], message: `expected an object, got ${kindOf(settings)}` });
  else if (settings !== undefined) append(issues, freeFormIssues(settings, ['settings']));

  return toResult(issues, () => {
    const value: SharedState = { creature: structuredClone(input.creature) as CreatureFile, gait: structuredClone(input.gait) as GaitFile };
    if (settings !== undefined) value.settings = structuredClone(settings) as Record<string, unknown>;
    return value;
  }, label);
}

/** Low level: the fragment (`w1.…`) carrying `text`; no validation. encodeShare is this of the JSON. */
export async function packShareText(text: string): Promise<string> {
  const raw = new TextEncoder().encode(text);
  if (raw.length > SHARE_MAX_BYTES) throw new Error(`payload is ${raw.length} bytes, over the share link limit of ${SHARE_MAX_BYTES} (2 MB)`);
  const deflated = await deflateRaw(raw);
  const out = new Uint8Array(deflated.length + 4);
  out.set(deflated);
  new DataView(out.buffer).setUint32(deflated.length, crc32(raw));
  return PREFIX + toBase64Url(out);
}

/** Low level: the text a fragment carries, checked (prefix, base64url, size, checksum, UTF-8). */
export async function unpackShareText(fragment: string): Promise<Result<string>> {
  let f = fragment.trim();
  const hash = f.indexOf('#');
  if (hash >= 0) f = f.slice(hash + 1);
  if (!f.startsWith(PREFIX)) {
    const other = /^w(\d+)\./.exec(f);
    if (other && Number(other[1]) > SHARE_VERSION) return fail(`${TAG}: version ${Number(other[1])} is newer than this app reads (${SHARE_VERSION})`);
    return fail(`${TAG}: not a Windup link (expected "${PREFIX}" at the start of the fragment${f ? `, got "${clip(f)}"` : ', got nothing'})`);
  }
  const bytes = fromBase64Url(f.slice(PREFIX.length));
  if (typeof bytes === 'string') return fail(`${TAG}: damaged (${bytes})`);
  if (bytes.length < 5) return fail(`${TAG}: damaged (too short)`);
  const body = bytes.subarray(0, bytes.length - 4);
  const expected = new DataView(bytes.buffer, bytes.byteOffset + body.length, 4).getUint32(0);

  const raw = await inflateRaw(body, SHARE_MAX_BYTES);
  if (raw === 'error') return fail(`${TAG}: damaged (cannot decompress)`);
  if (raw === 'too large') return fail(`${TAG}: too large (the decompressed payload is over ${SHARE_MAX_BYTES / 1024 / 1024} MB; refused)`);
  if (crc32(raw) !== expected) return fail(`${TAG}: damaged (checksum does not match)`);
  try {
    return { ok: true, value: new TextDecoder('utf-8', { fatal: true }).decode(raw) };
  } catch {
    return fail(`${TAG}: damaged (not JSON)`); // not even UTF-8 text
  }
}

// ---- compression -------------------------------------------------------------------------------

async function deflateRaw(bytes: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/** The inflated bytes; 'too large' as soon as more than `limit` bytes come out (the rest of the
 *  stream is not read, and input is fed in small slices so little is inflated beyond the limit);
 *  'error' for a damaged stream, including one cut short. */
async function inflateRaw(bytes: Uint8Array, limit: number): Promise<Uint8Array | 'error' | 'too large'> {
  const ds = new DecompressionStream('deflate-raw');
  const writer = ds.writable.getWriter();
  const reader = ds.readable.getReader();
  let stop = false;
  const SLICE = 1024; // deflate expands at most ~1032:1, so one slice is at most ~1 MB of output
  const pump = (async () => {
    for (let i = 0; i < bytes.length && !stop; i += SLICE) await writer.write(bytes.slice(i, i + SLICE));
    if (!stop) await writer.close();
  })();
  pump.catch(() => {}); // its failure shows on the reading side too

  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      if (total > limit) {
        stop = true;
        reader.cancel().catch(() => {});
        writer.abort().catch(() => {});
        return 'too large';
      }
      chunks.push(value);
    }
    await pump;
  } catch {
    stop = true;
    writer.abort().catch(() => {});
    return 'error';
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

// ---- base64url (by hand: canonical, no padding, strict alphabet) -----------------------------

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const INDEX = new Map([...ALPHABET].map((ch, i) => [ch, i]));

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const n = (bytes[i] << 16) | ((bytes[i + 1] ?? 0) << 8) | (bytes[i + 2] ?? 0);
    const left = bytes.length - i;
    s += ALPHABET[(n >> 18) & 63] + ALPHABET[(n >> 12) & 63];
    if (left > 1) s += ALPHABET[(n >> 6) & 63];
    if (left > 2) s += ALPHABET[n & 63];
  }
  return s;
}

/** The bytes, or what is wrong with the text. */
function fromBase64Url(s: string): Uint8Array | string {
  if (s.length % 4 === 1) return 'truncated: impossible base64url length';
  const out = new Uint8Array(Math.floor((s.length * 3) / 4));
  let acc = 0, bits = 0, at = 0;
  for (let i = 0; i < s.length; i++) {
    const d = INDEX.get(s[i]);
    if (d === undefined) return `unexpected character ${JSON.stringify(s[i])} at position ${PREFIX.length + i}`;
    acc = ((acc << 6) | d) & 0xffff;
    bits += 6;
    if (bits >= 8) { bits -= 8; out[at++] = (acc >> bits) & 0xff; }
  }
  if ((acc & ((1 << bits) - 1)) !== 0) return 'the last character is not canonical base64url';
  return out;
}

// ---- CRC-32 (IEEE, as in zip and gzip) -------------------------------------------------------

let crcTable: Uint32Array | undefined;

function crc32(bytes: Uint8Array): number {
  if (!crcTable) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = crcTable[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

// ---- small helpers -----------------------------------------------------------------------------

const fail = (...errors: string[]): { ok: false; errors: string[] } => ({ ok: false, errors });

const kindOf = (x: unknown): string => (x === null ? 'null' : Array.isArray(x) ? 'an array' : typeof x);

const clip = (s: string): string => (s.length > 24 ? `${s.slice(0, 24)}…` : s);
