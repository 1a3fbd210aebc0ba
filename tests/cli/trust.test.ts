// `windup trust`, run as a child process: the report is the library's, in-thread or in workers;
// bad input exits 2 with one line naming the flag.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { assessTrust } from '../../src/analysis/trust.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'windup-trust-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
const LUXO = ['--creature', 'public/creatures/luxo.json', '--gait', 'public/gaits/luxo-hop.json'];
const QUICK = ['--members', '2', '--duration', '0.5', '--cycles', '24'];

function windup(...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('windup trust', () => {
  it('prints the library report, the same in this thread and in 2 workers', () => {
    const a = windup('trust', ...LUXO, ...QUICK, '--workers', '0');
    const b = windup('trust', ...LUXO, ...QUICK, '--workers', '2');
    expect(a.code).toBe(0);
    expect(b.code).toBe(0);
    const ra = JSON.parse(a.stdout), rb = JSON.parse(b.stdout);
    expect(['robust', 'knife-edge', 'chaotic', 'fell']).toContain(ra.verdict);
    expect(ra.cost.seconds).toBeGreaterThan(0);
    const lib = assessTrust(JSON.parse(readFileSync(join(ROOT, 'public/creatures/luxo.json'), 'utf8')),
      JSON.parse(readFileSync(join(ROOT, 'public/gaits/luxo-hop.json'), 'utf8')), { members: 2, duration: 0.5, cycles: 24 });
    const strip = (r: { cost: object }) => ({ ...r, cost: null });
    expect(strip(ra)).toEqual(JSON.parse(JSON.stringify(strip(lib))));
    expect(strip(rb)).toEqual(strip(ra));
    expect(ra.cost.steps).toBe(lib.cost.steps);
  });

  it('refuses bad input with one line naming the flag, or one per problem naming the file', () => {
    const badGait = join(tmp, 'bad.json');
    writeFileSync(badGait, '{"format": "windup-gait/1"');
    const cases = [
      [[...LUXO, '--members', '0'], '--members: must be a positive integer'],
      [[...LUXO, '--members', '100000'], '--members: must be an integer in 1–'],
      [[...LUXO, '--cycles', '1'], '--cycles: must be an integer in 2–'],
      [[...LUXO, '--dt', '-1'], '--dt: must be a number in [0.000001, 0.01]'],
      [[...LUXO, '--metric', 'speed'], '--metric: must be one of distance, distance-per-effort'],
      [[...LUXO, '--workers', 'many'], '--workers: must be an integer'],
      [['--creature', 'public/creatures/luxo.json'], '--gait: required'],
      [['--creature', 'public/creatures/luxo.json', '--gait', badGait], 'bad.json'],
      [['--creature', 'public/creatures/luxo.json', '--gait', 'public/gaits/cheetah-bound.json'], 'cheetah-bound.json'],
    ] as const;
    for (const [flags, message] of cases) {
      const r = windup('trust', ...flags);
      expect(r.code, message).toBe(2);
      const lines = r.stderr.trim().split('\n');
      // A flag: one line. A file: one line per problem (at most 20 + "… and K more"), each naming it.
      if (message.endsWith('.json')) expect(lines.length).toBeLessThanOrEqual(21);
      else expect(lines).toHaveLength(1);
      for (const l of lines) expect(l).toContain(message);
    }
  });
});
