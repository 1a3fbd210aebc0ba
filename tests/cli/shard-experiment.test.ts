// Issue 12: `experiment fig6 --shard I/N` then `windup merge` gives the unsharded run's fig6.csv and
// fig6.svg byte for byte, and its fig6.json and summary apart from the wall time (and the workers);
// a Kubernetes Indexed Job's JOB_COMPLETION_INDEX with --shards N or WINDUP_SHARDS picks the shard.
import { readFileSync, readdirSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { expectUserError, tempDir, windup } from './in-process.ts';

// 3 runs × 2 trials of the paper's 3 lines, at a coarse step: a few seconds.
const FIG6 = ['experiment', 'fig6', '--runs', '3', '--trials', '2', '--extras', 'off', '--dt', '0.0004', '--workers', '0'];
const OUTPUTS = ['fig6.csv', 'fig6.svg', 'fig6.json'];

/** What may differ: how long it took and on how many workers. */
const WALL = /^ {2}"seconds": .*\n/m;
function timeless(summary: string[]) {
  const j = JSON.parse(summary[0]);
  for (const k of ['seconds', 'trialsPerSecond', 'workers', 'files']) delete j[k];
  return j;
}

async function run(argv: string[], out: string) {
  const r = await windup(...argv, '--out', out);
  expect(r.code, r.err.join('\n')).toBe(0);
  return r.out;
}

describe('sharded experiment, merged', () => {
  it('fig6 in 1, 2 and 4 shards (any order, N > runs too) merges to the single run', async () => {
    const root = tempDir('shard-fig6');
    const one = join(root, 'one');
    const summary = await run(FIG6, one);
    const want = Object.fromEntries(OUTPUTS.map((f) => [f, readFileSync(join(one, f), 'utf8')]));
    expect(want['fig6.json']).toMatch(WALL);
    for (const [n, order] of [[1, [0]], [2, [1, 0]], [4, [3, 1, 0, 2]]] as const) {
      const dirs: string[] = [];
      for (const i of order) {
        const dir = join(root, `n${n}-s${i}`);
        const r = JSON.parse((await run([...FIG6, '--shard', `${i}/${n}`], dir))[0]);
        expect(r).toMatchObject({ command: 'experiment', shard: i, of: n, values: i < 3 ? Math.ceil((3 - i) / n) : 0 });
        expect(readdirSync(dir)).toEqual([`shard-${i}-of-${n}.json`]);
        dirs.push(dir);
      }
      const out = join(root, `merged-${n}`);
      const r = await windup('merge', ...dirs, '--out', out);
      expect(r.code, r.err.join('\n')).toBe(0);
      expect(timeless(r.out)).toEqual(timeless(summary));
      for (const f of ['fig6.csv', 'fig6.svg']) expect(readFileSync(join(out, f), 'utf8'), `${f} from ${n} shards`).toBe(want[f]);
      expect(readFileSync(join(out, 'fig6.json'), 'utf8').replace(WALL, '')).toBe(want['fig6.json'].replace(WALL, ''));
      rmSync(out, { recursive: true });
    }
  }, 120_000);
});

describe('Kubernetes Indexed Job variables', () => {
  const saved = { ...process.env };
  afterEach(() => {
    for (const k of ['JOB_COMPLETION_INDEX', 'WINDUP_SHARDS']) {
      if (saved[k] === undefined) delete process.env[k];
      else process.env[k] = saved[k];
    }
  });
  const SMALL = ['experiment', 'fig6', '--runs', '2', '--trials', '1', '--extras', 'off', '--dt', '0.001', '--workers', '0'];

  it('JOB_COMPLETION_INDEX with --shards N or WINDUP_SHARDS chooses the shard; without N it is refused', async () => {
    const root = tempDir('shard-k8s');
    process.env.JOB_COMPLETION_INDEX = '1';
    await run([...SMALL, '--shards', '2'], join(root, 'a'));
    expect(readdirSync(join(root, 'a'))).toEqual(['shard-1-of-2.json']);
    process.env.WINDUP_SHARDS = '3';
    await run(SMALL, join(root, 'b'));
    expect(readdirSync(join(root, 'b'))).toEqual(['shard-1-of-3.json']);
    // --shard none: the whole job inside the Indexed Job (a pod that is not a shard).
    await run([...SMALL, '--shard', 'none'], join(root, 'whole'));
    expect(readdirSync(join(root, 'whole')).sort()).toEqual(['fig6.csv', 'fig6.json', 'fig6.svg']);
    delete process.env.WINDUP_SHARDS;
    expectUserError(await windup(...SMALL, '--out', join(root, 'c')), 'JOB_COMPLETION_INDEX: is set but N is not');
    process.env.JOB_COMPLETION_INDEX = '2';
    expectUserError(await windup(...SMALL, '--shards', '2', '--out', join(root, 'c')), 'JOB_COMPLETION_INDEX/--shards: must be I/N');
    delete process.env.JOB_COMPLETION_INDEX;
    expectUserError(await windup(...SMALL, '--shards', '2', '--out', join(root, 'c')), '--shards: needs JOB_COMPLETION_INDEX');
    expectUserError(await windup(...SMALL, '--shard', '0/2', '--shards', '2', '--out', join(root, 'c')), '--shards: only with JOB_COMPLETION_INDEX');
  }, 60_000);
});
