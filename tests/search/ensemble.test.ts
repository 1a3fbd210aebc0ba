import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { combineMembers, DEFAULT_ENSEMBLE, Evaluation, perturbStart, scoreOf, type EvalJob } from '../../src/search/evaluation.ts';
import { createInlineEvaluator, type Evaluator } from '../../src/search/evaluator.ts';
import { modifyAndTest, type ModifySettings } from '../../src/search/modify-and-test.ts';
import { createNodePool } from '../../src/search/node-pool.ts';
import { stream } from '../../src/search/rng.ts';
import { makeSpace, randomPoint, decode } from '../../src/search/space.ts';
import { accept, propose, temperatureAt } from '../../src/search/step-rules.ts';
import { compile, controllerFromDegrees, runTrial } from '../../src/sim/index.ts';

const luxo = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const model = compile(luxo);
const spaceSpec = { nState: 3, interpolation: 'hold' as const, duration: 0.12, timing: 'fixed' as const };
const space = makeSpace(model, spaceSpec);
const ensemble = { ...DEFAULT_ENSEMBLE, members: 4, seed: 7 };
const job: EvalJob = { creature: luxo, space: spaceSpec, trial: { duration: 0.6, metric: 'distance', fallGuard: false, ensemble } };
const points = Array.from({ length: 3 }, (_, i) => randomPoint(space, stream(4, 'random', i)));

describe('the ensemble objective', () => {
  it('member k is perturbation k at dt (k even) or dt/2.5 (k odd), the same for every candidate (common random numbers)', () => {
    const ev = new Evaluation(job);
    for (const x of points) {
      const { posesDeg, durations } = decode(space, x);
      const ctrl = controllerFromDegrees(model, posesDeg, durations, false);
      for (let k = 0; k < ensemble.members; k++) {
        const dt = k % 2 === 0 ? model.dt : model.dt / 2.5;
        const ref = runTrial(model, ctrl, { duration: 0.6, dt, onStart: (s) => perturbStart(model, s, ensemble, k) });
        const r = ev.member(x, k); // one Evaluation, candidates in turn: no state leaks between them
        expect(r.score).toBe(scoreOf(ref, 'distance'));
        expect(r.steps).toBe(Math.round(0.6 / dt));
      }
    }
    // The perturbations are k's own (members differ) and bounded by ±0.5° and ±0.01 m/s.
    const a = runTrial(model, null, { duration: 0, onStart: (s) => perturbStart(model, s, ensemble, 0) });
    const q0 = new Float64Array(model.nBody + 2), q1 = new Float64Array(model.nBody + 2);
    runTrial(model, null, { duration: 0, onStart: (s) => { perturbStart(model, s, ensemble, 0); q0.set(s.q.subarray(0, q0.length)); } });
    runTrial(model, null, { duration: 0, onStart: (s) => { perturbStart(model, s, ensemble, 1); q1.set(s.q.subarray(0, q1.length)); } });
    expect(a.failed).toBe(false);
    expect(q0).not.toEqual(q1);
    for (let b = 1; b < model.nBody; b++) expect(Math.abs(q0[2 + b] - (model.q0 as Float64Array)[2 + b])).toBeLessThanOrEqual((0.5 * Math.PI) / 180);
  });

  it('scores the mean over members with its standard error, the same in every backend', async () => {
    const ev = new Evaluation(job);
    const members = Array.from({ length: 4 }, (_, k) => ev.member(points[0], k));
    const full = ev.evaluate(points[0]);
    const v = members.map((r) => (r.failed ? 0 : r.score));
    const mean = v.reduce((a, b) => a + b, 0) / 4;
    expect(full.score).toBeCloseTo(mean, 12);
    expect(full.standardError).toBeCloseTo(Math.sqrt(v.reduce((a, b) => a + (b - mean) ** 2, 0) / 3 / 4), 12);
    expect(full.memberScores).toEqual(v);
    expect(full).toEqual(combineMembers(members, 4));
    const inline = await createInlineEvaluator(job).evaluate(points);
    const pool = createNodePool(job, { workers: 2 });
    try {
      const pooled = await pool.evaluate([...points, { x: points[1], member: 3 }]);
      expect(pooled.slice(0, 3)).toEqual(inline);
      expect(pooled[3]).toEqual(ev.member(points[1], 3));
    } finally {
      await pool.close();
    }
  });
});

const settings = (over: Partial<ModifySettings> = {}): ModifySettings =>
  ({ rule: 'random-delta', changes: 1, deltaStart: 0.5, trials: 14, objective: { members: 4, race: true }, ...over });

describe('speculative, raced modify-and-test', () => {
  it.each([['paired', 14], ['pooled', 30]] as const)('%s racing: bit-identical in-thread and with 1 and 2 worker_threads, with and without annealing', async (raceRule, trials) => {
    let raced = 0, accepted = 0, one = 0;
    for (const over of [{}, { anneal: { t0: 0.002, schedule: 'linear' as const, tEnd: 0.00002 } }]) {
      const s = settings({ ...over, trials, objective: { members: 4, race: true, raceRule } });
      const inline = await modifyAndTest(createInlineEvaluator(job), space, { x: points[0], score: 0 }, s, 5, 0);
      raced += inline.history.filter((h) => h.raced).length;
      one += inline.history.filter((h) => h.members === 1).length;
      accepted += inline.history.filter((h) => h.accepted).length;
      for (const workers of [1, 2]) {
        const pool = createNodePool(job, { workers });
        try {
          const r = await modifyAndTest(pool, space, { x: points[0], score: 0 }, s, 5, 0);
          expect(r.history).toEqual(inline.history);
          expect(r.steps).toBe(inline.steps);
          expect(r.best).toEqual(inline.best);
          // The workers' own count: one worker runs exactly what is read (the start's scoring included),
          // two run more (speculation an acceptance discards, members past a drop).
          if (workers === 1) expect(pool.stepsRun).toBe(r.steps);
          else expect(pool.stepsRun).toBeGreaterThan(r.steps);
        } finally {
          await pool.close();
        }
      }
    }
    expect(raced).toBeGreaterThan(0); // racing did drop candidates
    expect(accepted).toBeGreaterThan(0);
    if (raceRule === 'pooled') expect(one).toBeGreaterThan(0); // … some on one member, with the pooled spread
  }, 240_000);

  it("a candidate leading on its first member gets all its other members at once, and the climb is unchanged", async () => {
    const inline = createInlineEvaluator(job);
    // Members requested together (one call each, in the same synchronous turn), as the two-worker climb asked for them.
    const batches: number[][] = [];
    let open = false;
    const two: Evaluator = { workers: 2, close: () => inline.close(), evaluate: (tasks, o) => {
      if (!open) { open = true; batches.push([]); queueMicrotask(() => { open = false; }); }
      batches[batches.length - 1].push(...tasks.map((t) => (t instanceof Float64Array ? -1 : t.member)));
      return inline.evaluate(tasks, o);
    } };
    const s = settings({ trials: 30, lookahead: 1, objective: { members: 4, race: true, raceRule: 'pooled' } });
    const ref = await modifyAndTest(createInlineEvaluator(job), space, { x: points[0], score: 0 }, s, 5, 0);
    const r = await modifyAndTest(two, space, { x: points[0], score: 0 }, s, 5, 0);
    expect(r.history).toEqual(ref.history);
    expect(r.steps).toBe(ref.steps);
    // raceBatches('pooled', 4, 2) is [1, 1, 2]; leaderBatches [1, 3]: members 2, 1 and 3 together only after a lead on member 0.
    expect(batches.some((b) => b.length === 3 && b[0] === 2 && b[1] === 1 && b[2] === 3)).toBe(true);
    expect(batches.some((b) => b.length === 1 && b[0] === 2)).toBe(true); // … and singly after no lead
  });

  it("'pooled' racing with any lookahead equals the sequential climb (the spread a trial reads is frozen at its incumbent's acceptance)", async () => {
    const ev = createInlineEvaluator(job);
    const s = (lookahead: number) => settings({ trials: 30, lookahead, objective: { members: 4, race: true, raceRule: 'pooled' } });
    const ref = await modifyAndTest(ev, space, { x: points[0], score: 0 }, s(1), 5, 0);
    expect(ref.history.some((h) => h.members === 1)).toBe(true);
    const pool = createNodePool(job, { workers: 2 });
    try {
      for (const [e, lookahead] of [[ev, 5], [pool, 2], [pool, 6]] as const) {
        const r = await modifyAndTest(e, space, { x: points[0], score: 0 }, s(lookahead), 5, 0);
        expect(r.history).toEqual(ref.history);
        expect(r.steps).toBe(ref.steps);
      }
    } finally {
      await pool.close();
    }
  }, 120_000);

  it('speculation never changes a result: any lookahead equals the sequential climb, accept draw included', async () => {
    const single: EvalJob = { ...job, trial: { ...job.trial, ensemble: undefined } };
    const ev = createInlineEvaluator(single);
    const anneal = { t0: 0.02, schedule: 'linear' as const, tEnd: 0.0002 };
    // The climb as it was before speculation: propose, score, then draw u for the accept test.
    let current = { x: points[1], score: (await ev.evaluate([points[1]]))[0].score };
    const reference: { score: number; accepted: boolean }[] = [];
    for (let t = 0; t < 20; t++) {
      const rng = stream(5, 'modify', 0, t);
      const { x } = propose(space, current.x, { rule: 'random-delta', changes: 1, deltaStart: 0.5 }, t, 20, rng);
      const [r] = await ev.evaluate([x]);
      const ok = accept(r.score, current.score, temperatureAt(anneal, t, 20), rng());
      if (ok) current = { x, score: r.score };
      reference.push({ score: r.score, accepted: ok });
    }
    expect(reference.filter((h) => h.accepted).length).toBeGreaterThan(1);
    for (const lookahead of [1, 3, 8]) {
      const r = await modifyAndTest(ev, space, { x: points[1], score: (await ev.evaluate([points[1]]))[0].score },
        settings({ trials: 20, anneal, objective: undefined, lookahead }), 5, 0);
      expect(r.history.map((h) => ({ score: h.score, accepted: h.accepted }))).toEqual(reference);
    }
  });
});
