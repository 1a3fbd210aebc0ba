// Every file a command reads (creature, gait): a regular file only, read in chunks up to
// MAX_FILE_BYTES (never whole first), then decoded as strict UTF-8. `/dev/zero` would otherwise be
// read for ever and a FIFO with no writer would block the open: the file is opened non-blocking
// (a FIFO opens at once then) and its type checked on the open descriptor before any read.
import * as nodeFs from 'node:fs';
import { MAX_FILE_BYTES } from '../limits.ts';
import { fsReason, UserError } from './errors.ts';

export type ReadFs = Pick<typeof nodeFs, 'openSync' | 'fstatSync' | 'readSync' | 'closeSync'>;

const CHUNK_BYTES = 1 << 16;

function kind(st: nodeFs.Stats): string {
  if (st.isDirectory()) return 'a directory';
  if (st.isFIFO()) return 'a FIFO (named pipe)';
  if (st.isCharacterDevice()) return 'a character device';
  if (st.isBlockDevice()) return 'a block device';
  if (st.isSocket()) return 'a socket';
  return 'not a regular file';
}

const mb = (bytes: number) => `${+(bytes / (1024 * 1024)).toFixed(1)} MB`;

/** The file's bytes, at most `maxBytes`; `flag` names it in errors (`--gait: cannot read "x" (…)`). */
export function readInputBytes(file: string, flag: string, maxBytes = MAX_FILE_BYTES, fs: ReadFs = nodeFs): Uint8Array {
  let fd: number;
  try {
    fd = fs.openSync(file, nodeFs.constants.O_RDONLY | (nodeFs.constants.O_NONBLOCK ?? 0));
  } catch (e) {
    throw new UserError(`${flag}: cannot read "${file}" (${fsReason(e)})`);
  }
  try {
    const st = fs.fstatSync(fd);
    if (!st.isFile()) throw new UserError(`${flag}: cannot read "${file}" (${kind(st)}; give a file)`);
    const tooBig = () => new UserError(`${flag}: "${file}" is larger than ${mb(maxBytes)} (the limit for a creature or gait file)`);
    if (st.size > maxBytes) throw tooBig();
    // Read to maxBytes + 1: a file that grew since fstat (or reports no size) is still caught.
    const chunks: Buffer[] = [];
    let total = 0;
    for (;;) {
      const chunk = Buffer.allocUnsafe(Math.min(CHUNK_BYTES, maxBytes + 1 - total));
      let n: number;
      try {
        n = fs.readSync(fd, chunk, 0, chunk.length, null);
      } catch (e) {
        throw new UserError(`${flag}: cannot read "${file}" (${fsReason(e)})`);
      }
      if (n === 0) break;
      total += n;
      if (total > maxBytes) throw tooBig();
      chunks.push(chunk.subarray(0, n));
    }
    return Buffer.concat(chunks, total);
  } finally {
    try { fs.closeSync(fd); } catch { /* nothing to do */ }
  }
}

/** The file as text: strict UTF-8 (a byte-order mark is dropped; any invalid byte is an error). */
export function readInputText(file: string, flag: string, maxBytes = MAX_FILE_BYTES, fs: ReadFs = nodeFs): string {
  const bytes = readInputBytes(file, flag, maxBytes, fs);
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new UserError(`${flag}: "${file}" is not valid UTF-8 text`);
  }
}
