// Issue 12: `synth --restarts R --shard I/N` then `windup merge` writes the unsharded command's gait
// file byte for byte and prints its summary (apart from wall time, workers and the file's path).
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { expectUserError, LUXO, tempDir, windup } from './in-process.ts';

const SYNTH = ['synth', '--creature', LUXO, '--random', '8', '--trials', '3', '--restarts', '3', '--objective', 'single', '--trial-duration', '0.5',
  '--workers', '0'];

const timeless = (line: string) => {
  const j = JSON.parse(line);
  for (const k of ['seconds', 'trialsPerSecond', 'workers', 'out']) delete j[k];
  return j;
};

describe('sharded synth --restarts', () => {
  it('3 restarts in 2 shards (in either order) merge to the unsharded gait and summary', async () => {
    const root = tempDir('shard-synth');
    const one = await windup(...SYNTH, '--out', join(root, 'one', 'best.json'));
    expect(one.code, one.err.join('\n')).toBe(0);
    const dirs = [];
    for (const i of [1, 0]) {
      const r = await windup(...SYNTH, '--shard', `${i}/2`, '--out', join(root, `s${i}`, 'best.json'));
      expect(r.code, r.err.join('\n')).toBe(0);
      expect(readdirSync(join(root, `s${i}`))).toEqual([`shard-${i}-of-2.json`]);
      dirs.push(join(root, `s${i}`));
    }
    const m = await windup('merge', ...dirs, '--out', join(root, 'merged'));
    expect(m.code, m.err.join('\n')).toBe(0);
    expect(timeless(m.out[0])).toEqual(timeless(one.out[0]));
    expect(JSON.parse(m.out[0]).out).toBe(join(root, 'merged', 'best.json'));
    expect(readFileSync(join(root, 'merged', 'best.json'), 'utf8')).toBe(readFileSync(join(root, 'one', 'best.json'), 'utf8'));
  }, 120_000);

  it('--require robust is refused with --shard', async () => {
    expectUserError(await windup(...SYNTH, '--require', 'robust', '--shard', '0/2'), '--require robust: not with --shard');
  });
});
