// Phase 2 of synthesis (paper §3): change parameters of the current gait, keep the change if the
// score improves — sequential, exactly as the paper describes: trial t is decided only after trial
// t − 1. With an annealing schedule some worse changes are kept too; the best point ever seen is
// returned. Two things make it affordable without changing a single result:
//  - speculation: trial t's proposal and accept draw come from stream(seed, 'modify', run, t) and
//    the current gait only, so the next `lookahead` trials that need work (a proposal that changes
//    nothing reuses its incumbent's result) are proposed and scored in parallel on
//    the assumption that the earlier ones are rejected (most are); after an acceptance the
//    speculative ones are discarded and proposed again from the new gait;
//  - racing (race.ts): under the ensemble objective a candidate is scored in rounds of members and
//    dropped as soon as it cannot beat the incumbent. The 'pooled' rule's spread is pooled over
//    decided trials in trial order and frozen into each incumbent when it is accepted, so every
//    trial launched from an incumbent (speculative or not) uses the same spread.
import { combineMembers, type EvalResult } from './evaluation.ts';
import type { Evaluator } from './evaluator.ts';
import { addToSpread, cannotBeat, LEGACY_RACE_RULE, NO_SPREAD, leaderBatches, pairedDifference, raceBatches, raceOrder, type RaceRule, type Spread } from './race.ts';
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
  steps: number; // simulated for this trial's members read (0: a proposal that changed nothing, its result reused)
  members?: number; // members scored (ensemble objective)
  raced?: boolean; // dropped early by racing
}

export interface SearchRun {
  best: Scored;
  history: TrialRecord[];
  failedTrials: number;
  fellTrials: number;
  steps: number; // simulated steps of every member read and the start's re-scoring (discarded speculation and members run past a drop excluded)
}

/** What modify-and-test needs to know of the objective (from the job's TrialSettings). */
export interface ObjectiveShape {
  members: number; // 1: the single trial
  race: boolean;
  raceRule?: RaceRule; // default LEGACY_RACE_RULE (what a setting recorded without one ran)
}

export interface ModifySettings extends StepSettings {
  trials: number;
  anneal?: AnnealSchedule; // simulated annealing when given
  objective?: ObjectiveShape; // default the single trial
  lookahead?: number; // trials that need work scored at once (speculation; reused proposals not counted); default the evaluator's workers (+1 under 'pooled' racing). Never changes a result.
  batches?: readonly number[]; // racing: members requested at a time, in read order (default raceBatches); never changes a result (benchmarks)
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
  spread: Spread; // the pooled spread of paired differences as of its acceptance ('pooled' rule)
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
  diffs: Promise<number[] | null>; // paired differences read (read order); null: not raced or reused
  cancel: () => void;
  reused: boolean; // changed nothing: the incumbent's result, no work
}

/** How far past the trial being decided speculation may reach, in lookaheads (reused proposals skipped). */
const MAX_AHEAD = 8;

export async function modifyAndTest(ev: Evaluator, space: Space, start: Scored, s: ModifySettings, seed: number, run: number,
  onTrial?: (t: number, rec: TrialRecord) => void): Promise<SearchRun> {
  const shape = s.objective ?? { members: 1, race: false };
  const racing = shape.race && shape.members > 2;
  const order = racing ? raceOrder(shape.members) : [];
  const rule = shape.raceRule ?? LEGACY_RACE_RULE;
  const batches = racing ? (s.batches ?? raceBatches(rule, shape.members, ev.workers)) : [];
  const leading = racing && !s.batches ? leaderBatches(rule, shape.members, ev.workers) : null;
  let current: Incumbent = { ...start, members: null, result: null, spread: NO_SPREAD };
  let spread = NO_SPREAD; // pooled over decided trials, in trial order
  const out = emptyRun(start);
  if (racing) {
    // The incumbent's per-member scores, for the paired differences.
    const [r] = await ev.evaluate([start.x], { signal: s.signal });
    out.steps += r.steps;
    current = { x: Float64Array.from(start.x), score: r.score, members: r.memberScores ?? null, result: r, spread: NO_SPREAD };
    out.best = { x: Float64Array.from(start.x), score: r.score };
  }
  // 'pooled' racing reads a candidate's first members one at a time, so one more trial than there
  // are workers keeps them busy while the trial being decided waits on its next member.
  const deflt = racing && batches[0] === 1 && ev.workers > 1 ? ev.workers + 1 : ev.workers;
  const lookahead = Math.max(1, Math.floor(s.lookahead ?? deflt));

  type Scoring = { r: EvalResult; d: number[] | null };
  const score = async (x: Float64Array, inc: Incumbent, margin: number, signal: AbortSignal, priority: number): Promise<Scoring> => {
    if (!racing || !inc.members) return { r: (await ev.evaluate([x], { signal, priority }))[0], d: null };
    const seen: { member: number; r: EvalResult }[] = [];
    const d: number[] = [];
    let plan: readonly number[] = batches;
    for (let b = 0, i = 0; b < plan.length; i += plan[b++]) {
      const batch = order.slice(i, i + plan[b]);
      // Each member its own request (queued in order, side by side), read in order as it arrives:
      // a drop cancels the rest of the batch, running ones included where the backend can.
      const rest = new AbortController();
      const both = AbortSignal.any([signal, rest.signal]);
      const rs = batch.map((member) => ev.evaluate([{ x, member }], { signal: both, priority }).then(([r]) => r));
      for (const p of rs) p.catch(() => undefined); // the cancelled ones are never read
      for (let j = 0; j < batch.length; j++) {
        const r = await rs[j];
        seen.push({ member: batch[j], r });
        d.push(pairedDifference(r, batch[j], inc.members));
        if (cannotBeat(rule, d, shape.members, inc.spread, margin)) {
          // Members of the batch after this one are cancelled or ran unread: like discarded
          // speculation, not counted, so the steps are the same whatever the batches (and the workers).
          rest.abort();
          return { r: combineMembers(seen.map((m) => m.r), shape.members), d };
        }
      }
      if (b === 0 && leading && d.length === 1 && d[0] > margin) plan = leading; // likely an acceptance: the rest side by side
    }
    seen.sort((a, b) => a.member - b.member); // the full mean, summed in member order like every backend
    return { r: combineMembers(seen.map((m) => m.r), shape.members), d };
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
    const reused = inc.result !== null && sameBits(x, inc.x);
    const scoring: Promise<Scoring> = reused ? Promise.resolve({ r: { ...inc.result!, steps: 0 }, d: null })
      : score(x, inc, margin, controller.signal, t);
    // Marks a discarded speculation's cancellation as expected; the awaited one still throws.
    scoring.then(() => s.signal?.removeEventListener('abort', stop), () => s.signal?.removeEventListener('abort', stop));
    const result = scoring.then((o) => o.r);
    const diffs = scoring.then((o) => o.d, () => null);
    result.catch(() => undefined); // a discarded speculation is never awaited
    return { t, x, u, T, result, diffs, cancel: stop, reused };
  };

  let pending: Pending[] = [];
  let next = 0;
  for (let t = 0; t < s.trials; t++) {
    // `lookahead` trials that need work in flight: a reused one costs nothing and holds no worker
    // (Luxo's late proposals are about 40 % reused), so it does not count, up to a bound.
    while (next < s.trials && next < t + MAX_AHEAD * lookahead && pending.reduce((n, q) => n + (q.reused ? 0 : 1), 0) < lookahead) pending.push(launch(next++, current));
    const p = pending.shift()!;
    const r = await p.result;
    const d = await p.diffs;
    if (d) spread = addToSpread(spread, d); // in trial order, decided trials only
    const ok = !r.raced && accept(r.score, current.score, p.T, p.u);
    if (ok) {
      const unchanged = sameBits(p.x, current.x) && r.score === current.score; // annealing takes an equal score
      // An unchanged acceptance keeps the trials already launched, so it keeps their spread too.
      current = { x: p.x, score: r.score, members: r.memberScores ?? null, result: r, spread: unchanged ? current.spread : spread };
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
