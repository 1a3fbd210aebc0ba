// `windup merge DIR… --out DIR [--list-missing]` (issue 12): reads the shard-I-of-N.json files of a
// sharded sweep or bifurcation, checks they are one job with every shard exactly once, and writes
// the files and summary the unsharded command writes (through the same functions, from the same
// raw rows, so the outputs are byte-identical).
import { readdirSync } from 'node:fs';
import path from 'node:path';
import type { BifurcationColumn } from '../analysis/bifurcation.ts';
import type { SweepRow } from '../analysis/sweep.ts';
import { MAX_MERGE_BYTES, MAX_PROBLEMS_SHOWN, MAX_SHARD_BYTES, MAX_SHARDS } from '../limits.ts';
import { APP_VERSION } from '../version.ts';
import { BIFURCATION_OUTPUTS, SWEEP_OUTPUTS, bifurcationFlags, bifurcationPlan, sweepFlags, sweepItems, sweepPlan, writeBifurcation, writeSweep,
  type BifurcationSettings, type SweepSettings } from './analysis.ts';
import { filesFromText, outputDir, probeOutputs } from './analysis-io.ts';
import { fsReason, UserError } from './errors.ts';
import { readInputBytes, readInputText } from './read-input.ts';
import { gunzipSync } from 'node:zlib';
import { SHARD_COMMANDS, SHARD_FORMAT, decodeNumber, inputsHash, shardIndices, type ShardFile } from './shard.ts';
import { mergeExperiment } from './merge-experiment.ts';
import { mergeSynth } from './synth-shard.ts';

export const MERGE_USAGE = `usage: windup merge DIR… --out DIR [--list-missing]
Reads every shard-I-of-N.json (or .json.gz) in the DIRs (the --out folders of windup sweep|bifurcation|experiment|synth --shard I/N), checks they are one job
(same command, settings, inputs and app version) with each of the N shards exactly once, and writes into --out exactly the files
and summary the unsharded command writes. --list-missing: print the missing shard indices on one line (empty if none), exit 0.
Limits: ${MAX_SHARDS} shards, ${MAX_SHARD_BYTES / (1024 * 1024)} MB per shard file, ${MAX_MERGE_BYTES / (1024 * 1024)} MB in all.`;

const SHARD_NAME = /^shard-(\d{1,9})-of-(\d{1,9})\.json(\.gz)?$/;

interface MergeArgs { dirs: string[]; out: string | undefined; listMissing: boolean }

function parseMergeArgs(argv: readonly string[]): MergeArgs {
  const a: MergeArgs = { dirs: [], out: undefined, listMissing: false };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--list-missing') a.listMissing = true;
    else if (arg === '--out' || arg.startsWith('--out=')) {
      if (a.out !== undefined) throw new UserError('--out: given more than once');
      const v = arg === '--out' ? argv[++i] : arg.slice(6);
      if (v === undefined || v === '' || v.startsWith('--')) throw new UserError('--out: missing value (expected --out DIR)');
      a.out = v;
    } else if (arg.startsWith('--')) throw new UserError(`${arg.split('=')[0]}: unknown flag (expected DIR…, --out DIR, --list-missing)`);
    else a.dirs.push(arg);
  }
  if (a.dirs.length === 0) throw new UserError('merge: give the folders that hold the shard files (windup merge DIR… --out DIR)');
  if (a.dirs.length > MAX_SHARDS) throw new UserError(`merge: at most ${MAX_SHARDS} folders`);
  if (!a.listMissing && a.out === undefined) throw new UserError('--out: required (--out DIR)');
  return a;
}

/** Every shard file in the folders, each once (a folder named twice is read once). */
function shardPaths(dirs: readonly string[]): string[] {
  const seen = new Set<string>();
  for (const dir of dirs) {
    let names: string[];
    try {
      names = readdirSync(dir);
    } catch (e) {
      throw new UserError(`merge: cannot read the folder "${dir}" (${fsReason(e)})`);
    }
    for (const n of names.filter((x) => SHARD_NAME.test(x)).sort()) {
      seen.add(path.resolve(dir, n));
      if (seen.size > MAX_SHARDS) throw new UserError(`merge: more than ${MAX_SHARDS} shard files`);
    }
  }
  if (seen.size === 0) throw new UserError(`merge: no shard-*-of-*.json(.gz) files in ${dirs.join(', ')}`);
  return [...seen];
}

/** A shard file's JSON text: as written, or gunzipped (.json.gz), within `max` bytes either way. */
function shardText(file: string, max: number): string {
  if (!file.endsWith('.gz')) return readInputText(file, 'merge', max);
  const bytes = readInputBytes(file, 'merge', max);
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(gunzipSync(bytes, { maxOutputLength: max }));
  } catch (e) {
    throw new UserError(`merge: ${file}: not a gzip-compressed shard within ${max / (1024 * 1024)} MB (${(e as Error).message})`);
  }
}

const isInt = (x: unknown) => Number.isSafeInteger(x) && (x as number) >= 0;

function readShard(file: string, budget: { left: number }): ShardFile {
  const text = shardText(file, Math.min(MAX_SHARD_BYTES, budget.left));
  budget.left -= Buffer.byteLength(text);
  let j: ShardFile;
  try {
    j = JSON.parse(text, decodeNumber);
  } catch (e) {
    throw new UserError(`merge: ${file}: JSON: ${(e as Error).message}`);
  }
  const bad = (what: string) => new UserError(`merge: ${file}: ${what}`);
  if (j === null || typeof j !== 'object' || j.format !== SHARD_FORMAT) throw bad(`not a shard file (format must be "${SHARD_FORMAT}")`);
  if (!SHARD_COMMANDS.includes(j.command)) throw bad(`command: must be one of ${SHARD_COMMANDS.join(', ')}`);
  if (!(isInt(j.of) && j.of >= 1 && j.of <= MAX_SHARDS && isInt(j.shard) && j.shard < j.of)) throw bad(`shard, of: must be 0 ≤ shard < of ≤ ${MAX_SHARDS}`);
  const m = SHARD_NAME.exec(path.basename(file))!;
  if (Number(m[1]) !== j.shard || Number(m[2]) !== j.of) throw bad(`holds shard ${j.shard} of ${j.of}, not what its name says`);
  if (typeof j.version !== 'string' || typeof j.inputsHash !== 'string') throw bad('version, inputsHash: must be strings');
  if (!Array.isArray(j.indices) || !Array.isArray(j.rows) || j.rows.length !== j.indices.length) throw bad('indices, rows: must be arrays of one length');
  return j;
}

function listed(xs: number[]): string {
  const shown = xs.slice(0, MAX_PROBLEMS_SHOWN).join(', ');
  return xs.length > MAX_PROBLEMS_SHOWN ? `${shown} and ${xs.length - MAX_PROBLEMS_SHOWN} more` : shown;
}

export async function mergeCommand(argv: readonly string[]): Promise<string> {
  const args = parseMergeArgs(argv);
  const budget = { left: MAX_MERGE_BYTES };
  const shards = shardPaths(args.dirs).map((file) => ({ file, s: readShard(file, budget) }));
  const ref = shards[0];
  for (const { file, s } of shards) {
    const same = s.command === ref.s.command && s.version === ref.s.version && s.inputsHash === ref.s.inputsHash && s.of === ref.s.of;
    if (!same) {
      throw new UserError(`merge: ${file} is not of the same job as ${ref.file} (command ${s.command} / ${ref.s.command}, `
        + `app version ${s.version} / ${ref.s.version}, shards ${s.of} / ${ref.s.of}, inputs and settings hash ${s.inputsHash.slice(0, 12)} / ${ref.s.inputsHash.slice(0, 12)})`);
    }
  }
  const n = ref.s.of;
  const byIndex = new Map<number, { file: string; s: ShardFile }>();
  for (const x of shards) {
    const other = byIndex.get(x.s.shard);
    if (other) throw new UserError(`merge: shard ${x.s.shard} of ${n} is given twice (${other.file}, ${x.file})`);
    byIndex.set(x.s.shard, x);
  }
  const missing: number[] = [];
  for (let i = 0; i < n; i++) if (!byIndex.has(i)) missing.push(i);
  if (args.listMissing) return missing.join(' ');
  if (missing.length === 1) throw new UserError(`merge: shard ${missing[0]} of ${n} is missing`);
  if (missing.length > 1) throw new UserError(`merge: shards ${listed(missing)} of ${n} are missing`);
  if (ref.s.version !== APP_VERSION) throw new UserError(`merge: the shards were made by Windup ${ref.s.version}; this is ${APP_VERSION} (run them again)`);
  const ordered = [...byIndex.values()].sort((a, b) => a.s.shard - b.s.shard);
  try {
    return await writeMerged(ordered, outputDir(args.out));
  } catch (err) {
    // The hash covers the inputs and settings, not the computed rows: a row edited by hand (or a
    // file damaged in transit) must end as one line naming the problem, not a stack trace.
    if (err instanceof UserError) throw err;
    throw new UserError(`merge: the shards' rows or columns are damaged (${err instanceof Error ? err.message : String(err)}); run the shards again`);
  }
}

function writeMerged(shards: { file: string; s: ShardFile }[], dir: string): string | Promise<string> {
  const first = shards[0];
  const { command, settings } = first.s;
  if (typeof first.s.creature !== 'string' || typeof first.s.gait !== 'string') throw new UserError(`merge: ${first.file}: creature, gait: must be the input texts`);
  const text = { creature: first.s.creature, gait: first.s.gait };
  if (inputsHash(command, settings, text) !== first.s.inputsHash) throw new UserError(`merge: ${first.file}: inputsHash does not match its settings and inputs`);
  if (command === 'experiment') return mergeExperiment(shards, text.creature, dir);
  if (command === 'synth') return mergeSynth(shards, text.creature, dir);
  const files = filesFromText(text.creature, text.gait, `${first.file}: creature`, `${first.file}: gait`);
  const again = <T>(f: () => T): T => {
    try {
      return f();
    } catch (e) {
      if (e instanceof UserError) throw new UserError(`merge: ${first.file}: settings: ${e.message}`);
      throw e;
    }
  };
  const plan = command === 'sweep' ? again(() => sweepPlan(sweepFlags(settings as SweepSettings), files))
    : again(() => bifurcationPlan(bifurcationFlags(settings as BifurcationSettings), files));
  if (JSON.stringify(plan.settings) !== JSON.stringify(settings)) throw new UserError(`merge: ${first.file}: settings: not as the command records them`);
  const count = command === 'sweep' ? sweepItems(plan as ReturnType<typeof sweepPlan>) : plan.values.length;
  const rows: unknown[] = new Array(count);
  for (const { file, s } of shards) {
    const want = shardIndices(count, { index: s.shard, count: s.of });
    if (JSON.stringify(want) !== JSON.stringify(s.indices)) throw new UserError(`merge: ${file}: indices: not those of shard ${s.shard} of ${s.of}`);
    want.forEach((k, i) => (rows[k] = s.rows[i]));
  }
  if (command === 'sweep') {
    if (first.s.nominal === null || typeof first.s.nominal !== 'object') throw new UserError(`merge: ${first.file}: nominal: missing`);
    probeOutputs(dir, SWEEP_OUTPUTS);
    return writeSweep(files, plan as ReturnType<typeof sweepPlan>, first.s.nominal as SweepRow, rows as SweepRow[], dir);
  }
  probeOutputs(dir, BIFURCATION_OUTPUTS);
  return writeBifurcation(files, plan as ReturnType<typeof bifurcationPlan>, rows as BifurcationColumn[], dir);
}
