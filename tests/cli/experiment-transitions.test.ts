// `windup experiment transitions` with a tiny budget, as a child process: the report's numbers are
// recomputed here from the gait files the run describes, and its limits refuse big runs.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'windup-transitions-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
const windup = (...args: string[]) => {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
};

describe('windup experiment transitions', () => {
  it('synthesises a timed and an event-driven gait per seed and reports period, λ, dt and dt/4 scores', () => {
    const out = join(tmp, 'tr.json');
    const r = windup('experiment', 'transitions', '--creatures', 'luxo', '--seeds', '1', '--random', '6', '--trials', '6',
      '--cycles', '12', '--workers', '0', '--out', out);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/1 creatures × 1 seeds × 2 = 2 gaits, 44 synthesis trials/);
    const summary = JSON.parse(r.stdout);
    expect(summary.gaits).toBe(2);
    const file = JSON.parse(readFileSync(out, 'utf8'));
    expect(file.gaits.map((g: any) => g.transitions)).toEqual(['timed', 'events']);
    expect(file.gaits[0].events).toBe(0);
    for (const g of file.gaits) {
      const agree = Math.abs(g.scoreQuarterDt - g.score) <= 0.05 * Math.abs(g.score);
      expect(g.robust).toBe(g.period === 1 && g.lyapunovPerCycle < 0 && agree);
      expect(g.speed).toBeCloseTo(g.score / 4, 12);
    }
  });

  it('refuses budgets over its limits, naming the flag', () => {
    const r = windup('experiment', 'transitions', '--seeds', '51');
    expect(r.code).toBe(2);
    expect(r.stderr.trim()).toBe('--seeds: must be ≤ 50 (got 51)');
  });
});
