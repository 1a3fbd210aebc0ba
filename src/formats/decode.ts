// Bytes of a file → its text, for every place a user's file comes in (the CLI's reader, the app's
// import and drop): strict UTF-8 (a damaged or non-UTF-8 file is refused, never silently given
// U+FFFD replacement characters that then read as a different name) and a byte limit.
import { MAX_FILE_BYTES } from '../limits.ts';
import type { Result } from './types.ts';

/**
 * The text of a file's bytes, or one error line (no path: the caller prefixes it with the file's
 * name, e.g. `luxo.json: not UTF-8 text (byte 0xff at offset 12)`).
 *
 * - Refuses more than `limit` bytes (default MAX_FILE_BYTES): `bytes` may be the first limit + 1
 *   bytes of a longer file; read it with a byte limit, not whole (`/dev/zero` never ends).
 * - Refuses invalid UTF-8 (TextDecoder with fatal: true), with the offset of the first bad byte.
 * - A leading byte-order mark is dropped.
 *
 * The CLI (src/cli) and the app's import (src/ui) call this, then parseCreatureText/parseGaitText.
 */
export function decodeFileBytes(bytes: Uint8Array, limit: number = MAX_FILE_BYTES): Result<string> {
  if (bytes.length > limit) return { ok: false, errors: [`too large: more than ${limit} bytes${limit >= 1024 * 1024 ? ` (${mb(limit)})` : ''}; refused`] };
  try {
    return { ok: true, value: new TextDecoder('utf-8', { fatal: true }).decode(bytes) };
  } catch {
    const at = firstInvalidUtf8(bytes);
    return { ok: false, errors: [`not UTF-8 text (byte 0x${bytes[at].toString(16).padStart(2, '0')} at offset ${at}); save the file as UTF-8`] };
  }
}

const mb = (n: number): string => `${+(n / 1024 / 1024).toFixed(1)} MB`;

/** Offset of the first byte that does not start a well-formed UTF-8 sequence (RFC 3629: no
 *  overlong forms, no surrogates, nothing above U+10FFFF); only called once decoding has failed. */
export function firstInvalidUtf8(b: Uint8Array): number {
  let i = 0;
  while (i < b.length) {
    const c = b[i];
    if (c < 0x80) { i++; continue; }
    let n: number, lo = 0x80, hi = 0xbf;
    if (c >= 0xc2 && c <= 0xdf) n = 1;
    else if (c >= 0xe0 && c <= 0xef) { n = 2; if (c === 0xe0) lo = 0xa0; if (c === 0xed) hi = 0x9f; }
    else if (c >= 0xf0 && c <= 0xf4) { n = 3; if (c === 0xf0) lo = 0x90; if (c === 0xf4) hi = 0x8f; }
    else return i;
    for (let k = 1; k <= n; k++) {
      const x = b[i + k];
      if (x === undefined) return i; // cut short at the end
      if (k === 1 ? x < lo || x > hi : x < 0x80 || x > 0xbf) return i; // the start of the broken character
    }
    i += n + 1;
  }
  return Math.max(0, b.length - 1);
}
