// Racing rules priced on the same candidates (docs/synthesis.md, Racing): a full-evaluation climb
// (every candidate on all M members, decided by the full ensemble) is replayed with each rule as the
// search applies it (replayRace), its members priced in trial-units (a dt/2.5 member = 2.5 trials),
// against the single objective's own climb from the same start; and an event simulation of two
// workers running the raced climb speculatively (no latency, lowest trial first) for the 1 → 2
// speed-up on free cores. `npm run bench -- race-replay` (bounder, cheetah, Luxo × seeds 1, 2: about
// 12 M trial-steps each; slow on a loaded machine).
import { DEFAULT_ENSEMBLE } from '../src/search/evaluation.ts';
import { createInlineEvaluator } from '../src/search/evaluator.ts';
import { modifyAndTest } from '../src/search/modify-and-test.ts';
import { membersRun, raceBatches, raceOrder, replayRace, type RaceRule, type ScoredCandidate } from '../src/search/race.ts';
import { stream } from '../src/search/rng.ts';
import { climbSetup, climbStart } from './climb-start.ts';
import { accept, propose } from '../src/search/step-rules.ts';

const M = DEFAULT_ENSEMBLE.members;

/** The full-evaluation climb and the single objective's steps (in trials) from the same start. */
async function climbs(name: string, seed: number, trials: number) {
  const setup = climbSetup(name), { space, single } = setup;
  const start = await climbStart(setup, seed);
  const step = { rule: 'random-delta' as const, changes: 1, deltaStart: 0.5 };
  const one = await modifyAndTest(createInlineEvaluator(single), space, { x: start, score: -Infinity }, { ...step, trials }, seed, 0);
  const ev = createInlineEvaluator({ ...single, trial: { ...single.trial, ensemble: { ...DEFAULT_ENSEMBLE, seed: 1 } } });
  let x = start;
  let [cur] = await ev.evaluate([x]);
  const cases: ScoredCandidate[] = [];
  for (let t = 0; t < trials; t++) {
    const rng = stream(seed, 'modify', 0, t);
    const p = propose(space, x, step, t, trials, rng).x;
    const [r] = await ev.evaluate([p]);
    const ok = accept(r.score, cur.score, 0, rng());
    cases.push({ c: r.memberScores!, i: cur.memberScores!, accepted: ok, unchanged: p.every((v, k) => Object.is(v, x[k])) });
    if (ok) { x = p; cur = r; }
  }
  return { cases, singleTrials: one.steps / Math.round(4 / 1e-4) };
}

/** Per trial, the batches of member costs racing runs (trial-units). */
export function tasks(cases: readonly ScoredCandidate[], rule: RaceRule, divisor: number, workers = 1): number[][][] {
  const order = raceOrder(M), batches = raceBatches(rule, M, workers), reads = replayRace(cases, rule);
  return reads.map((read, t) => {
    const out: number[][] = [];
    if (cases[t].unchanged) return out;
    for (let b = 0, j = 0; b < batches.length && j < membersRun(read, batches); j += batches[b++])
      out.push(order.slice(j, j + batches[b]).map((k) => (k % 2 === 0 ? 1 : divisor)));
    return out;
  });
}

/** Wall time (trial-units) of the speculative raced climb on `workers` workers; a trial discarded after an acceptance is charged as its own tasks. */
export function schedule(cases: readonly ScoredCandidate[], work: number[][][], workers: number, lookahead: number): number {
  type Trial = { t: number; batch: number; pending: number; done: boolean; live: boolean };
  let time = 0, cur = 0, next = 0;
  let window: Trial[] = [];
  const queue: { tr: Trial; cost: number }[] = [];
  const busy: { until: number; tr: Trial | null }[] = Array.from({ length: workers }, () => ({ until: 0, tr: null }));
  const start = (tr: Trial) => {
    if (tr.batch >= work[tr.t].length) { tr.done = true; return; }
    tr.pending = work[tr.t][tr.batch].length;
    for (const cost of work[tr.t][tr.batch]) queue.push({ tr, cost });
  };
  const launch = () => {
    while (next < cases.length && next < cur + lookahead) { const tr = { t: next++, batch: 0, pending: 0, done: false, live: true }; window.push(tr); start(tr); }
  };
  launch();
  while (cur < cases.length) {
    while (cur < cases.length && window[0]?.done) {
      const tr = window.shift()!;
      if (cases[tr.t].accepted && !cases[tr.t].unchanged) { // speculation discarded: queued tasks dropped, running ones run out
        for (const w of window) w.live = false;
        window = [];
        queue.length = 0;
        next = tr.t + 1;
      }
      cur++;
      launch();
    }
    if (cur >= cases.length) break;
    queue.sort((a, b) => a.tr.t - b.tr.t);
    for (const w of busy) if (w.until <= time && queue.length) { const q = queue.shift()!; w.until = time + q.cost; w.tr = q.tr; }
    time = Math.min(...busy.filter((w) => w.until > time).map((w) => w.until));
    for (const w of busy) {
      if (w.until !== time || !w.tr) continue;
      const tr = w.tr;
      w.tr = null;
      if (tr.live && --tr.pending === 0) { tr.batch++; start(tr); }
    }
  }
  return time;
}

export async function raceReplay(trials = 200, divisors = [2.5, 2, 1.5]) {
  const rows = [];
  for (const name of ['bounder', 'cheetah', 'luxo']) for (const seed of [1, 2]) {
    const { cases, singleTrials } = await climbs(name, seed, trials);
    const row: Record<string, unknown> = { name, seed, trials, accepted: cases.filter((c) => c.accepted && !c.unchanged).length,
      changed: cases.filter((c) => !c.unchanged).length, singleTrials };
    for (const rule of ['paired', 'pooled'] as RaceRule[]) for (const divisor of rule === 'pooled' ? divisors : [DEFAULT_ENSEMBLE.dtDivisor]) {
      const work = tasks(cases, rule, divisor); // one worker: the members read (pooled) or run in pairs (paired)
      const work2 = tasks(cases, rule, divisor, 2);
      const units = 2 + 2 * divisor + work.flat(2).reduce((a, b) => a + b, 0); // the start's re-scoring included
      const reads = replayRace(cases, rule);
      row[`${rule}@dt/${divisor}`] = {
        stepsRatioToSingle: +(units / singleTrials).toFixed(2),
        wronglyDropped: cases.filter((c, t) => c.accepted && !c.unchanged && reads[t] < M).length,
        droppedOnOneMember: reads.filter((r) => r === 1).length,
        ...(divisor === DEFAULT_ENSEMBLE.dtDivisor ? { speedup1to2Workers: Object.fromEntries([2, 3].map((L) => [`lookahead${L}`, +((units - 2 - 2 * divisor) / schedule(cases, work2, 2, L)).toFixed(2)])) } : {}),
      };
    }
    rows.push(row);
  }
  return rows;
}
