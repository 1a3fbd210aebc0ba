// `windup synth --restarts R --shard I/N` and its merge (issue 12). A shard runs phase 1 — the same
// in every shard, deterministic and cheap next to R restarts — then the restarts r with
// r mod N = I, as synthesise runs them (start: mode r, seed and run index r), and writes their
// runs. The merge puts the runs back in order and ends as synthesise does (finishSynthesis: the
// verdict of the best, its final score, the gait with provenance), so the gait file and summary are
// the unsharded command's. Phase 1's modes are recorded by shard 0.
import path from 'node:path';
import { parseCreatureText, serialiseGait } from '../formats/index.ts';
import type { CreatureFile } from '../formats/types.ts';
import { createNodePool } from '../search/node-pool.ts';
import { createInlineEvaluator } from '../search/evaluator.ts';
import { generateAndTest } from '../search/generate-and-test.ts';
import type { SearchRun } from '../search/modify-and-test.ts';
import { NoWorkingGaitError } from '../search/no-working-gait.ts';
import { makeSpace } from '../search/space.ts';
import { finishSynthesis, runStrategy, type Phase1, type SynthSettings } from '../search/synth.ts';
import { compile } from '../sim/model.ts';
import { UserError } from './errors.ts';
import { allFailedError, tallied } from './failure-count.ts';
import { progressLine } from './progress.ts';
import { probeWritable, writeFileSafe } from './safe-write.ts';
import { shardFileName, shardIndices, writeShard, type Shard, type ShardFile } from './shard.ts';
import { unwrap } from './simulate.ts';
import { synthSummary } from './synth.ts';
import { trustReport } from './trust.ts';

interface Parsed { creature: CreatureFile; creatureText: string; settings: SynthSettings; workers: number | null; out: string | null }

const plainRun = (r: SearchRun) => ({ ...r, best: { x: Array.from(r.best.x), score: r.best.score } });
const typedRun = (r: SearchRun) => ({ ...r, best: { x: Float64Array.from(r.best.x as ArrayLike<number>), score: r.best.score } });

export async function synthShard(p: Parsed, shard: Shard): Promise<string> {
  const { creature, settings: s, workers, out } = p;
  const dir = out ? path.dirname(out) : '.';
  probeWritable(path.join(dir, shardFileName(shard)));
  const job = { creature, space: s.space, trial: s.trial };
  const { ev, tally } = tallied(workers === 0 ? createInlineEvaluator(job) : createNodePool(job, workers ? { workers } : {}));
  const space = makeSpace(compile(creature), s.space);
  const only = shardIndices(s.restarts, shard);
  const progress = progressLine(process.stderr);
  const t0 = performance.now();
  try {
    const { phase1, runs } = await (async () => {
      const phase1 = await generateAndTest(ev, space, s.random, Math.max(s.keep, s.restarts), s.seed, { onProgress: (d, t) => progress('phase 1 (random)', d, t) });
      if (phase1.modes.length === 0) throw new NoWorkingGaitError(`synth: all ${s.random} random gaits failed; nothing to improve`);
      let done = 0;
      const runs = await Promise.all(only.map((r) => {
        const start = phase1.modes[Math.min(r, phase1.modes.length - 1)];
        return runStrategy(ev, space, { x: start.x, score: start.score }, s, r, () => progress(`phase 2 (${s.strategy})`, ++done, only.length * s.trials));
      }));
      return { phase1, runs };
    })().catch((e: unknown) => {
      progress.end();
      throw allFailedError('synth', tally, e);
    });
    progress.end();
    const first: Phase1 | null = shard.index === 0 ? phase1 : null;
    return writeShard(dir, { command: 'synth', settings: s, shard, text: { creature: p.creatureText, gait: '' }, indices: only,
      nominal: first && { modes: first.modes.map((m) => ({ x: Array.from(m.x), score: m.score, index: m.index })), failedTrials: first.failedTrials, fellTrials: first.fellTrials },
      rows: runs.map(plainRun), run: { seconds: (performance.now() - t0) / 1000, workers: ev.workers }, output: out ? path.basename(out) : null });
  } finally {
    await ev.close();
  }
}

export async function mergeSynth(shards: readonly { file: string; s: ShardFile }[], creatureText: string, dir: string): Promise<string> {
  const first = shards[0];
  const s = first.s.settings as SynthSettings;
  const creature = unwrap(`${first.file}: creature`, parseCreatureText(creatureText));
  const p1 = first.s.nominal as { modes: { x: number[]; score: number; index: number }[]; failedTrials: number; fellTrials: number } | null;
  if (!p1 || !Array.isArray(p1.modes) || p1.modes.length === 0) throw new UserError(`merge: ${first.file}: nominal: phase 1's modes missing`);
  const phase1: Phase1 = { modes: p1.modes.map((m) => ({ ...m, x: Float64Array.from(m.x) })), failedTrials: p1.failedTrials, fellTrials: p1.fellTrials };
  const runs: SearchRun[] = new Array(s.restarts);
  let seconds = 0, workers = 0;
  for (const { file, s: sh } of shards) {
    const want = shardIndices(s.restarts, { index: sh.shard, count: sh.of });
    if (JSON.stringify(want) !== JSON.stringify(sh.indices)) throw new UserError(`merge: ${file}: indices: not those of shard ${sh.shard} of ${sh.of}`);
    want.forEach((k, i) => (runs[k] = typedRun(sh.rows[i] as SearchRun)));
    seconds += sh.run?.seconds ?? 0;
    workers += sh.run?.workers ?? 0;
  }
  const output = first.s.output ? path.join(dir, path.basename(first.s.output)) : null;
  if (output) probeWritable(output);
  const job = { creature, space: s.space, trial: s.trial };
  const ev = createNodePool(job, {});
  const t0 = performance.now();
  try {
    const r = await finishSynthesis(ev, creature, s, phase1, runs, [], { assess: (c, g, o) => trustReport({ creature: c, gait: g }, o, null) });
    if (output) writeFileSafe(output, serialiseGait(r.gait));
    return synthSummary(r, seconds + (performance.now() - t0) / 1000, workers, output, false);
  } finally {
    await ev.close();
  }
}
