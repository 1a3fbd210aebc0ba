// Issue 12: two-parameter sweeps (--param2 …): the grid's CSV and heat map, sharded in any order
// and merged byte for byte into the single run's files and summary; their flags' errors.
import { readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { expectUserError, HOP, LUXO, readCsv, tempDir, windup } from './in-process.ts';

// 3 × 2 cells of 0.2-s trials.
const GRID = ['sweep', '--creature', LUXO, '--gait', HOP, '--param', 'joints.A2.actuator.kp', '--from', '0.04', '--to', '0.12', '--steps', '3',
  '--param2', 'durations[1]', '--from2', '0.1', '--to2', '0.2', '--steps2', '2', '--duration', '0.2', '--workers', '0'];

describe('two-parameter sweep', () => {
  it('writes one CSV row per cell (value, value2 …) and a heat map, and shards merge to the same bytes', async () => {
    const root = tempDir('shard-grid');
    const one = join(root, 'one');
    const r = await windup(...GRID, '--out', one);
    expect(r.code, r.err.join('\n')).toBe(0);
    const summary = JSON.parse(r.out[0]);
    expect(summary).toMatchObject({ param: 'joints.A2.actuator.kp', param2: 'durations[1]', nominalValue: 0.08, values: 3, values2: 2, cells: 6 });
    const csv = readFileSync(join(one, 'sweep.csv'), 'utf8'), svg = readFileSync(join(one, 'sweep.svg'), 'utf8');
    const rows = readCsv(csv);
    expect(rows[0].slice(0, 3)).toEqual(['value', 'value2', 'status']);
    expect(rows.slice(1).map((x) => [+Number(x[0]).toFixed(12), +Number(x[1]).toFixed(12)])).toEqual([[0.04, 0.1], [0.04, 0.2], [0.08, 0.1], [0.08, 0.2], [0.12, 0.1], [0.12, 0.2]]);
    // One coloured cell each (the colour bar's swatches come after them).
    expect(svg.match(/<rect [^>]*fill="(#|rgb)/g)?.length).toBeGreaterThanOrEqual(6);
    expect(svg).toContain('speed ÷ nominal');
    for (const [n, order] of [[2, [1, 0]], [4, [2, 0, 3, 1]]] as const) {
      const dirs: string[] = [];
      for (const i of order) {
        const dir = join(root, `n${n}-s${i}`);
        const s = await windup(...GRID, '--shard', `${i}/${n}`, '--out', dir);
        expect(s.code, s.err.join('\n')).toBe(0);
        dirs.push(dir);
      }
      const out = join(root, `merged-${n}`);
      const m = await windup('merge', ...dirs, '--out', out);
      expect(m.code, m.err.join('\n')).toBe(0);
      expect(JSON.parse(m.out[0])).toEqual({ ...summary, files: [join(out, 'sweep.csv'), join(out, 'sweep.svg')] });
      expect(readFileSync(join(out, 'sweep.csv'), 'utf8')).toBe(csv);
      expect(readFileSync(join(out, 'sweep.svg'), 'utf8')).toBe(svg);
      rmSync(out, { recursive: true });
    }
  }, 60_000);

  it('refuses incomplete or impossible grids naming the flag', async () => {
    const base = GRID.slice(0, GRID.indexOf('--param2'));
    expectUserError(await windup(...base, '--from2', '0.1', '--to2', '0.2'), '--param2: required with --from2');
    expectUserError(await windup(...base, '--param2', 'durations[1]', '--to2', '0.2'), '--from2: required with --param2');
    expectUserError(await windup(...base, '--param2', 'joints.A2.actuator.kp', '--from2', '0', '--to2', '1'), '--param2: must differ from --param');
    expectUserError(await windup(...base, '--param2', 'joints.nope.actuator.kp', '--from2', '0', '--to2', '1'), '--param2:');
    expectUserError(await windup(...base.map((x) => (x === '3' ? '200' : x)), '--param2', 'durations[1]', '--from2', '0.1', '--to2', '0.2', '--steps2', '51'),
      '--steps2: 200 × 51 cells is more than 10000');
  });
});
