// Terminal safety: names from files reach stderr and stdout as visible text, never as escape
// sequences, carriage returns or bidi overrides.
import { rmSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import { terminalSafe, terminalSafeJson, terminalSafeLines } from '../../src/cli/terminal.ts';
import { UserError } from '../../src/cli/errors.ts';
import { HOP, LUXO, renamedLuxo, tempDir, variant, windup } from './in-process.ts';
import { join } from 'node:path';

const EVIL = '\u001b[2J evil\r\nfake';
// Raw controls a terminal acts on: C0 (newline aside when meant), DEL, C1, separators, bidi.
const RAW = /[\x00-\x09\x0b-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/;
const tmp = tempDir('terminal');
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

describe('terminalSafe', () => {
  it('shows every control character as visible text and leaves the rest alone', () => {
    expect(terminalSafe(EVIL)).toBe('\\x1b[2J evil\\r\\nfake');
    expect(terminalSafe('tab\there\x7f\x9b\u2028\u202e\u2066')).toBe('tab\\there\\x7f\\x9b\\u2028\\u202e\\u2066');
    expect(terminalSafe('knee, "left" — Ünïcødé ✓ 日本')).toBe('knee, "left" — Ünïcødé ✓ 日本');
    expect(terminalSafeLines('a\nb\x1b')).toBe('a\nb\\x1b');
  });

  it('JSON stays the same JSON, without raw C1 or bidi characters', () => {
    const value = { name: `${EVIL}\x9b\u202e\u2028` };
    const safe = terminalSafeJson(JSON.stringify(value));
    expect(safe).not.toMatch(RAW);
    expect(JSON.parse(safe)).toEqual(value);
  });

  it('a UserError is one line with no raw control characters', () => {
    const e = new UserError(`no joint named "${EVIL}"`);
    expect(e.message).toBe('no joint named "\\x1b[2J evil\\r\\nfake"');
    expect(e.message).not.toMatch(/[\r\n\x1b]/);
  });
});

describe('names with escape sequences on the command line', () => {
  it('an error quoting a hostile creature name has no raw ESC or CR', async () => {
    const creature = variant(LUXO, join(tmp, 'evil.json'), (c) => (c.name = EVIL));
    const r = await windup('simulate', '--creature', creature, '--gait', HOP, '--duration', '0.1');
    expect(r.code).toBe(2);
    expect(r.err).toHaveLength(1);
    expect(r.err[0]).toContain('\\x1b[2J evil\\r\\nfake');
    expect(r.err[0]).not.toMatch(RAW);
  });

  it('a summary naming a hostile joint has no raw ESC, CR, C1 or bidi override', async () => {
    const name = `${EVIL}\x9b\u202e`;
    const { creature, gait } = renamedLuxo(tmp, name, `${EVIL} lamp`);
    const r = await windup('simulate', '--creature', creature, '--gait', gait, '--duration', '0.1');
    expect(r.code, r.err.join('\n')).toBe(0);
    expect(r.out).toHaveLength(1);
    expect(r.out[0]).not.toMatch(RAW);
    expect(Object.keys(JSON.parse(r.out[0]).work)).toEqual(['A1', name]); // still the same JSON
  });

  it('a flag or a file name with control characters is quoted escaped', async () => {
    const flag = await windup('simulate', '--\x1b]0;title\x07', '1');
    expect(flag.code).toBe(2);
    expect(flag.err[0]).toContain('--\\x1b]0;title\\x07: unknown flag');
    expect(flag.err[0]).not.toMatch(RAW);
    const file = await windup('simulate', '--creature', join(tmp, 'no\rsuch\u202e.json'), '--gait', HOP);
    expect(file.err[0]).toContain('no\\rsuch\\u202e.json');
    expect(file.err[0]).not.toMatch(RAW);
  });
});
