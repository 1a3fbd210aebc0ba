// The structural schema of a creature file (DESIGN §4): shapes, types, signs and finiteness.
// Cross-references (names, the joint tree, ranges) are checked in creature-file.ts, because
// zod skips refinements once a part has failed and we want every error of a file at once.
import { z } from 'zod';

// No code generation: zod otherwise compiles object parsers with `new Function`, which the app's
// Content-Security-Policy (no eval) forbids; it also probes for eval, which a CSP reports.
z.config({ jitless: true });
import { MAX_CONTACTS_PER_LINK, MAX_DESCRIPTION_LENGTH, MAX_DT, MAX_LINKS, MAX_NAME_LENGTH, MIN_DT } from '../limits.ts';
import { CREATURE_FORMAT, type CreatureFile } from './types.ts';

const WHAT: Record<string, string> = {
  number: 'a number',
  string: 'a string',
  boolean: 'true or false',
  object: 'an object',
  record: 'an object',
  array: 'an array',
  tuple: 'an array',
};

/** Turns a zod issue into the short message that follows a field path ("must be ≥ 0"). */
export const humanError: z.core.$ZodErrorMap = (iss) => {
  // A missing key reaches its schema as undefined; JSON has no undefined, so this is "absent".
  if (iss.input === undefined && iss.code !== 'unrecognized_keys') return 'required';
  switch (iss.code) {
    case 'invalid_type':
      // z.number() refuses NaN and ±Infinity (JSON 1e999 parses to Infinity) as a type error.
      if (iss.expected === 'number' && typeof iss.input === 'number') return 'must be a finite number';
      return `must be ${WHAT[iss.expected] ?? iss.expected}`;
    case 'too_small':
      if (iss.origin === 'array') return iss.minimum === 1 ? 'must not be empty' : `must have at least ${iss.minimum} entries`;
      return `must be ${iss.inclusive ? '≥' : '>'} ${iss.minimum}`;
    case 'too_big':
      if (iss.origin === 'array') return `must have at most ${iss.maximum} entries${Array.isArray(iss.input) ? ` (it has ${iss.input.length})` : ''}`;
      if (iss.origin === 'string') return `must be at most ${iss.maximum} characters${typeof iss.input === 'string' ? ` (it has ${iss.input.length})` : ''}`;
      return `must be ${iss.inclusive ? '≤' : '<'} ${iss.maximum}`;
    case 'invalid_key': // a record key (a joint name in a pose) over the name limit
      return `a key of ${String(iss.input).length} characters (at most ${MAX_NAME_LENGTH})`;
    case 'invalid_value': {
      const vs = iss.values.map((v) => JSON.stringify(v));
      return vs.length === 1 ? `must be ${vs[0]}` : `must be one of ${vs.join(', ')}`;
    }
    case 'unrecognized_keys':
      return 'unknown field'; // expanded to one error per key by issues.ts
    default:
      return undefined; // zod's own message
  }
};

// Every schema and check carries humanError: zod looks up a message on the failing check
// first, so a message on the parent schema alone would not reach `.min()` and friends.
const e = { error: humanError };
export const num = () => z.number(e);
export const str = () => z.string(e);
export const nonNeg = () => num().min(0, e);
export const pos = () => num().gt(0, e);
/** A name (link, joint, creature) or a reference to one. */
export const name = () => str().max(MAX_NAME_LENGTH, e);
export const description = () => str().max(MAX_DESCRIPTION_LENGTH, e);
/** `1e-12 is below the smallest time step, 1e-6 s`: a bound with its unit, naming what it bounds. */
export const fmtNum = (x: number): string => (x !== 0 && Math.abs(x) < 1e-4 ? x.toExponential() : String(x));
export const bounded = (lo: number, hi: number, what: [string, string], unit: string) =>
  num().min(lo, { error: (iss) => `${fmtNum(iss.input as number)} is below the ${what[0]}, ${fmtNum(lo)} ${unit}` })
    .max(hi, { error: (iss) => `${fmtNum(iss.input as number)} is above the ${what[1]}, ${fmtNum(hi)} ${unit}` });
export const obj = <S extends z.core.$ZodLooseShape>(shape: S) => z.strictObject(shape, e);
export const vec2 = () =>
  z.tuple([num(), num()], {
    error: (iss) => (iss.code === 'invalid_type' && iss.input !== undefined) || iss.code === 'too_small' || iss.code === 'too_big'
      ? 'must be a pair [x, y] of numbers'
      : humanError(iss),
  });

const deg = (what: string) => num().describe(`${what}, degrees`);

export const groundSchema = obj({
  stiffness: nonNeg().describe('N/m per contact point, normal direction'),
  damping: nonNeg().describe('N·s/m per contact point, normal direction'),
  friction: nonNeg().describe('Coulomb friction coefficient μ'),
  tangentialStiffness: nonNeg().describe('N/m, default = stiffness').optional(),
  tangentialDamping: nonNeg().describe('N·s/m, default = damping').optional(),
});

export const linkSchema = obj({
  name: name(),
  length: pos().describe('m'),
  mass: pos().describe('kg'),
  height: pos().describe('m: a box of this height instead of a rod').optional(),
  com: vec2().describe('m, link frame; default [length/2, 0]').optional(),
  inertia: pos().describe('kg·m² about the centre of mass; default m(l² + h²)/12').optional(),
  contacts: z.array(vec2(), e).max(MAX_CONTACTS_PER_LINK, e).describe('m, link frame: the points that touch the ground').optional(),
  fragile: z.boolean(e).describe('with the fall guard on, a trial fails when this link touches the ground').optional(),
});

export const actuatorSchema = obj({
  minDeg: deg('lowest target angle'),
  maxDeg: deg('highest target angle, ≥ minDeg'),
  kp: nonNeg().describe('N·m/rad'),
  kd: nonNeg().describe('N·m·s/rad'),
  maxTorque: pos().describe('N·m').optional(),
});

export const passiveSchema = obj({
  restDeg: deg('rest angle'),
  kp: nonNeg().describe('N·m/rad'),
  kd: nonNeg().describe('N·m·s/rad'),
});

export const limitsSchema = obj({
  minDeg: deg('lower hard limit'),
  maxDeg: deg('upper hard limit, ≥ minDeg'),
  stiffness: nonNeg().describe('N·m/rad of the limit spring').optional(),
  damping: nonNeg().describe('N·m·s/rad of the limit damper').optional(),
});

export const jointSchema = obj({
  name: name(),
  parent: name().describe('link name'),
  child: name().describe('link name'),
  parentAnchor: vec2().describe('m, parent link frame'),
  childAnchor: vec2().describe('m, child link frame; default [0, 0]').optional(),
  actuator: actuatorSchema.optional(),
  passive: passiveSchema.optional(),
  limits: limitsSchema.optional(),
});

export const initialSchema = obj({
  rootPosition: vec2().describe('m, world position of the root link frame origin'),
  rootAngleDeg: deg('root link world angle'),
  jointDeg: z.record(name(), num(), e).describe('joint name → degrees; joints not named start at 0 (passive: restDeg)').optional(),
  rootVelocity: vec2().describe('m/s; default [0, 0]').optional(),
  rootAngularVelocityDeg: num().describe('deg/s; default 0').optional(),
});

export const creatureSchema = obj({
  format: z.literal(CREATURE_FORMAT, e),
  name: name(),
  description: description().optional(),
  gravity: nonNeg().describe('m/s², pointing −y'),
  ground: groundSchema,
  // MAX_DT is far coarser than any stable step for these stiff contacts; larger is a typo. Below
  // MIN_DT a trial would take millions of steps (src/limits.ts).
  simulation: obj({ dt: bounded(MIN_DT, MAX_DT, ['smallest time step', 'largest time step'], 's').describe('s, fixed time step') }),
  links: z.array(linkSchema, e).min(1, e).max(MAX_LINKS, e),
  root: name().describe('name of the root link'),
  joints: z.array(jointSchema, e).max(MAX_LINKS, e),
  initial: initialSchema,
});

// Compile-time checks, both ways: what the schema accepts is a CreatureFile, and every field
// CreatureFile allows is in the schema (strict objects would otherwise refuse valid files).
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
type Assert<T extends true> = T;
type _CreatureSchemaMatchesType = Assert<Same<z.infer<typeof creatureSchema>, CreatureFile>>;
