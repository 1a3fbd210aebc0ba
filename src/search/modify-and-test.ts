// Phase 2 of synthesis (paper §3): change parameters of the current gait, keep the change if the
// score improves — sequential, exactly as the paper describes: trial t is decided only after trial
// t − 1. With an annealing schedule some worse changes are kept too; the best point ever seen is
// returned. Two things make it affordable without changing a single result:
//  - speculation: trial t's proposal and accept draw come from stream(seed, 'modify', run, t) and
//    the current gait only, so the next `lookahead` trials are proposed and scored in parallel on
//    the assumption that the earlier ones are rejected (most are); after an acceptance the
//    speculative ones are discarded and proposed again from the new gait;
//  - racing (race.ts): under the ensemble objective a candidate is scored in rounds of members and
//    dropped as soon as it cannot beat the incumbent.
import { combineMembers, type EvalResult } from './evaluation.ts';
import type { Evaluator } from './evaluator.ts';
import { cannotBeat, RACE_BATCH, raceOrder } from './race.ts';
import { stream } from './rng.ts';
import type { Space } from './space.ts';
import { log } from '../sim/fmath.ts';
import { accept, propose, temperatureAt, type AnnealSchedule, type StepSettings } from './step-rules.ts';

export interface Scored {
  x: Float64Array;
  score: number;
}

export interface TrialRecord {
  score: number; // this trial's candidate (raced: the mean over the members it was scored on)
  best: number; // best score so far (including the start)
  accepted: boolean;
  failed: boolean;
  fell: boolean;
  steps: number; // simulated for this trial (0: a proposal that changed nothing, its result reused)
  members?: number; // members scored (ensemble objective)
  raced?: boolean; // dropped early by racing
}

export interface SearchRun {
  best: Scored;
  history: TrialRecord[];
  failedTrials: number;
  fellTrials: number;
  steps: number; // simulated steps, every member and the start's re-scoring (discarded speculation excluded)
}

/** What modify-and-test needs to know of the objective (from the job's TrialSettings). */
export interface ObjectiveShape {
  members: number; // 1: the single trial
  race: boolean;
}

export interface ModifySettings extends StepSettings {
  trials: number;
  anneal?: AnnealSchedule; // simulated annealing when given
  objective?: ObjectiveShape; // default the single trial
  lookahead?: number; // trials scored at once (speculation); default the evaluator's workers. Never changes a result.
  signal?: AbortSignal;
}

/** Folds one evaluated trial into a run's bookkeeping (shared by every optimiser). */
export function record(run: SearchRun, x: Float64Array, r: EvalResult, accepted: boolean): void {
  if (r.failed) run.failedTrials++;
  if (r.fell) run.fellTrials++;
  run.steps += r.steps;
  if (!r.raced && r.score > run.best.score) run.best = { x: Float64Array.from(x), score: r.score };
  const rec: TrialRecord = { score: r.score, best: run.best.score, accepted, failed: r.failed, fell: r.fell, steps: r.steps };
  if (r.members !== undefined) rec.members = r.members;
  if (r.raced) rec.raced = true;
  run.history.push(rec);
}

export function emptyRun(start: Scored): SearchRun {
  return { best: { x: Float64Array.from(start.x), score: start.score }, history: [], failedTrials: 0, fellTrials: 0, steps: 0 };
}

interface Incumbent extends Scored {
  members: number[] | null; // per-member scores, for racing
  result: EvalResult | null; // its evaluation in this run, when there was one
}

function sameBits(a: Float64Array, b: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

interface Pending {
  t: number;
  x: Float64Array;
  u: number; // the accept draw
  T: number; // temperature
  result: Promise<EvalResult>;
  cancel: () => void;
}

export async function modifyAndTest(ev: Evaluator, space: Space, start: Scored, s: ModifySettings, seed: number, run: number,
  onTrial?: (t: number, rec: TrialRecord) => void): Promise<SearchRun> {
  const shape = s.objective ?? { members: 1, race: false };
  const racing = shape.race && shape.members > 2;
  const order = racing ? raceOrder(shape.members) : [];
  let current: Incumbent = { ...start, members: null, result: null };
  const out = emptyRun(start);
  if (racing) {
    // The incumbent's per-member scores, for the paired differences.
    const [r] = await ev.evaluate([start.x], { signal: s.signal });
    out.steps += r.steps;
    current = { x: Float64Array.from(start.x), score: r.score, members: r.memberScores ?? null, result: r };
    out.best = { x: Float64Array.from(start.x), score: r.score };
  }
  const lookahead = Math.max(1, Math.floor(s.lookahead ?? ev.workers));

  const score = async (x: Float64Array, inc: Incumbent, margin: number, signal: AbortSignal, priority: number): Promise<EvalResult> => {
    if (!racing || !inc.members) return (await ev.evaluate([x], { signal, priority }))[0];
    const seen: { member: number; r: EvalResult }[] = [];
    for (let i = 0; i < order.length; i += RACE_BATCH) {
      const batch = order.slice(i, i + RACE_BATCH);
      const rs = await ev.evaluate(batch.map((member) => ({ x, member })), { signal, priority });
      for (let j = 0; j < batch.length; j++) {
        seen.push({ member: batch[j], r: rs[j] });
        if (seen.length < order.length && cannotBeat(seen, inc.members, margin)) {
          const partial = combineMembers(seen.map((m) => m.r), shape.members);
          for (let l = j + 1; l < batch.length; l++) partial.steps += rs[l].steps; // run, not read
          return partial;
        }
      }
    }
    seen.sort((a, b) => a.member - b.member); // the full mean, summed in member order like every backend
    return combineMembers(seen.map((m) => m.r), shape.members);
  };

  const launch = (t: number, inc: Incumbent): Pending => {
    const rng = stream(seed, 'modify', run, t);
    const { x } = propose(space, inc.x, s, t, s.trials, rng);
    const u = rng(); // the same draw, at the same place in the stream, as the sequential climb's
    const T = s.anneal ? temperatureAt(s.anneal, t, s.trials) : 0;
    // accept() takes c when c > i, or when u < exp((c − i)/T), i.e. c − i > T·ln u.
    const margin = T > 0 ? T * log(u) : 0;
    const controller = new AbortController();
    const stop = () => controller.abort();
    s.signal?.addEventListener('abort', stop, { once: true });
    if (s.signal?.aborted) controller.abort();
    // A proposal that changes nothing (a move clamped at a limit the parameter already sits on:
    // about 40 % of late proposals on Luxo) scores exactly what the incumbent scored — every
    // evaluation is deterministic — so its result is reused, not simulated again (0 steps).
    const result = inc.result && sameBits(x, inc.x) ? Promise.resolve({ ...inc.result, steps: 0 })
      : score(x, inc, margin, controller.signal, t);
    // Marks a discarded speculation's cancellation as expected; the awaited one still throws.
    result.then(() => s.signal?.removeEventListener('abort', stop), () => s.signal?.removeEventListener('abort', stop));
    return { t, x, u, T, result, cancel: stop };
  };

  let pending: Pending[] = [];
  let next = 0;
  for (let t = 0; t < s.trials; t++) {
    while (next < s.trials && next < t + lookahead) pending.push(launch(next++, current));
    const p = pending.shift()!;
    const r = await p.result;
    const ok = !r.raced && accept(r.score, current.score, p.T, p.u);
    if (ok) {
      const unchanged = sameBits(p.x, current.x) && r.score === current.score; // annealing takes an equal score
      current = { x: p.x, score: r.score, members: r.memberScores ?? null, result: r };
      if (!unchanged) {
        for (const q of pending) q.cancel(); // discarded speculation: proposed from the old gait
        pending = [];
        next = t + 1;
      }
    }
    record(out, p.x, r, ok);
    onTrial?.(t, out.history[t]);
  }
  return out;
}
