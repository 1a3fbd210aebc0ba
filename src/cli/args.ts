// A small argument parser: `--flag value` pairs only. Unknown flags, missing values, repeated
// flags and stray positional arguments are user errors that name the offending flag.
import { availableParallelism } from 'node:os';
import { MAX_DT, MAX_DURATION, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS, MAX_WORKERS, MIN_DT, MIN_DURATION } from '../limits.ts';
import { UserError } from './errors.ts';

export interface FlagSpec {
  /** The parse fails (`--gait: required`) when a required flag is absent. */
  required?: boolean;
  /** Shown in messages: what the value is (`FILE`, `S`, …). */
  value?: string;
}

export type FlagSpecs = Record<string, FlagSpec>;

/** Flag name (without the dashes) → value, for the flags that were given. */
export type ParsedFlags = Record<string, string>;

/** `--help` / `-h` anywhere in argv asks for usage instead of running. */
export function wantsHelp(argv: readonly string[]): boolean {
  return argv.some((a) => a === '--help' || a === '-h');
}

export function parseFlags(argv: readonly string[], specs: FlagSpecs): ParsedFlags {
  const out: ParsedFlags = {};
  const known = Object.keys(specs).map((k) => `--${k}`).join(', ');
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (!arg.startsWith('--') || arg === '--') {
      throw new UserError(`unexpected argument "${arg}" (flags come as --flag value pairs: ${known})`);
    }
    const eq = arg.indexOf('=');
    const name = eq >= 0 ? arg.slice(2, eq) : arg.slice(2);
    if (!Object.hasOwn(specs, name)) throw new UserError(`--${name}: unknown flag (expected one of ${known})`);
    if (Object.hasOwn(out, name)) throw new UserError(`--${name}: given more than once`);
    let value: string | undefined;
    if (eq >= 0) value = arg.slice(eq + 1);
    else {
      value = argv[i + 1];
      // `--gait --duration 1`: the next flag is not a value (negative numbers start with one dash).
      if (value === undefined || value.startsWith('--')) value = undefined;
      else i++;
    }
    if (value === undefined || value === '') {
      const what = specs[name].value ?? 'value';
      throw new UserError(`--${name}: missing value (expected --${name} ${what})`);
    }
    out[name] = value;
  }
  for (const [name, spec] of Object.entries(specs)) {
    if (spec.required && !Object.hasOwn(out, name)) {
      throw new UserError(`--${name}: required (--${name} ${spec.value ?? 'value'})`);
    }
  }
  return out;
}

const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** A decimal number in (0, max], else `--flag: must be a number > 0 and ≤ max`. */
export function positiveNumber(flag: string, text: string, max: number): number {
  const x = DECIMAL.test(text.trim()) ? Number(text) : NaN;
  if (!(Number.isFinite(x) && x > 0 && x <= max)) throw new UserError(`--${flag}: must be a number > 0 and ≤ ${max}`);
  return x;
}

/** A whole number ≥ 1, else `--flag: must be a positive integer`. */
export function positiveInteger(flag: string, text: string): number {
  const x = /^\+?\d+$/.test(text.trim()) ? Number(text) : NaN;
  if (!(Number.isSafeInteger(x) && x >= 1)) throw new UserError(`--${flag}: must be a positive integer`);
  return x;
}

/** A decimal number in [min, max], else `--dt: must be a number in [1e-6, 0.01] (got 1e-12)`. */
export function numberIn(flag: string, text: string, min: number, max: number): number {
  const x = DECIMAL.test(text.trim()) ? Number(text) : NaN;
  if (!(Number.isFinite(x) && x >= min && x <= max)) throw new UserError(`--${flag}: must be a number in [${min}, ${max}] (got ${text})`);
  return x;
}

/** A whole number in [min, max], else `--steps: must be an integer in 1–10000 (got 1e9)`. */
export function integerIn(flag: string, text: string, min: number, max: number): number {
  const x = /^[+-]?\d+$/.test(text.trim()) ? Number(text) : NaN;
  if (!(Number.isSafeInteger(x) && x >= min && x <= max)) throw new UserError(`--${flag}: must be an integer in ${min}–${max} (got ${text})`);
  return x;
}

/** A time step (--dt), s: in [MIN_DT, MAX_DT]. */
export const dtFlag = (text: string, flag = 'dt') => numberIn(flag, text, MIN_DT, MAX_DT);

/** A pose's duration (--duration-per-pose), s: in [MIN_DURATION, MAX_DURATION]. */
export const poseDurationFlag = (flag: string, text: string) => numberIn(flag, text, MIN_DURATION, MAX_DURATION);

/** A trial's length (--duration, --trial-duration), s: in [MIN_DURATION, max] (MAX_TRIAL_SECONDS). */
export const trialSecondsFlag = (flag: string, text: string, max = MAX_TRIAL_SECONDS) => numberIn(flag, text, MIN_DURATION, max);

/** Refuses, before any work, a trial that would take more than MAX_TRIAL_STEPS steps at its finest
 *  step (`finest` divides dt: the trust verdict re-runs at dt/4). `flags` names what the user set. */
export function checkTrialSteps(duration: number, dt: number, flags: string, finest = 1): void {
  const steps = Math.round(duration / (dt / finest));
  if (!(steps <= MAX_TRIAL_STEPS)) {
    const at = finest === 1 ? '' : ` at dt/${finest}`;
    throw new UserError(`${flags}: ${duration} s at dt ${dt} s is ${steps.toPrecision(3)} steps${at}; at most ${MAX_TRIAL_STEPS} per trial (raise the step or shorten the trial)`);
  }
}

/** The cores worker_threads may use here (availableParallelism, capped by MAX_WORKERS). */
export function coreCount(): number {
  return Math.max(1, Math.min(MAX_WORKERS, availableParallelism()));
}

/** --workers W, shared by every command: an integer in 0 (this thread) … the machine's cores. */
export function workersFlag(text: string, cores = coreCount()): number {
  const x = /^\+?\d+$/.test(text.trim()) ? Number(text) : NaN;
  if (!Number.isSafeInteger(x)) throw new UserError(`--workers: must be an integer in 0–${cores} (got ${text})`);
  if (x > cores) throw new UserError(`--workers: ${x} is more than this machine's ${cores} core${cores === 1 ? '' : 's'}; use 0–${cores}`);
  return x;
}

/** A flag's value from a fixed list, or a UserError naming the flag and the choices. */
export function oneOf<T extends string>(flag: string, text: string, options: readonly T[]): T {
  if (!(options as readonly string[]).includes(text)) throw new UserError(`--${flag}: must be one of ${options.join(', ')} (got "${text}")`);
  return text as T;
}
