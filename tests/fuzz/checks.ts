// What every fuzz case must satisfy, as a list of violations (empty: the case passed). Each has a
// kind, so that a finding fixed on another branch can be tolerated by kind (known.ts) until merge.
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import {
  MAX_CONTACTS_PER_LINK, MAX_DESCRIPTION_LENGTH, MAX_DT, MAX_DURATION, MAX_FILE_BYTES, MAX_JSON_DEPTH, MAX_LINKS,
  MAX_NAME_LENGTH, MAX_POSES, MAX_PROBLEMS_SHOWN, MAX_STATES_PER_STEP, MAX_STRING_LENGTH, MAX_TRIAL_STEPS, MIN_DT, MIN_DURATION,
} from '../../src/limits.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';

export type Kind =
  | 'throw' // a loader or the simulator threw
  | 'stack-overflow' // … with RangeError: Maximum call stack size exceeded
  | 'error-format' // errors not a non-empty list of one-line strings naming a field
  | 'too-many-problems' // more than MAX_PROBLEMS_SHOWN problems + one "… and K more" line
  | 'timing-limit' // accepted: dt or a duration outside src/limits.ts (a trial could hang)
  | 'size-limit' // accepted: links, contacts, poses or a string beyond src/limits.ts
  | 'depth-limit' // accepted: JSON nested deeper than MAX_JSON_DEPTH
  | 'non-finite-success' // a trial with failed: false and a NaN or infinite number
  | 'round-trip' // serialise(parse(text)) does not parse back to the same value
  | 'names-not-data' // renaming a joint or link everywhere changed a trial's numbers
  | 'storage-changed' // loading a session changed what is stored
  | 'cli-exit' // exit code other than 0 and 2 (1: a bug, null: killed / hung)
  | 'cli-hang' // a run that would hang or exhaust memory today (tiny dt, /dev/zero): not spawned while known
  | 'cli-output' // stdout not one JSON line, a stack trace, or a joint missing from `work`
  | 'control-chars'; // raw control characters on stderr

export interface Violation { kind: Kind; detail: string }

/** The simulated time of a fuzz trial, and the guards that keep a case from hanging the test run
 *  (the case is then counted as over budget instead; the limit checks report why). */
export const SIM_SECONDS = 0.2;
export const STEP_BUDGET = 1_000_000; // refuse a case whose SIM_SECONDS / dt is more
export const SIM_MAX_STEPS = 20_000; // and simulate at most this many steps of the rest
export const DEFAULT_TRIAL_SECONDS = 4;

/** Counts of one property, printed with FUZZ_REPORT=1 (docs/reliability.md has a run's figures). */
export class Figures {
  tried = 0; valid = 0; rejected = 0; simulated = 0; failedTrials = 0; overBudget = 0; maxCaseMs = 0;
  readonly violations: Partial<Record<Kind, number>> = {};
  readonly known: Partial<Record<Kind, number>> = {};
  readonly examples: Partial<Record<Kind, string>> = {}; // the first detail of each kind
  constructor(readonly name: string) {}
  print(): void {
    if (process.env.FUZZ_REPORT) console.log(`FUZZ ${JSON.stringify({ ...this, maxCaseMs: Math.round(this.maxCaseMs) })}`);
  }
}

export function classify(err: unknown): Violation {
  const msg = err instanceof Error ? `${err.name}: ${err.message}` : String(err);
  return { kind: err instanceof RangeError && /call stack/i.test(err.message) ? 'stack-overflow' : 'throw', detail: msg.slice(0, 300) };
}

/** Runs `f`; a throw becomes a violation. */
export function guard<T>(f: () => T): { value: T } | { violation: Violation } {
  try {
    return { value: f() };
  } catch (err) {
    return { violation: classify(err) };
  }
}

const TOP_FIELDS = new Set(['format', 'name', 'description', 'gravity', 'ground', 'simulation', 'links', 'root', 'joints', 'initial',
  'creature', 'creatureFile', 'interpolation', 'poses', 'durations', 'events', 'provenance', 'v', 'gait', 'settings', 'state', 'version', 'savedAt', 'ui', 'id', 'title']);
export const MORE_LINE = /^(…|\.\.\.) ?and \d+ more/;

/** A rejected input's errors: a non-empty list of at most MAX_PROBLEMS_SHOWN + 1 one-line strings,
 *  each `JSON: …`, `(file): …` or `<field path>: <message>` after `label: ` (e.g. `share link: `),
 *  the last possibly "… and K more". */
export function checkErrors(errors: unknown, label = ''): Violation[] {
  if (!Array.isArray(errors) || errors.length === 0) return [{ kind: 'error-format', detail: `errors: ${JSON.stringify(errors)?.slice(0, 200)}` }];
  const out: Violation[] = [];
  if (errors.length > MAX_PROBLEMS_SHOWN + 1) out.push({ kind: 'too-many-problems', detail: `${errors.length} lines` });
  for (const e of errors) {
    if (typeof e !== 'string') { out.push({ kind: 'error-format', detail: `not a string: ${typeof e}` }); continue; }
    if (/[\r\n\u2028\u2029]/.test(e)) { out.push({ kind: 'error-format', detail: `not one line: ${JSON.stringify(e.slice(0, 200))}` }); continue; }
    if (!namesAField(e, label)) out.push({ kind: 'error-format', detail: `names no field: ${JSON.stringify(e.slice(0, 200))}` });
  }
  return out;
}

function namesAField(line: string, label: string): boolean {
  if (MORE_LINE.test(line)) return true;
  if (!line.startsWith(label)) return false;
  const rest = line.slice(label.length);
  if (/^(JSON|\(file\)): ./.test(rest)) return true;
  if (/: unknown field( \(did you mean "[^"]*"\?\))?$/.test(rest)) return true; // any name, including hostile ones
  if (/^\[\d+\][.[:…]/.test(rest)) return true; // the file itself is an array: paths start at an index
  if (label && /^(damaged|too large|not a Windup link|version \d+|expected an object|cannot read|the saved session)/.test(rest)) return true; // the whole link or entry
  const m = /^([^.[:]+)([.[]|: .)/.exec(rest);
  return m !== null && TOP_FIELDS.has(m[1]);
}

/** A Result-like value: { ok: true, value } or { ok: false, errors } with well-formed errors. */
export function checkResult(r: unknown, label = ''): Violation[] {
  if (typeof r !== 'object' || r === null || typeof (r as { ok?: unknown }).ok !== 'boolean')
    return [{ kind: 'error-format', detail: `not a result: ${String(r).slice(0, 100)}` }];
  const res = r as { ok: boolean; errors?: unknown };
  return res.ok ? [] : checkErrors(res.errors, label);
}

const depthOf = (x: unknown): number => {
  // Iterative: the value may be nested deeper than the stack allows.
  let max = 0;
  const stack: [unknown, number][] = [[x, 1]];
  while (stack.length > 0) {
    const [v, d] = stack.pop()!;
    if (typeof v !== 'object' || v === null) continue;
    if (d > max) max = d;
    for (const c of Object.values(v)) stack.push([c, d + 1]);
  }
  return max;
};

function longestString(x: unknown): number {
  let max = 0;
  const stack: unknown[] = [x];
  while (stack.length > 0) {
    const v = stack.pop();
    if (typeof v === 'string') max = Math.max(max, v.length);
    else if (typeof v === 'object' && v !== null) for (const [k, c] of Object.entries(v)) { max = Math.max(max, k.length); stack.push(c); }
  }
  return max;
}

/** An accepted file is within every limit of src/limits.ts that applies to it. */
export function checkFileLimits(kind: 'creature' | 'gait', value: unknown, text: string | null, dt?: number): Violation[] {
  const out: Violation[] = [];
  const size = (detail: string) => out.push({ kind: 'size-limit', detail });
  const timing = (detail: string) => out.push({ kind: 'timing-limit', detail });
  if (text !== null && Buffer.byteLength(text) > MAX_FILE_BYTES) size(`${Buffer.byteLength(text)} bytes`);
  const depth = depthOf(value);
  if (depth > MAX_JSON_DEPTH) out.push({ kind: 'depth-limit', detail: `nested ${depth} deep` });
  if (longestString(value) > MAX_STRING_LENGTH) size(`a string of ${longestString(value)} characters`);
  const v = value as Record<string, any>;
  if (typeof v.description === 'string' && v.description.length > MAX_DESCRIPTION_LENGTH) size(`description of ${v.description.length} characters`);
  if (kind === 'creature') {
    const c = v as CreatureFile;
    if (c.links.length > MAX_LINKS) size(`${c.links.length} links`);
    for (const l of c.links) if ((l.contacts ?? []).length > MAX_CONTACTS_PER_LINK) size(`link with ${(l.contacts ?? []).length} contacts`);
    for (const n of [c.name, ...c.links.map((l) => l.name), ...c.joints.map((j) => j.name)])
      if (n.length > MAX_NAME_LENGTH) size(`a name of ${n.length} characters`);
    const cdt = c.simulation.dt;
    if (!(cdt >= MIN_DT && cdt <= MAX_DT)) timing(`simulation.dt ${cdt}`);
    if (Math.round(DEFAULT_TRIAL_SECONDS / cdt) > MAX_TRIAL_STEPS) timing(`a ${DEFAULT_TRIAL_SECONDS}-s trial is ${Math.round(DEFAULT_TRIAL_SECONDS / cdt)} steps`);
  } else {
    const g = v as GaitFile;
    if (g.poses.length > MAX_POSES) size(`${g.poses.length} poses`);
    for (const d of g.durations) {
      if (!(d >= MIN_DURATION && d <= MAX_DURATION)) timing(`duration ${d}`);
      else if (dt !== undefined && d < dt) timing(`duration ${d} < dt ${dt}`);
    }
    if (dt !== undefined && g.durations.length > 0 && dt / Math.min(...g.durations) > MAX_STATES_PER_STEP) timing('more states per step than MAX_STATES_PER_STEP');
  }
  return out;
}

/** A short trial of an accepted pair: no throw, and finite numbers unless `failed`. Cases that
 *  would run over the test's own budget are not simulated (counted in `overBudget`). */
export function checkTrial(c: CreatureFile, g: GaitFile, fig: Figures, dt = c.simulation.dt): Violation[] {
  const minDur = Math.min(...g.durations);
  if (!(dt > 0) || Math.round(SIM_SECONDS / dt) > STEP_BUDGET || !(minDur > 0) || dt / minDur > MAX_STATES_PER_STEP) {
    fig.overBudget++;
    return [];
  }
  const r = guard(() => {
    const model = compile(c);
    const ctrl = compileGait(model, g);
    return runTrial(model, ctrl, { duration: Math.min(SIM_SECONDS, SIM_MAX_STEPS * dt), dt });
  });
  if ('violation' in r) return [r.violation];
  fig.simulated++;
  const t = r.value;
  if (t.failed) {
    fig.failedTrials++;
    return typeof t.reason === 'string' && t.reason.length > 0 ? [] : [{ kind: 'non-finite-success', detail: 'failed without a reason' }];
  }
  const numbers = [t.distance, t.effort, ...t.work];
  return numbers.every(Number.isFinite) ? [] : [{ kind: 'non-finite-success', detail: `failed: false with distance ${t.distance}, effort ${t.effort}, work [${t.work.join(', ')}]` }];
}

/** Same own keys (any order) and equal leaves; -0 equals 0, as JSON cannot tell them apart.
 *  Iterative: an accepted value may be nested deeper than the stack allows. */
export function deepEqual(x: unknown, y: unknown): boolean {
  const stack: [unknown, unknown][] = [[x, y]];
  while (stack.length > 0) {
    const [a, b] = stack.pop()!;
    if (typeof a !== 'object' || a === null || typeof b !== 'object' || b === null) {
      if (a !== b) return false;
      continue;
    }
    if (Array.isArray(a) !== Array.isArray(b) || Object.getPrototypeOf(a) !== Object.getPrototypeOf(b)) return false;
    const ka = Object.keys(a), kb = Object.keys(b);
    if (ka.length !== kb.length) return false;
    for (const k of ka) {
      if (!Object.hasOwn(b, k)) return false;
      stack.push([(a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]]);
    }
  }
  return true;
}

/** Raw control characters (C0 but newline, DEL, C1): what a terminal would act on. */
export const CONTROL = /[\u0000-\u0009\u000b-\u001f\u007f-\u009f]/;
