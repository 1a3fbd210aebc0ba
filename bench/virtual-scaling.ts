// 1 → W workers for modify-and-test with the ensemble objective on a virtual clock (virtual-pool.ts):
// the real search, the real pool and its dispatch, with a task taking as long as the steps it
// simulates. So the speed-up printed is the one the scheduling allows on perfect cores with no
// message latency, the same on any machine and in every run — the bound that wall-time ratios on a
// shared machine (worker-scaling.ts, browser-climb.ts) scatter under. One worker's makespan is its
// steps (tests/search/virtual-pool.test.ts), so only the W-worker runs are made. `npm run bench --
// virtual` (bounder and cheetah seeds 1, 2 and Luxo seed 1, 200 trials; about 9 minutes on one core).
import { DEFAULT_ENSEMBLE } from '../src/search/evaluation.ts';
import { modifyAndTest } from '../src/search/modify-and-test.ts';
import { raceBatches } from '../src/search/race.ts';
import { climbSetup, climbStart } from './climb-start.ts';
import { createVirtualPool } from './virtual-pool.ts';

async function virtualClimb(name: string, seed: number, trials: number, workers: number) {
  const setup = climbSetup(name), { space, single } = setup;
  const start = await climbStart(setup, seed);
  const job = { ...single, trial: { ...single.trial, ensemble: { ...DEFAULT_ENSEMBLE, seed: 1 } } };
  const M = DEFAULT_ENSEMBLE.members;
  // The default (running trials cancelled when discarded, as in Node and a cross-origin-isolated
  // page), the same where they cannot be (a page that is not isolated), and fixed batches.
  const modes = [['default', undefined, undefined], ['noCancel', undefined, { poll: 0 }], ['fixedBatches', raceBatches('pooled', M, workers), undefined]] as const;
  const out: Record<string, unknown> = { name, seed, trials, members: M, workers };
  let ref: { score: number; steps: number } | null = null;
  for (const [mode, batches, cancel] of modes) {
    const { pool, clock } = createVirtualPool(job, workers, undefined, undefined, cancel);
    try {
      const run = await clock.drive(modifyAndTest(pool, space, { x: start, score: -Infinity }, {
        rule: 'random-delta', changes: 1, deltaStart: 0.5, trials, objective: { members: M, race: true, raceRule: DEFAULT_ENSEMBLE.raceRule },
        ...(batches ? { batches } : {}),
      }, seed, 0));
      ref ??= { score: run.best.score, steps: run.steps };
      if (run.best.score !== ref.score || run.steps !== ref.steps) throw new Error(`${name} seed ${seed}: ${mode} differs`);
      out.accepted ??= run.history.filter((h) => h.accepted).length;
      out[mode] = {
        speedup: +(run.steps / clock.now).toFixed(3), // one worker's makespan is run.steps
        extraWork: +((pool.stepsRun - run.steps) / run.steps).toFixed(4), // discarded speculation and members run past a drop
        idle: +((workers * clock.now - pool.stepsRun) / (workers * clock.now)).toFixed(4),
        cancelled: pool.cancelled,
      };
    } finally {
      await pool.close();
    }
  }
  return out;
}

export async function virtualScaling(climbs: [string, number][] = [['bounder', 1], ['bounder', 2], ['cheetah', 1], ['cheetah', 2], ['luxo', 1]], trials = 200, workers = 2) {
  const out = [];
  for (const [name, seed] of climbs) out.push(await virtualClimb(name, seed, trials, workers));
  return out;
}
