// `windup`'s commands and their dispatch (the entry point is windup.ts; tests call `main` in-process).
// JSON on stdout, progress on stderr; exit 0 on success, 2 on a user error (one line, no stack), 1 on a bug.
// Everything printed passes through terminal.ts: names from files are data, never escape sequences.
import { wantsHelp } from './args.ts';
import { UserError } from './errors.ts';
import { terminalSafe, terminalSafeJson, terminalSafeLines } from './terminal.ts';
import { SIMULATE_USAGE, simulateCommand } from './simulate.ts';
import { SYNTH_USAGE, synthCommand } from './synth.ts';
import { EXPERIMENT_USAGE, experimentCommand } from './experiment.ts';
import { TRUST_USAGE, trustCommand } from './trust.ts';
import { EXPORT_USAGE, exportCommand } from './export.ts';
import { MERGE_USAGE, mergeCommand } from './merge.ts';
import { BIFURCATION_USAGE, PERIOD_USAGE, PHASE_USAGE, SWEEP_USAGE, bifurcationCommand, periodCommand, phaseCommand, sweepCommand } from './analysis.ts';

export const USAGE = `usage: windup <command> [--flag value …]    (npm run windup -- <command> …)

commands:
  simulate --creature FILE --gait FILE [--duration S] [--dt S] [--trace FILE.csv] [--trace-every K]
           run one trial and print {distance, effort, work, steps, failed, reason} as JSON
  synth --creature FILE [--seed N] [--random N] [--keep K] [--trials N] [--strategy S] [--changes K] [--workers W] [--out GAIT] …
           synthesise a gait (written to GAIT only with --out); print {score, randomBestScore, trials, failedTrials, seconds, trialsPerSecond, out}
  experiment fig6|fig7 [--out DIR] [--workers W]
           the paper's Fig. 6 and Fig. 7 experiments on the bounder: CSV, SVG chart and JSON in DIR (default .)
  sweep --creature FILE --gait FILE --param PATH --from A --to B [--steps N] …   a parameter sweep (Figs. 11, 12)
  phase --creature FILE --gait FILE [--x VAR] [--y VAR] …                        a phase diagram (Fig. 13)
  period --creature FILE --gait FILE [--cycles N] [--var VAR] …                  period and Lyapunov exponent
  bifurcation --creature FILE --gait FILE --param PATH --from A --to B …         a bifurcation diagram (§5)
  merge DIR… --out DIR [--list-missing]      put the shards of sweep, bifurcation, experiment, synth --shard I/N together (docs/cluster.md)
  trust --creature FILE --gait FILE [--dt S] [--members M] …                     the gait's trust verdict: robust, knife-edge, chaotic or fell
  export --creature FILE --gait FILE --format bvh|csv|json --out FILE [--fps N] [--cycle | --from S --to S] [--in-place]
           the motion at an exact frame rate, one span or one seamless loop (docs/export.md)

Files are written to --out (default: the current directory), each whole or not at all; a command's files
all or none. Every number has a bound (docs/cli.md); --workers is 0 (this thread) to the machine's cores.
windup <command> --help shows a command's flags; docs/cli.md has the details.`;

const COMMANDS: Record<string, { usage: string; run: (argv: readonly string[]) => string | Promise<string> }> = {
  simulate: { usage: SIMULATE_USAGE, run: simulateCommand },
  synth: { usage: SYNTH_USAGE, run: synthCommand },
  experiment: { usage: EXPERIMENT_USAGE, run: experimentCommand },
  sweep: { usage: SWEEP_USAGE, run: sweepCommand },
  phase: { usage: PHASE_USAGE, run: phaseCommand },
  period: { usage: PERIOD_USAGE, run: periodCommand },
  bifurcation: { usage: BIFURCATION_USAGE, run: bifurcationCommand },
  trust: { usage: TRUST_USAGE, run: trustCommand },
  export: { usage: EXPORT_USAGE, run: exportCommand },
  merge: { usage: MERGE_USAGE, run: mergeCommand },
};
const COMING = new Set<string>();

export interface Io {
  out: (line: string) => void;
  err: (line: string) => void;
}

/** Runs a command line; returns the exit code. Only unexpected errors escape. */
export async function main(argv: readonly string[], io: Io): Promise<number> {
  const [command, ...rest] = argv;
  if (command === undefined) {
    io.err(USAGE);
    return 2;
  }
  if (command === '--help' || command === '-h' || command === 'help') {
    io.out(USAGE);
    return 0;
  }
  try {
    const cmd = Object.hasOwn(COMMANDS, command) ? COMMANDS[command] : undefined;
    if (!cmd) {
      if (COMING.has(command)) throw new UserError(`${command}: not implemented yet (coming; available: simulate, synth, experiment)`);
      throw new UserError(`unknown command "${command}" (available: simulate, synth, experiment, sweep, phase, period, bifurcation, trust, export, merge; see windup --help)`);
    }
    if (wantsHelp(rest)) {
      io.out(terminalSafeLines(cmd.usage));
      return 0;
    }
    io.out(terminalSafeJson(await cmd.run(rest)));
    return 0;
  } catch (err) {
    if (err instanceof UserError) {
      io.err(terminalSafe(err.message));
      for (const line of err.more) io.err(terminalSafe(line));
      return 2;
    }
    throw err;
  }
}
