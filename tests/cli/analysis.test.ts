// The analysis commands, run as child processes on small cases.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { sweep } from '../../src/analysis/sweep.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'windup-analysis-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
const LUXO = ['--creature', 'public/creatures/luxo.json', '--gait', 'public/gaits/luxo-hop.json'];

function windup(...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('analysis commands', () => {
  it('sweep writes CSV and SVG, and its numbers are those of the library call', () => {
    const out = join(tmp, 'sweep');
    const r = windup('sweep', ...LUXO, '--param', 'joints.A2.actuator.kp', '--from', '0.06', '--to', '0.1', '--steps', '3', '--duration', '1', '--out', out);
    expect(r.code).toBe(0);
    const summary = JSON.parse(r.stdout);
    expect(summary).toMatchObject({ param: 'joints.A2.actuator.kp', nominalValue: 0.08, values: 3 });
    const csv = readFileSync(join(out, 'sweep.csv'), 'utf8').trim().split('\n');
    expect(csv).toHaveLength(4);
    const files = { creature: JSON.parse(readFileSync(join(ROOT, 'public/creatures/luxo.json'), 'utf8')), gait: JSON.parse(readFileSync(join(ROOT, 'public/gaits/luxo-hop.json'), 'utf8')) };
    const lib = sweep(files, 'joints.A2.actuator.kp', [0.06, 0.08, 0.1], { duration: 1 });
    expect(csv.slice(1).map((line) => Number(line.split(',')[2]))).toEqual(lib.rows.map((x) => x.distance));
    expect(readFileSync(join(out, 'sweep.svg'), 'utf8')).toContain('relative to the nominal design');
  });

  it('sweep --members writes the ensemble bands beside the single trial and bounds M', () => {
    const out = join(tmp, 'sweep-members');
    const r = windup('sweep', ...LUXO, '--param', 'joints.A2.actuator.kp', '--from', '0.07', '--to', '0.09', '--steps', '2', '--duration', '0.5', '--members', '3', '--out', out);
    expect(r.code).toBe(0);
    const summary = JSON.parse(r.stdout);
    expect(summary.members).toBe(3);
    expect(summary.nominal.ensemble.up).toBe(3);
    const [head, ...rows] = readFileSync(join(out, 'sweep.csv'), 'utf8').trim().split('\n').map((l) => l.split(','));
    expect(head).toContain('speedN.mean');
    expect(rows).toHaveLength(2);
    expect(readFileSync(join(out, 'sweep.svg'), 'utf8')).toContain('3 perturbed starts');
    const bad = windup('sweep', ...LUXO, '--param', 'joints.A2.actuator.kp', '--from', '0', '--to', '1', '--members', '65');
    expect(bad.code).toBe(2);
    expect(bad.stderr.trim()).toBe('--members: must be an integer in 0…64');
  });

  it('period reports the shipped hop as period 1 with a negative Lyapunov exponent', () => {
    const r = windup('period', ...LUXO, '--cycles', '40', '--transient', '30', '--var', 'upper.y', '--out', join(tmp, 'period'));
    expect(r.code).toBe(0);
    const s = JSON.parse(r.stdout);
    expect(s.period).toBe(1);
    expect(s.lyapunov.perSecond).toBeLessThan(0);
  });

  it('bifurcation and phase write their charts; bad names are user errors naming the flag', () => {
    const b = windup('bifurcation', ...LUXO, '--param', 'period', '--from', '0.3', '--to', '0.4', '--steps', '2', '--cycles', '20', '--transient', '10', '--out', join(tmp, 'bif'));
    expect(b.code).toBe(0);
    expect(JSON.parse(b.stdout).periods).toHaveLength(2);
    expect(readFileSync(join(tmp, 'bif', 'bifurcation.svg'), 'utf8')).toContain('bifurcation diagram');
    const p = windup('phase', ...LUXO, '--duration', '1', '--transient', '0.5', '--out', join(tmp, 'phase'));
    expect(p.code).toBe(0);
    const bad = windup('phase', ...LUXO, '--x', 'tail.angle');
    expect(bad.code).toBe(2);
    expect(bad.stderr.trim()).toBe('--x: tail.angle: no link or joint named "tail" (nor root, com)');
    const badPath = windup('sweep', ...LUXO, '--param', 'joints.A9.actuator.kp', '--from', '0', '--to', '1');
    expect(badPath.code).toBe(2);
    expect(badPath.stderr.trim()).toBe('--param: joints.A9.actuator.kp: no joint named "A9" with an actuator');
  });
});
