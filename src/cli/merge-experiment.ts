// `windup merge` of `experiment fig6|fig7 --shard I/N`: the runs of every shard, put back in run
// order, give the experiment one run gives (assembleExperiment), written by the same function.
import path from 'node:path';
import { assembleExperiment, type RunPart } from '../search/experiments.ts';
import { parseCreatureText } from '../formats/index.ts';
import { experimentFlags, experimentOutputs, experimentPlan, writeExperimentAll, type ExperimentSettings } from './experiment.ts';
import { UserError } from './errors.ts';
import { probeWritable } from './safe-write.ts';
import { shardIndices, type ShardFile } from './shard.ts';
import { unwrap } from './simulate.ts';

export function mergeExperiment(shards: readonly { file: string; s: ShardFile }[], creatureText: string, dir: string): string {
  const first = shards[0];
  const settings = first.s.settings as ExperimentSettings;
  const creature = unwrap(`${first.file}: creature`, parseCreatureText(creatureText));
  let plan: ReturnType<typeof experimentPlan>;
  try {
    if (settings.name !== 'fig6' && settings.name !== 'fig7') throw new UserError('name: must be fig6 or fig7');
    plan = experimentPlan(settings.name, experimentFlags(settings), creature);
  } catch (e) {
    if (e instanceof UserError) throw new UserError(`merge: ${first.file}: settings: ${e.message}`);
    throw e;
  }
  if (JSON.stringify(plan.settings) !== JSON.stringify(settings)) throw new UserError(`merge: ${first.file}: settings: not as the command records them`);
  const parts: RunPart[] = new Array(plan.spec.runs);
  let seconds = 0, workers = 0;
  for (const { file, s } of shards) {
    const want = shardIndices(plan.spec.runs, { index: s.shard, count: s.of });
    if (JSON.stringify(want) !== JSON.stringify(s.indices)) throw new UserError(`merge: ${file}: indices: not those of shard ${s.shard} of ${s.of}`);
    want.forEach((k, i) => {
      const p = s.rows[i] as RunPart;
      if (p?.run !== k || !Array.isArray(p.lines) || p.lines.length !== plan.spec.lines.length) throw new UserError(`merge: ${file}: run ${k}: damaged`);
      parts[k] = p;
    });
    // Wall time and workers are how the shards ran, not results: their sums stand for the job's.
    seconds += s.run?.seconds ?? 0;
    workers += s.run?.workers ?? 0;
  }
  for (const name of experimentOutputs(settings.name)) probeWritable(path.join(dir, name));
  const result = assembleExperiment(creature, plan.spec, plan.base, parts, seconds);
  return writeExperimentAll(dir, result, creature.name, plan.settings, workers, plan.objective, plan.members);
}
