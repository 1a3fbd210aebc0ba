// `windup experiment transitions` with a tiny budget, as a child process: the report's numbers are
// recomputed here from the gait files it writes, and its limits refuse big runs.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCreatureText } from '../../src/formats/index.ts';
import { assessTrust } from '../../src/analysis/trust.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'windup-transitions-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
const windup = (...args: string[]) => {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
};

describe('windup experiment transitions', () => {
  it('synthesises a timed and an event-driven gait per seed, with synth\'s ensemble objective, and reports their verdicts', () => {
    const out = join(tmp, 'tr.json'), csv = join(tmp, 'tr.csv');
    const r = windup('experiment', 'transitions', '--creatures', 'luxo', '--seeds', '1', '--first-seed', '2', '--random', '6', '--trials', '6',
      '--members', '2', '--cycles', '12', '--workers', '0', '--out', out, '--csv', csv);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/1 creatures × 1 seeds × 2 = 2 gaits, each synth 6 random \+ 6 modify-and-test candidates \(ensemble objective, M = 5/);
    const summary = JSON.parse(r.stdout);
    expect(summary.gaits).toBe(2);
    const file = JSON.parse(readFileSync(out, 'utf8'));
    expect(file.gaits.map((g: any) => [g.seed, g.transitions])).toEqual([[2, 'timed'], [2, 'events']]);
    expect(file.gaits[0].events).toBe(0);
    expect(readFileSync(csv, 'utf8').trim().split('\n')).toHaveLength(3);
    const luxo = parseCreatureText(readFileSync(join(ROOT, 'public/creatures/luxo.json'), 'utf8'));
    if (!luxo.ok) throw new Error('luxo');
    for (const g of file.gaits) {
      // The gait is what `windup synth --seed 2` writes: its provenance records the ensemble objective.
      expect(g.gait.provenance.settings.trial.ensemble).toMatchObject({ seed: 2, race: true, members: 5 });
      expect(g.gait.provenance.trust.verdict).toBe(g.verdict);
      // The numbers are the gait's verdict, recomputed here from the file.
      const t = assessTrust(luxo.value, g.gait, { members: 2, cycles: 12 });
      expect(t.steps.map((p) => p.ensemble.mean)).toEqual(g.mean);
      expect([t.period, t.lyapunov.perSecond, t.verdict]).toEqual([g.period, g.lyapunovPerSecond, g.verdict]);
      const agree = Math.abs(g.mean[2] - g.mean[0]) <= 0.05 * Math.abs(g.mean[0]);
      expect(g.robust).toBe(g.verdict !== 'fell' && g.period === 1 && g.lyapunovPerSecond < 0 && agree);
      expect(g.speed).toBeCloseTo(g.mean[0] / 4, 12);
    }
  });

  it('refuses budgets over its limits, naming the flag', () => {
    const r = windup('experiment', 'transitions', '--seeds', '51');
    expect(r.code).toBe(2);
    expect(r.stderr.trim()).toBe('--seeds: must be ≤ 50 (got 51)');
  });
});
