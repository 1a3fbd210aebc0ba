// `windup synth` and `windup experiment`, run as child processes with tiny budgets.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'windup-synth-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

function windup(...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('windup synth', () => {
  it('prints its summary, writes a valid gait with provenance, and simulate reproduces the score exactly', () => {
    const out = join(tmp, 'luxo-synth.json');
    const r = windup('synth', '--creature', 'public/creatures/luxo.json', '--seed', '5', '--random', '8', '--trials', '12',
      '--trial-duration', '1', '--workers', '1', '--out', out);
    expect(r.code).toBe(0);
    const summary = JSON.parse(r.stdout);
    for (const key of ['score', 'objective', 'objectiveStandardError', 'randomBestScore', 'trials', 'failedTrials', 'seconds', 'trialsPerSecond', 'out']) {
      expect(summary).toHaveProperty(key);
    }
    expect(summary.trials).toBe(20);
    expect(summary.members).toBe(5); // the ensemble objective by default
    expect(summary.objectiveStandardError).toBeGreaterThan(0);
    expect(summary.objective).toBeGreaterThanOrEqual(summary.randomBestScore); // both ensemble means
    expect(r.stderr).toMatch(/phase 2 \(random-delta\): 12\/12/); // progress with an ETA on stderr
    expect(r.stderr).toMatch(/ETA/);
    const creature = parseCreatureText(readFileSync(join(ROOT, 'public/creatures/luxo.json'), 'utf8'));
    const gait = parseGaitText(readFileSync(out, 'utf8'), creature.ok ? creature.value : undefined);
    expect(gait.ok).toBe(true);
    if (!gait.ok) return;
    expect(gait.value.provenance).toMatchObject({ metric: 'distance', score: summary.score, seed: 5 });
    expect(['robust', 'knife-edge', 'chaotic', 'fell']).toContain(summary.trust.verdict);
    expect((gait.value.provenance as Record<string, unknown>).trust).toEqual(summary.trust);
    expect(summary.trust.single[0]).toBe(summary.score);
    const sim = windup('simulate', '--creature', 'public/creatures/luxo.json', '--gait', out, '--duration', '1');
    expect(JSON.parse(sim.stdout).distance).toBe(summary.score);
  });

  it('--require robust returns a robust gait, or exits 2 saying none of the finalists is', () => {
    const out = join(tmp, 'luxo-robust.json');
    const r = windup('synth', '--creature', 'public/creatures/luxo.json', '--seed', '5', '--random', '16', '--keep', '3', '--trials', '30',
      '--trial-duration', '1.5', '--workers', '1', '--require', 'robust', '--out', out);
    if (r.code === 0) {
      const summary = JSON.parse(r.stdout);
      expect(summary.trust.verdict).toBe('robust');
      expect(summary.finalists.at(-1).verdict).toBe('robust');
      expect(JSON.parse(readFileSync(out, 'utf8')).provenance.trust).toEqual(summary.trust);
    } else {
      expect(r.code).toBe(2);
      expect(r.stderr.trim().split('\n').at(-1)).toMatch(/^--require robust: no robust gait among the \d+ finalists; the best .* is (chaotic|knife-edge|fell): /);
      expect(existsSync(out)).toBe(false);
    }
  });

  it('refuses bad settings with a one-line message naming the flag', () => {
    const bad = [
      [['--strategy', 'greedy'], '--strategy: must be one of fixed-range, fixed-delta, random-delta, anneal, cmaes, one-plus-lambda'],
      [['--changes', '0'], '--changes: must be an integer ≥ 1'],
      [['--delta', '2'], '--delta: must be a number > 0 and ≤ 1'],
      [['--timing', 'sometimes'], '--timing: must be one of fixed, period, durations'],
      [['--metric', 'speed'], '--metric: must be one of distance, distance-per-effort'],
      [['--require', 'sometimes'], '--require: must be one of robust'],
      [['--ensemble', '0'], '--ensemble: must be an integer ≥ 1'],
      [['--ensemble', '257'], '--ensemble: must be at most 256 (got 257)'],
      [['--robust', '300'], '--robust: must be at most 256 (got 300)'],
      [['--objective', 'best'], '--objective: must be one of ensemble, periodic, single'],
      [['--objective', 'single', '--ensemble', '4'], '--ensemble: needs --objective ensemble'],
      [['--objective', 'single', '--race', 'off'], '--race: needs --objective ensemble'],
      [['--robust', '4', '--ensemble', '4'], '--robust: is the old name of --ensemble; give one of them'],
      [['--race', 'maybe'], '--race: must be one of on, off'],
    ] as const;
    for (const [flags, message] of bad) {
      const r = windup('synth', '--creature', 'public/creatures/luxo.json', ...flags);
      expect(r.code).toBe(2);
      expect(r.stderr.trim().split("\n")).toHaveLength(1);
      expect(r.stderr).toContain(message);
    }
  });
});

describe('windup synth --objective single', () => {
  it('is the paper\'s single trial: the objective is the nominal score', () => {
    const r = windup('synth', '--creature', 'public/creatures/luxo.json', '--seed', '5', '--random', '6', '--trials', '6',
      '--trial-duration', '0.5', '--workers', '0', '--objective', 'single');
    expect(r.code).toBe(0);
    const summary = JSON.parse(r.stdout);
    expect(summary.members).toBe(1);
    expect(summary.objective).toBe(summary.score);
    expect(summary.objectiveStandardError).toBe(0);
  });
});

describe('windup experiment', () => {
  it('refuses --ensemble without the ensemble objective, and M beyond the limit', () => {
    for (const [flags, message] of [[['--ensemble', '4'], '--ensemble: needs --objective ensemble'],
      [['--objective', 'ensemble', '--ensemble', '999'], '--ensemble: must be an integer in 1–256 (got 999)'],
      [['--objective', 'mean'], '--objective: must be single or ensemble']] as const) {
      const r = windup('experiment', 'fig6', ...flags);
      expect(r.code).toBe(2);
      expect(r.stderr.trim().split('\n')).toHaveLength(1);
      expect(r.stderr).toContain(message);
    }
  });

  it('fig6 writes the CSV, the SVG chart and a JSON summary', () => {
    const dir = join(tmp, 'exp');
    const r = windup('experiment', 'fig6', '--runs', '2', '--trials', '6', '--extras', 'off', '--out', dir, '--workers', '2');
    expect(r.code).toBe(0);
    const summary = JSON.parse(r.stdout);
    expect(summary.final.map((l: { line: string }) => l.line)).toEqual([
      'random amount within fixed range', 'fixed delta, linearly decreasing', 'random delta, linearly decreasing range']);
    expect(summary.dtCheck.starts.total).toBe(2);
    const csv = readFileSync(join(dir, 'fig6.csv'), 'utf8').trim().split('\n');
    expect(csv[0]).toBe('line,strategy,changes,run,trial,score,best,improvement');
    expect(csv).toHaveLength(1 + 2 * 3 * 6);
    const svg = readFileSync(join(dir, 'fig6.svg'), 'utf8');
    expect(svg).toContain('Fig. 6');
    expect(svg).toContain('improvement in distance in 4 s (m)');
    expect(existsSync(join(dir, 'fig6.json'))).toBe(true);
  });
});
