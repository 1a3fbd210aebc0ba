// Where outputs go and how they are written: by default the current folder (never the project's
// docs/), all of a command's files or none, the previous files kept on a failure, names with
// commas and quotes kept in their own CSV column, and a search where every trial fails ending as
// one line and exit 2.
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { toCsv, type GaitReport } from '../../src/cli/experiment-transitions.ts';
import { USAGE } from '../../src/cli/main.ts';
import { BIFURCATION_USAGE, PERIOD_USAGE, PHASE_USAGE, SWEEP_USAGE } from '../../src/cli/analysis.ts';
import { EXPERIMENT_USAGE } from '../../src/cli/experiment.ts';
import { expectUserError, HOP, LUXO, readCsv, renamedLuxo, ROOT, tempDir, variant, windup } from './in-process.ts';

const tmp = tempDir('outputs');
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
const FILES = ['--creature', LUXO, '--gait', HOP];
const QUICK_PERIOD = ['--cycles', '6', '--transient', '3'];
const HOSTILE = 'knee, "left"';

describe('default output folder', () => {
  it('period and sweep write into the current folder, not docs/analysis', async () => {
    const here = join(tmp, 'cwd');
    mkdirSync(here);
    const before = readdirSync(join(ROOT, 'docs/analysis')).sort();
    const cwd = process.cwd();
    process.chdir(here);
    try {
      const p = await windup('period', ...FILES, ...QUICK_PERIOD);
      expect(p.code, p.err.join('\n')).toBe(0);
      expect(JSON.parse(p.out[0]).files).toEqual(['period.csv', 'return-map.svg']);
      const s = await windup('sweep', ...FILES, '--param', 'joints.A2.actuator.kp', '--from', '0.07', '--to', '0.09', '--steps', '2', '--duration', '0.2', '--workers', '0');
      expect(s.code, s.err.join('\n')).toBe(0);
    } finally {
      process.chdir(cwd);
    }
    expect(readdirSync(here).sort()).toEqual(['period.csv', 'return-map.svg', 'sweep.csv', 'sweep.svg']);
    expect(readdirSync(join(ROOT, 'docs/analysis')).sort()).toEqual(before);
  });

  it('the usage texts say so and name no docs/ folder as a default', () => {
    for (const u of [SWEEP_USAGE, PHASE_USAGE, PERIOD_USAGE, BIFURCATION_USAGE, EXPERIMENT_USAGE]) {
      expect(u).toMatch(/current\s+directory/);
      expect(u).not.toMatch(/docs\/(analysis|experiments)(?!\.md)/);
    }
    expect(USAGE).not.toMatch(/default.*docs\//);
  });
});

describe('a failed write keeps the previous outputs', () => {
  it('sweep with a folder in place of sweep.svg: exit 2 naming it, sweep.csv byte-identical', async () => {
    const out = join(tmp, 'sweep-blocked');
    mkdirSync(join(out, 'sweep.svg'), { recursive: true });
    const old = Buffer.from('value,speed\n0.08,1\n');
    writeFileSync(join(out, 'sweep.csv'), old);
    const r = await windup('sweep', ...FILES, '--param', 'joints.A2.actuator.kp', '--from', '0.07', '--to', '0.09', '--steps', '2', '--duration', '0.2',
      '--workers', '0', '--out', out);
    expectUserError(r, `cannot write ${join(out, 'sweep.svg')}: EISDIR: is a directory`);
    expect(readFileSync(join(out, 'sweep.csv')).equals(old)).toBe(true);
    expect(readdirSync(out).sort()).toEqual(['sweep.csv', 'sweep.svg']);
  });

  it('experiment (three files): one in the way, the others untouched, before any trial is run', async () => {
    const out = join(tmp, 'fig6-blocked');
    mkdirSync(join(out, 'fig6.json'), { recursive: true });
    writeFileSync(join(out, 'fig6.csv'), 'old csv');
    const r = await windup('experiment', 'fig6', '--runs', '1', '--trials', '2', '--extras', 'off', '--workers', '0', '--out', out);
    expectUserError(r, `cannot write ${join(out, 'fig6.json')}: EISDIR: is a directory`);
    expect(readFileSync(join(out, 'fig6.csv'), 'utf8')).toBe('old csv');
    expect(readdirSync(out).sort()).toEqual(['fig6.csv', 'fig6.json']);
  });

  it('synth --out under a file fails before the search; simulate --trace keeps the old trace', async () => {
    const file = join(tmp, 'plain-file');
    writeFileSync(file, 'x');
    const r = await windup('synth', '--creature', LUXO, '--random', '2', '--trials', '2', '--workers', '0', '--out', join(file, 'gait.json'));
    expect(r.code).toBe(2);
    expect(r.err).toHaveLength(1);
    expect(r.err[0]).toMatch(new RegExp(`^cannot write ${join(file, 'gait.json')}: (ENOTDIR|EEXIST)`));
    const trace = join(tmp, 'trace.csv');
    writeFileSync(trace, 'old trace');
    // 1.5e7 steps fit one trial, but one row per step is more than MAX_TRACE_ROWS: refused before the run.
    expectUserError(await windup('simulate', ...FILES, '--duration', '15', '--trace', trace, '--trace-every', '1', '--dt', '0.000001'),
      '--trace-every: 15000000 steps every 1 is more than 10000000 trace rows; raise --trace-every');
    expect(readFileSync(trace, 'utf8')).toBe('old trace');
  });
});

/** Luxo with gains that blow up at dt = 0.01 s: every trial ends in a non-finite state. */
const blowUp = () => variant(LUXO, join(tmp, 'blow.json'), (c) => {
  for (const j of c.joints) if (j.actuator) Object.assign(j.actuator, { kp: 1e9, kd: 0 });
});

describe('degenerate results: every trial fails', () => {
  it('period and bifurcation report the blow-up as a failure, not as a result', async () => {
    const files = ['--creature', blowUp(), '--gait', HOP, '--dt', '0.01', '--out', join(tmp, 'blown')];
    const p = await windup('period', ...files, '--cycles', '10', '--transient', '5');
    expect(p.code, p.err.join('\n')).toBe(0);
    expect(JSON.parse(p.out[0])).toMatchObject({ failed: true, period: null, reason: expect.stringMatching(/^non-finite state/) });
    const b = await windup('bifurcation', ...files, '--param', 'period', '--from', '0.3', '--to', '0.4', '--steps', '2', '--cycles', '6', '--transient', '3', '--workers', '0');
    expect(b.code, b.err.join('\n')).toBe(0);
    expect(JSON.parse(b.out[0]).periods.map((x: { status: string }) => x.status)).toEqual(['failed', 'failed']);
  });

  it('synth: one line, exit 2, the old --out file untouched', async () => {
    const blow = blowUp();
    const out = join(tmp, 'kept-gait.json');
    writeFileSync(out, 'my previous gait');
    const r = await windup('synth', '--creature', blow, '--random', '4', '--trials', '4', '--workers', '0', '--trial-duration', '0.5', '--dt', '0.01', '--out', out);
    expectUserError(r, 'synth: all ');
    expect(r.err[0]).toMatch(/^synth: all \d+ trials failed \(the first: non-finite state at t = [\d.]+ s\); nothing to improve/);
    expect(readFileSync(out, 'utf8')).toBe('my previous gait');
  });
});

describe('CSV fields are RFC 4180', () => {
  it('a joint named with a comma and quotes keeps its columns in sweep.csv and the trace', async () => {
    const dir = join(tmp, 'hostile');
    mkdirSync(dir);
    const { creature, gait } = renamedLuxo(dir, HOSTILE);
    const s = await windup('sweep', '--creature', creature, '--gait', gait, '--param', 'joints.A1.actuator.kp', '--from', '0.07', '--to', '0.09',
      '--steps', '2', '--duration', '0.2', '--workers', '0', '--out', dir);
    expect(s.code, s.err.join('\n')).toBe(0);
    const [head, ...rows] = readCsv(readFileSync(join(dir, 'sweep.csv'), 'utf8'));
    expect(head).toContain(`work.${HOSTILE}`);
    expect(head).toContain('work.A1');
    for (const r of rows) expect(r).toHaveLength(head.length);
    expect(rows.map((r) => Number(r[head.indexOf('value')]))).toEqual([0.07, 0.09]);

    const trace = join(dir, 'trace.csv');
    const t = await windup('simulate', '--creature', creature, '--gait', gait, '--duration', '0.05', '--trace', trace);
    expect(t.code, t.err.join('\n')).toBe(0);
    const [th, ...tr] = readCsv(readFileSync(trace, 'utf8'));
    expect(th).toContain(`${HOSTILE}.torque`);
    expect(tr.length).toBe(51);
    for (const r of tr) expect(r).toHaveLength(th.length);
  });

  it('the transitions CSV quotes a creature name with a comma', () => {
    const report = { creature: 'Luxo, "Jr."', seed: 1, transitions: 'timed', events: 0, score: 0.25, objective: 0.24, mean: [0.24, 0.24, 0.24],
      se: [0.01, 0.01, 0.01], single: [0.25, 0.25, 0.25], speed: 0.06, period: 1, lyapunovPerSecond: -1, lyapunovPerCycle: -0.3,
      verdict: 'robust', robust: true, seconds: 1, gait: {} } as unknown as GaitReport;
    const [head, row] = readCsv(toCsv([report]));
    expect(row).toHaveLength(head.length);
    expect(row[0]).toBe('Luxo, "Jr."');
    expect(row[head.indexOf('verdict')]).toBe('robust');
  });
});

describe('phase and bifurcation write both files', () => {
  it('phase into --out, both files there', async () => {
    const out = join(tmp, 'phase');
    const r = await windup('phase', ...FILES, '--duration', '0.5', '--transient', '0.2', '--out', out);
    expect(r.code, r.err.join('\n')).toBe(0);
    expect(readdirSync(out).sort()).toEqual(['phase.csv', 'phase.svg']);
    expect(existsSync(join(out, 'phase.csv'))).toBe(true);
  });
});
