// `windup simulate`: one trial of a gait on a creature, scored like the app scores it, printed as
// one line of JSON; optionally the trace CSV of DESIGN §4.
import { setOwn } from '../formats/own.ts';
import { parseCreatureText, parseGaitText, type CreatureFile, type GaitFile, type Result } from '../formats/index.ts';
import { compile, compileGait, runTrial, JOINT_ACTUATED, type Model, type State } from '../sim/index.ts';
import { MAX_DT, MAX_TRACE_ROWS, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS, MIN_DT, MIN_DURATION } from '../limits.ts';
import { csvRow } from '../formats/csv.ts';
import { checkTrialSteps, dtFlag, integerIn, parseFlags, trialSecondsFlag, type FlagSpecs } from './args.ts';
import { UserError } from './errors.ts';
import { readInputText } from './read-input.ts';
import { RowWriter } from './safe-write.ts';

export const SIMULATE_USAGE = `usage: windup simulate --creature FILE --gait FILE [--duration S] [--dt S] [--trace FILE.csv] [--trace-every K]

  --creature FILE    creature file (windup-creature/1)
  --gait FILE        gait file (windup-gait/1, or /2 with events), validated against the creature
  --duration S       trial length in seconds, in [${MIN_DURATION}, ${MAX_TRIAL_SECONDS}] (default 4)
  --dt S             time step in seconds, in [${MIN_DT}, ${MAX_DT}] (default: the creature's simulation.dt);
                     at most ${MAX_TRIAL_STEPS} steps (duration / dt) per trial
  --trace FILE.csv   write the trace CSV (columns: docs/cli.md), streamed; at most ${MAX_TRACE_ROWS} rows
  --trace-every K    steps between trace rows, an integer in 1–${MAX_TRIAL_STEPS} (default 10)

Prints {"distance","effort","work","steps","failed","reason"} as one line of JSON.`;

const FLAGS: FlagSpecs = {
  creature: { required: true, value: 'FILE' },
  gait: { required: true, value: 'FILE' },
  duration: { value: 'S' },
  dt: { value: 'S' },
  trace: { value: 'FILE.csv' },
  'trace-every': { value: 'K' },
};

export const DEFAULT_TRACE_EVERY = 10;
const DEFAULT_DURATION = 4; // s, runTrial's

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
  /** Given the trace CSV header, then one row per sample (DESIGN §4). */
  trace?: { header: (line: string) => void; row: (line: string) => void };
}

/** The `simulate` command: argv after the command name → the JSON line to print. */
export function simulateCommand(argv: readonly string[]): string {
  const flags = parseFlags(argv, FLAGS);
  const duration = flags.duration !== undefined ? trialSecondsFlag('duration', flags.duration) : undefined;
  const dt = flags.dt !== undefined ? dtFlag(flags.dt) : undefined;
  const traceEvery = flags['trace-every'] !== undefined ? integerIn('trace-every', flags['trace-every'], 1, MAX_TRIAL_STEPS) : DEFAULT_TRACE_EVERY;

  const creature = loadCreature(flags.creature, '--creature');
  const gait = loadGait(flags.gait, creature, '--gait');
  const steps = Math.round((duration ?? DEFAULT_DURATION) / (dt ?? creature.simulation.dt));
  checkTrialSteps(duration ?? DEFAULT_DURATION, dt ?? creature.simulation.dt, dt === undefined ? '--duration (with the creature\'s dt)' : '--duration with --dt');
  if (flags.trace !== undefined && Math.floor(steps / traceEvery) + 1 > MAX_TRACE_ROWS) {
    throw new UserError(`--trace-every: ${steps} steps every ${traceEvery} is more than ${MAX_TRACE_ROWS} trace rows; raise --trace-every`);
  }

  if (flags.trace === undefined) return JSON.stringify(simulate(creature, gait, { duration, dt, traceEvery }));
  // Streamed to a temporary file beside the target and renamed over it at the end: an error or a
  // full disk leaves the previous trace as it was.
  const w = new RowWriter(flags.trace, MAX_TRACE_ROWS + 1);
  try {
    const out = simulate(creature, gait, { duration, dt, traceEvery, trace: { header: (h) => w.row(h), row: (r) => w.row(r) } });
    w.finish();
    return JSON.stringify(out);
  } finally {
    w.abort();
  }
}

/** Runs the trial in-process (also the library entry for other commands and tests). */
export function simulate(creature: CreatureFile, gait: GaitFile, options: SimulateOptions = {}): SimulateOutput {
  const model = compile(creature);
  const ctrl = compileGait(model, gait);
  const trace = options.trace;
  const sampler = trace ? traceSampler(model, creature) : undefined;
  if (trace && sampler) trace.header(sampler.header);
  const result = runTrial(model, ctrl, {
    duration: options.duration,
    dt: options.dt,
    traceEvery: options.traceEvery ?? DEFAULT_TRACE_EVERY,
    onSample: trace && sampler ? (s) => trace.row(sampler.row(s)) : undefined,
  });
  const work: Record<string, number> = {};
  // setOwn: a joint named "__proto__" is a key of the output like any other (names are data).
  for (const j of creature.joints) setOwn(work, j.name, result.work[model.jointBody.get(j.name)!]);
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
  // Names are data ("knee, left"): the header's cells are RFC 4180 fields; the rows are numbers.
  return { header: csvRow(cols), row };
}

export function loadCreature(file: string, flag: string): CreatureFile {
  return unwrap(file, parseCreatureText(readText(file, flag)));
}

export function loadGait(file: string, creature: CreatureFile, flag: string): GaitFile {
  return unwrap(file, parseGaitText(readText(file, flag), creature));
}

function readText(file: string, flag: string): string {
  return readInputText(file, flag);
}

/** One line per problem, each naming the file: `luxo.json: joints[1].actuator.kp: must be ≥ 0`.
 *  The loaders list at most MAX_PROBLEMS_SHOWN, most telling first, then `… and K more problems`. */
export function unwrap<T>(file: string, r: Result<T>): T {
  if (r.ok) return r.value;
  const [first = 'invalid', ...rest] = r.errors;
  throw new UserError(`${file}: ${first}`, rest.map((e) => `${file}: ${e}`));
}
