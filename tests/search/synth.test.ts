import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseGait } from '../../src/formats/index.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { distinctModes } from '../../src/search/generate-and-test.ts';
import { createNodePool } from '../../src/search/node-pool.ts';
import { makeSpace } from '../../src/search/space.ts';
import { defaultSettings, synthesise, type SynthSettings } from '../../src/search/synth.ts';
import { APP_VERSION } from '../../src/version.ts';

const luxo = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));

/** Small budgets, the paper's single-trial objective (the ensemble has its own tests below and in ensemble.test.ts). */
function small(over: Partial<SynthSettings> = {}): SynthSettings {
  const s = defaultSettings(luxo, { seed: 3, random: 16, keep: 3, trials: 40, ...over });
  const { ensemble: _ensemble, ...single } = s.trial;
  s.trial = { ...single, duration: 1.5 };
  return s;
}

async function run(s: SynthSettings, workers: number) {
  const job = { creature: luxo, space: s.space, trial: s.trial };
  const ev = workers === 0 ? createInlineEvaluator(job) : createNodePool(job, { workers });
  try {
    return await synthesise(ev, luxo, s, { trust: { members: 4, cycles: 40 } }); // a small verdict: these tests are about the search
  } finally {
    await ev.close();
  }
}

describe('synthesis', () => {
  it('is bit-identical in-thread and in 2 worker_threads, for a sequential climb, (1+λ) and CMA-ES', async () => {
    for (const strategy of ['random-delta', 'one-plus-lambda', 'cmaes'] as const) {
      const s = small({ strategy, restarts: 2 });
      const [a, b] = [await run(s, 0), await run(s, 2)];
      expect(b.score).toBe(a.score);
      expect(b.gait.poses).toEqual(a.gait.poses);
      expect(b.runs.map((r) => r.history.map((h) => h.score))).toEqual(a.runs.map((r) => r.history.map((h) => h.score)));
    }
  });

  it('improves on the best random gait, and the gait it writes reproduces its recorded score exactly', async () => {
    const s = small({ trials: 80 });
    const r = await run(s, 0);
    expect(r.score).toBeGreaterThan(r.randomBestScore);
    expect(r.runs[0].history).toHaveLength(80);
    expect(r.trials).toBe(16 + 80);
    const parsed = parseGait(JSON.parse(JSON.stringify(r.gait)), luxo);
    expect(parsed.ok).toBe(true);
    const gait = parsed.ok ? parsed.value : r.gait;
    expect(gait.provenance).toMatchObject({ metric: 'distance', score: r.score, seed: 3, appVersion: APP_VERSION });
    expect((gait.provenance as any).settings.trials).toBe(80);
    const m = compile(luxo);
    const replay = runTrial(m, compileGait(m, gait), { duration: 1.5 });
    expect(replay.distance).toBe(r.score);
    // The trust verdict's nominal trial is the same trial: the recorded score is its score at dt.
    expect(r.trust.steps[0].single.score).toBe(r.score);
    expect(r.trust.settings.duration).toBe(1.5);
    expect((gait.provenance as any).trust.verdict).toBe(r.trust.verdict);
  });

  it('with robust starts it maximises their mean, yet records the nominal score that a replay reproduces', async () => {
    const s = small({ trials: 10 });
    s.trial = { ...s.trial, robust: { starts: 2, jointDeg: 0.5, rootVelocity: 0.01, seed: 3 } };
    const r = await run(s, 0);
    const m = compile(luxo);
    const replay = runTrial(m, compileGait(m, r.gait), { duration: 1.5 });
    expect(replay.distance).toBe(r.score);
    expect(r.gait.provenance?.score).toBe(r.score);
    expect(r.objective).not.toBe(r.score);
  });

  it('defaults to the ensemble objective; it reports the mean and its standard error, and records a nominal score a replay reproduces', async () => {
    const d = defaultSettings(luxo, { seed: 4 });
    expect(d.trial.ensemble).toMatchObject({ members: 5, jointDeg: 0.5, rootVelocity: 0.01, dtDivisor: 2.5, race: true, raceRule: 'pooled', seed: 4 });
    const s = small({ random: 6, trials: 12 });
    s.trial = { ...s.trial, duration: 0.8, ensemble: { ...d.trial.ensemble!, members: 4, seed: 3 } };
    const r = await run(s, 2);
    expect(r.members).toBe(4);
    expect(r.objectiveStandardError).toBeGreaterThan(0);
    expect(r.objective).not.toBe(r.score);
    expect(r.gait.provenance).toMatchObject({ objective: r.objective, objectiveStandardError: r.objectiveStandardError });
    const m = compile(luxo);
    expect(runTrial(m, compileGait(m, r.gait), { duration: 0.8 }).distance).toBe(r.score);
    const inline = await run(s, 0);
    expect(inline.objective).toBe(r.objective);
    expect(inline.runs[0].history).toEqual(r.runs[0].history);
  });

  it('reports distinct modes, not copies of one gait', () => {
    const model = compile(luxo);
    const space = makeSpace(model, { nState: 1, interpolation: 'hold', duration: 0.1, timing: 'fixed' });
    const a = Float64Array.from([115, -100]), nearA = Float64Array.from([115.5, -101]), b = Float64Array.from([128, -70]);
    const modes = distinctModes(space, [a, nearA, b], [3, 2.9, 1], 2);
    expect(modes.map((m) => m.index)).toEqual([0, 2]);
  });

  it('counts failed and fallen trials instead of hiding them', async () => {
    const s = small({ trials: 20 });
    s.trial = { ...s.trial, fallGuard: true, maxRootTurnDeg: 1 }; // a 1° turn counts as a fall: many trials fall
    const r = await run(s, 0);
    expect(r.fellTrials).toBeGreaterThan(0);
    expect(r.failedTrials).toBeGreaterThanOrEqual(r.fellTrials);
  });
});

describe('app version', () => {
  it('matches package.json', () => {
    expect(APP_VERSION).toBe(JSON.parse(readFileSync('package.json', 'utf8')).version);
  });
});
