// The optimise panel: phase 1 (N random gaits in Web Workers, the best K in a gallery), then
// phase 2 (modify-and-test with any strategy of synth.ts, or CMA-ES, (1+λ), annealing) from the
// best mode or from the editor's gait; start / pause / stop, progress with trials/s and ETA, and
// the live score chart. The best gait found can be applied to the editor (undoable).
import type { GaitFile } from '../formats/types.ts';
import type { EvalJob, Metric } from '../search/evaluation.ts';
import type { Evaluator } from '../search/evaluator.ts';
import { generateAndTest } from '../search/generate-and-test.ts';
import { fromGaitFile, makeSpace, toGaitFile, type Timing } from '../search/space.ts';
import { defaultSettings, runStrategy, STRATEGIES, type Strategy, type SynthSettings } from '../search/synth.ts';
import { createWebPool } from '../search/web-pool.ts';
import { compile } from '../sim/index.ts';
import { APP_VERSION } from '../version.ts';
import { download, h } from './dom.ts';
import { Gallery } from './gallery.ts';
import type { AppContext } from './panels.ts';
import { ScoreChart } from './score-chart.ts';
import { TRIAL_SECONDS } from './trial-score.ts';

const STRATEGY_LABELS: Record<Strategy, string> = {
  'fixed-range': 'fixed range (a)', 'fixed-delta': 'fixed delta (b)', 'random-delta': 'random delta (c)',
  anneal: 'simulated annealing', cmaes: 'CMA-ES', 'one-plus-lambda': '(1+λ) batches',
};

function num(label: string, id: string, value: number, min: number, max: number, step = 1, title?: string) {
  const input = h('input', { type: 'number', id, value, min, max, step, title });
  return { input, wrap: h('label', { class: 'field', for: id }, h('span', { text: label }), input) };
}

function choice(label: string, id: string, options: [string, string][], value: string) {
  const input = h('select', { id }, ...options.map(([v, t]) => h('option', { value: v, text: t })));
  input.value = value;
  return { input, wrap: h('label', { class: 'field', for: id }, h('span', { text: label }), input) };
}

/** The panel's settings as plain values (for share links), and a way to set them back. */
export interface OptimiseSettings {
  get(): Record<string, string>;
  set(values: Record<string, unknown>): void;
  onChange(fn: () => void): void;
}

export function initOptimisePanel(root: HTMLElement, ctx: AppContext): OptimiseSettings {
  const cores = navigator.hardwareConcurrency || 2;
  const f = {
    random: num('Random gaits N', 'opt-random', 60, 1, 10000, 1, 'Phase 1: random gaits tried once each'),
    keep: num('Show best K', 'opt-keep', 6, 1, 12),
    from: choice('Improve from', 'opt-from', [['random', 'best random gait'], ['editor', "the editor's gait"]], 'random'),
    strategy: choice('Strategy', 'opt-strategy', STRATEGIES.map((s) => [s, STRATEGY_LABELS[s]]), 'random-delta'),
    trials: num('Trials / run', 'opt-trials', 300, 0, 100000, 10, 'Phase 2: modify-and-test trials per run'),
    changes: num('Changes / trial', 'opt-changes', 1, 1, 20),
    runs: num('Runs', 'opt-runs', 1, 1, 6, 1, 'Independent phase-2 runs from the best distinct modes'),
    seed: num('Seed', 'opt-seed', 1, 0, 2 ** 31, 1),
    states: num('States', 'opt-states', 0, 1, 12, 1, 'Poses in the ring (random phase)'),
    duration: num('State ms', 'opt-duration', 0, 5, 2000, 5),
    timing: choice('Timing', 'opt-timing', [['fixed', 'fixed'], ['period', 'search T'], ['durations', 'search each duration']], 'fixed'),
    interp: choice('Interpolation', 'opt-interp', [['hold', 'hold'], ['linear', 'linear']], 'hold'),
    workers: num('Workers', 'opt-workers', Math.max(1, cores - 1), 1, 32),
    metric: choice('Metric', 'opt-metric', [['distance', 'distance (m)'], ['distance-per-effort', 'distance / effort']], 'distance'),
    trialS: num('Trial length (s)', 'opt-trial-s', TRIAL_SECONDS, 0.1, 60, 0.5),
    fall: choice('Fall guard', 'opt-fall', [['off', 'off'], ['on', 'fail on a fall']], 'off'),
    delta: num('Delta at start', 'opt-delta', 0.5, 0.01, 1, 0.05, 'Step of the delta rules at trial 0, as a fraction of each range'),
    t0: num('Anneal T₀', 'opt-t0', 0.05, 0, 10, 0.01, 'Initial temperature, in score units'),
    schedule: choice('Schedule', 'opt-schedule', [['linear', 'linear'], ['geometric', 'geometric']], 'linear'),
    sigma: num('CMA-ES σ', 'opt-sigma', 0.2, 0.01, 1, 0.05, 'Initial step, fraction of each range'),
    lambda: num('(1+λ) λ', 'opt-lambda', 4, 1, 64, 1),
  };
  const start = h('button', { type: 'button', class: 'primary', 'data-testid': 'optimise-start', text: 'Start' });
  const pause = h('button', { type: 'button', 'data-testid': 'optimise-pause', text: 'Pause', disabled: true });
  const stop = h('button', { type: 'button', 'data-testid': 'optimise-stop', text: 'Stop', disabled: true });
  const apply = h('button', { type: 'button', 'data-testid': 'optimise-apply', text: 'Apply best to editor', disabled: true });
  const bar = h('progress', { max: 1, value: 0, 'aria-label': 'Optimisation progress' });
  const status = h('output', { class: 'status', 'data-testid': 'optimise-status', text: 'Idle.' });
  const galleryEl = h('div', { class: 'gallery', role: 'list', 'aria-label': 'Best random gaits' });
  const chartBox = h('div', { class: 'chart-box' });
  const svgButton = h('button', { type: 'button', text: 'Chart SVG' });
  const pngButton = h('button', { type: 'button', text: 'Chart PNG' });
  const clearButton = h('button', { type: 'button', text: 'Clear chart' });
  const details = h('details', {}, h('summary', { text: 'Search space, trial, optimiser settings and workers' }),
    h('div', { class: 'grid' }, f.states.wrap, f.duration.wrap, f.timing.wrap, f.interp.wrap,
      f.metric.wrap, f.trialS.wrap, f.fall.wrap, f.workers.wrap, f.delta.wrap, f.t0.wrap, f.schedule.wrap, f.sigma.wrap, f.lambda.wrap));
  root.append(
    h('h2', { text: 'Optimise' }),
    h('div', { class: 'grid' }, f.random.wrap, f.keep.wrap, f.from.wrap, f.strategy.wrap, f.trials.wrap, f.changes.wrap, f.runs.wrap, f.seed.wrap),
    details,
    h('div', { class: 'row' }, start, pause, stop, apply),
    h('div', { class: 'progress' }, bar, status),
    galleryEl, h('p', { class: 'hint', text: 'Click a random gait to load it into the editor; “Improve from: the editor’s gait” refines it.' }), chartBox, h('div', { class: 'row' }, svgButton, pngButton, clearButton));

  const chart = new ScoreChart(chartBox);
  const gallery = new Gallery(galleryEl, (gait, i) => ctx.store.edit(`random gait #${i + 1}`, (d) => (d.gait = gait)));
  let best: { gait: GaitFile; score: number } | null = null;
  let abort: AbortController | null = null;
  let paused: { promise: Promise<void>; resume: () => void } | null = null;

  // The space defaults follow the creature (synth.ts: 3 × 120 ms for Luxo, 4 × 80 ms otherwise).
  const syncDefaults = () => {
    const d = defaultSettings(ctx.store.doc.creature);
    f.states.input.value = String(d.space.nState);
    f.duration.input.value = String(d.space.duration * 1000);
  };
  syncDefaults();
  let creatureName = ctx.store.doc.creature.name;
  ctx.store.subscribe((doc) => {
    if (doc.creature.name !== creatureName) { creatureName = doc.creature.name; syncDefaults(); gallery.clear(); }
  });

  const value = (i: { input: HTMLInputElement | HTMLSelectElement }) => Number(i.input.value);
  const setRunning = (on: boolean) => {
    start.disabled = on;
    pause.disabled = !on;
    stop.disabled = !on;
    pause.textContent = 'Pause';
    root.setAttribute('aria-busy', String(on));
  };

  async function run(): Promise<void> {
    const doc = ctx.store.doc;
    const creature = doc.creature;
    const fromEditor = f.from.input.value === 'editor';
    const g = doc.gait;
    const evenly = g.durations.every((d) => Math.abs(d - g.durations[0]) < 1e-12);
    let timing = f.timing.input.value as Timing;
    if (fromEditor && timing === 'fixed' && !evenly) timing = 'durations'; // keep the editor's timing reachable
    const space = fromEditor
      ? { nState: g.poses.length, interpolation: g.interpolation, duration: g.durations.reduce((a, b) => a + b, 0) / g.durations.length, timing,
        ...(g.events ? { transitions: 'events' as const } : {}) } // an event gait is improved as one (docs/events.md)
      : { nState: value(f.states), interpolation: f.interp.input.value as 'hold' | 'linear', duration: value(f.duration) / 1000, timing };
    const s: SynthSettings = defaultSettings(creature, {
      seed: value(f.seed), random: value(f.random), keep: value(f.keep), trials: value(f.trials),
      strategy: f.strategy.input.value as Strategy, changes: value(f.changes), restarts: value(f.runs), space,
      deltaStart: value(f.delta), sigma: value(f.sigma), lambda: value(f.lambda),
      anneal: { t0: value(f.t0), schedule: f.schedule.input.value as 'linear' | 'geometric', tEnd: value(f.t0) / 100 },
      trial: { duration: value(f.trialS), metric: f.metric.input.value as Metric, fallGuard: f.fall.input.value === 'on' },
    });
    chart.setYLabel(s.trial.metric === 'distance' ? `distance in a ${s.trial.duration}-s trial (m)` : `distance / effort in a ${s.trial.duration}-s trial`);
    const unit = s.trial.metric === 'distance' ? ' m' : '';
    const job: EvalJob = { creature, space: s.space, trial: s.trial };
    const sp = makeSpace(compile(creature), s.space);
    const pool = createWebPool(job, value(f.workers));
    const ev: Evaluator = {
      workers: pool.workers,
      async evaluate(xs, o) {
        while (paused) await paused.promise;
        return pool.evaluate(xs, o);
      },
      close: () => pool.close(),
    };
    abort = new AbortController();
    const signal = abort.signal;
    const total = (fromEditor ? 1 : s.random) + s.restarts * s.trials;
    let done = 0;
    let shown = -Infinity; // best score seen, for the status line
    const t0 = performance.now();
    const progress = (phase: string) => {
      bar.value = total ? done / total : 1;
      const secs = (performance.now() - t0) / 1000;
      const rate = done / Math.max(secs, 1e-3);
      const eta = rate > 0 ? (total - done) / rate : Infinity;
      status.value = `${phase}: ${done} / ${total} trials · ${rate.toFixed(0)} trials/s · ETA ${Number.isFinite(eta) ? `${eta.toFixed(0)} s` : '—'}`
        + (Number.isFinite(shown) ? ` · best ${shown.toFixed(3)}${unit}` : '');
    };
    setRunning(true);
    best = null;
    apply.disabled = true;
    try {
      let starts: { x: Float64Array; score: number }[];
      if (fromEditor) {
        const x = fromGaitFile(sp, g);
        const [r] = await ev.evaluate([x], { signal });
        starts = [{ x, score: r.score }];
        done = 1;
      } else {
        progress('random gaits');
        const p1 = await generateAndTest(ev, sp, s.random, Math.max(s.keep, s.restarts), s.seed,
          { signal, onProgress: (d) => { done = d; progress('random gaits'); } });
        if (p1.modes.length === 0) throw new Error(`all ${s.random} random gaits failed; nothing to improve`);
        gallery.show(creature, p1.modes.slice(0, s.keep).map((m) => ({ gait: toGaitFile(sp, creature.name, m.x), score: m.score })), unit);
        starts = p1.modes;
      }
      // Until phase 2 ends, "best" is where it started: a stopped run's improvements are not kept.
      best = { gait: toGaitFile(sp, creature.name, starts[0].x), score: starts[0].score };
      shown = Math.max(shown, starts[0].score);
      apply.disabled = false;
      const results = await Promise.all(Array.from({ length: s.restarts }, (_, r) => {
        const from = starts[Math.min(r, starts.length - 1)];
        const series = chart.addRun(`${STRATEGY_LABELS[s.strategy]}, seed ${s.seed}${s.restarts > 1 ? `, run ${r + 1}` : ''}`);
        return runStrategy(ev, sp, from, s, r, (_t, rec) => {
          done++;
          chart.push(series, rec.score, rec.best);
          if (rec.best > shown) shown = rec.best;
          progress('modify-and-test');
        }, signal);
      }));
      let top = results[0];
      for (const r of results) if (r.best.score > top.best.score) top = r;
      best = {
        score: top.best.score,
        gait: toGaitFile(sp, creature.name, top.best.x, { provenance: { metric: s.trial.metric, score: top.best.score, seed: s.seed,
          appVersion: APP_VERSION, createdBy: 'windup app', settings: JSON.parse(JSON.stringify({ ...s, seed: undefined })) } }),
      };
      progress('done');
    } catch (e) {
      if ((e as Error).name === 'AbortError') status.value = `Stopped after ${done} trials.` + (best ? ` "Apply best" gives the gait it started from (${best.score.toFixed(3)}${unit}).` : '');
      else { status.value = 'Failed.'; ctx.errors.show('optimise', (e as Error).message); }
    } finally {
      paused?.resume();
      paused = null;
      abort = null;
      await pool.close();
      setRunning(false);
    }
  }

  start.addEventListener('click', () => { ctx.errors.clear('optimise'); void run(); });
  stop.addEventListener('click', () => abort?.abort());
  pause.addEventListener('click', () => {
    if (paused) { paused.resume(); paused = null; pause.textContent = 'Pause'; return; }
    let resume = () => {};
    const promise = new Promise<void>((r) => (resume = r));
    paused = { promise, resume };
    pause.textContent = 'Resume';
  });
  apply.addEventListener('click', () => {
    if (best) ctx.store.edit(`optimised gait (score ${best.score.toFixed(3)})`, (d) => (d.gait = structuredClone(best!.gait)));
  });
  svgButton.addEventListener('click', () => download('windup-scores.svg', chart.toSvgText(), 'image/svg+xml'));
  pngButton.addEventListener('click', async () => download('windup-scores.png', await chart.toPng()));
  clearButton.addEventListener('click', () => chart.clear());

  const inputs = Object.values(f).map((x) => x.input);
  return {
    get: () => Object.fromEntries(inputs.map((i) => [i.id.replace(/^opt-/, ''), i.value])),
    set(values) {
      for (const i of inputs) {
        const v = values[i.id.replace(/^opt-/, '')];
        if (typeof v === 'string' || typeof v === 'number') i.value = String(v);
      }
    },
    onChange: (fn) => root.addEventListener('change', fn),
  };
}
