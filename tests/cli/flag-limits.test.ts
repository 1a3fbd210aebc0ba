// Every numeric flag has a bound (src/limits.ts) and is refused at once with one line naming it:
// tiny time steps and durations that would hang a command, a trial over MAX_TRIAL_STEPS, and more
// workers than the machine has cores.
import { availableParallelism } from 'node:os';
import { describe, expect, it } from 'vitest';
import { workersFlag } from '../../src/cli/args.ts';
import { MAX_TRIAL_STEPS } from '../../src/limits.ts';
import { expectUserError, HOP, LUXO, windup } from './in-process.ts';

const FILES = ['--creature', LUXO, '--gait', HOP];
const OUT = ['--out', '/nonexistent-never-written'];

/** Each command with the flags it needs to get as far as the flag under test. */
const COMMANDS: Record<string, string[]> = {
  simulate: ['simulate', ...FILES],
  synth: ['synth', '--creature', LUXO],
  trust: ['trust', ...FILES],
  sweep: ['sweep', ...FILES, '--param', 'period', '--from', '0.3', '--to', '0.4', ...OUT],
  phase: ['phase', ...FILES, ...OUT],
  period: ['period', ...FILES, ...OUT],
  bifurcation: ['bifurcation', ...FILES, '--param', 'period', '--from', '0.3', '--to', '0.4', ...OUT],
  experiment: ['experiment', 'fig6', ...OUT],
};

describe('time steps and durations', () => {
  for (const [name, argv] of Object.entries(COMMANDS)) {
    it(`${name}: --dt 1e-12 and 5e-324 refused`, async () => {
      expectUserError(await windup(...argv, '--dt', '1e-12'), '--dt: must be a number in [0.000001, 0.01] (got 1e-12)');
      expectUserError(await windup(...argv, '--dt', '5e-324'), '--dt: must be a number in [0.000001, 0.01] (got 5e-324)');
    });
  }

  for (const [name, flag] of [['simulate', 'duration'], ['trust', 'duration'], ['sweep', 'duration'], ['phase', 'duration'], ['synth', 'trial-duration'], ['synth', 'duration-per-pose']]) {
    it(`${name}: --${flag} 1e-12 refused`, async () => {
      const r = await windup(...COMMANDS[name], `--${flag}`, '1e-12');
      expectUserError(r, `--${flag}: must be a number in [0.0001, `);
    });
  }

  it('a trial over the step ceiling is refused up front, naming the flags', async () => {
    const r = await windup(...COMMANDS.simulate, '--duration', '3600', '--dt', '0.00001');
    expectUserError(r, `--duration with --dt: 3600 s at dt 0.00001 s is 3.60e+8 steps; at most ${MAX_TRIAL_STEPS} per trial`);
    // The creature's own dt (1e-4 s) names it: 3600 s is 3.6e7 steps.
    expectUserError(await windup(...COMMANDS.simulate, '--duration', '3600'), "--duration (with the creature's dt)");
    // synth's verdict re-runs at dt/4: a trial that fits at dt can be too long there.
    expectUserError(await windup(...COMMANDS.synth, '--trial-duration', '1000', '--dt', '0.0001'), 'at dt/4');
    expectUserError(await windup(...COMMANDS.synth, '--dt', '0.000002'), "the trust verdict's 60-s section");
    expectUserError(await windup(...COMMANDS.synth, '--duration-per-pose', '0.001', '--dt', '0.002'), '--duration-per-pose: 0.001 s is shorter than one time step');
    expectUserError(await windup(...COMMANDS.trust, '--duration', '60', '--dt', '0.00001'), '--duration with --dt');
    expectUserError(await windup(...COMMANDS.period, '--cycles', '10000', '--dt', '0.00001'), '--cycles with --dt');
    expectUserError(await windup(...COMMANDS.phase, '--duration', '3600', '--every', '1'), "--duration (with the creature's dt): 3600 s");
  });

  it('too many trace rows or chart samples are refused before the run', async () => {
    expectUserError(await windup(...COMMANDS.phase, '--duration', '1000', '--every', '1'), 'samples is more than 1000000');
    expectUserError(await windup(...COMMANDS.bifurcation, '--steps', '10000', '--cycles', '1000'), 'samples is more than 1000000');
  });
});

describe('counts', () => {
  it('ceilings on steps, cycles, runs, trials, seeds and poses', async () => {
    expectUserError(await windup(...COMMANDS.sweep, '--steps', '1000000000'), '--steps: must be an integer in 1–10000');
    expectUserError(await windup(...COMMANDS.period, '--cycles', '1000000000'), '--cycles: must be an integer in 2–10000');
    expectUserError(await windup(...COMMANDS.experiment, '--runs', '1000000'), '--runs: must be an integer in 1–1000');
    expectUserError(await windup(...COMMANDS.experiment, '--trials', '1e9'), '--trials: must be an integer in 1–1000000');
    expectUserError(await windup(...COMMANDS.synth, '--random', '1000000000'), '--random: must be at most 1000000');
    expectUserError(await windup(...COMMANDS.synth, '--seed', '99999999999'), '--seed: must be at most 4294967295');
    expectUserError(await windup(...COMMANDS.synth, '--poses', '100000'), '--poses: must be at most 256');
    expectUserError(await windup(...COMMANDS.simulate, '--trace-every', '1e9'), '--trace-every: must be an integer in 1–20000000');
  });
});

describe('--workers', () => {
  const cores = Math.min(64, availableParallelism());
  const message = `--workers: 1000 is more than this machine's ${cores} core${cores === 1 ? '' : 's'}; use 0–${cores}`;
  const withWorkers = { synth: COMMANDS.synth, trust: COMMANDS.trust, sweep: COMMANDS.sweep, bifurcation: COMMANDS.bifurcation,
    experiment: COMMANDS.experiment, transitions: ['experiment', 'transitions', '--out', '/nonexistent-never-written'] };

  for (const [name, argv] of Object.entries(withWorkers)) {
    it(`${name}: --workers 1000 refused with the machine's core count`, async () => {
      expectUserError(await windup(...argv, '--workers', '1000'), message);
      expectUserError(await windup(...argv, '--workers', '-1'), `--workers: must be an integer in 0–${cores} (got -1)`);
    });
  }

  it('one parser: 0 … the cores are accepted, anything else refused', () => {
    expect(workersFlag('0', 2)).toBe(0);
    expect(workersFlag('2', 2)).toBe(2);
    expect(() => workersFlag('3', 2)).toThrow("--workers: 3 is more than this machine's 2 cores; use 0–2");
    expect(() => workersFlag('1.5', 2)).toThrow('--workers: must be an integer in 0–2 (got 1.5)');
    expect(() => workersFlag('many', 2)).toThrow('--workers: must be an integer');
  });
});
