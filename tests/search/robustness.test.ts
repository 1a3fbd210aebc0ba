// The synthesis re-check: the finalists list, choosing the best robust finalist, and synthesis
// with --require robust. Small ensembles keep it quick; no recorded score is hard-coded.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { GaitFile } from '../../src/formats/types.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { distance } from '../../src/search/generate-and-test.ts';
import { finalists, FINALIST_MIN_DISTANCE, recheckFinalists, trustOptionsFor } from '../../src/search/robustness.ts';
import { makeSpace } from '../../src/search/space.ts';
import { defaultSettings, NoRobustGaitError, synthesise } from '../../src/search/synth.ts';
import { compile } from '../../src/sim/index.ts';

const luxo = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const hop: GaitFile = JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8'));
const chaotic: GaitFile = { ...hop, durations: hop.durations.map(() => 0.15 / 3) }; // the hop at T = 150 ms: chaotic under the implicit ground (170 ms now flips it)
const TRUST = { members: 2, duration: 1.5 };

describe('finalists', () => {
  const space = makeSpace(compile(luxo), defaultSettings(luxo).space);
  const pt = (a: number, b: number, c = 0) => Float64Array.from([120, -100, 120, -100 + c, 115 + a, -90 + b]);

  it('lists the runs’ bests, then the best distinct points seen, whatever order they arrived in', () => {
    const runBests = [{ x: pt(0, 0), score: 2 }, { x: pt(0, 0), score: 2 }, { x: pt(10, 0), score: 1.5 }];
    const seen = [
      { x: pt(0, 0, 0.1), score: 1.9 }, // a nudge of the best: not distinct
      { x: pt(-5, 40), score: 1.2 }, { x: pt(5, -40), score: 1.7 }, { x: pt(-5, 41), score: 1.1 }, { x: pt(-8, 20), score: 0.3 },
    ];
    const f = finalists(space, runBests, seen, 4);
    expect(f.map((p) => p.score)).toEqual([2, 1.7, 1.5, 1.2]);
    for (let i = 0; i < f.length; i++) for (let j = 0; j < i; j++) expect(distance(space, f[i].x, f[j].x)).toBeGreaterThanOrEqual(FINALIST_MIN_DISTANCE);
    expect(finalists(space, [...runBests].reverse(), [...seen].reverse(), 4)).toEqual(f);
    expect(finalists(space, runBests, seen, 1).map((p) => p.score)).toEqual([2]);
  });
});

describe('choosing among finalists', () => {
  it('without a requirement, assesses only the best; with one, goes on to the first robust finalist', async () => {
    const any = await recheckFinalists(luxo, [chaotic, hop], [2, 1], TRUST, false);
    expect(any).toMatchObject({ chosen: 0, robustFound: false });
    expect(any.assessed.map((a) => a.verdict)).toEqual(['chaotic']);
    const robust = await recheckFinalists(luxo, [chaotic, hop], [2, 1], TRUST, true);
    expect(robust).toMatchObject({ chosen: 1, robustFound: true });
    expect(robust.assessed.map((a) => a.verdict)).toEqual(['chaotic', 'robust']);
    expect(robust.report.verdict).toBe('robust');
    const none = await recheckFinalists(luxo, [chaotic], [2], TRUST, true);
    expect(none).toMatchObject({ chosen: 0, robustFound: false });
  });

  it('scores with the search’s own trial settings', () => {
    const s = defaultSettings(luxo);
    expect(trustOptionsFor({ ...s.trial, duration: 2, fallGuard: true, maxRootTurnDeg: 30 }, { members: 3 }))
      .toMatchObject({ duration: 2, fallGuard: true, maxRootTurnDeg: 30, metric: 'distance', members: 3 });
  });
});

describe('synthesis with requireRobust', () => {
  it('returns a robust gait with its verdict in provenance, or says that none of the finalists is', async () => {
    const s = defaultSettings(luxo, { seed: 6, random: 16, keep: 3, trials: 30 });
    s.trial = { ...s.trial, duration: 1.5 };
    const ev = createInlineEvaluator({ creature: luxo, space: s.space, trial: s.trial });
    try {
      const r = await synthesise(ev, luxo, s, { requireRobust: true, finalists: 4, trust: { members: 4 } });
      expect(r.trust.verdict).toBe('robust');
      expect(r.finalists.at(-1)!.verdict).toBe('robust');
      expect(r.finalists.slice(0, -1).every((a) => a.verdict !== 'robust')).toBe(true);
      const objectives = r.finalists.map((a) => a.objective);
      expect(objectives).toEqual([...objectives].sort((a, b) => b - a));
      expect(r.objective).toBe(objectives.at(-1));
      const p = r.gait.provenance as Record<string, any>;
      expect(p.trust.verdict).toBe('robust');
      expect(p.requireRobust).toBe(true);
      expect(p.score).toBe(r.trust.steps[0].single.score);
    } catch (e) {
      if (!(e instanceof NoRobustGaitError)) throw e;
      expect(e.assessed).toHaveLength(4);
      expect(e.assessed.every((a) => a.verdict !== 'robust')).toBe(true);
      expect(e.message).toMatch(/^no robust gait among the 4 finalists; the best \(objective [-\d.e]+\) is (chaotic|knife-edge|fell): /);
    }
  });
});
