// A search on a degenerate creature (gains that blow up at this dt, a body that cannot stand) can
// have every trial fail, and the search library then has nothing to work from. The commands wrap
// their evaluator in this tally, so such a run ends as one line and exit 2 saying so, with the
// first trial's reason, instead of a stack trace; an error with any successful trial is not ours
// to explain and is passed on.
import type { Evaluator } from '../search/evaluator.ts';
import { NoWorkingGaitError } from '../search/no-working-gait.ts';
import { UserError } from './errors.ts';

export interface Tally {
  trials: number;
  failed: number;
  firstReason: string | null;
}

/** The evaluator, counting its results. */
export function tallied(ev: Evaluator): { ev: Evaluator; tally: Tally } {
  const tally: Tally = { trials: 0, failed: 0, firstReason: null };
  const wrapped: Evaluator = {
    get workers() { return ev.workers; },
    async evaluate(tasks, options) {
      const rs = await ev.evaluate(tasks, options);
      for (const r of rs) {
        tally.trials++;
        if (r.failed || !(r.score > -Infinity)) {
          tally.failed++;
          tally.firstReason ??= r.reason;
        }
      }
      return rs;
    },
    close: () => ev.close(),
  };
  return { ev: wrapped, tally };
}

/** `err` as a UserError when every trial so far failed; otherwise `err` itself. */
export function allFailedError(command: string, tally: Tally, err: unknown): unknown {
  if (err instanceof UserError) return err;
  // Some trials worked, but one run had nothing to start from (an experiment's run whose random starts all failed).
  if (err instanceof NoWorkingGaitError && tally.failed < tally.trials) return new UserError(`${command}: ${err.message.replace(/^synth: /, '')}`);
  if (tally.trials === 0 || tally.failed < tally.trials) return err;
  const why = tally.firstReason ? ` (the first: ${tally.firstReason})` : '';
  return new UserError(`${command}: all ${tally.trials} trials failed${why}; nothing to improve: check the creature's gains and masses, or a smaller --dt`);
}
