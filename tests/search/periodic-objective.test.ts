import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { DEFAULT_ENSEMBLE, Evaluation, perturbStart, scoreOf, type EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { createNodePool } from '../../src/search/node-pool.ts';
import { CycleTail, FLIP_DEG, periodicScore, periodicWeight } from '../../src/search/periodic-objective.ts';
import { stream } from '../../src/search/rng.ts';
import { decode, makeSpace, randomPoint } from '../../src/search/space.ts';
import { compile, compileGait, controllerFromDegrees, runTrial } from '../../src/sim/index.ts';
import { parseSynthFlags } from '../../src/cli/synth.ts';

const read = (p: string) => JSON.parse(readFileSync(p, 'utf8'));
const tailOf = (creature: string, gait: string) => {
  const m = compile(read(`public/creatures/${creature}.json`));
  const tail = new CycleTail(m);
  let cycles = 0;
  const r = runTrial(m, compileGait(m, read(`public/gaits/${gait}.json`)), { onCycle: (s) => { cycles++; tail.record(s); } });
  return { r, tail, cycles };
};

describe('the periodic objective', () => {
  it('sees a robust gait repeat by the end of its trial and the labelled chaotic one not', () => {
    const hop = tailOf('luxo', 'luxo-hop'); // robust, λ < 0: converged to machine precision in 4 s
    expect(hop.tail.mismatch()).toBeLessThan(1e-6);
    expect(periodicWeight(hop.tail.mismatch())).toBe(1);
    const chaos = tailOf('bounder', 'bounder-chaotic');
    expect(chaos.tail.mismatch()).toBeGreaterThan(10); // off by over ten tolerances
    expect(periodicScore(chaos.r.distance, chaos.tail.mismatch())).toBeLessThan(0.1 * chaos.r.distance);
  });

  it('onCycle runs once per wrap of the pose graph, and a trial without enough wraps gets weight 0', () => {
    const { cycles } = tailOf('luxo', 'luxo-hop');
    const m = compile(read('public/creatures/luxo.json'));
    const ctrl = compileGait(m, read('public/gaits/luxo-hop.json'));
    let end = 0;
    runTrial(m, ctrl, { onSample: (s) => { end = s.ctrlCycles; }, traceEvery: 1 });
    expect(cycles).toBe(end);
    expect(cycles).toBeGreaterThanOrEqual(3);
    const short = new CycleTail(m);
    runTrial(m, ctrl, { duration: 0.5, onCycle: short.record });
    expect(short.mismatch()).toBe(Infinity);
    expect(periodicScore(0.2, Infinity)).toBe(0);
  });

  it('leaves a backward or failed score as it is', () => {
    expect(periodicScore(-0.3, 50)).toBe(-0.3);
    expect(periodicScore(-Infinity, 50)).toBe(-Infinity);
    expect(periodicScore(2, 4)).toBe(0.5);
    expect(periodicScore(2, 0.5)).toBe(2);
  });

  it("scores each member as distance × weight, fails a flip, and every backend agrees", async () => {
    const luxo = read('public/creatures/luxo.json');
    const spec = { nState: 3, interpolation: 'hold' as const, duration: 0.12, timing: 'fixed' as const };
    const space = makeSpace(compile(luxo), spec);
    const ensemble = { ...DEFAULT_ENSEMBLE, members: 3, seed: 2 };
    const job: EvalJob = { creature: luxo, space: spec, trial: { duration: 2, metric: 'distance', fallGuard: false, ensemble, periodic: true } };
    const points = Array.from({ length: 4 }, (_, i) => randomPoint(space, stream(9, 'random', i)));
    const ev = new Evaluation(job);
    const m = compile(luxo);
    for (const x of points) {
      const { posesDeg, durations } = decode(space, x);
      const ctrl = controllerFromDegrees(m, posesDeg, durations, false);
      const tail = new CycleTail(m);
      const ref = runTrial(m, ctrl, { duration: 2, onStart: (s) => perturbStart(m, s, ensemble, 0), onCycle: tail.record, maxRootTurnDeg: FLIP_DEG });
      expect(ev.member(x, 0).score).toBe(periodicScore(scoreOf(ref, 'distance'), tail.mismatch()));
    }
    // Random point 132 flips Luxo within 2 s (its root turns past 90°): a failed member under the
    // periodic objective, even with a looser --max-turn; a plain score without it.
    const flip = randomPoint(space, stream(9, 'random', 132));
    const single = (over: Partial<EvalJob['trial']>) => new Evaluation({ ...job, trial: { duration: 2, metric: 'distance', fallGuard: false, ...over } }).member(flip, 0);
    expect(single({ periodic: true, maxRootTurnDeg: 170 })).toMatchObject({ failed: true, fell: true });
    expect(single({}).failed).toBe(false);
    const pool = createNodePool(job, { workers: 2 });
    try {
      expect(await pool.evaluate(points)).toEqual(await createInlineEvaluator(job).evaluate(points));
    } finally {
      await pool.close();
    }
  }, 60_000);

  it('is `synth --objective periodic`: the ensemble, with the periodic flag', () => {
    const base = ['--creature', 'public/creatures/bounder.json'];
    const p = parseSynthFlags([...base, '--objective', 'periodic']).settings.trial;
    expect(p.periodic).toBe(true);
    expect(p.ensemble?.members).toBe(DEFAULT_ENSEMBLE.members);
    expect(parseSynthFlags(base).settings.trial.periodic).toBeUndefined();
    expect(() => parseSynthFlags([...base, '--objective', 'periodical'])).toThrow('--objective: must be one of ensemble, periodic, single (got "periodical")');
  });
});
