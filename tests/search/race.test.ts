import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { DEFAULT_ENSEMBLE, type EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { generateAndTest } from '../../src/search/generate-and-test.ts';
import { racedMembers, raceOrder, upperBound, Z95 } from '../../src/search/race.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace } from '../../src/search/space.ts';
import { accept, propose } from '../../src/search/step-rules.ts';
import { compile } from '../../src/sim/index.ts';

describe('racing rounds and bound', () => {
  it('reads the dt members first, then the finer-step ones; every member once', () => {
    expect(raceOrder(4)).toEqual([0, 2, 1, 3]);
    expect(raceOrder(8)).toEqual([0, 2, 4, 6, 1, 3, 5, 7]);
    for (const m of [1, 3, 5, 16, 256]) expect([...raceOrder(m)].sort((a, b) => a - b)).toEqual(Array.from({ length: m }, (_, k) => k));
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
});

/** Every candidate of a full-evaluation climb, with its and the incumbent's member scores. */
async function cases(file: string, duration: number, trials: number, seed: number) {
  const creature = JSON.parse(readFileSync(file, 'utf8'));
  const spec = { nState: file.includes('luxo') ? 3 : 4, interpolation: 'hold' as const, duration: file.includes('luxo') ? 0.12 : 0.08, timing: 'fixed' as const };
  const job: EvalJob = { creature, space: spec, trial: { duration, metric: 'distance', fallGuard: false, ensemble: { ...DEFAULT_ENSEMBLE, seed } } };
  const ev = createInlineEvaluator(job);
  const space = makeSpace(compile(creature), spec);
  let x = (await generateAndTest(ev, space, 6, 1, seed)).modes[0].x;
  let [cur] = await ev.evaluate([x]);
  const out: { c: number[]; i: number[]; accepted: boolean }[] = [];
  for (let t = 0; t < trials; t++) {
    const rng = stream(seed, 'modify', 0, t);
    const p = propose(space, x, { rule: 'random-delta', changes: 1, deltaStart: 0.5 }, t, trials, rng).x;
    const [r] = await ev.evaluate([p]);
    const ok = accept(r.score, cur.score, 0, rng());
    out.push({ c: r.memberScores!, i: cur.memberScores!, accepted: ok });
    if (ok) { x = p; cur = r; }
  }
  return out;
}

describe('racing against full evaluation', () => {
  it('on seeded climbs (Luxo and the bounder), it drops most rejected candidates and almost none that the full ensemble accepts', async () => {
    const all = [...await cases('public/creatures/luxo.json', 0.6, 40, 2), ...await cases('public/creatures/bounder.json', 0.8, 40, 3)];
    const accepted = all.filter((c) => c.accepted);
    const rejected = all.filter((c) => !c.accepted && c.c.some((v, k) => v !== c.i[k]));
    const dropped = (c: { c: number[]; i: number[] }) => racedMembers(c.c, c.i) < c.c.length;
    const wronglyDropped = accepted.filter(dropped).length;
    const droppedRejected = rejected.filter(dropped).length;
    console.log(`racing: ${accepted.length} accepted (${wronglyDropped} wrongly dropped), ${rejected.length} rejected (${droppedRejected} dropped early)`);
    expect(accepted.length).toBeGreaterThan(3);
    expect(wronglyDropped).toBeLessThanOrEqual(Math.ceil(0.05 * accepted.length));
    expect(droppedRejected).toBeGreaterThan(0.5 * rejected.length);
  }, 120_000);
});
