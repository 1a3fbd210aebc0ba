// Reading creature and gait files: regular files only, at most MAX_FILE_BYTES, strict UTF-8.
// `/dev/zero` and a FIFO with no writer would hang a whole-file read; they are refused at once.
import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { readInputText } from '../../src/cli/read-input.ts';
import { UserError } from '../../src/cli/errors.ts';
import { MAX_FILE_BYTES } from '../../src/limits.ts';
import { expectUserError, HOP, LUXO, tempDir, windup } from './in-process.ts';

const tmp = tempDir('read-input');
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

describe('readInputText', () => {
  it('reads a shipped file exactly', () => {
    expect(readInputText(LUXO, '--creature')).toBe(readFileSync(LUXO, 'utf8'));
  });

  it('refuses /dev/zero without reading it', async () => {
    expect(() => readInputText('/dev/zero', '--creature')).toThrow('--creature: cannot read "/dev/zero" (a character device; give a file)');
    expectUserError(await windup('simulate', '--creature', '/dev/zero', '--gait', HOP), '--creature: cannot read "/dev/zero" (a character device');
  });

  it('refuses a FIFO with no writer at once (no blocking open)', () => {
    const fifo = join(tmp, 'pipe');
    const mk = spawnSync('mkfifo', [fifo]);
    if (mk.status !== 0) return; // no mkfifo here: nothing to test
    expect(() => readInputText(fifo, '--gait')).toThrow(`--gait: cannot read "${fifo}" (a FIFO (named pipe); give a file)`);
  });

  it('refuses a folder', () => {
    expect(() => readInputText(tmp, '--gait')).toThrow('(a directory; give a file)');
  });

  it('refuses a file over the byte limit, naming the limit', async () => {
    const big = join(tmp, 'big.json');
    writeFileSync(big, Buffer.alloc(MAX_FILE_BYTES + 1, 0x20));
    expectUserError(await windup('simulate', '--creature', big, '--gait', HOP), `--creature: "${big}" is larger than 8 MB`);
    // Exactly at the limit is read (and then fails as JSON, not as a size).
    const small = join(tmp, 'limit.json');
    writeFileSync(small, Buffer.alloc(1000, 0x20));
    expect(readInputText(small, '--gait', 1000)).toHaveLength(1000);
    expect(() => readInputText(small, '--gait', 999)).toThrow(UserError);
  });

  it('refuses invalid UTF-8 instead of replacing it', async () => {
    const bad = join(tmp, 'latin1.json');
    const text = readFileSync(LUXO, 'utf8').replace('"Luxo"', '"Lux\u00f6"');
    writeFileSync(bad, Buffer.from(text, 'latin1'));
    expectUserError(await windup('simulate', '--creature', bad, '--gait', HOP), `--creature: "${bad}" is not valid UTF-8 text`);
  });

  it('a missing file names the flag, the path and the reason', async () => {
    expectUserError(await windup('simulate', '--creature', join(tmp, 'nope.json'), '--gait', HOP),
      `--creature: cannot read "${join(tmp, 'nope.json')}" (ENOENT: no such file or directory)`);
  });
});
