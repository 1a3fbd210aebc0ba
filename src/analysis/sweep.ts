// Parameter sweeps (paper Figs. 11, 12): for each value of one named parameter, run the current
// gait for a trial and record speed, effort and each joint's share of the mechanical work,
// normalised to the nominal value (the parameter as the files have it). Values that make an
// invalid file, and trials that fall or blow up, are kept in the table as such, not dropped.
// With `members` > 0 each value also runs that many perturbed starts (the trust verdict's
// perturbation: each joint ±0.5°, forward velocity ±0.01 m/s, the same starts at every value), and
// the row carries their mean, standard error and min–max (`ensemble`), so a chaotic gait's single
// trial is not read as the value's effect.
import { perturbStart } from '../search/evaluation.ts';
import { compile, type Model } from '../sim/model.ts';
import { compileGait } from '../sim/controller.ts';
import { runTrial } from '../sim/trial.ts';
import { getParam, setParam, type Files } from './parameter-path.ts';

export interface SweepOptions {
  duration?: number; // s, default 4
  dt?: number; // s, default the creature's
  shareOf?: string[]; // joints whose summed share of the work is reported (default: passive joints)
  fallGuard?: boolean; // a fragile link touching the ground counts as a fall (default false: a back that taps the ground is not a fall)
  maxRootTurnDeg?: number; // the root turning further than this counts as a fall (default 90: flipped over)
  members?: number; // perturbed starts per value besides the nominal one (default 0; at most MAX_SWEEP_MEMBERS)
  memberSeed?: number; // start k draws from stream(memberSeed, 'start', k), default 1 (as `windup trust`)
}

export const MAX_SWEEP_MEMBERS = 64;

/** Mean, standard error (sd/√n) and range over the ensemble members that stayed up. */
export interface Band {
  mean: number;
  se: number;
  min: number;
  max: number;
}

export interface SweepEnsemble {
  members: number;
  up: number; // members that neither fell nor failed; the bands are over these
  fell: number;
  failed: number;
  speed: Band;
  effort: Band;
  share: Band;
  // each band divided by the nominal value's ensemble mean (NaN if that value's ensemble did not stand)
  speedN: Band;
  effortN: Band;
  shareN: Band;
}

export interface SweepRow {
  value: number;
  status: 'ok' | 'fell' | 'failed' | 'invalid';
  reason: string | null;
  distance: number; // m
  speed: number; // m/s
  effort: number; // N²·m²·s
  work: Record<string, number>; // J per joint
  share: number; // fraction of all joints' work done by `shareOf`
  // normalised to the nominal row (1 = as designed)
  speedN: number;
  effortN: number;
  shareN: number;
  ensemble?: SweepEnsemble; // with `members` > 0
}

export interface SweepResult {
  path: string;
  nominalValue: number;
  nominal: SweepRow;
  shareOf: string[];
  rows: SweepRow[];
}

/** The joints whose share of the work is reported by default: the passive ones (a back). */
export function defaultShareOf(files: Files): string[] {
  return files.creature.joints.filter((j) => j.passive).map((j) => j.name);
}

interface Outcome {
  status: SweepRow['status'];
  reason: string | null;
  distance: number;
  effort: number;
  work: Record<string, number>;
  share: number;
}

function trialOutcome(m: Model, files: Files, shareOf: string[], o: SweepOptions, member: number | null): Outcome {
  const r = runTrial(m, compileGait(m, files.gait), {
    duration: o.duration ?? 4, dt: o.dt, fallGuard: o.fallGuard ?? false, maxRootTurnDeg: o.maxRootTurnDeg ?? 90,
    onStart: member === null ? undefined : (s) => perturbStart(m, s, { jointDeg: 0.5, rootVelocity: 0.01, seed: o.memberSeed ?? 1 }, member),
  });
  const work: Record<string, number> = Object.create(null); // names are data: "__proto__" is a key like any other
  let total = 0, part = 0;
  for (const j of files.creature.joints) {
    const w = r.work[m.jointBody.get(j.name)!];
    work[j.name] = w;
    total += w;
    if (shareOf.includes(j.name)) part += w;
  }
  return { status: r.fell ? 'fell' : r.failed ? 'failed' : 'ok', reason: r.reason, distance: r.distance, effort: r.effort, work,
    share: total > 0 ? part / total : 0 };
}

function band(xs: number[]): Band {
  const n = xs.length;
  if (n === 0) return { mean: NaN, se: NaN, min: NaN, max: NaN };
  let sum = 0, min = Infinity, max = -Infinity;
  for (const x of xs) {
    sum += x;
    if (x < min) min = x;
    if (x > max) max = x;
  }
  const mean = sum / n;
  let ss = 0;
  for (const x of xs) ss += (x - mean) * (x - mean);
  return { mean, se: n > 1 ? Math.sqrt(ss / (n - 1) / n) : 0, min, max };
}

const NO_BAND: Band = { mean: NaN, se: NaN, min: NaN, max: NaN };

/** One value's trial, and its ensemble if asked for (not yet normalised): what a worker computes. */
export function sweepRow(files: Files, path: string, value: number, o: SweepOptions = {}): SweepRow {
  const shareOf = o.shareOf ?? defaultShareOf(files);
  const members = o.members ?? 0;
  if (!(Number.isInteger(members) && members >= 0 && members <= MAX_SWEEP_MEMBERS)) throw new Error(`members: must be an integer in 0…${MAX_SWEEP_MEMBERS}`);
  const set = setParam(files, path, value);
  const blank = { value, distance: NaN, speed: NaN, effort: NaN, work: {}, share: NaN, speedN: NaN, effortN: NaN, shareN: NaN };
  if (!set.ok) return { ...blank, status: 'invalid', reason: set.errors[0] };
  const m = compile(set.value.creature);
  const duration = o.duration ?? 4;
  const r = trialOutcome(m, set.value, shareOf, o, null);
  const row: SweepRow = { value, status: r.status, reason: r.reason, distance: r.distance, speed: r.distance / duration, effort: r.effort, work: r.work,
    share: r.share, speedN: NaN, effortN: NaN, shareN: NaN };
  if (members === 0) return row;
  const up: Outcome[] = [];
  let fell = 0, failed = 0;
  for (let k = 0; k < members; k++) {
    const e = trialOutcome(m, set.value, shareOf, o, k);
    if (e.status === 'ok') up.push(e);
    else if (e.status === 'fell') fell++;
    else failed++;
  }
  row.ensemble = { members, up: up.length, fell, failed, speed: band(up.map((e) => e.distance / duration)), effort: band(up.map((e) => e.effort)),
    share: band(up.map((e) => e.share)), speedN: NO_BAND, effortN: NO_BAND, shareN: NO_BAND };
  return row;
}

function scaled(b: Band, by: number): Band {
  return by > 0 ? { mean: b.mean / by, se: b.se / by, min: b.min / by, max: b.max / by } : NO_BAND;
}

/** Rows normalised to the nominal row (in place), as a SweepResult. */
export function normaliseSweep(files: Files, path: string, nominal: SweepRow, rows: SweepRow[], o: SweepOptions = {}): SweepResult {
  const nominalValue = getParam(files, path);
  if (!nominalValue.ok) throw new Error(nominalValue.errors[0]);
  for (const row of [nominal, ...rows]) {
    if (row.status !== 'ok') continue;
    row.speedN = row.speed / nominal.speed;
    row.effortN = row.effort / nominal.effort;
    row.shareN = nominal.share > 0 ? row.share / nominal.share : NaN;
  }
  const ref = nominal.ensemble;
  for (const row of [nominal, ...rows]) {
    const e = row.ensemble;
    if (!e || !ref || ref.up === 0) continue;
    e.speedN = scaled(e.speed, ref.speed.mean);
    e.effortN = scaled(e.effort, ref.effort.mean);
    e.shareN = scaled(e.share, ref.share.mean);
  }
  return { path, nominalValue: nominalValue.value, nominal, shareOf: o.shareOf ?? defaultShareOf(files), rows };
}

/** The whole sweep in this thread. */
export function sweep(files: Files, path: string, values: number[], o: SweepOptions = {}, onProgress?: (done: number, total: number) => void): SweepResult {
  const nominalValue = getParam(files, path);
  if (!nominalValue.ok) throw new Error(nominalValue.errors[0]);
  const nominal = sweepRow(files, path, nominalValue.value, o);
  const rows = values.map((v, i) => {
    const row = sweepRow(files, path, v, o);
    onProgress?.(i + 1, values.length);
    return row;
  });
  return normaliseSweep(files, path, nominal, rows, o);
}
