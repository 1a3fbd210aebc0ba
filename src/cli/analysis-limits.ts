// Up-front bounds of the analysis commands: a run that would take more steps than one trial may
// (MAX_TRIAL_STEPS) or make a chart too big to hold (MAX_CHART_POINTS) is refused before any work,
// with the flags named. A --param range is checked at both ends (durations, period and dt act
// monotonically, so the ends are the extremes).
import { setParam, type Files } from '../analysis/parameter-path.ts';
import { MAX_CHART_POINTS } from '../limits.ts';
import { checkTrialSteps } from './args.ts';
import { UserError } from './errors.ts';

/** Simulated seconds of one control cycle: the sum of the durations (for events, the timeouts). */
export const cycleSeconds = (f: Files) => f.gait.durations.reduce((a, b) => a + b, 0);

/** Every value of the range (`ends`, or the nominal files alone) within MAX_TRIAL_STEPS. */
export function checkRangeSteps(files: Files, seconds: (f: Files) => number, dt: number | undefined, flags: string,
  param?: string, ends: readonly number[] = []): void {
  const cases = [files];
  for (const v of ends) {
    const r = param === undefined ? undefined : setParam(files, param, v);
    if (r?.ok) cases.push(r.value);
  }
  for (const f of cases) checkTrialSteps(seconds(f), dt ?? f.creature.simulation.dt, flags);
}

/** At most MAX_CHART_POINTS points (and CSV rows). */
export function checkPoints(points: number, flags: string): void {
  if (!(points <= MAX_CHART_POINTS)) {
    throw new UserError(`${flags}: ${points.toPrecision(3)} samples is more than ${MAX_CHART_POINTS} for one chart and CSV`);
  }
}
