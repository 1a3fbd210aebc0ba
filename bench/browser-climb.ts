// Browser benchmark, run by hand (issue 8): modify-and-test with the ensemble objective and racing
// in the app's Web Workers, 1 worker against 2, from the same start as Node's worker_threads run,
// checking that the climbs are bit-identical (scores, acceptances, steps). Prints the speed-up and
// the steps the two workers simulated over one worker's (speculation discarded, trials abandoned
// part-way), per round: one worker, two with the fixed batches (1, 1, 1, 2), two with the default batches,
// interleaved so that a machine slowing down minute to minute slows all three alike. Figures only.
//   npx tsx bench/browser-climb.ts [--creature bounder] [--seeds 1,2] [--trials 200] [--rounds 1]
import { readFileSync } from 'node:fs';
import os from 'node:os';
import { parseCreatureText } from '../src/formats/index.ts';
import { DEFAULT_ENSEMBLE, type EvalJob } from '../src/search/evaluation.ts';
import { createInlineEvaluator } from '../src/search/evaluator.ts';
import { experimentSettings } from '../src/search/experiments.ts';
import { generateAndTest } from '../src/search/generate-and-test.ts';
import { modifyAndTest, type ModifySettings } from '../src/search/modify-and-test.ts';
import { createNodePool } from '../src/search/node-pool.ts';
import { raceBatches } from '../src/search/race.ts';
import { makeSpace } from '../src/search/space.ts';
import { compile } from '../src/sim/index.ts';
import { launchBrowser } from '../tests/e2e/browser.ts';
import { serveApp } from '../tests/e2e/serve.ts';

const arg = (name: string, fallback: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : fallback;
};

export async function browserClimb(name = arg('creature', 'bounder'), seeds = arg('seeds', '1,2').split(',').map(Number), trials = Number(arg('trials', '200')),
  rounds = Number(arg('rounds', '1'))) {
  const c = parseCreatureText(readFileSync(new URL(`../public/creatures/${name}.json`, import.meta.url), 'utf8'));
  if (!c.ok) throw new Error(name);
  const s = experimentSettings(c.value, 1, 1e-4);
  const space = makeSpace(compile(c.value), s.space);
  const single: EvalJob = { creature: c.value, space: s.space, trial: { ...s.trial, ensemble: undefined } };
  const job: EvalJob = { ...single, trial: { ...single.trial, ensemble: { ...DEFAULT_ENSEMBLE, seed: 1 } } };
  const settings: Omit<ModifySettings, 'signal'> = { rule: 'random-delta', changes: 1, deltaStart: 0.5, trials,
    objective: { members: DEFAULT_ENSEMBLE.members, race: true, raceRule: DEFAULT_ENSEMBLE.raceRule } };
  const served = await serveApp();
  const browser = await launchBrowser();
  const rows = [];
  try {
    const page = await browser.newPage();
    await page.goto(served.url);
    await page.waitForFunction(() => window.windupTest !== undefined);
    for (const seed of seeds) {
      const start = (await generateAndTest(createInlineEvaluator(single), space, 12, 1, seed)).modes[0].x;
      const pool = createNodePool(job, { workers: 2 });
      const node = await modifyAndTest(pool, space, { x: start, score: -Infinity }, settings, seed, 0);
      await pool.close();
      const inPage = (workers: number, st: Omit<ModifySettings, 'signal'> = settings) => page.evaluate(([j, x, st, sd, w]) => window.windupTest!.climbInWorkers(j, x, st, sd, w),
        [job, Array.from(start), st, seed, workers] as const);
      const fixed = { ...settings, batches: raceBatches('pooled', DEFAULT_ENSEMBLE.members, 2) };
      const nodeKey = JSON.stringify([node.best.score, node.steps, node.history.map((h) => [h.score, h.accepted, h.steps])]);
      for (let round = 0; round < rounds; round++) {
        const one = await inPage(1);
        const twoFixed = await inPage(2, fixed);
        const two = await inPage(2);
        const key = (d: typeof one) => JSON.stringify([d.best, d.steps, d.history]);
        rows.push({ creature: name, seed, trials, round, accepted: one.history.filter((h) => h[1]).length,
          oneWorkerSeconds: +one.seconds.toFixed(2), twoWorkerSeconds: +two.seconds.toFixed(2), speedup1to2: +(one.seconds / two.seconds).toFixed(2),
          workOverOneWorker: +(two.stepsRun / one.stepsRun).toFixed(4), cancelled: two.cancelled, isolated: two.isolated,
          fixedBatches: { twoWorkerSeconds: +twoFixed.seconds.toFixed(2), speedup1to2: +(one.seconds / twoFixed.seconds).toFixed(2), workOverOneWorker: +(twoFixed.stepsRun / one.stepsRun).toFixed(4) },
          bitIdentical: { oneAndTwoWorkers: key(one) === key(two) && key(one) === key(twoFixed), webAndNode: key(one) === nodeKey } });
      }
    }
  } finally {
    await browser.close();
    await served.close();
  }
  return { cores: os.cpus().length, loadBefore: os.loadavg()[0], rows };
}

if (import.meta.url === `file://${process.argv[1]}`) console.log(JSON.stringify(await browserClimb(), null, 1));
