// Issue 9: the simulator never hangs and never reports a wrong number as success, even when it is
// called with input no validator has seen (searches, sweeps, code): trials it cannot run fail at
// once with the reason, the controller's loop is bounded, an overflowed sum fails the trial. And
// names are data: a creature whose joints are called `__proto__` and `constructor` simulates
// exactly like the same creature with ordinary names.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseCreature, parseCreatureText, parseGaitText, type CreatureFile } from '../../src/formats/index.ts';
import { MAX_STATES_PER_STEP, MAX_TRIAL_SECONDS, MAX_TRIAL_STEPS, MIN_DT } from '../../src/limits.ts';
import { compile, compileGait, createState, makeController, runTrial, step } from '../../src/sim/index.ts';
import { hostileNames } from '../formats/hostile-names.ts';

const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');
function ok<T>(r: { ok: true; value: T } | { ok: false; errors: string[] }): T {
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.value;
}
const LUXO = ok(parseCreatureText(read('creatures/luxo.json')));
const HOP = ok(parseGaitText(read('gaits/luxo-hop.json'), LUXO));
const model = compile(LUXO);
const hop = compileGait(model, HOP);

describe('trials that cannot be run fail at once, with the reason', () => {
  it('a time step below MIN_DT, zero, negative or not a number', () => {
    for (const dt of [1e-12, 5e-324, 0, -1e-4, NaN, Infinity, MIN_DT / 2]) {
      const r = runTrial(model, hop, { dt });
      expect(r).toMatchObject({ failed: true, fell: false, steps: 0, distance: 0, effort: 0 });
      expect(r.reason).toMatch(/^cannot run: time step/);
      expect(r.work).toEqual(new Array(model.nBody).fill(0));
    }
    expect(runTrial(model, hop, { dt: MIN_DT, duration: 0.001 }).failed).toBe(false);
  });

  it('more than MAX_TRIAL_STEPS steps, or a duration that is not a number ≥ 0', () => {
    const r = runTrial(model, hop, { duration: 3600, dt: 1e-4 }); // 36 M steps
    expect(r).toMatchObject({ failed: true, steps: 0 });
    expect(r.reason).toBe(`cannot run: 3600 s at a step of 0.0001 s is 36000000 steps (at most ${MAX_TRIAL_STEPS})`);
    for (const duration of [NaN, -1, Infinity]) expect(runTrial(model, hop, { duration }).reason).toMatch(/^cannot run: duration/);
    expect(runTrial(model, hop, { duration: MAX_TRIAL_SECONDS + 1, dt: 0.01 }).reason).toBe(`cannot run: duration ${MAX_TRIAL_SECONDS + 1} s (at most ${MAX_TRIAL_SECONDS} s)`);
    expect(runTrial(model, hop, { duration: 0 })).toMatchObject({ failed: false, steps: 0 });
  });

  it('a controller state whose duration is zero, negative or not a number', () => {
    for (const bad of [0, -0.1, NaN, Infinity]) {
      const ctrl = makeController(model, hop.poses, Float64Array.from([0.12, bad, 0.12]), false);
      const r = runTrial(model, ctrl);
      expect(r).toMatchObject({ failed: true, steps: 0, reason: `cannot run: state 1 has duration ${bad} s` });
    }
  });
});

describe('the controller loop is bounded', () => {
  it('states far shorter than a step (unvalidated) fail the trial instead of spinning', () => {
    const ctrl = makeController(model, hop.poses, Float64Array.from([1e-300, 1e-300, 1e-300]), false);
    const r = runTrial(model, ctrl);
    expect(r.failed).toBe(true);
    expect(r.reason).toMatch(new RegExp(`^controller: states far shorter than the time step \\(over ${MAX_STATES_PER_STEP} in one step\\)`));
    expect(r.steps).toBe(16); // the first check
  });

  it('a zero-duration ring stepped directly (the app\'s Play) returns, and says so', () => {
    const ctrl = makeController(model, hop.poses, new Float64Array(3), false);
    const s = createState(model);
    for (let k = 0; k < 10; k++) step(model, s, ctrl);
    expect(s.ctrlOverrun).toBe(10);
    expect(s.steps).toBe(10);
  });

  it('states at least a step long never reach the bound (the shipped gait)', () => {
    const s = createState(model);
    for (let k = 0; k < 5000; k++) step(model, s, hop);
    expect(s.ctrlOverrun).toBe(0);
    expect(s.ctrlCycles).toBeGreaterThan(0);
  });
});

describe('no wrong number is reported as success', () => {
  it('an effort that overflows to Infinity while the state stays finite fails the trial', () => {
    // A valid file: Luxo with absurd gains (kp = kd = 1e200; the format has no ceiling on them).
    // The implicit PD keeps the motion finite, but τ² overflows: before, failed: false.
    const c: CreatureFile = structuredClone(LUXO);
    for (const j of c.joints) j.actuator = { ...j.actuator!, kp: 1e200, kd: 1e200 };
    const m = compile(ok(parseCreature(c)));
    const r = runTrial(m, compileGait(m, HOP));
    expect(r.effort).toBe(Infinity);
    expect(Number.isFinite(r.distance)).toBe(true);
    expect(r.steps).toBe(40_000); // ran to the end: nothing else was wrong
    expect(r.failed).toBe(true);
    expect(r.fell).toBe(false);
    expect(r.reason).toMatch(/^overflow: /);
  });

  it('a shipped gait still succeeds with finite totals', () => {
    const r = runTrial(model, hop);
    expect(r.failed).toBe(false);
    expect(Number.isFinite(r.effort) && r.work.every(Number.isFinite)).toBe(true);
  });
});

describe('names are data in the simulator', () => {
  const { creatureText, gaitText } = hostileNames();
  const c = ok(parseCreatureText(creatureText));
  const m = compile(c);

  it('initial angles of joints called __proto__ and constructor are read, not Object.prototype\'s', () => {
    expect(m.jointNames).toEqual(['', '__proto__', 'constructor']);
    expect(Array.from(m.q0)).toEqual(Array.from(model.q0));
    expect(m.q0.every(Number.isFinite)).toBe(true);
    // Without initial angles: 0 (not NaN from Object.prototype.constructor).
    const none = compile({ ...c, initial: { ...c.initial, jointDeg: {} } });
    expect(Array.from(none.q0.slice(3))).toEqual([0, 0]);
  });

  it('simulate bit for bit like the same creature with ordinary names, per-joint work included', () => {
    const g = ok(parseGaitText(gaitText, c));
    const r = runTrial(m, compileGait(m, g));
    const plain = runTrial(model, hop);
    expect(r.failed).toBe(false);
    expect(r).toEqual(plain);
    expect(m.jointBody.get('__proto__')).toBe(model.jointBody.get('A1'));
    expect(r.work[m.jointBody.get('constructor')!]).toBe(plain.work[model.jointBody.get('A2')!]);
    expect(r.work.every((w) => w > 0 || w === 0)).toBe(true);
  });

  it('compileGait refuses a pose without an angle for a joint (no prototype lookup)', () => {
    const g = ok(parseGaitText(gaitText, c));
    const missing = { ...g, poses: g.poses.map((p) => ({ __proto__x: 1, ...Object.fromEntries(Object.entries(p).filter(([k]) => k !== 'constructor')) })) };
    expect(() => compileGait(m, missing)).toThrow('compileGait: poses[0] has no angle for joint "constructor"');
  });
});
