import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { compile, compileGait, createState, hashState, runTrial, TrialCancelled } from '../../src/sim/index.ts';

const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const gait = JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8'));

function luxoAfter4s() {
  const m = compile(creature);
  const s = createState(m);
  const r = runTrial(m, compileGait(m, gait), { state: s });
  return { hash: hashState(s), r };
}

describe('determinism', () => {
  it('the same inputs give a bit-identical Luxo after 4 s', () => {
    const a = luxoAfter4s(), b = luxoAfter4s();
    expect(a.hash).toBe(b.hash);
    expect(a.r).toEqual(b.r);
  });

  it('Luxo after 4 s of its hop matches the pinned golden hash', () => {
    // If a deliberate change to the physics moves this, update it in the same commit and say why.
    // (0ee9c519632f72aa → bf24e01a282fcca3: implicit ground dampers and the slip rule, issue 8.)
    expect(luxoAfter4s().hash).toBe('bf24e01a282fcca3');
  });

  it("a trial's stop poll changes nothing until it says stop, then abandons the trial at a poll", () => {
    const m = compile(creature), ctrl = compileGait(m, gait);
    const plain = runTrial(m, ctrl, { state: createState(m) });
    let polls = 0;
    const s = createState(m);
    expect(runTrial(m, ctrl, { state: s, stop: () => { polls++; return false; } })).toEqual(plain);
    expect(polls).toBe(Math.ceil(plain.steps / 256)); // every 256 steps and at the last
    polls = 0;
    let thrown: unknown = null;
    try {
      runTrial(m, ctrl, { state: s, stop: () => ++polls === 10 });
    } catch (e) {
      thrown = e;
    }
    expect(thrown).toBeInstanceOf(TrialCancelled);
    expect((thrown as TrialCancelled).steps).toBe(10 * 256);
  });
});
