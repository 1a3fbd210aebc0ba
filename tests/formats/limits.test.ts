// Issue 9: every input is held to src/limits.ts, with one clear line naming the field, and no
// file (deep, huge, with 125,000 problems) overflows the stack or takes long.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  creatureJsonSchema, gaitJsonSchema, parseCreature, parseCreatureText, parseGait, parseGaitText, serialiseGait,
  type CreatureFile, type GaitFile,
} from '../../src/formats/index.ts';
import { decodeShare, packShareText, parseSharedState } from '../../src/formats/share-link.ts';
import {
  MAX_CONTACTS_PER_LINK, MAX_DESCRIPTION_LENGTH, MAX_DT, MAX_DURATION, MAX_FILE_BYTES, MAX_JSON_DEPTH, MAX_LINKS,
  MAX_NAME_LENGTH, MAX_POSES, MAX_PROBLEMS_SHOWN, MAX_STRING_LENGTH, MIN_DT, MIN_DURATION,
} from '../../src/limits.ts';

const text = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');
const LUXO: CreatureFile = JSON.parse(text('creatures/luxo.json'));
const HOP: GaitFile = JSON.parse(text('gaits/luxo-hop.json'));

function errors<T>(r: { ok: true; value: T } | { ok: false; errors: string[] }): string[] {
  if (r.ok) throw new Error('expected the input to be refused');
  return r.errors;
}
const creatureWith = (change: (c: any) => void) => { const c = structuredClone(LUXO) as any; change(c); return errors(parseCreature(c)); };
const gaitWith = (change: (g: any) => void, against: CreatureFile | null = LUXO) => {
  const g = structuredClone(HOP) as any;
  change(g);
  return errors(parseGait(g, against ?? undefined));
};

/** `{"a":{"a":…{"a":1}…}}` nested `n` deep (n objects). */
const nested = (n: number): unknown => { let v: unknown = 1; for (let i = 0; i < n; i++) v = { a: v }; return v; };
/** `[[…[1]…]]` nested `n` deep: two bytes a level. */
const nestedArrays = (n: number): unknown => { let v: unknown = 1; for (let i = 0; i < n; i++) v = [v]; return v; };

describe('time steps and durations', () => {
  it('refuses a tiny or huge dt in a creature with one line naming the field', () => {
    expect(creatureWith((c) => { c.simulation.dt = 1e-12; })).toEqual(['simulation.dt: 1e-12 is below the smallest time step, 1e-6 s']);
    expect(creatureWith((c) => { c.simulation.dt = 5e-324; })).toEqual(['simulation.dt: 5e-324 is below the smallest time step, 1e-6 s']);
    expect(creatureWith((c) => { c.simulation.dt = 1; })).toEqual([`simulation.dt: 1 is above the largest time step, ${MAX_DT} s`]);
    expect(errors(parseCreatureText(text('creatures/luxo.json').replace('"dt": 0.0001', '"dt": 1e-12')))).toHaveLength(1);
    expect(parseCreature({ ...structuredClone(LUXO), simulation: { dt: MIN_DT } }).ok).toBe(true);
  });

  it('refuses a duration shorter than the creature\'s step, or outside the bounds, naming the entry', () => {
    expect(gaitWith((g) => { g.durations[2] = 1e-9; })).toEqual(["durations[2]: 1e-9 is shorter than the creature's time step 0.0001 s"]);
    expect(gaitWith((g) => { g.durations[0] = 5e-324; })).toEqual(["durations[0]: 5e-324 is shorter than the creature's time step 0.0001 s"]);
    // Alone (no creature): the bound of the format.
    expect(gaitWith((g) => { g.durations[1] = 1e-12; }, null)).toEqual([`durations[1]: 1e-12 is below the shortest duration, ${MIN_DURATION} s`]);
    expect(gaitWith((g) => { g.durations[1] = 1e6; }, null)).toEqual([`durations[1]: 1000000 is above the longest duration, ${MAX_DURATION} s`]);
    // Against an embedded creature with a coarser step: at least that step.
    const coarse = { ...structuredClone(LUXO), simulation: { dt: 0.002 } };
    const g = { ...structuredClone(HOP), creatureFile: coarse, durations: [0.001, 0.3, 0.3, 0.3].slice(0, HOP.poses.length) };
    expect(errors(parseGait(g))).toEqual(["durations[0]: 0.001 is shorter than the creature's time step 0.002 s"]);
  });
});

describe('counts, names and text', () => {
  it('refuses too many links, joints, contacts and poses, reporting only that', () => {
    const link = { name: 'x', length: 'not a number', mass: 1 };
    expect(creatureWith((c) => { c.links = Array.from({ length: MAX_LINKS + 1 }, (_, i) => ({ ...link, name: `l${i}` })); }))
      .toEqual([`links: must have at most ${MAX_LINKS} entries (it has ${MAX_LINKS + 1})`]);
    expect(creatureWith((c) => { c.joints = Array(MAX_LINKS + 1).fill(c.joints[0]); })).toEqual([`joints: must have at most ${MAX_LINKS} entries (it has ${MAX_LINKS + 1})`]);
    expect(creatureWith((c) => { c.links[1].contacts = Array(MAX_CONTACTS_PER_LINK + 1).fill([0, 0]); }))
      .toEqual([`links[1].contacts: must have at most ${MAX_CONTACTS_PER_LINK} entries (it has ${MAX_CONTACTS_PER_LINK + 1})`]);
    expect(gaitWith((g) => { g.poses = Array(MAX_POSES + 1).fill(g.poses[0]); g.durations = Array(MAX_POSES + 1).fill(0.1); })).toEqual([
      `durations: must have at most ${MAX_POSES} entries (it has ${MAX_POSES + 1})`,
      `poses: must have at most ${MAX_POSES} entries (it has ${MAX_POSES + 1})`,
    ]);
    expect(gaitWith((g) => { for (let i = 0; i < MAX_LINKS + 1; i++) g.poses[0][`j${i}`] = 0; }))
      .toEqual([`poses[0]: must have at most ${MAX_LINKS} entries (it has ${MAX_LINKS + 3})`]); // A1, A2 and 257 more
  });

  it('refuses names, descriptions and free-form strings over their lengths', () => {
    const long = 'n'.repeat(MAX_NAME_LENGTH + 1);
    expect(creatureWith((c) => { c.name = long; })).toEqual([`name: must be at most ${MAX_NAME_LENGTH} characters (it has ${MAX_NAME_LENGTH + 1})`]);
    expect(creatureWith((c) => { c.description = 'd'.repeat(MAX_DESCRIPTION_LENGTH + 1); }))
      .toEqual([`description: must be at most ${MAX_DESCRIPTION_LENGTH} characters (it has ${MAX_DESCRIPTION_LENGTH + 1})`]);
    // A too-long name that is also referred to: the messages quote it cut short.
    const e = creatureWith((c) => { c.root = 'r'.repeat(50_000); });
    expect(e).toEqual([`root: must be at most ${MAX_NAME_LENGTH} characters (it has 50000)`, `root: no link named "${'r'.repeat(MAX_NAME_LENGTH)}…"`]);
    expect(gaitWith((g) => { g.provenance = { metric: 'distance', score: 1, settings: { note: 'x'.repeat(MAX_STRING_LENGTH + 1) } }; }))
      .toEqual([`provenance.settings.note: must be at most ${MAX_STRING_LENGTH} characters (it has ${MAX_STRING_LENGTH + 1})`]);
    expect(gaitWith((g) => { g.provenance = { metric: 'distance', score: 1, log: [['y'.repeat(MAX_STRING_LENGTH + 1)]] }; }))
      .toEqual([`provenance.log[0][0]: must be at most ${MAX_STRING_LENGTH} characters (it has ${MAX_STRING_LENGTH + 1})`]);
  });

  it('publishes the limits in the JSON Schemas', () => {
    const c = creatureJsonSchema() as any, g = gaitJsonSchema() as any;
    expect(c.properties.simulation.properties.dt).toMatchObject({ minimum: MIN_DT, maximum: MAX_DT });
    expect(c.properties.links).toMatchObject({ minItems: 1, maxItems: MAX_LINKS });
    expect(c.properties.joints.maxItems).toBe(MAX_LINKS);
    expect(c.properties.links.items.properties.contacts.maxItems).toBe(MAX_CONTACTS_PER_LINK);
    expect(c.properties.links.items.properties.name.maxLength).toBe(MAX_NAME_LENGTH);
    expect(c.properties.description.maxLength).toBe(MAX_DESCRIPTION_LENGTH);
    expect(c.properties.initial.properties.jointDeg.maxProperties).toBe(MAX_LINKS);
    expect(g.properties.durations).toMatchObject({ maxItems: MAX_POSES, items: { minimum: MIN_DURATION, maximum: MAX_DURATION } });
    expect(g.properties.poses).toMatchObject({ maxItems: MAX_POSES, items: { maxProperties: MAX_LINKS, propertyNames: { maxLength: MAX_NAME_LENGTH } } });
    expect(g.properties.events.maxItems).toBe(MAX_POSES);
    expect(g.properties.provenance.properties.settings.additionalProperties).toEqual({ $ref: '#/$defs/freeJson' });
    expect(g.properties.provenance.additionalProperties).toEqual({ $ref: '#/$defs/freeJson' });
    expect(g.$defs.freeJson.anyOf[0]).toEqual({ type: 'string', maxLength: MAX_STRING_LENGTH });
    expect(JSON.parse(text('gait.schema.json'))).toEqual(g);
  });
});

describe('deep nesting', () => {
  // The finding: an 8.5 KB gait whose provenance nests ~4000 deep overflowed structuredClone.
  const deepGait = { ...structuredClone(HOP), provenance: { metric: 'distance', score: 1, settings: { x: nestedArrays(4000) } } };
  const deepText = serialiseGait(deepGait as GaitFile).replace(/\s+/g, '');
  const line = `provenance.settings.x…: nested deeper than ${MAX_JSON_DEPTH}`;

  it('refuses it with one line, from text, from a parsed value and against a creature', () => {
    console.log(`deep gait: ${deepText.length} bytes`);
    expect(deepText.length).toBeLessThan(9_000);
    expect(() => structuredClone(JSON.parse(deepText))).toThrow(RangeError); // what the loaders used to do first
    expect(errors(parseGaitText(deepText))).toEqual([line]);
    expect(errors(parseGaitText(deepText, LUXO))).toEqual([line]);
    expect(errors(parseGait(JSON.parse(deepText)))).toEqual([line]);
    expect(errors(parseGait({ ...structuredClone(HOP), creatureFile: { ...structuredClone(LUXO), initial: nested(5000) } })))
      .toEqual([`creatureFile.initial.a…: nested deeper than ${MAX_JSON_DEPTH}`]);
    expect(errors(parseCreatureText(`{"links":[${'['.repeat(100_000)}${']'.repeat(100_000)}]}`))).toEqual([`links[0][0]…: nested deeper than ${MAX_JSON_DEPTH}`]);
  });

  it('through share links and the autosave (parseSharedState)', async () => {
    const state = { v: 1, creature: LUXO, gait: deepGait };
    // The path is that of the first three levels of what was given: here the state.
    const shared = `gait.provenance.settings…: nested deeper than ${MAX_JSON_DEPTH}`;
    expect(errors(parseSharedState(state, 'autosave'))).toEqual([`autosave: ${shared}`]);
    expect(errors(parseSharedState({ v: 1, creature: LUXO, gait: HOP, settings: { s: nested(3000) } }, 'autosave')))
      .toEqual([`autosave: settings.s.a…: nested deeper than ${MAX_JSON_DEPTH}`]);
    expect(errors(await decodeShare(await packShareText(JSON.stringify(state).replace(/\s+/g, ''))))).toEqual([`share link: ${shared}`]);
  });

  it('accepts exactly MAX_JSON_DEPTH levels and refuses one more', () => {
    // The gait is level 1, provenance 2, settings 3, so x may hold MAX_JSON_DEPTH − 3 levels.
    const at = (n: number) => ({ ...structuredClone(HOP), provenance: { metric: 'd', score: 1, settings: { x: nested(n) } } });
    expect(parseGait(at(MAX_JSON_DEPTH - 3)).ok).toBe(true);
    expect(parseGaitText(JSON.stringify(at(MAX_JSON_DEPTH - 3))).ok).toBe(true);
    expect(errors(parseGait(at(MAX_JSON_DEPTH - 2)))).toEqual([line]);
    expect(errors(parseGaitText(JSON.stringify(at(MAX_JSON_DEPTH - 2))))).toEqual([line]);
  });

  it('refuses a text longer than MAX_FILE_BYTES before reading it', () => {
    expect(errors(parseCreatureText(' '.repeat(MAX_FILE_BYTES + 1)))).toEqual([`(file): too large: more than ${MAX_FILE_BYTES} characters; refused`]);
  });

  it('reads MAX_FILE_BYTES of brackets without a RangeError', () => {
    const open = '['.repeat(MAX_FILE_BYTES);
    const half = '['.repeat(MAX_FILE_BYTES / 2) + ']'.repeat(MAX_FILE_BYTES / 2);
    for (const t of [open, half, `{"a":${'{"a":'.repeat(MAX_FILE_BYTES / 5 - 1)}`]) {
      expect(() => parseCreatureText(t)).not.toThrow();
      expect(errors(parseCreatureText(t))).toHaveLength(1);
      expect(errors(parseGaitText(t))[0]).toMatch(/nested deeper than 64$/);
    }
  });
});

describe('files with very many problems', () => {
  it('a 5 MB creature with 125,000 bad links: one line, quickly', () => {
    const c = structuredClone(LUXO) as any;
    c.links = Array.from({ length: 125_000 }, (_, i) => ({ name: `l${i}`, length: 1, mass: 'x' }));
    const t = JSON.stringify(c);
    expect(t.length).toBeGreaterThan(5_000_000);
    const t0 = performance.now();
    const e = errors(parseCreatureText(t));
    console.log(`125,000 links, ${t.length} bytes: ${e.length} line(s) in ${(performance.now() - t0).toFixed(0)} ms`);
    expect(e).toEqual(['links: must have at most 256 entries (it has 125000)']);
  });

  it('125,000 problems within the counts: the first 20, then "… and K more problems"', () => {
    const c = structuredClone(LUXO) as any;
    // 250 links × 500 unknown fields; nothing else wrong but the unconnected links.
    c.links = Array.from({ length: 250 }, (_, i) => {
      const l: Record<string, unknown> = { name: `l${i}`, length: 1, mass: 1 };
      for (let k = 0; k < 500; k++) l[`extra${k}`] = k;
      return l;
    });
    c.root = 'l0';
    c.joints = [];
    c.initial.jointDeg = {};
    const t = JSON.stringify(c);
    const t0 = performance.now();
    const e = errors(parseCreatureText(t));
    console.log(`125,000 unknown fields, ${t.length} bytes: ${e.length} lines in ${(performance.now() - t0).toFixed(0)} ms`);
    expect(e).toHaveLength(MAX_PROBLEMS_SHOWN + 1);
    expect(e[0]).toBe('links[0].extra0: unknown field');
    expect(e[1]).toBe('links[0].extra1: unknown field');
    const total = 125_000 + 249; // and every link but the root is unconnected
    expect(e[MAX_PROBLEMS_SHOWN]).toBe(`… and ${total - MAX_PROBLEMS_SHOWN} more problems`);
  });

  it('a gait whose every pose entry is wrong: no stack overflow in zod', () => {
    const g = structuredClone(HOP) as any;
    g.poses = Array.from({ length: MAX_POSES }, () => Object.fromEntries(Array.from({ length: MAX_LINKS }, (_, i) => [`j${i}`, 'x'])));
    g.durations = Array(MAX_POSES).fill(0.1);
    const e = errors(parseGait(g));
    expect(e).toHaveLength(MAX_PROBLEMS_SHOWN + 1);
    expect(e[0]).toBe('poses[0].j0: must be a number');
    expect(e[MAX_PROBLEMS_SHOWN]).toBe(`… and ${MAX_POSES * MAX_LINKS - MAX_PROBLEMS_SHOWN} more problems`);
  });
});
