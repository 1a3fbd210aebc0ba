// The `windup simulate` command, run as a child process exactly as a user would run it.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const CREATURE = 'public/creatures/luxo.json';
const GAIT = 'public/gaits/luxo-hop.json';
const tmp = mkdtempSync(join(tmpdir(), 'windup-cli-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

function windup(...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

const simulate = (...extra: string[]) => windup('simulate', '--creature', CREATURE, '--gait', GAIT, ...extra);

/** A copy of a shipped file with one change, in the temp directory. */
function variant(file: string, name: string, edit: (json: any) => void): string {
  const json = JSON.parse(readFileSync(join(ROOT, file), 'utf8'));
  edit(json);
  const path = join(tmp, name);
  writeFileSync(path, JSON.stringify(json, null, 2));
  return path;
}

/** Exit 2, one line on stderr containing `message`, nothing on stdout, no stack trace. */
function expectUserError(r: ReturnType<typeof windup>, message: string) {
  expect(r.code).toBe(2);
  expect(r.stdout).toBe('');
  const lines = r.stderr.trimEnd().split('\n');
  expect(lines).toHaveLength(1);
  expect(lines[0]).toContain(message);
  expect(r.stderr).not.toMatch(/^\s*at /m);
}

describe('windup simulate', () => {
  it('scores the Luxo hop: one JSON line with work keyed by joint', () => {
    const r = simulate();
    expect(r.code).toBe(0);
    expect(r.stdout.trimEnd().split('\n')).toHaveLength(1);
    const out = JSON.parse(r.stdout);
    expect(Object.keys(out)).toEqual(['distance', 'effort', 'work', 'steps', 'failed', 'reason']);
    expect(out.failed).toBe(false);
    expect(out.reason).toBeNull();
    expect(out.distance).toBeGreaterThan(0.1);
    expect(out.effort).toBeGreaterThan(0);
    expect(out.steps).toBe(40000);
    expect(Object.keys(out.work)).toEqual(['A1', 'A2']);
    for (const w of Object.values(out.work)) expect(w).toBeGreaterThan(0);
  });

  it('gives exactly the in-process runTrial result on the same files', () => {
    const c = parseCreatureText(readFileSync(join(ROOT, CREATURE), 'utf8'));
    if (!c.ok) throw new Error(c.errors[0]);
    const g = parseGaitText(readFileSync(join(ROOT, GAIT), 'utf8'), c.value);
    if (!g.ok) throw new Error(g.errors[0]);
    const model = compile(c.value);
    const expected = runTrial(model, compileGait(model, g.value));
    const out = JSON.parse(simulate().stdout);
    expect(out.distance).toBe(expected.distance);
    expect(out.effort).toBe(expected.effort);
    expect(out.steps).toBe(expected.steps);
    expect(out.work.A2).toBe(expected.work[model.jointBody.get('A2')!]);
  });

  it('--duration 1 takes 10000 steps', () => {
    const out = JSON.parse(simulate('--duration', '1').stdout);
    expect(out.steps).toBe(10000);
    expect(out.failed).toBe(false);
  });

  it('--dt overrides the creature time step', () => {
    const out = JSON.parse(simulate('--duration', '1', '--dt', '0.0002').stdout);
    expect(out.steps).toBe(5000);
  });

  it('writes the trace CSV of DESIGN §4', () => {
    const file = join(tmp, 'trace.csv');
    const r = simulate('--duration', '1', '--trace', file);
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout);
    const lines = readFileSync(file, 'utf8').trimEnd().split('\n');
    const header = lines[0].split(',');
    expect(header).toEqual([
      't',
      'base.x', 'base.y', 'base.angle', 'lower.x', 'lower.y', 'lower.angle', 'upper.x', 'upper.y', 'upper.angle',
      'A1.angle', 'A1.target', 'A1.torque', 'A2.angle', 'A2.target', 'A2.torque',
    ]);
    const rows = lines.slice(1).map((l) => l.split(','));
    expect(rows).toHaveLength(out.steps / 10 + 1);
    for (const row of rows) {
      expect(row).toHaveLength(header.length);
      for (const cell of row) {
        expect(cell).not.toBe('');
        expect(Number.isFinite(Number(cell))).toBe(true);
      }
    }
    const col = (name: string) => rows.map((row) => Number(row[header.indexOf(name)]));
    const t = col('t');
    expect(t[0]).toBe(0);
    expect(t[1]).toBeCloseTo(10 * 0.0001, 12);
    expect(t[t.length - 1]).toBeCloseTo(1, 9);
    const deg = Math.PI / 180;
    for (const x of col('A1.target')) {
      expect(x).toBeGreaterThanOrEqual(110 * deg);
      expect(x).toBeLessThanOrEqual(130 * deg);
    }
    // The first row is the initial pose, at rest, in the world: base frame at (0, 0.005).
    expect(col('base.x')[0]).toBeCloseTo(0.03, 12);
    expect(col('base.y')[0]).toBeCloseTo(0.005, 12);
    expect(col('A1.angle')[0]).toBeCloseTo(120 * deg, 12);
    // Round-trip precision: cells are full doubles, not rounded to a few digits.
    expect(rows.some((row) => row.some((cell) => cell.replace(/^-?0\.0*/, '').length > 12))).toBe(true);
  });

  it('--trace-every K gives steps/K + 1 rows', () => {
    const file = join(tmp, 'trace50.csv');
    const r = simulate('--duration', '0.5', '--trace', file, '--trace-every', '50');
    expect(r.code).toBe(0);
    const lines = readFileSync(file, 'utf8').trimEnd().split('\n');
    expect(lines).toHaveLength(5000 / 50 + 1 + 1);
  });

  it('leaves target empty for passive joints', () => {
    const creature = variant(CREATURE, 'passive.json', (c) => {
      c.joints[1] = { ...c.joints[1], actuator: undefined, passive: { restDeg: -105, kp: 0.08, kd: 0.001 } };
    });
    const gait = variant(GAIT, 'passive-gait.json', (g) => {
      g.poses = g.poses.map((p: Record<string, number>) => ({ A1: p.A1 }));
    });
    const file = join(tmp, 'passive.csv');
    const r = windup('simulate', '--creature', creature, '--gait', gait, '--duration', '0.1', '--trace', file);
    expect(r.code).toBe(0);
    expect(Object.keys(JSON.parse(r.stdout).work)).toEqual(['A1', 'A2']);
    const lines = readFileSync(file, 'utf8').trimEnd().split('\n');
    const header = lines[0].split(',');
    const i = header.indexOf('A2.target');
    for (const line of lines.slice(1)) expect(line.split(',')[i]).toBe('');
  });
});

describe('windup usage and user errors', () => {
  it('--help prints usage and exits 0; no command exits 2', () => {
    const help = windup('--help');
    expect(help.code).toBe(0);
    expect(help.stdout).toContain('simulate');
    for (const c of ["simulate", "synth", "experiment", "sweep", "phase", "period", "bifurcation"]) expect(help.stdout).toContain(c);
    const none = windup();
    expect(none.code).toBe(2);
    expect(none.stderr).toContain('simulate');
  });

  it('missing --gait', () => {
    expectUserError(windup('simulate', '--creature', CREATURE), '--gait: required');
  });

  it('nonexistent file', () => {
    expectUserError(windup('simulate', '--creature', 'nope/missing.json', '--gait', GAIT), '--creature: cannot read "nope/missing.json"');
  });

  it('malformed JSON creature', () => {
    const path = join(tmp, 'broken.json');
    writeFileSync(path, '{ "format": "windup-creature/1", ');
    expectUserError(windup('simulate', '--creature', path, '--gait', GAIT), `${path}: JSON: `);
  });

  it('a creature with a negative kp', () => {
    const path = variant(CREATURE, 'negative-kp.json', (c) => (c.joints[1].actuator.kp = -0.1));
    expectUserError(windup('simulate', '--creature', path, '--gait', GAIT), `${path}: joints[1].actuator.kp: must be ≥ 0`);
  });

  it('several errors: one line each, naming the file and the field', () => {
    const path = variant(CREATURE, 'two-errors.json', (c) => {
      c.joints[0].actuator.kd = -1;
      c.joints[1].actuator.kp = -1;
    });
    const r = windup('simulate', '--creature', path, '--gait', GAIT);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr.trimEnd().split('\n')).toEqual([`${path}: joints[0].actuator.kd: must be ≥ 0`, `${path}: joints[1].actuator.kp: must be ≥ 0`]);
  });

  it('a gait pose out of range', () => {
    const path = variant(GAIT, 'out-of-range.json', (g) => (g.poses[1].A1 = 150));
    expectUserError(windup('simulate', '--creature', CREATURE, '--gait', path), `${path}: poses[1].A1: 150 is outside the joint's range [110, 130]`);
  });

  it('--dt 0', () => {
    expectUserError(simulate('--dt', '0'), '--dt: must be a number in [0.000001, 0.01] (got 0)');
  });

  it('bad --duration and --trace-every', () => {
    expectUserError(simulate('--duration', '-1'), '--duration: must be a number in [0.0001, 3600] (got -1)');
    expectUserError(simulate('--duration', '4s'), '--duration: must be a number in [0.0001, 3600] (got 4s)');
    expectUserError(simulate('--trace-every', '0'), '--trace-every: must be an integer in 1–20000000 (got 0)');
    expectUserError(simulate('--trace-every', '2.5'), '--trace-every: must be an integer in 1–20000000 (got 2.5)');
  });

  it('unknown flag', () => {
    expectUserError(simulate('--speed', '3'), '--speed: unknown flag');
  });

  it('missing value', () => {
    expectUserError(windup('simulate', '--creature', CREATURE, '--gait'), '--gait: missing value');
  });

  it('unknown command', () => {
    expectUserError(windup('fly'), 'unknown command "fly"');
  });

  it('an unwritable trace file (its folder would be a file)', () => {
    const file = join(tmp, 'a-file');
    writeFileSync(file, 'x');
    expectUserError(simulate('--duration', '0.01', '--trace', join(file, 't.csv')), `cannot write ${join(file, 't.csv')}: ENOTDIR`);
  });
});
