// The ensemble objective's figures (issue 8): the standard error of the ensemble mean for every
// shipped gait at a few M (to choose the default), what racing costs against the single trial in
// modify-and-test (simulated steps and wall time, same candidates), the 1 → 2 worker speed-up of
// speculative modify-and-test (checking that the runs are bit-identical), and Fig. 6 at 1e-4 s.
import { readdirSync, readFileSync } from 'node:fs';
import { parseCreatureText, parseGaitText } from '../src/formats/index.ts';
import { DEFAULT_ENSEMBLE, perturbStart, scoreOf, type EnsembleSettings } from '../src/search/evaluation.ts';
import { createInlineEvaluator, type Evaluator } from '../src/search/evaluator.ts';
import { experimentSettings, experimentSpec, runExperiment } from '../src/search/experiments.ts';
import { generateAndTest } from '../src/search/generate-and-test.ts';
import { modifyAndTest, type SearchRun } from '../src/search/modify-and-test.ts';
import { climbSetup, climbStart } from './climb-start.ts';
import { createNodePool } from '../src/search/node-pool.ts';
import type { RaceRule } from '../src/search/race.ts';
import { makeSpace } from '../src/search/space.ts';
import type { SynthSettings } from '../src/search/synth.ts';
import { compile, compileGait, runTrial } from '../src/sim/index.ts';

const pub = (p: string) => new URL(`../public/${p}`, import.meta.url);

/** SE/|mean| of every shipped gait's ensemble mean at M = 4, 5, 6, 8, 16, 32 (members are nested: M's members are the first M of 32). */
export function gaitStandardErrors(ms = [4, 5, 6, 8, 16, 32]) {
  const creatures = new Map<string, ReturnType<typeof parseCreatureText>>();
  const rows = [];
  for (const file of readdirSync(pub('gaits')).filter((f) => f.endsWith('.json')).sort()) {
    const name = file.replace(/-.*$/, '');
    if (!creatures.has(name)) creatures.set(name, parseCreatureText(readFileSync(pub(`creatures/${name}.json`), 'utf8')));
    const c = creatures.get(name)!;
    if (!c.ok) throw new Error(name);
    const g = parseGaitText(readFileSync(pub(`gaits/${file}`), 'utf8'), c.value);
    if (!g.ok) throw new Error(file);
    const model = compile(c.value), ctrl = compileGait(model, g.value);
    const e: EnsembleSettings = { ...DEFAULT_ENSEMBLE, seed: 1 };
    const scores: number[] = [];
    for (let k = 0; k < Math.max(...ms); k++) {
      const r = runTrial(model, ctrl, { dt: k % 2 === 0 ? model.dt : model.dt / e.dtDivisor, onStart: (s) => perturbStart(model, s, e, k) });
      scores.push(r.failed ? 0 : scoreOf(r, 'distance'));
    }
    const single = runTrial(model, ctrl, {}).distance;
    const byM: Record<string, { mean: number; se: number; sePercent: number }> = {};
    for (const m of ms) {
      const v = scores.slice(0, m), mean = v.reduce((a, b) => a + b, 0) / m;
      const se = Math.sqrt(v.reduce((a, b) => a + (b - mean) ** 2, 0) / (m - 1) / m);
      byM[m] = { mean: +mean.toFixed(4), se: +se.toPrecision(2), sePercent: +((100 * se) / Math.abs(mean)).toFixed(3) };
    }
    rows.push({ gait: file, single: +single.toFixed(4), byM });
  }
  return rows;
}

function bounderJob(members: number | null, dt = 1e-4) {
  const c = parseCreatureText(readFileSync(pub('creatures/bounder.json'), 'utf8'));
  if (!c.ok) throw new Error('bounder');
  const s: SynthSettings = experimentSettings(c.value, 1, dt);
  s.trial = { ...s.trial, ensemble: members === null ? undefined : { ...DEFAULT_ENSEMBLE, members, seed: 1 } };
  return { creature: c.value, settings: s, job: { creature: c.value, space: s.space, trial: s.trial } };
}

async function climb(ev: Evaluator, members: number | null, x: Float64Array, trials: number, seed: number,
  raceRule: RaceRule = DEFAULT_ENSEMBLE.raceRule!): Promise<{ run: SearchRun; seconds: number }> {
  const { creature, settings } = bounderJob(members);
  const space = makeSpace(compile(creature), settings.space);
  const t0 = performance.now();
  const run = await modifyAndTest(ev, space, { x, score: -Infinity }, {
    rule: 'random-delta', changes: 1, deltaStart: 0.5, trials, objective: { members: members ?? 1, race: members !== null, raceRule },
  }, seed, 0);
  return { run, seconds: (performance.now() - t0) / 1000 };
}

const same = (a: SearchRun, b: SearchRun) => a.best.score === b.best.score && a.steps === b.steps
  && a.history.every((h, i) => h.score === b.history[i].score && h.accepted === b.history[i].accepted);

/**
 * Bounder, dt = 1e-4, `trials` random-delta trials from the best of 12 random gaits, for `starts`
 * seeds: the ensemble with racing against the single trial (steps and wall time, one worker; the
 * default 'pooled' rule beside the first, 'paired', one), and the ensemble with 1 and with 2 workers
 * (wall time; histories must be bit-identical).
 */
export async function ensembleCost(trials = 100, starts = 2, members = DEFAULT_ENSEMBLE.members) {
  const out = [];
  for (let seed = 1; seed <= starts; seed++) {
    const { creature, settings, job } = bounderJob(null);
    const space = makeSpace(compile(creature), settings.space);
    const inline = createInlineEvaluator(job);
    const start = (await generateAndTest(inline, space, 12, 1, seed)).modes[0].x;
    const one = createNodePool(job, { workers: 1 });
    await one.evaluate([start]); // warm the worker
    const single = await climb(one, null, start, trials, seed);
    await one.close();
    const ens = bounderJob(members).job;
    const pools = { 1: createNodePool(ens, { workers: 1 }), 2: createNodePool(ens, { workers: 2 }) };
    for (const p of Object.values(pools)) for (let i = 0; i < 3; i++) await p.evaluate([start]); // warm every worker's JIT
    const before = { one: pools[1].completed, completed: pools[2].completed, busy: pools[2].busySeconds };
    const e1 = await climb(pools[1], members, start, trials, seed);
    const e2 = await climb(pools[2], members, start, trials, seed);
    // Tasks run with one worker (no speculation) against two: the difference is discarded speculation.
    const used = pools[1].completed - before.one;
    const completed = pools[2].completed - before.completed;
    const paired = await climb(pools[1], members, start, trials, seed, 'paired'); // the first rule, side by side
    for (const p of Object.values(pools)) await p.close();
    const raced = e1.run.history.filter((h) => h.raced).length;
    out.push({
      seed, trials, members,
      stepsRatioEnsembleToSingle: +(e1.run.steps / single.run.steps).toFixed(2),
      stepsRatioPairedRuleToSingle: +(paired.run.steps / single.run.steps).toFixed(2),
      pairedRule: { accepted: paired.run.history.filter((h) => h.accepted).length, best: +paired.run.best.score.toFixed(4),
        meanMembersPerCandidate: +(paired.run.history.reduce((a, h) => a + (h.members ?? 1), 0) / trials).toFixed(2) },
      // The single objective also skips proposals that change nothing (their result is reused), so
      // this is the ratio against one full trial for every candidate, as before that shortcut.
      stepsRatioEnsembleToOneTrialPerCandidate: +(e1.run.steps / (trials * Math.round(4 / 1e-4))).toFixed(2),
      wallRatioEnsembleToSingle1Worker: +(e1.seconds / single.seconds).toFixed(2),
      singleSeconds1Worker: +single.seconds.toFixed(2), ensembleSeconds1Worker: +e1.seconds.toFixed(2), ensembleSeconds2Workers: +e2.seconds.toFixed(2),
      speedup1to2Workers: +(e1.seconds / e2.seconds).toFixed(2),
      bitIdentical1and2Workers: same(e1.run, e2.run),
      // Machine-independent: how busy the two workers were (2 = always both), and how much of
      // their work was speculation discarded after an acceptance.
      twoWorkerUtilisation: +((pools[2].busySeconds - before.busy) / e2.seconds).toFixed(2),
      discardedSpeculationFraction: +(1 - used / completed).toFixed(3),
      speedupOnTwoFreeCoresEstimate: +(((pools[2].busySeconds - before.busy) / e2.seconds) * (used / completed)).toFixed(2),
      raced, droppedOnOneMember: e1.run.history.filter((h) => h.raced && h.members === 1).length, accepted: e1.run.history.filter((h) => h.accepted).length,
      meanMembersPerCandidate: +(e1.run.history.reduce((a, h) => a + (h.members ?? 1), 0) / trials).toFixed(2),
      singleBest: +single.run.best.score.toFixed(4), ensembleBest: +e1.run.best.score.toFixed(4),
    });
  }
  return out;
}

/** Fig. 6 (3 lines × 6 runs × 500 trials) with the ensemble objective at dt = 1e-4 s: `runs` of the 6 runs, extrapolated ×6/runs. */
export async function fig6Ensemble(runs = 1) {
  const { creature, settings, job } = bounderJob(DEFAULT_ENSEMBLE.members);
  const spec = experimentSpec('fig6', false);
  spec.runs = runs;
  const pool = createNodePool(job, { workers: 2 });
  try {
    const cpu0 = process.cpuUsage(); // this process and its worker threads
    const r = await runExperiment(pool, creature, spec, settings);
    const cpu = process.cpuUsage(cpu0);
    const cpuSeconds = (cpu.user + cpu.system) / 1e6;
    return { dt: 1e-4, members: DEFAULT_ENSEMBLE.members, runsMeasured: runs, trialsPerRun: spec.trials, seconds: +r.seconds.toFixed(1),
      steps: r.steps, dtCheck: r.dtCheck,
      extrapolatedSecondsFor6Runs: +((r.seconds * 6) / runs).toFixed(1), cpuSeconds: +cpuSeconds.toFixed(1),
      // On a shared machine the wall time says how busy the others were; CPU time / 2 says what two free cores would take.
      extrapolatedSecondsFor6RunsOnTwoFreeCores: +((cpuSeconds / 2) * (6 / runs)).toFixed(1),
      label: `measured ${runs} of 6 runs per line (3 lines × ${runs} × 500 trials), extrapolated ×${6 / runs}` };
  } finally {
    await pool.close();
  }
}

/**
 * What M costs in the search (docs/synthesis.md, Racing): for each creature and seed, the single
 * objective's climb and the raced ensemble climbs at each M (their own paths, one worker, `pooled`),
 * from the best of 12 random gaits: simulated steps against the single climb's, acceptances, best.
 */
export async function costByMembers(names = ['bounder', 'cheetah', 'luxo'], seeds = [1, 2], trials = 200, ms = [4, 5, 6]) {
  const rows = [];
  for (const name of names) {
    const setup = climbSetup(name), { space, single } = setup;
    for (const seed of seeds) {
      const start = await climbStart(setup, seed);
      const step = { rule: 'random-delta' as const, changes: 1, deltaStart: 0.5, trials };
      const one = await modifyAndTest(createInlineEvaluator(single), space, { x: start, score: -Infinity }, step, seed, 0);
      const byM: Record<string, unknown> = {};
      for (const members of ms) {
        const e = { ...DEFAULT_ENSEMBLE, members, seed: 1 };
        const ev = createInlineEvaluator({ ...single, trial: { ...single.trial, ensemble: e } });
        const r = await modifyAndTest(ev, space, { x: start, score: -Infinity }, { ...step, objective: { members, race: true, raceRule: e.raceRule } }, seed, 0);
        byM[members] = { stepsRatioToSingle: +(r.steps / one.steps).toFixed(2), accepted: r.history.filter((h) => h.accepted).length, best: +r.best.score.toFixed(4) };
      }
      rows.push({ creature: name, seed, trials, singleBest: +one.best.score.toFixed(4), byM });
    }
  }
  return rows;
}
