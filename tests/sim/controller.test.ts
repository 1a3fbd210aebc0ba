import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { compile, compileGait, copyState, createState, forward, hashState, integrate, runTrial, step, type Controller, type State } from '../../src/sim/index.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';

const DEG = Math.PI / 180;
const luxo = compile(JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8')) as CreatureFile);
const gait = (interpolation: 'hold' | 'linear'): GaitFile => ({
  format: 'windup-gait/1', creature: 'Luxo', interpolation,
  poses: [{ A1: 110, A2: -60 }, { A1: 130, A2: -150 }, { A1: 120, A2: -100 }],
  durations: [0.1, 0.05, 0.2],
});
const a1 = luxo.jointBody.get('A1')!, a2 = luxo.jointBody.get('A2')!;

function targetsAt(g: GaitFile, t: number): [number, number, number] {
  const ctrl = compileGait(luxo, g);
  const s = createState(luxo);
  const n = Math.round(t / luxo.dt);
  for (let i = 0; i < n; i++) step(luxo, s, ctrl);
  step(luxo, s, ctrl); // the forward stage of this step writes the targets for time t
  return [s.target[a1] / DEG, s.target[a2] / DEG, n];
}

describe('cyclic pose control graph', () => {
  it('hold keeps each pose for its state’s duration and wraps round the ring', () => {
    expect(targetsAt(gait('hold'), 0.0).slice(0, 2)).toEqual([110, -60].map((v) => expect.closeTo(v, 9)));
    expect(targetsAt(gait('hold'), 0.0999).slice(0, 2)).toEqual([110, -60].map((v) => expect.closeTo(v, 9)));
    expect(targetsAt(gait('hold'), 0.1).slice(0, 2)).toEqual([130, -150].map((v) => expect.closeTo(v, 9)));
    expect(targetsAt(gait('hold'), 0.16).slice(0, 2)).toEqual([120, -100].map((v) => expect.closeTo(v, 9)));
    expect(targetsAt(gait('hold'), 0.36).slice(0, 2)).toEqual([110, -60].map((v) => expect.closeTo(v, 9)));
  });

  it('linear moves from pose k towards pose k+1 over state k, and from the last back to the first', () => {
    const [m1, m2] = targetsAt(gait('linear'), 0.05); // halfway through state 0
    expect(m1).toBeCloseTo(120, 9);
    expect(m2).toBeCloseTo(-105, 9);
    const [w1, w2] = targetsAt(gait('linear'), 0.15 + 0.05); // a quarter into state 2
    expect(w1).toBeCloseTo(120 - 10 * 0.25, 9);
    expect(w2).toBeCloseTo(-100 + 40 * 0.25, 9);
  });

  it('after whole cycles the controller is back in state 0 with no drift', () => {
    const ctrl = compileGait(luxo, gait('hold'));
    const s = createState(luxo);
    for (let i = 0; i < 100 * 3500; i++) step(luxo, s, ctrl); // 100 cycles of 0.35 s
    expect(s.ctrlIndex).toBe(0);
    expect(Math.abs(s.ctrlTime)).toBeLessThan(1e-9);
  });
});

// Sensor-driven transitions (issue 8 item 3). The physics below is whatever the simulator does
// today: each check compares the controller with the contacts of the same run, not with figures.
describe('event transitions', () => {
  const luxoFile = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8')) as CreatureFile;
  const hop = JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8')) as GaitFile;
  const base0 = 0; // model contact index of the base's first contact (the root link comes first)

  /** Steps a gait and records, per step, the state after the step and the base contacts' flags. */
  function trace(g: GaitFile, n: number) {
    const ctrl = compileGait(luxo, g);
    const s = createState(luxo);
    const index: number[] = [], on0: number[] = [], on1: number[] = [];
    for (let i = 0; i < n; i++) {
      step(luxo, s, ctrl);
      index.push(s.ctrlIndex);
      on0.push(s.contactOn[base0]);
      on1.push(s.contactOn[base0 + 1]);
    }
    return { index, on0, on1, s };
  }
  const withEvents = (events: GaitFile['events']): GaitFile => ({ ...hop, format: 'windup-gait/2', events });

  it('a state ending on touchdown switches in exactly the step its contact touches, after the state was entered', () => {
    // State 1 (the crouch) ends when the base's first contact touches down, timeout 0.3 s.
    const g = withEvents([null, { on: 'touchdown', link: 'base', contact: 0 }, null]);
    g.durations = [0.12, 0.3, 0.12];
    const { index, on0 } = trace(g, 8000);
    let checked = 0;
    for (let n = 1; n < index.length; n++) {
      if (!(index[n - 1] === 0 && index[n] === 1)) continue;
      // State 1 entered at step n: the first later off→on edge of contact 0 (or the timeout) ends it.
      let edge = -1;
      for (let j = n + 1; j < index.length && j <= n + 3000; j++) if (on0[j - 1] === 0 && on0[j] === 1) { edge = j; break; }
      const leave = index.indexOf(2, n);
      expect(edge).toBeGreaterThan(n);
      expect(leave).toBe(edge);
      checked++;
    }
    expect(checked).toBeGreaterThanOrEqual(2);
  });

  it('a lift-off of any contact of a link ends the state at the first edge of either', () => {
    const g = withEvents([{ on: 'liftoff', link: 'base' }, null, null]);
    const { index, on0, on1 } = trace(g, 6000);
    let checked = 0;
    for (let n = 1; n < index.length; n++) {
      if (!(index[n - 1] === 2 && index[n] === 0)) continue;
      let edge = -1;
      for (let j = n + 1; j < index.length && j <= n + 1200; j++)
        if ((on0[j - 1] === 1 && on0[j] === 0) || (on1[j - 1] === 1 && on1[j] === 0)) { edge = j; break; }
      if (edge < 0) continue; // the timeout ended it; checked by the next test
      expect(index.indexOf(1, n)).toBe(edge);
      checked++;
    }
    expect(checked).toBeGreaterThanOrEqual(1);
  });

  it('the timeout fires when no event comes: an event that never happens gives the timed gait bit for bit', () => {
    // The upper arm's tip (fragile) never touches the ground in this hop.
    const never = withEvents([{ on: 'touchdown', link: 'upper' }, { on: 'touchdown', link: 'upper' }, null]);
    const a = trace(never, 40000), b = trace(hop, 40000);
    expect(a.on0.includes(1)).toBe(true);
    expect(a.index).toEqual(b.index);
    expect(hashState(a.s)).toBe(hashState(b.s));
    const none = withEvents([null, null, null]);
    expect(hashState(trace(none, 40000).s)).toBe(hashState(b.s));
  });

  it('is deterministic, and a copied state continues exactly as the original', () => {
    const g = withEvents([{ on: 'liftoff', link: 'base' }, { on: 'touchdown', link: 'base', contact: 1 }, null]);
    const ctrl = compileGait(luxo, g);
    const r1 = runTrial(luxo, ctrl), r2 = runTrial(luxo, compileGait(luxo, g));
    expect(r1).toEqual(r2);
    const s = createState(luxo), t = createState(luxo);
    for (let i = 0; i < 12345; i++) step(luxo, s, ctrl);
    copyState(s, t);
    for (let i = 0; i < 20000; i++) { step(luxo, s, ctrl); step(luxo, t, ctrl); }
    expect(hashState(t)).toBe(hashState(s));
    expect(t.ctrlIndex).toBe(s.ctrlIndex);
  });

  it('timed gaits are bit-identical to the controller before events (its clock re-implemented here)', () => {
    // The timed controller as it was before event transitions: stepping with it must give the same
    // 4-s trial, bit for bit, as the current controller (same physics, same commit).
    function oldAdvance(s: State, ctrl: Controller, dt: number): void {
      let t = s.ctrlTime + dt;
      let k = s.ctrlIndex;
      while (t >= ctrl.durations[k] - dt * 1e-6) {
        t -= ctrl.durations[k];
        k = k + 1 === ctrl.nState ? 0 : k + 1;
        if (t < 0) t = 0;
      }
      s.ctrlTime = t;
      s.ctrlIndex = k;
    }
    for (const [creature, gaitName] of [['luxo', 'luxo-hop'], ['bounder', 'bounder-bound'], ['cheetah', 'cheetah-calm-synth']]) { // timed gaits (cheetah-bound is event-driven)
      const m = compile(JSON.parse(readFileSync(`public/creatures/${creature}.json`, 'utf8')) as CreatureFile);
      const ctrl = compileGait(m, JSON.parse(readFileSync(`public/gaits/${gaitName}.json`, 'utf8')) as GaitFile);
      const a = createState(m), b = createState(m);
      const n = Math.round(4 / m.dt);
      for (let i = 0; i < n; i++) {
        step(m, a, ctrl);
        forward(m, b, ctrl, m.dt);
        integrate(m, b, null, m.dt);
        oldAdvance(b, ctrl, m.dt);
      }
      expect(hashState(a), gaitName).toBe(hashState(b));
    }
  });

  it('refuses an event naming a link without contacts or a contact the link lacks', () => {
    const c = structuredClone(luxoFile);
    const m = compile(c);
    expect(() => compileGait(m, withEvents([{ on: 'touchdown', link: 'nope' }, null, null]))).toThrow(/no link named "nope"/);
    expect(() => compileGait(m, withEvents([{ on: 'touchdown', link: 'base', contact: 2 }, null, null]))).toThrow(/no contact 2/);
  });
});
