// Names are data (issue 9): links and joints called `__proto__`, `constructor`, `toString` or
// `hasOwnProperty` validate, round-trip byte for byte and are checked like any other name; and
// misspelt names are reported as the root cause, before what follows from them, with a hint.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { z } from 'zod';
import {
  decodeFileBytes, parseCreature, parseCreatureText, parseGait, parseGaitText, serialiseCreature, serialiseGait,
} from '../../src/formats/index.ts';
import { decodeShare, encodeShare } from '../../src/formats/share-link.ts';
import { MAX_FILE_BYTES } from '../../src/limits.ts';
import { hostileNames } from './hostile-names.ts';

const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');

function ok<T>(r: { ok: true; value: T } | { ok: false; errors: string[] }): T {
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.value;
}
function errors<T>(r: { ok: true; value: T } | { ok: false; errors: string[] }): string[] {
  if (r.ok) throw new Error('expected the input to be refused');
  return r.errors;
}

describe('names that Object.prototype has', () => {
  const { creatureText, gaitText } = hostileNames();

  it('are own keys in the files (the fixture is what it claims)', () => {
    const c = JSON.parse(creatureText), g = JSON.parse(gaitText);
    expect(c.joints.map((j: { name: string }) => j.name)).toEqual(['__proto__', 'constructor']);
    expect(c.links.map((l: { name: string }) => l.name)).toEqual(['toString', 'hasOwnProperty', '__proto__']);
    expect(Object.hasOwn(c.initial.jointDeg, '__proto__')).toBe(true);
    expect(Object.getPrototypeOf(g.poses[0])).toBe(Object.prototype);
    expect(Object.keys(g.poses[0])).toEqual(['__proto__', 'constructor']);
  });

  it('validate and round-trip exactly, alone, against the creature and embedded', () => {
    const c = ok(parseCreatureText(creatureText));
    expect(serialiseCreature(c)).toBe(creatureText);
    const g = ok(parseGaitText(gaitText, c));
    expect(serialiseGait(g)).toBe(gaitText);
    expect(Object.hasOwn(g.poses[1], '__proto__')).toBe(true);
    const embedded = serialiseGait({ ...JSON.parse(gaitText), creatureFile: JSON.parse(creatureText) });
    expect(serialiseGait(ok(parseGaitText(embedded)))).toBe(embedded);
  });

  it('round-trip through a share link', async () => {
    const state = { creature: JSON.parse(creatureText), gait: JSON.parse(gaitText), settings: { constructor: 1, __proto__x: 2 } };
    const back = ok(await decodeShare(await encodeShare(state)));
    expect(serialiseCreature(back.creature)).toBe(creatureText);
    expect(serialiseGait(back.gait)).toBe(gaitText);
    expect(JSON.stringify(back.settings)).toBe(JSON.stringify(state.settings));
  });

  it('are checked like any other name: ranges, values, unknown joints', () => {
    const c = ok(parseCreatureText(creatureText));
    const g = JSON.parse(gaitText);
    // zod's records skip a `__proto__` key, value and all: our loader checks it.
    expect(z.record(z.string(), z.number()).safeParse(JSON.parse('{"__proto__": "x"}')).success).toBe(true);
    expect(errors(parseGait(JSON.parse(gaitText.replace('"__proto__": 110', '"__proto__": "x"'))))).toEqual(['poses[0].__proto__: must be a number']);
    expect(errors(parseGait({ ...g, poses: g.poses.map((p: object, k: number) => (k === 1 ? JSON.parse(JSON.stringify(p).replace(/"__proto__":[^,]+/, '"__proto__":500')) : p)) }, c)))
      .toEqual([expect.stringMatching(/^poses\[1\]\.__proto__: 500 is outside the joint's range \[110, 130\]$/)]);
    expect(errors(parseCreatureText(creatureText.replace('"__proto__": 120', '"__proto__": "up"')))).toEqual(['initial.jointDeg.__proto__: must be a number']);
    // A gait for plain Luxo names joints this creature lacks, and the other way round.
    const luxo = ok(parseCreatureText(read('creatures/luxo.json')));
    expect(errors(parseGaitText(gaitText, luxo))).toContain('poses[0].__proto__: no joint named "__proto__"');
    expect(errors(parseCreatureText(creatureText.replace('"format"', '"__proto__": 1, "format"')))).toEqual(['__proto__: unknown field']);
    // A format called like a prototype property is an unknown version, not a crash.
    expect(errors(parseCreature({ ...JSON.parse(creatureText), format: 'constructor' }))).toEqual([
      'format: unknown format version "constructor" (this version of Windup reads "windup-creature/1")',
    ]);
  });
});

describe('root causes first', () => {
  const C = JSON.parse(read('creatures/luxo.json')), G = JSON.parse(read('gaits/luxo-hop.json'));
  const check = (change: (c: any, g: any) => void): string[] => {
    const c = structuredClone(C), g = structuredClone(G);
    change(c, g);
    const rc = parseCreature(c);
    return errors(rc.ok ? parseGait(g, rc.value) : rc);
  };

  // The five follow-on cases: before, the follow-on was listed first (and the root cause was
  // hidden in "+1 more" in the app), or followed without a hint to the name meant.
  it('a misspelt joint name in a pose, before the joint it leaves missing', () => {
    expect(check((c, g) => { g.poses[0].A1x = g.poses[0].A1; delete g.poses[0].A1; })).toEqual([
      'poses[0].A1x: no joint named "A1x" (did you mean "A1"?)',
      'poses[0].A1: required (actuated joint)',
    ]);
  });

  it('a misspelt field, before the required field it leaves missing (top level and nested)', () => {
    expect(check((c) => { c.formt = c.format; delete c.format; })).toEqual(['formt: unknown field (did you mean "format"?)', 'format: required']);
    expect(check((c) => { c.links[0].lenght = c.links[0].length; delete c.links[0].length; }))
      .toEqual(['links[0].lenght: unknown field (did you mean "length"?)', 'links[0].length: required']);
    expect(check((c) => { c.joints[1].actuator.pk = c.joints[1].actuator.kp; delete c.joints[1].actuator.kp; }))
      .toEqual(['joints[1].actuator.pk: unknown field (did you mean "kp"?)', 'joints[1].actuator.kp: required']);
    expect(check((c, g) => { g.duration = g.durations; delete g.durations; })).toEqual(['duration: unknown field (did you mean "durations"?)', 'durations: required']);
    // An unknown field that is no misspelling leaves a missing one a root cause of its own.
    expect(check((c) => { c.tempo = 1; delete c.name; })).toEqual(['name: required', 'tempo: unknown field']);
  });

  it('a misspelt actuator, before "needs an actuator or a passive spring"', () => {
    expect(check((c) => { c.joints[0].actuater = c.joints[0].actuator; delete c.joints[0].actuator; }))
      .toEqual(['joints[0].actuater: unknown field (did you mean "actuator"?)', 'joints[0]: needs an actuator or a passive spring (neither is given)']);
  });

  it('a misspelt child or link name, before the link left unconnected', () => {
    expect(check((c) => { c.joints[0].child = 'lowr'; })).toEqual([
      'joints[0].child: no link named "lowr" (did you mean "lower"?)',
      'links[1]: link "lower" is not connected to the root "base" (no joint has it as its child)',
    ]);
    expect(check((c) => { c.links[1].name = 'lowerx'; })).toEqual([
      'joints[0].child: no link named "lower" (did you mean "lowerx"?)',
      'joints[1].parent: no link named "lower" (did you mean "lowerx"?)',
      'links[1]: link "lowerx" is not connected to the root "base" (no joint has it as its child)',
    ]);
  });

  it('hints for misspelt names in root, initial angles and events', () => {
    expect(check((c) => { c.root = 'bsae'; })).toEqual(['root: no link named "bsae" (did you mean "base"?)']);
    expect(check((c) => { c.initial.jointDeg.a2 = c.initial.jointDeg.A2; delete c.initial.jointDeg.A2; })).toEqual(['initial.jointDeg.a2: no joint named "a2" (did you mean "A2"?)']);
    expect(check((c, g) => { g.format = 'windup-gait/2'; g.events = g.poses.map(() => null); g.events[1] = { on: 'touchdown', link: 'uper' }; }))
      .toEqual(['events[1].link: no link named "uper" (did you mean "upper"?)']);
    expect(check((c) => { c.root = 'somethingelse'; })).toEqual(['root: no link named "somethingelse"']); // nothing near it
  });
});

describe('decodeFileBytes', () => {
  const enc = (s: string) => new TextEncoder().encode(s);
  it('decodes UTF-8, dropping a byte-order mark', () => {
    expect(decodeFileBytes(enc('{"name": "ünï ✓ 🦘"}'))).toEqual({ ok: true, value: '{"name": "ünï ✓ 🦘"}' });
    expect(decodeFileBytes(new Uint8Array([0xef, 0xbb, 0xbf, 0x7b, 0x7d]))).toEqual({ ok: true, value: '{}' });
  });

  it('refuses invalid UTF-8 with the offset of the first bad byte, instead of replacing it', () => {
    const bad = (bytes: number[]) => errors(decodeFileBytes(new Uint8Array(bytes)));
    expect(bad([0x7b, 0x22, 0xff, 0x22, 0x7d])).toEqual(['not UTF-8 text (byte 0xff at offset 2); save the file as UTF-8']);
    expect(bad([0x61, 0x62, 0xe9, 0x74])[0]).toMatch(/byte 0xe9 at offset 2/); // Latin-1 "é"
    expect(bad([0x61, 0xc0, 0xaf])[0]).toMatch(/byte 0xc0 at offset 1/); // overlong "/"
    expect(bad([0xed, 0xa0, 0x80])[0]).toMatch(/byte 0xed at offset 0/); // a UTF-16 surrogate
    expect(bad([0x61, 0x62, 0x63, 0xf0, 0x9f, 0xa6])[0]).toMatch(/byte 0xf0 at offset 3/); // cut short
  });

  it('refuses more bytes than the limit', () => {
    expect(errors(decodeFileBytes(new Uint8Array(11), 10))).toEqual(['too large: more than 10 bytes; refused']);
    expect(errors(decodeFileBytes(new Uint8Array(MAX_FILE_BYTES + 1)))).toEqual(['too large: more than 8388608 bytes (8 MB); refused']);
    expect(decodeFileBytes(new Uint8Array(10), 10).ok).toBe(true);
  });
});
