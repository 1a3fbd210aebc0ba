// Safe writes: an output is the new file whole or the old one byte for byte, never empty or mixed,
// and no temporary file is left behind. Failures are made for real (a folder where the file or its
// parent should be) or injected through the file-system parameter (a full disk, a failing rename),
// since chmod does not stop root.
import * as fs from 'node:fs';
import { mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { probeWritable, RowWriter, writeFileSafe, writeFilesSafe, type SafeFs } from '../../src/cli/safe-write.ts';
import { UserError } from '../../src/cli/errors.ts';
import { tempDir } from './in-process.ts';

const tmp = tempDir('safe-write');
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
let n = 0;
const freshDir = () => {
  const d = join(tmp, `case${++n}`);
  mkdirSync(d);
  return d;
};
const enospc = () => Object.assign(new Error('ENOSPC: no space left on device, write'), { code: 'ENOSPC' });

/** The real file system, with writes failing after `okBytes` bytes (a disk that fills up). */
function fullDisk(okBytes: number): SafeFs {
  let written = 0;
  return { ...fs, writeSync: ((fd: number, buf: Uint8Array, off: number, len: number) => {
    if (written + len > okBytes) throw enospc();
    written += len;
    return fs.writeSync(fd, buf, off, len);
  }) as typeof fs.writeSync };
}

const failingRename = (failOn: number): SafeFs => {
  let k = 0;
  return { ...fs, renameSync: (a, b) => {
    if (++k === failOn) throw Object.assign(new Error('EXDEV'), { code: 'EXDEV' });
    fs.renameSync(a, b);
  } };
};

function thrown(f: () => void): UserError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(UserError);
    return e as UserError;
  }
  throw new Error('expected an error');
}

describe('writeFileSafe', () => {
  it('replaces a file whole, making its folders', () => {
    const d = freshDir();
    const target = join(d, 'a', 'b', 'out.csv');
    writeFileSafe(target, 'one\n');
    writeFileSafe(target, 'two\n');
    expect(readFileSync(target, 'utf8')).toBe('two\n');
    expect(readdirSync(join(d, 'a', 'b'))).toEqual(['out.csv']);
  });

  it('a full disk leaves the previous file byte-identical and no temporary file', () => {
    const d = freshDir();
    const target = join(d, 'sweep.csv');
    const old = Buffer.from('value,speed\n1,2\n');
    writeFileSync(target, old);
    const e = thrown(() => writeFileSafe(target, 'x'.repeat(100_000), fullDisk(1000)));
    expect(e.message).toBe(`cannot write ${target}: ENOSPC: no space left on device`);
    expect(readFileSync(target).equals(old)).toBe(true);
    expect(readdirSync(d)).toEqual(['sweep.csv']);
  });

  it('a folder where the parent should be: one line naming the path', () => {
    const d = freshDir();
    writeFileSync(join(d, 'file'), 'x');
    const e = thrown(() => writeFileSafe(join(d, 'file', 'out.csv'), 'y'));
    expect(e.message).toMatch(new RegExp(`^cannot write ${join(d, 'file', 'out.csv')}: (ENOTDIR|EEXIST)`));
  });

  it('a failed rename leaves the old file and removes the temporary one', () => {
    const d = freshDir();
    const target = join(d, 'gait.json');
    writeFileSync(target, 'old');
    const e = thrown(() => writeFileSafe(target, 'new', failingRename(1)));
    expect(e.message).toBe(`cannot write ${target}: EXDEV: not on the same file system`);
    expect(readFileSync(target, 'utf8')).toBe('old');
    expect(readdirSync(d)).toEqual(['gait.json']);
  });
});

describe('writeFilesSafe: all or none', () => {
  it('a failure writing the second file changes none of them', () => {
    const d = freshDir();
    const files = ['fig6.csv', 'fig6.svg', 'fig6.json'].map((f) => join(d, f));
    files.forEach((f, i) => writeFileSync(f, `old ${i}`));
    // The first file fits on the disk, the second does not.
    const e = thrown(() => writeFilesSafe(files.map((path, i) => ({ path, data: `new ${i} `.repeat(i === 1 ? 1000 : 1) })), fullDisk(100)));
    expect(e.message).toBe(`cannot write ${files[1]}: ENOSPC: no space left on device`);
    files.forEach((f, i) => expect(readFileSync(f, 'utf8')).toBe(`old ${i}`));
    expect(readdirSync(d).sort()).toEqual(['fig6.csv', 'fig6.json', 'fig6.svg']);
  });

  it('a folder in place of the last output is found before anything is renamed', () => {
    const d = freshDir();
    writeFileSync(join(d, 'sweep.csv'), 'old');
    mkdirSync(join(d, 'sweep.svg'));
    const e = thrown(() => writeFilesSafe([{ path: join(d, 'sweep.csv'), data: 'new' }, { path: join(d, 'sweep.svg'), data: '<svg/>' }]));
    expect(e.message).toBe(`cannot write ${join(d, 'sweep.svg')}: EISDIR: is a directory`);
    expect(readFileSync(join(d, 'sweep.csv'), 'utf8')).toBe('old');
    expect(readdirSync(d).sort()).toEqual(['sweep.csv', 'sweep.svg']);
  });

  it('all new when nothing fails', () => {
    const d = freshDir();
    writeFilesSafe([{ path: join(d, 'a'), data: 'A' }, { path: join(d, 'b'), data: 'B' }]);
    expect([readFileSync(join(d, 'a'), 'utf8'), readFileSync(join(d, 'b'), 'utf8')]).toEqual(['A', 'B']);
  });
});

describe('RowWriter (streamed outputs)', () => {
  it('streams rows to a temporary file and renames it at the end', () => {
    const d = freshDir();
    const target = join(d, 'trace.csv');
    writeFileSync(target, 'old trace');
    const w = new RowWriter(target, 1_000_000);
    for (let i = 0; i < 100_000; i++) w.row(`${i},${i * 0.5}`);
    expect(readFileSync(target, 'utf8')).toBe('old trace'); // not yet replaced
    w.finish();
    const lines = readFileSync(target, 'utf8').split('\n');
    expect(lines).toHaveLength(100_001);
    expect(lines[99_999]).toBe('99999,49999.5');
    expect(readdirSync(d)).toEqual(['trace.csv']);
  });

  it('more rows than the cap: a clear error, the old file kept', () => {
    const d = freshDir();
    const target = join(d, 'trace.csv');
    writeFileSync(target, 'old trace');
    const w = new RowWriter(target, 3);
    w.row('a');
    w.row('b');
    w.row('c');
    const e = thrown(() => w.row('d'));
    expect(e.message).toBe(`cannot write ${target}: more than 3 rows`);
    expect(readFileSync(target, 'utf8')).toBe('old trace');
    expect(readdirSync(d)).toEqual(['trace.csv']);
  });

  it('a disk that fills up part-way: the old file kept, no temporary file', () => {
    const d = freshDir();
    const target = join(d, 'trace.csv');
    writeFileSync(target, 'old trace');
    const w = new RowWriter(target, 10_000_000, fullDisk(200_000));
    const e = thrown(() => {
      for (let i = 0; i < 1_000_000; i++) w.row(`${i},0.123456789,0.987654321`);
    });
    expect(e.message).toBe(`cannot write ${target}: ENOSPC: no space left on device`);
    expect(readFileSync(target, 'utf8')).toBe('old trace');
    expect(readdirSync(d)).toEqual(['trace.csv']);
  });
});

describe('probeWritable', () => {
  it('fails as the write would, and leaves nothing behind', () => {
    const d = freshDir();
    writeFileSync(join(d, 'file'), 'x');
    expect(() => probeWritable(join(d, 'file', 'out.json'))).toThrow(UserError);
    probeWritable(join(d, 'ok.json'));
    expect(readdirSync(d)).toEqual(['file']);
  });
});
