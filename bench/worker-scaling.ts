// 1 → 2 worker_threads for modify-and-test with the ensemble objective (issue 8, Performance), side
// by side in one process: one worker; two whose running trials are never cancelled (they run to
// their end when discarded: what a page that is not cross-origin isolated does); two as by default
// (a discarded running trial stops at its next poll). Interleaved round by round, so a machine that
// slows down minute to minute slows all three alike; the wall ratios are per round. The
// machine-independent figure is `workOverOneWorker`: steps the two workers simulated (discarded
// speculation and members run past a drop included) over the steps one worker needed. Every run is
// checked bit-identical to the first. `npm run bench -- workers` (bounder and cheetah seeds 1, 2 and
// Luxo seed 1, 200 trials, 2 rounds: about 15 minutes on two free cores).
import { DEFAULT_ENSEMBLE } from '../src/search/evaluation.ts';
import { modifyAndTest, type SearchRun } from '../src/search/modify-and-test.ts';
import { createNodePool } from '../src/search/node-pool.ts';
import { climbSetup, climbStart } from './climb-start.ts';

const median = (v: number[]) => {
  const s = [...v].sort((a, b) => a - b), h = s.length >> 1;
  return s.length % 2 ? s[h] : +((s[h - 1] + s[h]) / 2).toFixed(3);
};

async function scaling(name: string, seed: number, trials: number, rounds: number) {
  const setup = climbSetup(name), { space, single } = setup;
  const start = await climbStart(setup, seed);
  const job = { ...single, trial: { ...single.trial, ensemble: { ...DEFAULT_ENSEMBLE, seed: 1 } } };
  const M = DEFAULT_ENSEMBLE.members;
  const pools = { one: createNodePool(job, { workers: 1 }), noCancel: createNodePool(job, { workers: 2, cancel: false }), two: createNodePool(job, { workers: 2 }) };
  try {
    for (const p of Object.values(pools)) for (let i = 0; i < 3; i++) await p.evaluate([start]); // every worker loaded and warm
    const modes = [['oneWorker', 'one'], ['twoNoCancel', 'noCancel'], ['two', 'two']] as const;
    const seconds: Record<string, number[]> = {}, work: Record<string, number> = {};
    let ref: SearchRun | null = null;
    for (let round = 0; round < rounds; round++) {
      for (const [mode, p] of modes) {
        const pool = pools[p], before = pool.stepsRun, t0 = performance.now();
        const run = await modifyAndTest(pool, space, { x: start, score: -Infinity }, {
          rule: 'random-delta', changes: 1, deltaStart: 0.5, trials, objective: { members: M, race: true, raceRule: DEFAULT_ENSEMBLE.raceRule },
        }, seed, 0);
        (seconds[mode] ??= []).push((performance.now() - t0) / 1000);
        work[mode] = pool.stepsRun - before;
        ref ??= run;
        const same = run.best.score === ref.best.score && run.steps === ref.steps && run.history.every((h, i) => h.score === ref!.history[i].score && h.accepted === ref!.history[i].accepted);
        if (!same) throw new Error(`${name} seed ${seed}: ${mode} differs from the first run`);
      }
    }
    const ratios = (mode: string) => seconds.oneWorker.map((v, i) => +(v / seconds[mode][i]).toFixed(3));
    return {
      name, seed, trials, members: M, accepted: ref!.history.filter((h) => h.accepted).length, bitIdentical: true,
      seconds: Object.fromEntries(Object.entries(seconds).map(([k, v]) => [k, v.map((x) => +x.toFixed(2))])),
      speedup: { noCancel: { perRound: ratios('twoNoCancel'), median: median(ratios('twoNoCancel')) },
        default: { perRound: ratios('two'), median: median(ratios('two')) } },
      workOverOneWorker: { noCancel: +(work.twoNoCancel / work.oneWorker).toFixed(4), default: +(work.two / work.oneWorker).toFixed(4) },
      cancelled: pools.two.cancelled,
    };
  } finally {
    for (const p of Object.values(pools)) await p.close();
  }
}

export async function workerScaling(climbs: [string, number][] = [['bounder', 1], ['bounder', 2], ['cheetah', 1], ['cheetah', 2], ['luxo', 1]], trials = 200, rounds = 2) {
  const out = [];
  for (const [name, seed] of climbs) out.push(await scaling(name, seed, trials, rounds));
  return out;
}
