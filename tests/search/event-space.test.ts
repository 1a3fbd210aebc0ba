import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseGait } from '../../src/formats/index.ts';
import type { CreatureFile } from '../../src/formats/types.ts';
import { compile, compileGait, createState, runTrial, step } from '../../src/sim/index.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { createNodePool } from '../../src/search/node-pool.ts';
import { clampToSpace, decode, footEvents, fromGaitFile, makeSpace, randomPoint, toGaitFile } from '../../src/search/space.ts';
import { stream } from '../../src/search/rng.ts';
import { defaultSettings, synthesise, type SynthSettings } from '../../src/search/synth.ts';

const creature = (name: string) => JSON.parse(readFileSync(`public/creatures/${name}.json`, 'utf8')) as CreatureFile;
const luxo = creature('luxo');

describe('event choices in the search space', () => {
  it('offers touchdown and lift-off of each foot: non-fragile links whose contacts carry the creature at rest', () => {
    for (const name of ['luxo', 'bounder', 'cheetah']) {
      const c = creature(name), m = compile(c);
      const feet = [...new Set(footEvents(m).map((e) => e.link))];
      expect(feet.length).toBeGreaterThan(0);
      expect(footEvents(m)).toEqual(feet.flatMap((link) => [{ on: 'touchdown', link }, { on: 'liftoff', link }]));
      // Physics check: standing still with no gait for 0.2 s, every foot has a contact on the ground.
      const s = createState(m);
      for (let i = 0; i < 2000; i++) step(m, s, null);
      for (const link of feet) {
        const b = m.linkBody.get(link)!;
        expect(m.fragile[b], link).toBe(0);
        expect([...s.contactOn].some((on, i) => on === 1 && m.contactBody[i] === b), link).toBe(true);
      }
    }
  });

  it('adds one categorical parameter per state, floored into [0, nChoices), and leaves timed spaces as they were', () => {
    const m = compile(luxo);
    const spec = { nState: 3, interpolation: 'hold' as const, duration: 0.12, timing: 'durations' as const };
    const timed = makeSpace(m, spec), ev = makeSpace(m, { ...spec, transitions: 'events' });
    expect(timed.eventChoices).toEqual([]);
    expect(decode(timed, randomPoint(timed, stream(1, 'x')))).not.toHaveProperty('events');
    const n = ev.eventChoices.length;
    expect(ev.size).toBe(timed.size + 3);
    expect(ev.labels.slice(timed.size)).toEqual(['events[0]', 'events[1]', 'events[2]']);
    expect([...ev.lower.slice(timed.size)]).toEqual([0, 0, 0]);
    expect([...ev.upper.slice(timed.size)]).toEqual([n, n, n]);
    const x = fromGaitFile(ev, JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8')));
    x.set([0.99, 1, n + 5], timed.size);
    clampToSpace(ev, x);
    expect(decode(ev, x).events).toEqual([null, ev.eventChoices[1], ev.eventChoices[n - 1]]);
    // The file of a point decodes back to the same choices, and an all-timed point is a /1 file.
    const g = toGaitFile(ev, 'Luxo', x);
    expect(g.format).toBe('windup-gait/2');
    expect(decode(ev, fromGaitFile(ev, g)).events).toEqual(decode(ev, x).events);
    x.fill(0.2, timed.size);
    const plain = toGaitFile(ev, 'Luxo', x);
    expect(plain.format).toBe('windup-gait/1');
    expect('events' in plain).toBe(false);
  });
});

describe('synthesis with event transitions', () => {
  function small(): SynthSettings {
    const s = defaultSettings(luxo, { seed: 5, random: 16, keep: 2, trials: 30 });
    s.space = { ...s.space, timing: 'durations', transitions: 'events' };
    s.trial = { ...s.trial, duration: 1.5 };
    return s;
  }
  async function run(s: SynthSettings, workers: number) {
    const job = { creature: luxo, space: s.space, trial: s.trial };
    const ev = workers === 0 ? createInlineEvaluator(job) : createNodePool(job, { workers });
    try { return await synthesise(ev, luxo, s); } finally { await ev.close(); }
  }

  it('writes a gait that reproduces its recorded score exactly, bit-identical in-thread and in 2 workers', async () => {
    const s = small();
    const [a, b] = [await run(s, 0), await run(s, 2)];
    expect(b.score).toBe(a.score);
    expect(b.gait).toEqual(a.gait);
    const parsed = parseGait(JSON.parse(JSON.stringify(a.gait)), luxo);
    if (!parsed.ok) throw new Error(parsed.errors.join('\n'));
    const m = compile(luxo);
    expect(runTrial(m, compileGait(m, parsed.value), { duration: 1.5 }).distance).toBe(a.score);
    // Some random gait of phase 1 uses events (16 draws over 3 states of 3 choices).
    expect(a.modes.some((mode) => mode.gait.events?.some((e) => e))).toBe(true);
  });
});
