import { describe, expect, it } from 'vitest';
import { parseCreature, parseGait, parseGaitText, serialiseGait, type CreatureFile } from '../../src/formats/index.ts';

// Two actuated joints in a chain and a passive one on the side.
const LUXO = {
  format: 'windup-creature/1',
  name: 'Luxo',
  gravity: 9.81,
  ground: { stiffness: 2000, damping: 10, friction: 1 },
  simulation: { dt: 0.0001 },
  links: [
    { name: 'base', length: 0.06, mass: 0.04, contacts: [[0, 0], [0.06, 0]] },
    { name: 'lower', length: 0.05, mass: 0.02 },
    { name: 'tail', length: 0.03, mass: 0.01 },
    { name: 'spring', length: 0.03, mass: 0.01 },
  ],
  root: 'base',
  joints: [
    { name: 'A1', parent: 'base', child: 'lower', parentAnchor: [0.03, 0], actuator: { minDeg: -70, maxDeg: -50, kp: 0.05, kd: 0.001 } },
    { name: 'A2', parent: 'lower', child: 'tail', parentAnchor: [0.05, 0], actuator: { minDeg: 0, maxDeg: 90, kp: 0.05, kd: 0.001 } },
    { name: 'B1', parent: 'base', child: 'spring', parentAnchor: [0, 0], passive: { restDeg: 0, kp: 0.1, kd: 0.001 } },
  ],
  initial: { rootPosition: [0, 0], rootAngleDeg: 0, jointDeg: { A1: -60 } },
};

const HOP = {
  format: 'windup-gait/1',
  creature: 'Luxo',
  interpolation: 'hold',
  poses: [{ A1: -60, A2: 10 }, { A1: -55, A2: 45 }, { A1: -65, A2: 80 }],
  durations: [0.1, 0.2, 0.1],
};

const creature = (() => {
  const r = parseCreature(LUXO);
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.value;
})();

/** The errors of HOP after `change`, checked against `against`; fails the test if it parses. */
function errorsAfter(change: (g: any) => void, against: CreatureFile | undefined = creature): string[] {
  const g: any = structuredClone(HOP);
  change(g);
  const r = parseGait(g, against);
  if (r.ok) throw new Error('expected the gait to be refused');
  return r.errors;
}

describe('parseGait accepts valid files', () => {
  it('parses a gait alone and against its creature, returning a clone of the input', () => {
    expect(parseGait(HOP)).toEqual({ ok: true, value: HOP });
    const r = parseGait(HOP, creature);
    expect(r).toEqual({ ok: true, value: HOP });
    if (r.ok) expect(r.value).not.toBe(HOP);
  });

  it('accepts provenance with the known keys and any others', () => {
    const provenance = { metric: 'distance', score: 0.42, seed: 7, settings: { strategy: 'fixed-delta' }, appVersion: '0.1.0', host: 'ci' };
    expect(parseGait({ ...HOP, description: 'a hop', provenance }, creature).ok).toBe(true);
  });

  it('round-trips canonical text exactly and leaves optional fields absent', () => {
    const text = serialiseGait(HOP as any);
    const r = parseGaitText(text, creature);
    if (!r.ok) throw new Error(r.errors.join('\n'));
    expect(serialiseGait(r.value)).toBe(text);
    expect(parseGait(JSON.parse(serialiseGait(r.value)))).toEqual({ ok: true, value: r.value });
    expect('creatureFile' in r.value || 'provenance' in r.value || 'description' in r.value).toBe(false);
    const shared = { ...HOP, creatureFile: LUXO };
    const withCreature = parseGait(shared);
    if (!withCreature.ok) throw new Error(withCreature.errors.join('\n'));
    expect(serialiseGait(withCreature.value)).toBe(JSON.stringify(shared, null, 2) + '\n');
  });

  it('checks the poses against an embedded creature when none is passed', () => {
    const r = parseGait({ ...HOP, creatureFile: LUXO, poses: [{ A1: -60, A2: 10 }, { A1: -55, A2: 45 }, { A1: -65, A2: 100 }] });
    expect(r).toEqual({ ok: false, errors: ['poses[2].A2: 100 is outside the joint\'s range [0, 90]'] });
  });
});

describe('parseGait refuses bad files with messages naming the field', () => {
  it('reports a JSON syntax error as one "JSON:" line', () => {
    const text = '{ "format": "windup-gait/1" ';
    let native = '';
    try { JSON.parse(text); } catch (e) { native = (e as Error).message; }
    expect(parseGaitText(text)).toEqual({ ok: false, errors: [`JSON: ${native}`] });
  });

  it('refuses an unknown format version and a creature file given as a gait', () => {
    expect(errorsAfter((g) => { g.format = 'windup-gait/9'; })).toEqual([
      'format: unknown format version "windup-gait/9" (this version of Windup reads "windup-gait/1" or "windup-gait/2")',
    ]);
    expect(parseGait(LUXO)).toEqual({ ok: false, errors: ['format: "windup-creature/1" is a creature file, not a gait file'] });
  });

  it('refuses unknown fields, missing fields and non-finite numbers', () => {
    expect(errorsAfter((g) => { g.tempo = 2; delete g.creature; g.provenance = { score: 1 }; })).toEqual([
      'creature: required',
      'provenance.metric: required',
      'tempo: unknown field',
    ]);
    const text = serialiseGait(HOP as any).replace('0.2', '1e999');
    expect(parseGaitText(text)).toEqual({ ok: false, errors: ['durations[1]: must be a finite number'] });
  });

  it('refuses a gait for another creature', () => {
    expect(errorsAfter(() => {}, { ...creature, name: 'Cheetah' })).toEqual(['creature: gait is for "Luxo", not "Cheetah"']);
  });

  it('requires every actuated joint in every pose', () => {
    expect(errorsAfter((g) => { delete g.poses[1].A2; })).toEqual(['poses[1].A2: required (actuated joint)']);
  });

  it('refuses passive and unknown joints in a pose', () => {
    expect(errorsAfter((g) => { g.poses[0].B1 = 0; g.poses[0].X = 1; })).toEqual([
      'poses[0].B1: "B1" is not an actuated joint',
      'poses[0].X: no joint named "X"',
    ]);
  });

  it('refuses a pose angle outside the joint\'s range rather than clamping it', () => {
    expect(errorsAfter((g) => { g.poses[2].A1 = -80; })).toEqual(['poses[2].A1: -80 is outside the joint\'s range [-70, -50]']);
  });

  it('requires one duration per pose, each positive', () => {
    expect(errorsAfter((g) => { g.durations.pop(); })).toEqual(['durations: expected 3 entries (one per pose), got 2']);
    expect(errorsAfter((g) => { g.durations[1] = 0; g.durations[2] = -0.1; })).toEqual(['durations[1]: 0 is below the shortest duration, 0.0001 s', 'durations[2]: -0.1 is below the shortest duration, 0.0001 s']);
  });

  it('requires at least one pose', () => {
    expect(errorsAfter((g) => { g.poses = []; g.durations = []; })).toEqual(['poses: must not be empty']);
  });

  it('refuses an unknown interpolation', () => {
    expect(errorsAfter((g) => { g.interpolation = 'cubic'; })).toEqual(['interpolation: must be one of "hold", "linear"']);
  });

  it('validates an embedded creature, prefixing its errors with creatureFile.', () => {
    const bad: any = structuredClone(LUXO);
    bad.links[0].mass = 0;
    bad.links.push({ name: 'lower', length: 0.05, mass: 0.02 });
    bad.joints[0].actuator.colour = 'red';
    expect(errorsAfter((g) => { g.creatureFile = bad; }, undefined)).toEqual([
      'creatureFile.joints[0].actuator.colour: unknown field',
      'creatureFile.links[0].mass: must be > 0',
      'creatureFile.links[4].name: duplicate link name "lower"',
    ]);
    expect(errorsAfter((g) => { g.creatureFile = { ...LUXO, format: 'windup-creature/2' }; }, undefined)).toEqual([
      'creatureFile.format: unknown format version "windup-creature/2" (this version of Windup reads "windup-creature/1")',
    ]);
    expect(errorsAfter((g) => { g.creatureFile = 5; }, undefined)).toEqual(['creatureFile: must be an object']);
  });
});

describe('event transitions in gait files (windup-gait/2)', () => {
  const EV = { ...HOP, format: 'windup-gait/2', events: [null, { on: 'touchdown', link: 'base', contact: 1 }, { on: 'liftoff', link: 'base' }] };

  it('loads and round-trips a /2 file byte-exactly, and a /1 file is unchanged by this version', () => {
    const text = JSON.stringify(EV, null, 2) + '\n';
    const r = parseGaitText(text, creature);
    if (!r.ok) throw new Error(r.errors.join('\n'));
    expect(serialiseGait(r.value)).toBe(text);
    expect(r.value.events).toEqual(EV.events);
    const old = JSON.stringify(HOP, null, 2) + '\n';
    const r1 = parseGaitText(old, creature);
    if (!r1.ok) throw new Error(r1.errors.join('\n'));
    expect(serialiseGait(r1.value)).toBe(old);
    expect('events' in r1.value).toBe(false);
  });

  it('refuses events in a /1 file and a /2 file without events, naming the field', () => {
    expect(errorsAfter((g) => { g.events = EV.events; })).toEqual([
      'events: needs "format": "windup-gait/2" (a "windup-gait/1" file has timed transitions only)',
    ]);
    expect(errorsAfter((g) => { g.format = 'windup-gait/2'; })).toEqual([
      'format: "windup-gait/2" is for gaits with events; a timed gait is "windup-gait/1"',
    ]);
  });

  it('refuses malformed events, unknown links and contact indices, and the wrong count', () => {
    const bad = (events: unknown[], against: CreatureFile | undefined = creature) => errorsAfter((g) => { Object.assign(g, EV, { events }); }, against);
    expect(bad([null, { on: 'landing', link: 'base' }, null])).toEqual(['events[1].on: must be one of "touchdown", "liftoff"']);
    expect(bad([null, { on: 'touchdown', link: 'base', contact: 0.5 }, null])).toEqual(['events[1].contact: must be a whole number']);
    expect(bad([null, { on: 'touchdown', link: 'base', foot: 1 }, null])).toEqual(['events[1].foot: unknown field']);
    expect(bad([null, { on: 'touchdown', link: 'paw' }, null])).toEqual(['events[1].link: no link named "paw"']);
    expect(bad([null, { on: 'touchdown', link: 'lower' }, null])).toEqual(['events[1].link: link "lower" has no contacts']);
    expect(bad([null, { on: 'touchdown', link: 'base', contact: 2 }, null])).toEqual(['events[1].contact: link "base" has 2 contacts (0…1), not 2']);
    expect(bad([null, null])).toEqual(['events: expected 3 entries (one per pose), got 2']);
    // Without a creature, the links cannot be checked; the structure still is.
    expect(parseGait({ ...EV, events: [null, { on: 'touchdown', link: 'paw' }, null] }).ok).toBe(true);
  });
});
