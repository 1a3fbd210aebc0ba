import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { DEFAULT_ENSEMBLE, type EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { generateAndTest } from '../../src/search/generate-and-test.ts';
import { addToSpread, cannotBeat, leaderBatches, membersRun, MIN_POOLED_DF, raceBatches, NO_SPREAD, predictiveBound, racedMembers, raceOrder, replayRace, t95, upperBound, Z95, type RaceRule, type ScoredCandidate } from '../../src/search/race.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace } from '../../src/search/space.ts';
import { accept, propose } from '../../src/search/step-rules.ts';
import { modifyAndTest } from '../../src/search/modify-and-test.ts';
import { compile } from '../../src/sim/index.ts';

describe('racing rounds and bound', () => {
  it('reads the dt members first, then the finer-step ones; every member once', () => {
    expect(raceOrder(4)).toEqual([0, 2, 1, 3]);
    expect(raceOrder(8)).toEqual([0, 2, 4, 6, 1, 3, 5, 7]);
    for (const m of [1, 3, 5, 16, 256]) expect([...raceOrder(m)].sort((a, b) => a - b)).toEqual(Array.from({ length: m }, (_, k) => k));
  });

  it("requests members two at a time ('paired'), or the first two dt members singly and then pairs ('pooled')", () => {
    expect(raceBatches('paired', 4)).toEqual([1, 1, 1, 1]);
    expect(raceBatches('paired', 4, 2)).toEqual([2, 2]);
    expect(raceBatches('pooled', 4)).toEqual([1, 1, 1, 1]); // one worker: nothing runs past a drop
    expect(raceBatches('pooled', 4, 2)).toEqual([1, 1, 2]);
    expect(raceBatches('pooled', 5, 2)).toEqual([1, 1, 1, 2]); // the dt members 0, 2, 4 one at a time, then 1 and 3
    expect(raceBatches('pooled', 7, 2)).toEqual([1, 1, 1, 1, 2, 1]);
    expect(raceBatches('pooled', 8, 3)).toEqual([1, 1, 1, 1, 3, 1]);
    for (const m of [1, 2, 3, 8, 256]) for (const r of ['paired', 'pooled'] as const) for (const w of [1, 2, 8])
      expect(raceBatches(r, m, w).reduce((a, b) => a + b, 0)).toBe(m);
    // A candidate leading on its first member: the rest W at a time ('pooled', W ≥ 2 only).
    expect(leaderBatches('pooled', 5, 2)).toEqual([1, 4]);
    expect(leaderBatches('pooled', 8, 3)).toEqual([1, 7]);
    expect(leaderBatches('pooled', 5, 1)).toBeNull();
    expect(leaderBatches('paired', 5, 2)).toBeNull();
    for (const m of [2, 3, 8, 256]) for (const w of [2, 3, 8]) expect(leaderBatches('pooled', m, w)!.reduce((a, b) => a + b, 0)).toBe(m);
    expect([1, 2, 3, 4].map((read) => membersRun(read, [1, 1, 2]))).toEqual([1, 2, 4, 4]); // a stop after the third pays the fourth
    expect([2, 3, 4].map((read) => membersRun(read, [2, 2]))).toEqual([2, 4, 4]);
  });

  it('the bound is the mean paired difference plus z · sd / √n', () => {
    const inc = [1, 2, 3, 4];
    const ucb = upperBound([0, 1, 2], [0.5, 1.7, 2.6], inc); // d = −0.5, −0.3, −0.4
    expect(ucb).toBeCloseTo(-0.4 + (Z95 * 0.1) / Math.sqrt(3), 12);
    // A clearly worse candidate stops after the first round; one equal to the incumbent never does.
    expect(racedMembers([0.5, 1.5, 2.5, 3.5], inc)).toBe(2);
    expect(racedMembers([0.5, 1.5, 2.9, 4.5], inc)).toBe(3); // d = −0.5, −0.1 (members 0, 2): not yet; then −0.5 (member 1)
    expect(racedMembers([1, 2, 3, 4], inc)).toBe(4);
    expect(racedMembers([1.1, 2.1, 3.1, 4.1], inc)).toBe(4);
  });

  it("the 'pooled' rule: one member with the pooled spread, then the finite-ensemble bound", () => {
    expect(t95(1)).toBeCloseTo(6.314, 3);
    expect(t95(30)).toBeCloseTo(1.697, 3);
    expect(t95(31)).toBeLessThan(t95(30)); // the series continues the table
    expect(t95(31)).toBeGreaterThan(1.69);
    expect(t95(1e6)).toBeCloseTo(Z95, 4);
    // Pooled spread: within-candidate sums of squares and degrees of freedom add.
    const sp = addToSpread(addToSpread(NO_SPREAD, [0, 0.2]), [1, 1.1, 1.2]);
    expect(sp.df).toBe(3);
    expect(sp.ss).toBeCloseTo(0.02 + 0.02, 12);
    expect(addToSpread(sp, [5])).toEqual(sp); // one member says nothing of the spread
    // No first-member drop until the pool has MIN_POOLED_DF degrees of freedom.
    const thin = { ss: 0.01, df: MIN_POOLED_DF - 1 }, pool = { ss: 0.01 * MIN_POOLED_DF, df: MIN_POOLED_DF };
    expect(predictiveBound([-1], 4, thin)).toBeNull();
    expect(predictiveBound([-1], 4, pool)).toBeCloseTo(-1 + t95(MIN_POOLED_DF) * 0.1 * Math.sqrt(3 / 4), 12);
    // n ≥ 2: own spread, shrunk by √((M − n)/M) against the 'paired' rule's bound.
    const d = [-0.1, -0.3];
    expect(predictiveBound(d, 4, NO_SPREAD)).toBeCloseTo(-0.2 + Z95 * Math.SQRT2 * 0.1 * Math.sqrt(2 / 8), 12);
    expect(cannotBeat('pooled', [-1], 4, pool, 0)).toBe(true);
    expect(cannotBeat('paired', [-1], 4, pool, 0)).toBe(false); // needs two
    expect(cannotBeat('pooled', [-1, -1, -1, -1], 4, pool, 0)).toBe(false); // all read: the ordinary test decides
    expect(cannotBeat('pooled', [-0.01], 4, pool, 0)).toBe(false); // within the pooled spread
    expect(cannotBeat('pooled', [-0.01], 4, pool, -0.5)).toBe(false); // annealing's margin T·ln u < 0
  });

  it("replaying 'pooled' freezes the spread at acceptances: a drop on one member needs an accepted incumbent's pool", () => {
    const inc = [1, 1, 1, 1];
    const near = (e: number): ScoredCandidate => ({ c: [1 + e, 1 + e + 0.01, 1 + e - 0.01, 1 + e], i: inc, accepted: false });
    const bad: ScoredCandidate = { c: [0, 0, 0, 0], i: inc, accepted: false };
    const warm = Array.from({ length: MIN_POOLED_DF }, () => near(-0.05)); // dropped after two members: 1 df each, no acceptance yet
    expect(replayRace([...warm, bad], 'pooled').at(-1)).toBeGreaterThan(1);
    const accepted: ScoredCandidate = { c: [1.1, 1.11, 1.09, 1.1], i: inc, accepted: true };
    expect(replayRace([...warm, accepted, { ...bad, i: accepted.c }], 'pooled').at(-1)).toBe(1);
    expect(replayRace([{ ...bad, unchanged: true }], 'pooled')).toEqual([0]);
  });
});

/** Every candidate of a full-evaluation climb, with its and the incumbent's member scores. */
async function cases(file: string, duration: number, trials: number, seed: number) {
  const creature = JSON.parse(readFileSync(file, 'utf8'));
  const spec = { nState: file.includes('luxo') ? 3 : 4, interpolation: 'hold' as const, duration: file.includes('luxo') ? 0.12 : 0.08, timing: 'fixed' as const };
  const job: EvalJob = { creature, space: spec, trial: { duration, metric: 'distance', fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, members: 4, seed } } };
  const ev = createInlineEvaluator(job);
  const space = makeSpace(compile(creature), spec);
  const start = (await generateAndTest(ev, space, 6, 1, seed)).modes[0].x;
  let x = start;
  let [cur] = await ev.evaluate([x]);
  const out: ScoredCandidate[] = [];
  for (let t = 0; t < trials; t++) {
    const rng = stream(seed, 'modify', 0, t);
    const p = propose(space, x, { rule: 'random-delta', changes: 1, deltaStart: 0.5 }, t, trials, rng).x;
    const [r] = await ev.evaluate([p]);
    const ok = accept(r.score, cur.score, 0, rng());
    out.push({ c: r.memberScores!, i: cur.memberScores!, accepted: ok, unchanged: p.every((v, k) => Object.is(v, x[k])) });
    if (ok) { x = p; cur = r; }
  }
  return Object.assign(out, { job, space, start, seed, trials });
}
const memo = new Map<string, ReturnType<typeof cases>>();
const cached = (file: string, duration: number, trials: number, seed: number) => {
  const key = `${file} ${duration} ${trials} ${seed}`;
  if (!memo.has(key)) memo.set(key, cases(file, duration, trials, seed));
  return memo.get(key)!;
};

describe('racing against full evaluation', () => {
  it.each(['paired', 'pooled'] as RaceRule[])('%s: on seeded climbs (Luxo and the bounder), it drops most rejected candidates and almost none that the full ensemble accepts', async (rule) => {
    const climbs = [await cached('public/creatures/luxo.json', 0.6, 40, 2), await cached('public/creatures/bounder.json', 0.8, 40, 3)];
    let accepted = 0, rejected = 0, wronglyDropped = 0, droppedRejected = 0, read = 0;
    for (const climb of climbs) {
      const reads = replayRace(climb, rule);
      climb.forEach((c, t) => {
        if (c.unchanged) return;
        read += reads[t];
        const dropped = reads[t] < c.c.length;
        if (c.accepted) { accepted++; if (dropped) wronglyDropped++; } else { rejected++; if (dropped) droppedRejected++; }
      });
    }
    console.log(`racing (${rule}): ${accepted} accepted (${wronglyDropped} wrongly dropped), ${rejected} rejected (${droppedRejected} dropped early), ${(read / (accepted + rejected)).toFixed(2)} members per candidate`);
    expect(accepted).toBeGreaterThan(3);
    expect(wronglyDropped).toBeLessThanOrEqual(Math.ceil(0.05 * accepted));
    expect(droppedRejected).toBeGreaterThan(0.5 * rejected);
  }, 120_000);
});

describe('modify-and-test races by the rule replayRace states', () => {
  it.each(['paired', 'pooled'] as RaceRule[])('%s: the raced climb reads, per trial, the members the replay of the full-evaluation climb says (until the first wrong drop)', async (rule) => {
    for (const climb of [await cached('public/creatures/luxo.json', 0.6, 40, 2), await cached('public/creatures/bounder.json', 0.8, 40, 3)]) {
      const reads = replayRace(climb, rule);
      const run = await modifyAndTest(createInlineEvaluator(climb.job), climb.space, { x: climb.start, score: -Infinity },
        { rule: 'random-delta', changes: 1, deltaStart: 0.5, trials: climb.trials, objective: { members: 4, race: true, raceRule: rule } }, climb.seed, 0);
      let compared = 0;
      for (let t = 0; t < climb.length; t++) {
        const h = run.history[t];
        expect(climb[t].unchanged ? 0 : h.raced ? h.members : 4).toBe(reads[t]);
        compared++;
        if (climb[t].accepted && reads[t] < 4) break; // a wrong drop: the climbs part here
      }
      expect(compared).toBeGreaterThan(10);
    }
  }, 240_000);
});
