// The optimiser's settings form: every field the app offers, and how the fields become the
// SynthSettings of src/search/synth.ts, as the CLI's options: the objective (ensemble of M, racing,
// or the paper's single trial), require robust, the guards. A new setting is one line in the
// fields (its input) plus one line in `synthSettings` (where it goes); the form, share links and
// autosave pick it up from the fields, and `setFields` checks values coming back against limits.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { DEFAULT_ENSEMBLE, MAX_MEMBERS, type Metric, type TrialSettings } from '../../search/evaluation.ts';
import type { Timing } from '../../search/space.ts';
import { defaultSettings, STRATEGIES, type Strategy, type SynthSettings } from '../../search/synth.ts';
import { MAX_WORKERS } from '../../limits.ts';
import { h } from '../app/dom.ts';
import { TRIAL_SECONDS } from '../score/trial-score.ts';

export const STRATEGY_LABELS: Record<Strategy, string> = {
  'fixed-range': 'fixed range (a)', 'fixed-delta': 'fixed delta (b)', 'random-delta': 'random delta (c)',
  anneal: 'simulated annealing', cmaes: 'CMA-ES', 'one-plus-lambda': '(1+λ) batches',
};

type Input = HTMLInputElement | HTMLSelectElement;
export interface Field { input: Input; wrap: HTMLLabelElement; label: string; main: boolean; whole?: boolean }

function num(label: string, id: string, value: number, min: number, max: number, step = 1, title?: string, main = false): Field {
  const input = h('input', { type: 'number', id, value, min, max, step, title });
  return { input, label, main, wrap: h('label', { class: 'field', for: id, title }, h('span', { text: label }), input) };
}

/** A count (gaits, trials, members, workers, a seed): refused unless whole, never silently rounded. */
function count(...args: Parameters<typeof num>): Field {
  return { ...num(...args), whole: true };
}

// `wide`: two grid columns, so that a long option ("random delta (c)") is not cut off.
function choice(label: string, id: string, options: [string, string][], value: string, title?: string, main = false, wide = false): Field {
  const input = h('select', { id, title }, ...options.map(([v, t]) => h('option', { value: v, text: t })));
  input.value = value;
  return { input, label, main, wrap: h('label', { class: wide ? 'field wide' : 'field', for: id, title }, h('span', { text: label }), input) };
}

export function makeFields(cores: number) {
  return {
    // Shown at the top of the panel (main = true).
    random: count('Random gaits N', 'opt-random', 60, 1, 10000, 1, 'Phase 1: random gaits tried once each', true),
    keep: count('Show best K', 'opt-keep', 6, 1, 12, 1, 'Distinct random gaits shown in the gallery', true),
    from: choice('Improve from', 'opt-from', [['random', 'best random gait'], ['editor', "the editor's gait"]], 'random', undefined, true, true),
    strategy: choice('Strategy', 'opt-strategy', STRATEGIES.map((s) => [s, STRATEGY_LABELS[s]]), 'random-delta', undefined, true, true),
    trials: count('Trials / run', 'opt-trials', 300, 0, 100000, 10, 'Phase 2: modify-and-test trials per run', true),
    changes: count('Changes / trial', 'opt-changes', 1, 1, 20, 1, undefined, true),
    runs: count('Runs', 'opt-runs', 1, 1, 6, 1, 'Independent phase-2 runs from the best distinct modes', true),
    seed: count('Seed', 'opt-seed', 1, 0, 2 ** 31, 1, undefined, true),
    // Under "Search space, trial, optimiser settings and workers".
    states: count('States', 'opt-states', 0, 1, 12, 1, 'Poses in the ring (random phase)'),
    duration: num('State ms', 'opt-duration', 0, 5, 2000, 5),
    timing: choice('Timing', 'opt-timing', [['fixed', 'fixed'], ['period', 'search T'], ['durations', 'search each duration']], 'fixed', undefined, false, true),
    interp: choice('Interpolation', 'opt-interp', [['hold', 'hold'], ['linear', 'linear']], 'hold'),
    metric: choice('Metric', 'opt-metric', [['distance', 'distance (m)'], ['distance-per-effort', 'distance / effort']], 'distance', undefined, false, true),
    trialS: num('Trial length (s)', 'opt-trial-s', TRIAL_SECONDS, 0.1, 60, 0.5),
    fall: choice('Fall guard', 'opt-fall', [['off', 'off'], ['on', 'fail on a fall']], 'off', 'A trial fails when a fragile link touches the ground (CLI --fall-guard)'),
    maxTurn: num('Max turn (deg)', 'opt-max-turn', 0, 0, 3600, 5, 'A trial fails when the body turns further than this; 0 = no limit (CLI --max-turn)'),
    objective: choice('Objective', 'opt-objective', [['ensemble', 'ensemble mean'], ['periodic', 'periodic ensemble'], ['single', 'single trial (paper)']], 'ensemble',
      'Ensemble: each gait scores the mean over M perturbed starts, odd members at dt/2.5 (CLI default); periodic: the same, each distance weighted by how well the last three cycles repeat (CLI --objective periodic); single: one nominal trial (CLI --objective single)', false, true),
    members: count('Ensemble M', 'opt-members', DEFAULT_ENSEMBLE.members, 1, MAX_MEMBERS, 1, 'Perturbed starts in the ensemble mean, ±0.5° per joint, ±0.01 m/s (CLI --ensemble M)'),
    race: choice('Racing', 'opt-race', [['on', 'on'], ['off', 'off']], DEFAULT_ENSEMBLE.race ? 'on' : 'off',
      'Stop scoring a candidate once it cannot beat the incumbent; never changes which gaits are accepted by much, saves trials (CLI --no-race)'),
    require: choice('Require robust', 'opt-require', [['off', 'off'], ['on', 'best robust finalist']], 'off',
      'After the search, check the best distinct finalists in order and return the first robust one, or say none was (CLI --require robust)', false, true),
    // Never more Web Workers than the machine has cores (nor MAX_WORKERS): a link cannot start hundreds.
    workers: count('Workers', 'opt-workers', Math.max(1, Math.min(cores, MAX_WORKERS) - 1), 1, Math.max(1, Math.min(cores, MAX_WORKERS)), 1,
      'Web Workers for the search (at most the cores of this machine); the default leaves one core for the page'),
    delta: num('Delta at start', 'opt-delta', 0.5, 0.01, 1, 0.05, 'Step of the delta rules at trial 0, as a fraction of each range'),
    t0: num('Anneal T₀', 'opt-t0', 0.05, 0, 10, 0.01, 'Initial temperature, in score units'),
    schedule: choice('Schedule', 'opt-schedule', [['linear', 'linear'], ['geometric', 'geometric']], 'linear'),
    sigma: num('CMA-ES σ', 'opt-sigma', 0.2, 0.01, 1, 0.05, 'Initial step, fraction of each range'),
    lambda: count('(1+λ) λ', 'opt-lambda', 4, 1, 64, 1),
  } satisfies Record<string, Field>;
}
export type Fields = ReturnType<typeof makeFields>;

/** A clear one-line error naming the field, or the number. */
function read(f: Field): number {
  const v = Number(f.input.value);
  const { min, max } = f.input as HTMLInputElement;
  if (f.input.value.trim() === '' || !Number.isFinite(v)) throw new Error(`${f.label}: must be a number`);
  if (f.whole && !Number.isInteger(v)) throw new Error(`${f.label}: must be a whole number (got ${v})`);
  if (min !== '' && v < Number(min)) throw new Error(`${f.label}: must be at least ${min} (got ${v})`);
  if (max !== '' && v > Number(max)) throw new Error(`${f.label}: must be at most ${max} (got ${v})`);
  return v;
}

/** The trial every candidate runs: the metric and the CLI's trial options. */
function trialSettings(f: Fields, seed: number): TrialSettings {
  const maxTurn = read(f.maxTurn), members = read(f.members);
  return {
    duration: read(f.trialS), metric: f.metric.input.value as Metric, fallGuard: f.fall.input.value === 'on',
    ...(maxTurn > 0 ? { maxRootTurnDeg: maxTurn } : {}),
    ...(f.objective.input.value !== 'single' ? { ensemble: { ...DEFAULT_ENSEMBLE, members, race: f.race.input.value === 'on', seed } } : {}),
    ...(f.objective.input.value === 'periodic' ? { periodic: true } : {}),
  };
}

/** The search's settings from the form and the editor's document; throws naming a bad field. */
export function synthSettings(f: Fields, creature: CreatureFile, g: GaitFile): SynthSettings {
  const fromEditor = f.from.input.value === 'editor';
  const evenly = g.durations.every((d) => Math.abs(d - g.durations[0]) < 1e-12);
  let timing = f.timing.input.value as Timing;
  if (fromEditor && timing === 'fixed' && !evenly) timing = 'durations'; // keep the editor's timing reachable
  const space = fromEditor
    ? { nState: g.poses.length, interpolation: g.interpolation, duration: g.durations.reduce((a, b) => a + b, 0) / g.durations.length, timing,
        ...(g.events ? { transitions: 'events' as const } : {}) } // an event gait is improved as one (docs/events.md)
    : { nState: Math.round(read(f.states)), interpolation: f.interp.input.value as 'hold' | 'linear', duration: read(f.duration) / 1000, timing };
  const seed = read(f.seed);
  return defaultSettings(creature, {
    seed, random: fromEditor ? 0 : Math.round(read(f.random)), keep: Math.round(read(f.keep)), trials: Math.round(read(f.trials)),
    strategy: f.strategy.input.value as Strategy, changes: Math.round(read(f.changes)), restarts: Math.round(read(f.runs)), space,
    deltaStart: read(f.delta), sigma: read(f.sigma), lambda: Math.round(read(f.lambda)),
    anneal: { t0: read(f.t0), schedule: f.schedule.input.value as 'linear' | 'geometric', tEnd: read(f.t0) / 100 },
    trial: trialSettings(f, seed),
  });
}

/** Whether the search must return a robust gait (the finalists' re-check, CLI --require robust). */
export const requireRobust = (f: Fields) => f.require.input.value === 'on';

/**
 * Sets the fields from a share link or the autosave, each checked against its limits (a number in
 * its range, a select's own options); returns one message per value refused (the field keeps its
 * value). An old link's "robust: N" (the legacy perturbed starts) becomes the ensemble of N.
 */
export function setFields(f: Fields, values: Record<string, unknown>): string[] {
  const v = { ...values };
  if (v.robust !== undefined && v.members === undefined && v.objective === undefined) {
    const n = Number(v.robust);
    if (Number.isFinite(n) && n > 1) { v.members = n; v.objective = 'ensemble'; }
  }
  const bad: string[] = [];
  for (const field of Object.values(f) as Field[]) {
    const x = v[field.input.id.replace(/^opt-/, '')];
    if (typeof x !== 'string' && typeof x !== 'number') continue;
    const text = String(x);
    if (field.input instanceof HTMLSelectElement) {
      if ([...field.input.options].some((o) => o.value === text)) field.input.value = text;
      else bad.push(`${field.label}: no option "${text.slice(0, 40)}"`);
      continue;
    }
    const n = Number(text), { min, max } = field.input;
    if (text.trim() === '' || !Number.isFinite(n)) bad.push(`${field.label}: must be a number (got "${text.slice(0, 40)}")`);
    else if (field.whole && !Number.isInteger(n)) bad.push(`${field.label}: must be a whole number (got ${n})`);
    else if (field.input.id === 'opt-workers' && n > Number(max)) {
      // Workers never change results, so too many is clamped (with a note), not refused.
      field.input.value = max;
      bad.push(`${field.label}: ${n} is more than this machine allows; using ${max}`);
    }
    else if ((min !== '' && n < Number(min)) || (max !== '' && n > Number(max))) bad.push(`${field.label}: must be in ${min}–${max} (got ${n})`);
    else field.input.value = text;
  }
  return bad;
}

/** Workers for the pool (read separately: not a search setting, results never depend on it). */
export const workerCount = (f: Fields) => Math.round(read(f.workers));
