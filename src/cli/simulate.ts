// `windup simulate`: one trial of a gait on a creature, scored like the app scores it, printed as
// one line of JSON; optionally the trace CSV of DESIGN §4.
import { readFileSync, writeFileSync } from 'node:fs';
import { parseCreatureText, parseGaitText, type CreatureFile, type GaitFile, type Result } from '../formats/index.ts';
import { compile, compileGait, runTrial, JOINT_ACTUATED, type Model, type State } from '../sim/index.ts';
import { parseFlags, positiveInteger, positiveNumber, type FlagSpecs } from './args.ts';
import { UserError } from './errors.ts';

export const SIMULATE_USAGE = `usage: windup simulate --creature FILE --gait FILE [--duration S] [--dt S] [--trace FILE.csv] [--trace-every K]

  --creature FILE    creature file (windup-creature/1)
  --gait FILE        gait file (windup-gait/1, or /2 with events), validated against the creature
  --duration S       trial length in seconds, > 0 and ≤ 3600 (default 4)
  --dt S             time step in seconds, > 0 and ≤ 0.01 (default: the creature's simulation.dt)
  --trace FILE.csv   write the trace CSV (columns: docs/cli.md)
  --trace-every K    steps between trace rows, a positive integer (default 10)

Prints {"distance","effort","work","steps","failed","reason"} as one line of JSON.`;

const FLAGS: FlagSpecs = {
  creature: { required: true, value: 'FILE' },
  gait: { required: true, value: 'FILE' },
  duration: { value: 'S' },
  dt: { value: 'S' },
  trace: { value: 'FILE.csv' },
  'trace-every': { value: 'K' },
};

export const MAX_DURATION = 3600; // s
export const MAX_DT = 0.01; // s
export const DEFAULT_TRACE_EVERY = 10;

export interface SimulateOutput {
  distance: number; // m
  effort: number; // N²·m²·s
  work: Record<string, number>; // J per joint, creature file's joint order
  steps: number;
  failed: boolean;
  reason: string | null;
}

export interface SimulateOptions {
  duration?: number;
  dt?: number;
  /** Steps between trace rows (default 10); only matters with `trace`. */
  traceEvery?: number;
  /** Filled with the trace CSV header and one row per sample (DESIGN §4). */
  trace?: { header: string; rows: string[] };
}

/** The `simulate` command: argv after the command name → the JSON line to print. */
export function simulateCommand(argv: readonly string[]): string {
  const flags = parseFlags(argv, FLAGS);
  const duration = flags.duration !== undefined ? positiveNumber('duration', flags.duration, MAX_DURATION) : undefined;
  const dt = flags.dt !== undefined ? positiveNumber('dt', flags.dt, MAX_DT) : undefined;
  const traceEvery = flags['trace-every'] !== undefined ? positiveInteger('trace-every', flags['trace-every']) : DEFAULT_TRACE_EVERY;

  const creature = loadCreature(flags.creature, '--creature');
  const gait = loadGait(flags.gait, creature, '--gait');

  const trace = flags.trace !== undefined ? { header: '', rows: [] as string[] } : undefined;
  const out = simulate(creature, gait, { duration, dt, traceEvery, trace });
  if (trace && flags.trace !== undefined) {
    const text = [trace.header, ...trace.rows].join('\n') + '\n';
    try {
      writeFileSync(flags.trace, text);
    } catch (err) {
      throw new UserError(`--trace: cannot write "${flags.trace}" (${fsReason(err)})`);
    }
  }
  return JSON.stringify(out);
}

/** Runs the trial in-process (also the library entry for other commands and tests). */
export function simulate(creature: CreatureFile, gait: GaitFile, options: SimulateOptions = {}): SimulateOutput {
  const model = compile(creature);
  const ctrl = compileGait(model, gait);
  const trace = options.trace;
  const sampler = trace ? traceSampler(model, creature) : undefined;
  if (trace && sampler) trace.header = sampler.header;
  const result = runTrial(model, ctrl, {
    duration: options.duration,
    dt: options.dt,
    traceEvery: options.traceEvery ?? DEFAULT_TRACE_EVERY,
    onSample: trace && sampler ? (s) => trace.rows.push(sampler.row(s)) : undefined,
  });
  const work: Record<string, number> = {};
  for (const j of creature.joints) work[j.name] = result.work[model.jointBody.get(j.name)!];
  return { distance: result.distance, effort: result.effort, work, steps: result.steps, failed: result.failed, reason: result.reason };
}

/** The trace columns of DESIGN §4: links then joints, each in the creature file's order. */
export function traceSampler(model: Model, creature: CreatureFile): { header: string; row: (s: State) => string } {
  const linkBodies = creature.links.map((l) => model.linkBody.get(l.name)!);
  const jointBodies = creature.joints.map((j) => model.jointBody.get(j.name)!);
  const cols = ['t'];
  for (const l of creature.links) cols.push(`${l.name}.x`, `${l.name}.y`, `${l.name}.angle`);
  for (const j of creature.joints) cols.push(`${j.name}.angle`, `${j.name}.target`, `${j.name}.torque`);
  const row = (s: State): string => {
    const cells: string[] = [String(s.t)];
    for (const b of linkBodies) cells.push(String(s.q[0] + s.cx[b]), String(s.q[1] + s.cy[b]), String(s.angle[b]));
    for (const b of jointBodies) {
      cells.push(String(s.q[2 + b]), model.jointType[b] === JOINT_ACTUATED ? String(s.target[b]) : '', String(s.torque[b]));
    }
    return cells.join(',');
  };
  return { header: cols.map(csvCell).join(','), row };
}

/** Names may in principle contain commas or quotes; quote them as RFC 4180 says. */
function csvCell(text: string): string {
  return /[",\r\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export function loadCreature(file: string, flag: string): CreatureFile {
  return unwrap(file, parseCreatureText(readText(file, flag)));
}

export function loadGait(file: string, creature: CreatureFile, flag: string): GaitFile {
  return unwrap(file, parseGaitText(readText(file, flag), creature));
}

function readText(file: string, flag: string): string {
  try {
    return readFileSync(file, 'utf8');
  } catch (err) {
    throw new UserError(`${flag}: cannot read "${file}" (${fsReason(err)})`);
  }
}

/** `luxo.json: joints[1].actuator.kp: must be ≥ 0 (+2 more)`. */
function unwrap<T>(file: string, r: Result<T>): T {
  if (r.ok) return r.value;
  const more = r.errors.length > 1 ? ` (+${r.errors.length - 1} more)` : '';
  throw new UserError(`${file}: ${r.errors[0] ?? 'invalid'}${more}`);
}

function fsReason(err: unknown): string {
  const code = (err as NodeJS.ErrnoException | null)?.code;
  switch (code) {
    case 'ENOENT': return 'no such file or directory';
    case 'EISDIR': return 'is a directory';
    case 'EACCES': case 'EPERM': return 'permission denied';
    case 'ENOTDIR': return 'a parent is not a directory';
    default: return code ?? (err instanceof Error ? err.message : String(err));
  }
}
