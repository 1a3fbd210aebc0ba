import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { creatureJsonSchema, gaitJsonSchema, parseCreature, parseCreatureText, serialiseCreature } from '../../src/formats/index.ts';

// A minimal creature: a base and an actuated arm.
const HINGE = {
  format: 'windup-creature/1',
  name: 'Hinge',
  gravity: 9.81,
  ground: { stiffness: 2000, damping: 10, friction: 1 },
  simulation: { dt: 0.0001 },
  links: [
    { name: 'base', length: 0.06, mass: 0.04, contacts: [[0, 0], [0.06, 0]] },
    { name: 'arm', length: 0.05, mass: 0.02 },
  ],
  root: 'base',
  joints: [
    { name: 'A1', parent: 'base', child: 'arm', parentAnchor: [0.03, 0], actuator: { minDeg: -70, maxDeg: -50, kp: 0.05, kd: 0.001 } },
  ],
  initial: { rootPosition: [0, 0], rootAngleDeg: 0, jointDeg: { A1: -60 } },
};

const passive = { restDeg: 0, kp: 0.1, kd: 0.001 };
const link = (name: string) => ({ name, length: 0.05, mass: 0.02 });

/** The errors of HINGE after `change`; fails the test if it still parses. */
function errorsAfter(change: (c: any) => void): string[] {
  const c: any = structuredClone(HINGE);
  change(c);
  const r = parseCreature(c);
  if (r.ok) throw new Error('expected the creature to be refused');
  return r.errors;
}

describe('parseCreature accepts valid files', () => {
  it('parses a minimal two-link creature and returns a clone of the input', () => {
    const r = parseCreature(HINGE);
    expect(r).toEqual({ ok: true, value: HINGE });
    if (r.ok) expect(r.value).not.toBe(HINGE);
  });

  it('accepts every optional field of the format', () => {
    const r = parseCreature({
      ...HINGE,
      description: 'all the options',
      ground: { stiffness: 2000, damping: 10, friction: 1, tangentialStiffness: 1500, tangentialDamping: 5 },
      links: [
        { name: 'base', length: 0.06, mass: 0.04, height: 0.01, com: [0.03, 0], inertia: 1.23e-5, contacts: [[0, -0.005]], fragile: false },
        { name: 'arm', length: 0.05, mass: 0.02, fragile: true },
        link('tail'),
      ],
      joints: [
        { ...HINGE.joints[0], childAnchor: [0, 0], actuator: { ...HINGE.joints[0].actuator, maxTorque: 0.2 } },
        { name: 'B1', parent: 'base', child: 'tail', parentAnchor: [0, 0], passive, limits: { minDeg: -40, maxDeg: 40, stiffness: 2, damping: 0.02 } },
      ],
      initial: { rootPosition: [0, 0.005], rootAngleDeg: 5, jointDeg: { A1: -50, B1: 10 }, rootVelocity: [0.1, 0], rootAngularVelocityDeg: 0 },
    });
    expect(r.ok).toBe(true);
  });

  it('round-trips canonical text exactly, keeps key order and leaves optional fields absent', () => {
    const text = serialiseCreature(HINGE as any);
    const r = parseCreatureText(text);
    if (!r.ok) throw new Error(r.errors.join('\n'));
    expect(serialiseCreature(r.value)).toBe(text);
    expect(parseCreature(JSON.parse(serialiseCreature(r.value)))).toEqual({ ok: true, value: r.value });
    expect('description' in r.value).toBe(false);
    expect('childAnchor' in r.value.joints[0]).toBe(false);
    expect('height' in r.value.links[1]).toBe(false);
    const { name, ...rest } = HINGE; // name before format: not the canonical order
    const reordered = JSON.stringify({ name, ...rest }, null, 2) + '\n';
    const again = parseCreatureText(reordered);
    if (!again.ok) throw new Error(again.errors.join('\n'));
    expect(serialiseCreature(again.value)).toBe(reordered);
  });
});

describe('parseCreature refuses bad files with messages naming the field', () => {
  it('reports a JSON syntax error as one "JSON:" line', () => {
    const text = '{ "format": "windup-creature/1", }';
    let native = '';
    try { JSON.parse(text); } catch (e) { native = (e as Error).message; }
    expect(parseCreatureText(text)).toEqual({ ok: false, errors: [`JSON: ${native}`] });
    expect(native).toMatch(/JSON/);
  });

  it('refuses an unknown format version, naming it, and reports nothing else', () => {
    expect(errorsAfter((c) => { c.format = 'windup-creature/2'; delete c.name; })).toEqual([
      'format: unknown format version "windup-creature/2" (this version of Windup reads "windup-creature/1")',
    ]);
  });

  it('refuses a gait file given as a creature', () => {
    expect(errorsAfter((c) => { c.format = 'windup-gait/1'; })).toEqual(['format: "windup-gait/1" is a gait file, not a creature file']);
  });

  it('refuses input that is not an object', () => {
    expect(parseCreature(42)).toEqual({ ok: false, errors: ['(file): must be an object'] });
    expect(parseCreature(null)).toEqual({ ok: false, errors: ['(file): must be an object'] });
  });

  it('refuses unknown fields, top-level and nested, one line each', () => {
    expect(errorsAfter((c) => { c.colour = 'red'; c.links[1].colour = 'blue'; c.joints[0].actuator.gain = 2; c.ground.mu = 1; })).toEqual([
      'colour: unknown field',
      'ground.mu: unknown field',
      'joints[0].actuator.gain: unknown field',
      'links[1].colour: unknown field',
    ]);
  });

  it('reports missing required fields', () => {
    expect(errorsAfter((c) => { delete c.format; delete c.links[0].mass; delete c.simulation.dt; delete c.initial; })).toEqual([
      'format: required',
      'initial: required',
      'links[0].mass: required',
      'simulation.dt: required',
    ]);
  });

  it('reports wrong types', () => {
    expect(errorsAfter((c) => {
      c.name = 5;
      c.links[0].mass = 'heavy';
      c.links[0].contacts[0][1] = 'x';
      c.links[1].com = [1];
      c.links[1].fragile = 'yes';
      c.initial.jointDeg = [];
    })).toEqual([
      'initial.jointDeg: must be an object',
      'links[0].contacts[0][1]: must be a number',
      'links[0].mass: must be a number',
      'links[1].com: must be a pair [x, y] of numbers',
      'links[1].fragile: must be true or false',
      'name: must be a string',
    ]);
    expect(errorsAfter((c) => { c.links = {}; c.joints = 'none'; })).toEqual(['joints: must be an array', 'links: must be an array']);
  });

  it('refuses non-finite numbers such as 1e999', () => {
    const text = serialiseCreature(HINGE as any).replace('"gravity": 9.81', '"gravity": 1e999').replace('"kd": 0.001', '"kd": -1e999');
    expect(parseCreatureText(text)).toEqual({ ok: false, errors: ['gravity: must be a finite number', 'joints[0].actuator.kd: must be a finite number'] });
  });

  it('checks signs and bounds of physical quantities', () => {
    expect(errorsAfter((c) => {
      c.joints[0].actuator.kp = -1;
      c.joints[0].actuator.maxTorque = 0;
      c.links[0].mass = 0;
      c.links[1].length = -0.1;
      c.links[1].inertia = 0;
      c.ground.friction = -0.5;
      c.gravity = -9.81;
      c.simulation.dt = 0.02;
    })).toEqual([
      'gravity: must be ≥ 0',
      'ground.friction: must be ≥ 0',
      'joints[0].actuator.kp: must be ≥ 0',
      'joints[0].actuator.maxTorque: must be > 0',
      'links[0].mass: must be > 0',
      'links[1].inertia: must be > 0',
      'links[1].length: must be > 0',
      'simulation.dt: 0.02 is above the largest time step, 0.01 s',
    ]);
    expect(errorsAfter((c) => { c.simulation.dt = 0; })).toEqual(['simulation.dt: 0 is below the smallest time step, 1e-6 s']);
  });

  it('refuses a range whose min exceeds its max, for actuators and limits', () => {
    expect(errorsAfter((c) => {
      c.joints[0].actuator.minDeg = -40;
      c.joints[0].limits = { minDeg: 30, maxDeg: -30 };
    })).toEqual(['joints[0].actuator.minDeg: must be ≤ maxDeg (-40 > -50)', 'joints[0].limits.minDeg: must be ≤ maxDeg (30 > -30)']);
  });

  it('refuses duplicate link and joint names', () => {
    expect(errorsAfter((c) => { c.links.push(link('arm')); })).toEqual(['links[2].name: duplicate link name "arm"']);
    expect(errorsAfter((c) => {
      c.links.push(link('tip'));
      c.joints.push({ name: 'A1', parent: 'arm', child: 'tip', parentAnchor: [0.05, 0], passive });
    })).toEqual(['joints[1].name: duplicate joint name "A1"']);
  });

  it('refuses references to missing links, root included', () => {
    expect(errorsAfter((c) => { c.joints[0].parent = 'foo'; })).toEqual(['joints[0].parent: no link named "foo"']);
    expect(errorsAfter((c) => { c.joints[0].child = 'foo'; })).toEqual([
      'joints[0].child: no link named "foo"',
      'links[1]: link "arm" is not connected to the root "base" (no joint has it as its child)',
    ]);
    expect(errorsAfter((c) => { c.root = 'nope'; })).toEqual(['root: no link named "nope"']);
  });

  it('refuses a joint whose child is the root', () => {
    expect(errorsAfter((c) => { c.joints.push({ name: 'J2', parent: 'arm', child: 'base', parentAnchor: [0, 0], passive }); })).toEqual([
      'joints[1].child: "base" is the root link, which cannot be a joint\'s child',
    ]);
  });

  it('refuses a link that is the child of two joints', () => {
    expect(errorsAfter((c) => {
      c.links.push(link('tip'));
      c.joints.push({ name: 'A2', parent: 'base', child: 'tip', parentAnchor: [0, 0], passive });
      c.joints.push({ name: 'A3', parent: 'arm', child: 'tip', parentAnchor: [0, 0], passive });
    })).toEqual(['joints[2].child: link "tip" is already the child of joint "A2"']);
  });

  it('refuses a cycle in the joint tree, listing it parent to child', () => {
    expect(errorsAfter((c) => {
      c.links.push(link('a'), link('b'));
      c.joints.push({ name: 'J2', parent: 'a', child: 'b', parentAnchor: [0, 0], passive });
      c.joints.push({ name: 'J3', parent: 'b', child: 'a', parentAnchor: [0, 0], passive });
    })).toEqual(['joints: cycle through links a → b → a']);
    expect(errorsAfter((c) => {
      c.links.push(link('c'));
      c.joints.push({ name: 'J2', parent: 'c', child: 'c', parentAnchor: [0, 0], passive });
    })).toEqual(['joints: cycle through links c → c']);
  });

  it('refuses a disconnected link, reporting the top of the detached piece only', () => {
    expect(errorsAfter((c) => { c.links.push(link('loose')); })).toEqual([
      'links[2]: link "loose" is not connected to the root "base" (no joint has it as its child)',
    ]);
    expect(errorsAfter((c) => {
      c.links.push(link('loose'), link('hanger'));
      c.joints.push({ name: 'J2', parent: 'loose', child: 'hanger', parentAnchor: [0, 0], passive });
    })).toEqual(['links[2]: link "loose" is not connected to the root "base" (no joint has it as its child)']);
  });

  it('requires exactly one of actuator and passive', () => {
    expect(errorsAfter((c) => { c.joints[0].passive = passive; })).toEqual(['joints[0]: has both actuator and passive; give exactly one']);
    expect(errorsAfter((c) => { delete c.joints[0].actuator; delete c.initial.jointDeg; })).toEqual([
      'joints[0]: needs an actuator or a passive spring (neither is given)',
    ]);
  });

  it('refuses initial angles of unknown joints and actuated angles outside the range', () => {
    expect(errorsAfter((c) => { c.initial.jointDeg.X = 0; })).toEqual(['initial.jointDeg.X: no joint named "X"']);
    expect(errorsAfter((c) => { c.initial.jointDeg.A1 = -80; })).toEqual(['initial.jointDeg.A1: -80 is outside the joint\'s range [-70, -50]']);
  });

  it('reports all errors at once, structural and semantic, in natural path order', () => {
    expect(errorsAfter((c) => {
      for (let i = 0; i < 10; i++) { c.links.push(link(`l${i}`)); c.joints.push({ name: `J${i}`, parent: 'base', child: `l${i}`, parentAnchor: [0, 0], passive }); }
      c.links[10].mass = 0;
      c.links[2].mass = 0;
      c.joints[3].parent = 'ghost';
      c.extra = true;
    })).toEqual(['extra: unknown field', 'joints[3].parent: no link named "ghost"', 'links[2].mass: must be > 0', 'links[10].mass: must be > 0']);
  });
});

describe('published JSON Schemas', () => {
  it('public/*.schema.json are what the zod schemas generate now (rerun `npm run schemas` if not)', () => {
    const read = (f: string) => JSON.parse(readFileSync(new URL(`../../public/${f}`, import.meta.url), 'utf8'));
    expect(read('creature.schema.json')).toEqual(creatureJsonSchema());
    expect(read('gait.schema.json')).toEqual(gaitJsonSchema());
  });

  it('carry an $id and a title', () => {
    expect(creatureJsonSchema()).toMatchObject({ $id: 'urn:windup:creature:1', title: 'Windup creature', additionalProperties: false });
    expect(gaitJsonSchema()).toMatchObject({ $id: 'urn:windup:gait:1', title: 'Windup gait', additionalProperties: false });
  });
});
