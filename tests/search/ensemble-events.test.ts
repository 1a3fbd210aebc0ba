// The ensemble objective scores an event-driven candidate as the event-driven gait it is: each
// member is the trial of the gait file's controller from that member's perturbed start (a member
// that dropped the events would score the gait's timed twin, and the search would optimise that).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import type { CreatureFile } from '../../src/formats/types.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';
import { DEFAULT_ENSEMBLE, Evaluation, perturbStart } from '../../src/search/evaluation.ts';
import { decode, makeSpace, randomPoint, toGaitFile } from '../../src/search/space.ts';
import { stream } from '../../src/search/rng.ts';

const bounder = JSON.parse(readFileSync('public/creatures/bounder.json', 'utf8')) as CreatureFile;

describe('ensemble members of an event-driven point', () => {
  it('are the perturbed trials of its gait file, events included, at dt and at dt / divisor', () => {
    const spec = { nState: 4, interpolation: 'hold' as const, duration: 0.08, timing: 'durations' as const, transitions: 'events' as const };
    const ensemble = { ...DEFAULT_ENSEMBLE, seed: 3 };
    const e = new Evaluation({ creature: bounder, space: spec, trial: { duration: 1, metric: 'distance', fallGuard: false, ensemble } });
    const m = compile(bounder), space = makeSpace(m, spec);
    // A point whose every state ends on an event (the choice parameters set past the "timed" slot).
    const x = randomPoint(space, stream(7, 'x'));
    x.fill(1.5, space.size - spec.nState);
    expect(decode(space, x).events!.every((ev) => ev !== null)).toBe(true);
    const gait = toGaitFile(space, 'Bounder', x);
    const timedTwin = { ...gait, format: 'windup-gait/1' as const, events: undefined };
    for (const k of [0, 1]) {
      const dt = k % 2 === 0 ? m.dt : m.dt / ensemble.dtDivisor;
      const direct = (g: typeof gait) => runTrial(m, compileGait(m, g), { duration: 1, dt, onStart: (s) => perturbStart(m, s, ensemble, k) }).distance;
      expect(e.member(x, k).distance).toBe(direct(gait));
      expect(direct(gait)).not.toBe(direct(timedTwin)); // the test can fail: the events change the motion
    }
  });
});
