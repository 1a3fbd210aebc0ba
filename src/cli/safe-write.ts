// Every file the CLI writes goes through here, so an output is either the new one whole or the old
// one untouched (issue 9): write a temporary file in the target's folder, fsync it, then rename it
// over the target (a rename within one folder is atomic on POSIX). On any error the temporary file
// is removed and a UserError names the target: `cannot write out/sweep.csv: ENOSPC: no space left
// on device`. Several files (a command's CSV, SVG and JSON) are written as one transaction: all
// temporaries first, then the renames, so a failure before the renames changes nothing.
import * as nodeFs from 'node:fs';
import path from 'node:path';
import { fsReason, UserError } from './errors.ts';

/** The few calls used, so a test can pass a file system that fails where it wants. */
export type SafeFs = Pick<typeof nodeFs, 'openSync' | 'writeSync' | 'fsyncSync' | 'closeSync' | 'renameSync' | 'unlinkSync' | 'mkdirSync' | 'lstatSync'>;

export interface OutputFile {
  path: string;
  data: string | Uint8Array;
}

let counter = 0;
const tempPath = (target: string) =>
  path.join(path.dirname(target), `.${path.basename(target)}.${process.pid}.${++counter}.tmp`);

const cannot = (target: string, err: unknown) => new UserError(`cannot write ${target}: ${fsReason(err)}`);

function removeQuietly(fs: SafeFs, file: string): void {
  try {
    fs.unlinkSync(file);
  } catch {
    // Already gone or never made: nothing to clean.
  }
}

/** A temporary file beside `target`, open for writing; its folder is made first. */
function openTemp(fs: SafeFs, target: string): { temp: string; fd: number } {
  try {
    fs.mkdirSync(path.dirname(target) || '.', { recursive: true });
  } catch (e) {
    throw cannot(target, e);
  }
  const temp = tempPath(target);
  try {
    return { temp, fd: fs.openSync(temp, 'wx', 0o666) };
  } catch (e) {
    throw cannot(target, e);
  }
}

/** The target must be absent or a file we may replace: a folder there fails before any rename. */
function checkReplaceable(fs: SafeFs, target: string): void {
  let st: nodeFs.Stats | undefined;
  try {
    st = fs.lstatSync(target);
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'ENOENT') return;
    throw cannot(target, e);
  }
  if (st.isDirectory()) throw cannot(target, Object.assign(new Error('is a directory'), { code: 'EISDIR' }));
}

function writeAll(fs: SafeFs, fd: number, data: string | Uint8Array): void {
  const buf = typeof data === 'string' ? Buffer.from(data, 'utf8') : data;
  let off = 0;
  while (off < buf.length) {
    const n = fs.writeSync(fd, buf, off, buf.length - off);
    if (!(n > 0)) throw Object.assign(new Error('short write'), { code: 'EIO' });
    off += n;
  }
}

/** Writes `data` to a temporary file, flushed to disk and closed; returns its path. */
function writeTemp(fs: SafeFs, target: string, data: string | Uint8Array): string {
  checkReplaceable(fs, target);
  const { temp, fd } = openTemp(fs, target);
  try {
    writeAll(fs, fd, data);
    fs.fsyncSync(fd);
  } catch (e) {
    try { fs.closeSync(fd); } catch { /* reported below */ }
    removeQuietly(fs, temp);
    throw cannot(target, e);
  }
  try {
    fs.closeSync(fd);
  } catch (e) {
    removeQuietly(fs, temp);
    throw cannot(target, e);
  }
  return temp;
}

/** One file, atomically: the old content or the new, never a mix or an empty file. */
export function writeFileSafe(target: string, data: string | Uint8Array, fs: SafeFs = nodeFs): void {
  writeFilesSafe([{ path: target, data }], fs);
}

/** Several files, all or none: every temporary is written first; only then are they renamed. A
 *  rename failing part-way (a folder changing under us) leaves the earlier ones new, and says so. */
export function writeFilesSafe(files: readonly OutputFile[], fs: SafeFs = nodeFs): void {
  const temps: string[] = [];
  try {
    for (const f of files) temps.push(writeTemp(fs, f.path, f.data));
  } catch (e) {
    for (const t of temps) removeQuietly(fs, t);
    throw e;
  }
  for (let i = 0; i < files.length; i++) {
    try {
      fs.renameSync(temps[i], files[i].path);
    } catch (e) {
      for (const t of temps.slice(i)) removeQuietly(fs, t);
      const done = files.slice(0, i).map((f) => f.path);
      throw new UserError(`cannot write ${files[i].path}: ${fsReason(e)}${done.length ? ` (already replaced: ${done.join(', ')})` : ''}`);
    }
  }
}

const CHUNK_BYTES = 1 << 16;

/** A long output written as it is made (the trace): rows go to a temporary file in 64 KB chunks,
 *  never held as one string, and `finish` renames it over the target. At most `maxRows` rows. */
export class RowWriter {
  private readonly temp: string;
  private fd: number | null;
  private buffer = '';
  private rows = 0;

  constructor(readonly target: string, private readonly maxRows: number, private readonly fs: SafeFs = nodeFs) {
    checkReplaceable(fs, target);
    const { temp, fd } = openTemp(fs, target);
    this.temp = temp;
    this.fd = fd;
  }

  /** One line (without its newline). */
  row(line: string): void {
    if (this.fd === null) throw new Error('RowWriter: already finished');
    if (++this.rows > this.maxRows) {
      this.abort();
      throw new UserError(`cannot write ${this.target}: more than ${this.maxRows} rows`);
    }
    this.buffer += line + '\n';
    if (this.buffer.length >= CHUNK_BYTES) this.flush();
  }

  private flush(): void {
    try {
      writeAll(this.fs, this.fd!, this.buffer);
    } catch (e) {
      this.abort();
      throw cannot(this.target, e);
    }
    this.buffer = '';
  }

  /** Flushes, syncs and renames over the target. */
  finish(): void {
    if (this.fd === null) throw new Error('RowWriter: already finished');
    this.flush();
    const fd = this.fd;
    this.fd = null;
    try {
      this.fs.fsyncSync(fd);
      this.fs.closeSync(fd);
      this.fs.renameSync(this.temp, this.target);
    } catch (e) {
      try { this.fs.closeSync(fd); } catch { /* already closed */ }
      removeQuietly(this.fs, this.temp);
      throw cannot(this.target, e);
    }
  }

  /** Drops the temporary file; the target is left as it was. Safe to call more than once. */
  abort(): void {
    if (this.fd === null) return;
    try { this.fs.closeSync(this.fd); } catch { /* closing a broken file */ }
    this.fd = null;
    this.buffer = '';
    removeQuietly(this.fs, this.temp);
  }
}

/** Fails now, as the final write would, if `target` cannot be written (a missing permission, a
 *  file where a folder should be): checked before a long run, so its result is not lost at the end. */
export function probeWritable(target: string, fs: SafeFs = nodeFs): void {
  checkReplaceable(fs, target);
  const { temp, fd } = openTemp(fs, target);
  try { fs.closeSync(fd); } catch { /* an empty temporary file */ }
  removeQuietly(fs, temp);
}
