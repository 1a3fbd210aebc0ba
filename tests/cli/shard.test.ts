// Issue 12: `sweep|bifurcation --shard I/N` then `windup merge` gives byte for byte what one
// unsharded run writes and prints; a missing, doubled or foreign shard is refused naming it.
import { readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { afterEach, describe, expect, it } from 'vitest';
import { expectUserError, HOP, LUXO, tempDir, windup } from './in-process.ts';

// Small jobs: a 5-value sweep of 0.2-s trials, a 4-column bifurcation of few cycles.
const SWEEP = ['sweep', '--creature', LUXO, '--gait', HOP, '--param', 'joints.A2.actuator.kp', '--from', '0', '--to', '0.2', '--steps', '5',
  '--duration', '0.2', '--workers', '0'];
const BIF = ['bifurcation', '--creature', LUXO, '--gait', HOP, '--param', 'period', '--from', '0.8', '--to', '1.2', '--steps', '4',
  '--cycles', '4', '--transient', '2', '--workers', '0'];

/** The single run's files and summary, written to and read from `out`. */
async function single(argv: string[], out: string, names: string[]) {
  const r = await windup(...argv, '--out', out);
  expect(r.code, r.err.join('\n')).toBe(0);
  const files = Object.fromEntries(names.map((n) => [n, readFileSync(join(out, n), 'utf8')]));
  rmSync(out, { recursive: true });
  return { summary: r.out, files };
}

/** Runs shards `order` of N, each into its own folder; returns the folders. */
async function shards(argv: string[], root: string, n: number, order: number[]): Promise<string[]> {
  const dirs: string[] = [];
  for (const i of order) {
    const dir = join(root, `s${i}`);
    const r = await windup(...argv, '--shard', `${i}/${n}`, '--out', dir);
    expect(r.code, r.err.join('\n')).toBe(0);
    expect(readdirSync(dir)).toEqual([`shard-${i}-of-${n}.json`]);
    dirs.push(dir);
  }
  return dirs;
}

describe('sharded sweep and bifurcation, merged', () => {
  const ENSEMBLE = [...SWEEP, '--members', '2'];
  for (const [name, argv, outputs] of [['sweep', SWEEP, ['sweep.csv', 'sweep.svg']], ['sweep --members 2', ENSEMBLE, ['sweep.csv', 'sweep.svg']],
    ['bifurcation', BIF, ['bifurcation.csv', 'bifurcation.svg']]] as const) {
    it(`${name}: 1, 2 and 3 shards run in any order merge to the single run's files and summary`, async () => {
      const root = tempDir(`shard-${name.split(' ')[0]}`);
      const out = join(root, 'result');
      const want = await single([...argv], out, [...outputs]);
      for (const [n, order] of [[1, [0]], [2, [1, 0]], [3, [2, 0, 1]]] as const) {
        const dirs = await shards([...argv], join(root, `n${n}`), n, [...order]);
        const r = await windup('merge', ...dirs, '--out', out);
        expect(r.code, r.err.join('\n')).toBe(0);
        expect(r.out).toEqual(want.summary);
        for (const f of outputs) expect(readFileSync(join(out, f), 'utf8'), `${f} from ${n} shards`).toBe(want.files[f]);
        rmSync(out, { recursive: true });
      }
    }, 120_000);
  }

  it('non-finite numbers (Luxo has no passive joint: its work share is NaN) survive the shard file', async () => {
    const root = tempDir('shard-nan');
    const [dir] = await shards(SWEEP, root, 2, [0]);
    const text = readFileSync(join(dir, 'shard-0-of-2.json'), 'utf8');
    expect(text).toContain('{"$num":"NaN"}');
    const shard = JSON.parse(text);
    expect(shard).toMatchObject({ format: 'windup-shard/1', command: 'sweep', shard: 0, of: 2, indices: [0, 2, 4],
      settings: { param: 'joints.A2.actuator.kp', from: 0, to: 0.2, steps: 5, share: null, duration: 0.2, dt: null, members: 0 } });
    expect(shard.inputsHash).toMatch(/^[0-9a-f]{64}$/);
  }, 60_000);
});

describe('compressed shards', () => {
  it('--shard-format json.gz writes the same document gzip-compressed; merge reads it next to a plain shard', async () => {
    const root = tempDir('shard-gz');
    const want = await single(BIF, join(root, 'out'), ['bifurcation.csv', 'bifurcation.svg']);
    const gz = join(root, 'a'), plain = join(root, 'b');
    expect((await windup(...BIF, '--shard', '0/2', '--shard-format', 'json.gz', '--out', gz)).code).toBe(0);
    expect((await windup(...BIF, '--shard', '1/2', '--out', plain)).code).toBe(0);
    expect(readdirSync(gz)).toEqual(['shard-0-of-2.json.gz']);
    const bytes = readFileSync(join(gz, 'shard-0-of-2.json.gz'));
    expect([bytes[0], bytes[1]]).toEqual([0x1f, 0x8b]);
    expect(JSON.parse(gunzipSync(bytes).toString('utf8'))).toMatchObject({ format: 'windup-shard/1', command: 'bifurcation', shard: 0, of: 2 });
    const r = await windup('merge', gz, plain, '--out', join(root, 'out'));
    expect(r.code, r.err.join('\n')).toBe(0);
    expect(r.out).toEqual(want.summary);
    for (const f of ['bifurcation.csv', 'bifurcation.svg']) expect(readFileSync(join(root, 'out', f), 'utf8')).toBe(want.files[f]);
    writeFileSync(join(gz, 'shard-0-of-2.json.gz'), bytes.subarray(0, bytes.length >> 1));
    expectUserError(await windup('merge', gz, plain, '--out', join(root, 'o2')), 'not a gzip-compressed shard');
    expectUserError(await windup(...BIF, '--shard', '0/2', '--shard-format', 'zip', '--out', gz), '--shard-format: must be json or json.gz');
    expectUserError(await windup(...BIF, '--shard-format', 'json.gz', '--out', gz), '--shard-format: only with --shard');
  }, 60_000);
});

describe('merge refuses what is not one whole job', () => {
  it('a missing shard and a doubled shard exit 2 naming the index; --list-missing prints them', async () => {
    const root = tempDir('shard-missing');
    const dirs = await shards(SWEEP, root, 4, [0, 1, 3]);
    expectUserError(await windup('merge', ...dirs, '--out', join(root, 'out')), 'merge: shard 2 of 4 is missing');
    const list = await windup('merge', ...dirs, '--list-missing');
    expect(list).toEqual({ code: 0, out: ['2'], err: [] });
    const again = await shards(SWEEP, join(root, 'again'), 4, [1]);
    expectUserError(await windup('merge', ...dirs, ...again, '--out', join(root, 'out')), 'merge: shard 1 of 4 is given twice');
    expect(() => readdirSync(join(root, 'out'))).toThrow();
  }, 60_000);

  it('shards of different settings are refused', async () => {
    const root = tempDir('shard-foreign');
    const a = await shards(SWEEP, join(root, 'a'), 2, [0]);
    const other = SWEEP.map((x) => (x === '0.2' ? '0.3' : x));
    const b = await shards(other, join(root, 'b'), 2, [1]);
    expectUserError(await windup('merge', ...a, ...b, '--out', join(root, 'out')), 'is not of the same job');
  }, 60_000);

  it('merge needs --out and knows its flags; a tampered shard 0 is refused', async () => {
    const root = tempDir('shard-args');
    const [dir] = await shards(SWEEP, root, 1, [0]);
    expectUserError(await windup('merge', dir), '--out: required');
    expectUserError(await windup('merge', dir, '--out', join(root, 'o'), '--shards', '2'), '--shards: unknown flag');
    const file = join(dir, 'shard-0-of-1.json');
    writeFileSync(file, readFileSync(file, 'utf8').replace('"steps":5', '"steps":6'));
    expectUserError(await windup('merge', dir, '--out', join(root, 'o')), 'inputsHash does not match');
  });

  it('a shard whose rows were damaged ends as one line, exit 2 (the hash covers inputs, not rows)', async () => {
    const root = tempDir('shard-rows');
    const dirs = await shards(SWEEP, root, 2, [0, 1]);
    const file = join(dirs[1], 'shard-1-of-2.json');
    const json = JSON.parse(readFileSync(file, 'utf8'));
    const key = Object.keys(json).find((k) => Array.isArray(json[k]) && json[k].length > 0 && typeof json[k][0] === 'object' && k !== 'indices')!;
    json[key] = json[key].map(() => null);
    writeFileSync(file, JSON.stringify(json));
    const r = await windup('merge', ...dirs, '--out', join(root, 'o'));
    expect(r.code, r.err.join('\n')).toBe(2);
    expect(r.err[0]).toMatch(/^merge: .*damaged/);
  });

  it('bad --shard values are refused naming the flag', async () => {
    for (const bad of ['2/2', '1/0', 'a/3', '3', '1/10001']) expectUserError(await windup(...SWEEP, '--shard', bad), '--shard: must be I/N');
  });
});

describe('Slurm array variables', () => {
  const saved = { ...process.env };
  afterEach(() => {
    for (const k of ['SLURM_ARRAY_TASK_ID', 'SLURM_ARRAY_TASK_COUNT', 'SLURM_ARRAY_TASK_MIN']) {
      if (saved[k] === undefined) delete process.env[k];
      else process.env[k] = saved[k];
    }
  });

  it('SLURM_ARRAY_TASK_ID/COUNT (minus SLURM_ARRAY_TASK_MIN) choose the shard when --shard is not given', async () => {
    const root = tempDir('shard-slurm');
    const dirs: string[] = [];
    for (const id of ['1', '2']) {
      Object.assign(process.env, { SLURM_ARRAY_TASK_ID: id, SLURM_ARRAY_TASK_COUNT: '2', SLURM_ARRAY_TASK_MIN: '1' });
      const dir = join(root, `t${id}`);
      const r = await windup(...BIF, '--out', dir);
      expect(r.code, r.err.join('\n')).toBe(0);
      expect(readdirSync(dir)).toEqual([`shard-${Number(id) - 1}-of-2.json`]);
      dirs.push(dir);
    }
    delete process.env.SLURM_ARRAY_TASK_ID;
    const want = await single(BIF, join(root, 'out'), ['bifurcation.csv']);
    const r = await windup('merge', ...dirs, '--out', join(root, 'out'));
    expect(r.out).toEqual(want.summary);
    expect(readFileSync(join(root, 'out', 'bifurcation.csv'), 'utf8')).toBe(want.files['bifurcation.csv']);
    process.env.SLURM_ARRAY_TASK_ID = '5';
    expectUserError(await windup(...BIF, '--out', join(root, 'bad')), 'SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT: must be I/N');
  }, 60_000);
});
