// `--shard I/N` of `windup sweep` and `windup bifurcation` (issue 12): a shard computes the value
// indices k with k mod N = I (strided, so the costly end of a range is spread over all shards) and
// writes them raw, before any normalisation, to shard-I-of-N.json; `windup merge` (merge.ts) puts
// the shards back together and writes what the unsharded command writes. Shard 0 alone also runs
// the sweep's nominal row and records the creature and gait texts, so no work is done twice.
import { createHash } from 'node:crypto';
import { gzipSync } from 'node:zlib';
import { MAX_SHARDS } from '../limits.ts';
import { APP_VERSION } from '../version.ts';
import { outPath, writeOutputs } from './analysis-io.ts';
import { UserError } from './errors.ts';

export interface Shard { index: number; count: number; gzip?: boolean }

export const SHARD_FORMAT = 'windup-shard/1';
export type ShardCommand = 'sweep' | 'bifurcation' | 'experiment' | 'synth';
export const SHARD_COMMANDS: readonly ShardCommand[] = ['sweep', 'bifurcation', 'experiment', 'synth'];

export const SHARD_USAGE = `--shard I/N (0 ≤ I < N ≤ ${MAX_SHARDS}): compute only the items k with k mod N = I and write them to
shard-I-of-N.json in --out (put the shards together with windup merge). Without --shard, a Slurm array task is a shard
when SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are set: I = SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN (0 if unset), N = the count;
a Kubernetes Indexed Job's pod when JOB_COMPLETION_INDEX is set: I = JOB_COMPLETION_INDEX, N = --shards N or WINDUP_SHARDS.
--shard none: the whole job even where those variables are set (an array task that is not a shard).
--shard-format json|json.gz (default json): json.gz writes the same document gzip-compressed, shard-I-of-N.json.gz (merge reads both).`;

const INDEX = /^\d{1,9}$/;

function shardFrom(i: string, n: string, what: string): Shard {
  const index = INDEX.test(i) ? Number(i) : NaN, count = INDEX.test(n) ? Number(n) : NaN;
  if (!(count >= 1 && count <= MAX_SHARDS && index >= 0 && index < count)) {
    throw new UserError(`${what}: must be I/N with 0 ≤ I < N ≤ ${MAX_SHARDS} (got ${i}/${n})`);
  }
  return { index, count };
}

/** --shard I/N, else the Slurm array task's own index and count, else a Kubernetes Indexed Job's
 *  JOB_COMPLETION_INDEX with N from --shards (or WINDUP_SHARDS), else no shard (the whole job). */
export function shardOf(text: string | undefined, shards?: string, env: NodeJS.ProcessEnv = process.env): Shard | undefined {
  // --shard none: the whole job even inside an array task (one seed per task, say).
  if (text !== undefined && text.trim() === 'none') {
    if (shards !== undefined) throw new UserError('--shards: not with --shard none');
    return undefined;
  }
  if (text !== undefined) {
    if (shards !== undefined) throw new UserError('--shards: only with JOB_COMPLETION_INDEX, not with --shard I/N (which names N itself)');
    const m = /^([^/]*)\/([^/]*)$/.exec(text.trim());
    if (!m) throw new UserError(`--shard: must be I/N with 0 ≤ I < N ≤ ${MAX_SHARDS} (got ${text})`);
    return shardFrom(m[1], m[2], '--shard');
  }
  const id = env.SLURM_ARRAY_TASK_ID, count = env.SLURM_ARRAY_TASK_COUNT;
  if (id !== undefined && count !== undefined) {
    const min = env.SLURM_ARRAY_TASK_MIN ?? '0';
    const index = INDEX.test(id) && INDEX.test(min) ? String(Number(id) - Number(min)) : id;
    return shardFrom(index, count, 'SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT');
  }
  const k8s = env.JOB_COMPLETION_INDEX;
  if (k8s !== undefined) {
    const n = shards ?? env.WINDUP_SHARDS;
    if (n === undefined) throw new UserError('JOB_COMPLETION_INDEX: is set but N is not (give --shards N or set WINDUP_SHARDS to the Job\'s completions)');
    return shardFrom(k8s, n, shards !== undefined ? 'JOB_COMPLETION_INDEX/--shards' : 'JOB_COMPLETION_INDEX/WINDUP_SHARDS');
  }
  if (shards !== undefined) throw new UserError('--shards: needs JOB_COMPLETION_INDEX (a Kubernetes Indexed Job); elsewhere give --shard I/N');
  return undefined;
}

/** The value indices shard I of N computes: k in 0…total−1 with k mod N = I (maybe none). */
export function shardIndices(total: number, s: Shard): number[] {
  const out: number[] = [];
  for (let k = s.index; k < total; k += s.count) out.push(k);
  return out;
}

export const shardFileName = (s: Shard) => `shard-${s.index}-of-${s.count}.json${s.gzip ? '.gz' : ''}`;

/** The shard with --shard-format applied (json, or json.gz: the same document, gzip-compressed). */
export function withShardFormat(s: Shard | undefined, format: string | undefined): Shard | undefined {
  if (format !== undefined && format !== 'json' && format !== 'json.gz') throw new UserError(`--shard-format: must be json or json.gz (got "${format}")`);
  if (format !== undefined && !s) throw new UserError('--shard-format: only with --shard I/N (or a scheduler\'s array index)');
  return s && { ...s, gzip: format === 'json.gz' };
}

/** The hash that ties a job's shards together: the command, its settings and the input texts. */
export function inputsHash(command: ShardCommand, settings: unknown, text: { creature: string; gait: string }): string {
  return createHash('sha256').update(JSON.stringify([command, settings, text.creature, text.gait])).digest('hex');
}

// JSON has no NaN, ±Infinity or −0, which the raw rows hold (a fall's speed, a blown-up sample): they
// are written as {"$num": "NaN"} and read back, so a merge normalises exactly the numbers a run had.
const SPECIAL = '$num';

function encodeNumber(_key: string, v: unknown): unknown {
  if (typeof v !== 'number' || (Number.isFinite(v) && !Object.is(v, -0))) return v;
  return { [SPECIAL]: Object.is(v, -0) ? '-0' : String(v) };
}

export function decodeNumber(_key: string, v: unknown): unknown {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return v;
  const keys = Object.keys(v);
  const s = (v as Record<string, unknown>)[SPECIAL];
  if (keys.length !== 1 || keys[0] !== SPECIAL || typeof s !== 'string') return v;
  if (s === '-0') return -0;
  if (s === 'NaN' || s === 'Infinity' || s === '-Infinity') return Number(s);
  return v;
}

export interface ShardFile {
  format: typeof SHARD_FORMAT;
  command: ShardCommand;
  version: string;
  shard: number;
  of: number;
  assignment: 'k mod N = I';
  settings: unknown;
  inputsHash: string;
  /** The inputs, in shard 0 only (a merge needs them once). */
  creature: string | null;
  gait: string | null;
  indices: number[];
  /** A sweep's nominal row, in shard 0 only. */
  nominal: unknown;
  rows: unknown[];
  /** How the shard ran (wall time, workers): not results, and not covered by the hash. */
  run?: { seconds: number; workers: number };
  /** synth: the name of the gait file the merge writes (the basename of --out GAIT), or null. */
  output?: string | null;
}

export interface ShardWork {
  command: ShardCommand;
  settings: unknown;
  shard: Shard;
  text: { creature: string; gait: string };
  indices: number[];
  nominal: unknown;
  rows: unknown[];
  run?: { seconds: number; workers: number };
  output?: string | null;
}

/** Writes the shard's file (whole or not at all) and returns the command's summary. */
export function writeShard(dir: string, w: ShardWork): string {
  const first = w.shard.index === 0;
  const file: ShardFile = { format: SHARD_FORMAT, command: w.command, version: APP_VERSION, shard: w.shard.index, of: w.shard.count,
    assignment: 'k mod N = I', settings: w.settings, inputsHash: inputsHash(w.command, w.settings, w.text),
    creature: first ? w.text.creature : null, gait: first ? w.text.gait : null, indices: w.indices, nominal: w.nominal, rows: w.rows, ...(w.run ? { run: w.run } : {}), ...(w.output !== undefined ? { output: w.output } : {}) };
  const text = JSON.stringify(file, encodeNumber) + '\n';
  const written = writeOutputs([{ path: outPath(dir, shardFileName(w.shard)), data: w.shard.gzip ? gzipSync(text) : text }]);
  return JSON.stringify({ command: w.command, shard: w.shard.index, of: w.shard.count, values: w.indices.length, inputsHash: file.inputsHash, files: written });
}
