// Mutations of shipped files as a hostile user would make them: a number set to an extreme, a
// field deleted, renamed or of another type, deep nesting, long strings, repeated elements, tiny
// timing values, a joint or link renamed everywhere to a name like `__proto__`, and damage to the
// text itself (cut short, a character flipped, a line doubled). Every op picks its place with a
// plain integer (`sel`, taken modulo the candidates), so fast-check shrinks a failure towards the
// first candidate and the smallest op.
import fc from 'fast-check';

export type Json = null | boolean | number | string | Json[] | { [key: string]: Json };
type Obj = { [key: string]: Json };
type Path = (string | number)[];

/** A value to put in a file: JSON, or a raw number literal JSON.stringify cannot write. */
export type Val = Json | { raw: string };

// Raw text goes into the tree as a marker string naming its entry here, and render() writes the
// text in its place: number literals JSON.stringify cannot write, and deep nests, which stay text
// (JSON.stringify and the walks here would overflow the stack on them).
const raws: string[] = [];
const rawMarker = (text: string): string => `\u0001raw:${raws.push(text) - 1}\u0001`;
const isRaw = (v: Val): v is { raw: string } => typeof v === 'object' && v !== null && !Array.isArray(v) && Object.keys(v).length === 1 && typeof (v as { raw?: unknown }).raw === 'string';
const place = (v: Val): Json => (isRaw(v) ? rawMarker(v.raw) : structuredClone(v)); // a copy: constants are shared

export const EXTREME_NUMBERS: Val[] = [
  0, { raw: '-0' }, 1e-300, 5e-324, 1e308, -1e308, -1, 0.5, 1e21, 2 ** 53 + 1,
  { raw: '123456789012345678901234567890' }, { raw: '1e400' }, { raw: '-1e400' }, { raw: '1e-400' },
  'NaN', 'Infinity', '-0',
];
/** For simulation.dt and the durations: the values that hang a trial when accepted. */
export const TIMING_VALUES: Val[] = [1e-12, 5e-324, 1e-300, 1e-9, 1e-7, 1e-6, 1e-5, 0, { raw: '-0' }, 1e308, { raw: '1e-400' }];
export const OTHER_VALUES: Val[] = ['1', '', true, false, null, [], {}, [1, 2], { a: 1 }, 'x'.repeat(300)];
export const HOSTILE_NAMES = [
  '__proto__', 'constructor', 'prototype', 'toString', 'hasOwnProperty', 'valueOf', '', ' ', 'a,b', 'a"b', '=1+1',
  '\u001b[2J\u001b[H', 'x\ny', 'x\r\ny', '\u0000', 'bell\u0007', '\u202etxt', '\ud800', 'é', 'A1', 'base', 'n'.repeat(201),
];

export type Op =
  | { kind: 'number'; sel: number; value: Val }
  | { kind: 'timing'; which: 'dt' | 'one' | 'all'; sel: number; value: Val }
  | { kind: 'delete'; sel: number }
  | { kind: 'rename'; sel: number; name: string }
  | { kind: 'type'; sel: number; value: Val }
  | { kind: 'nest'; sel: number; depth: number; shape: 'array' | 'object' }
  | { kind: 'long'; sel: number; length: number }
  | { kind: 'repeat'; sel: number; times: number }
  | { kind: 'name'; what: 'joint' | 'link'; sel: number; name: string; keepInitial: boolean };

export type TextOp =
  | { kind: 'truncate'; at: number }
  | { kind: 'flip'; at: number; ch: string }
  | { kind: 'insert'; at: number; text: string }
  | { kind: 'dupLine'; at: number }
  | { kind: 'dropLine'; at: number };

const sel = fc.nat({ max: 1_000_000 });
const name = fc.oneof({ weight: 3, arbitrary: fc.constantFrom(...HOSTILE_NAMES) }, { weight: 1, arbitrary: fc.string({ maxLength: 6 }) });

export const opArb: fc.Arbitrary<Op> = fc.oneof(
  { weight: 4, arbitrary: fc.record({ kind: fc.constant('number' as const), sel, value: fc.constantFrom(...EXTREME_NUMBERS) }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('timing' as const), which: fc.constantFrom('dt' as const, 'one' as const, 'all' as const), sel, value: fc.constantFrom(...TIMING_VALUES) }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('delete' as const), sel }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('rename' as const), sel, name }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('type' as const), sel, value: fc.constantFrom(...OTHER_VALUES, ...EXTREME_NUMBERS) }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('nest' as const), sel, depth: fc.constantFrom(10, 100, 1000, 5000), shape: fc.constantFrom('array' as const, 'object' as const) }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('long' as const), sel, length: fc.constantFrom(201, 20_001, 100_001, 1_000_000) }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('repeat' as const), sel, times: fc.constantFrom(2, 21, 300, 3000) }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('name' as const), what: fc.constantFrom('joint' as const, 'link' as const), sel, name, keepInitial: fc.boolean() }) },
);

/** A rename alone: a joint or link renamed everywhere (keepInitial false: the joint's initial
 *  angle is dropped, which the format allows: "joints not named start at 0"). */
export const renameArb = fc.record({ kind: fc.constant('name' as const), what: fc.constantFrom('joint' as const, 'link' as const), sel, name, keepInitial: fc.boolean() });

const at = fc.nat({ max: 9999 }); // per ten thousand of the text's length
const ch = fc.oneof(fc.constantFrom('"', '{', '}', '[', ']', ',', ':', '\\', '0', '-', 'e', ' ', '\u0000', '\u001b', '\ud800', 'é', '\n'), fc.string({ minLength: 1, maxLength: 1 }));
export const textOpArb: fc.Arbitrary<TextOp> = fc.oneof(
  fc.record({ kind: fc.constant('truncate' as const), at }),
  fc.record({ kind: fc.constant('flip' as const), at, ch }),
  fc.record({ kind: fc.constant('insert' as const), at, text: fc.string({ maxLength: 12 }) }),
  fc.record({ kind: fc.constant('dupLine' as const), at }),
  fc.record({ kind: fc.constant('dropLine' as const), at }),
);

/** One fuzz case: which shipped pair, which of its files the ops change (a name op renames in
 *  both, consistently), and at most one text op, applied to that file's text. */
export interface FileCase { pair: number; target: 'creature' | 'gait'; ops: Op[]; text: TextOp[] }
export const fileCaseArb = (nPairs: number): fc.Arbitrary<FileCase> => fc.record({
  pair: fc.nat({ max: nPairs - 1 }),
  target: fc.constantFrom('creature' as const, 'gait' as const),
  ops: fc.array(opArb, { minLength: 1, maxLength: 3 }),
  text: fc.oneof({ weight: 4, arbitrary: fc.constant([] as TextOp[]) }, { weight: 1, arbitrary: fc.array(textOpArb, { minLength: 1, maxLength: 1 }) }),
});

// ---- applying ops to a JSON tree ----------------------------------------------------------------

const isObj = (x: unknown): x is Obj => typeof x === 'object' && x !== null && !Array.isArray(x);

/** Sets an own property, even `__proto__` (plain assignment would change the prototype). */
function setOwn(o: Obj, key: string, v: Json): void {
  Object.defineProperty(o, key, { value: v, writable: true, enumerable: true, configurable: true });
}

/** Every path below the root down to MAX_PATH_DEPTH (ops need not reach inside a deep nest),
 *  parents before children. Iterative: a tree may already be nested past the stack's depth. */
const MAX_PATH_DEPTH = 100;
function paths(root: Json): Path[] {
  const out: Path[] = [];
  const todo: [Json, Path][] = [[root, []]];
  for (let i = 0; i < todo.length; i++) {
    const [x, p] = todo[i];
    if (p.length >= MAX_PATH_DEPTH) continue;
    const kids: [string | number, Json][] = Array.isArray(x) ? x.map((v, k) => [k, v]) : isObj(x) ? Object.keys(x).map((k) => [k, x[k]]) : [];
    for (const [k, v] of kids) { out.push([...p, k]); todo.push([v, [...p, k]]); }
  }
  return out;
}

const get = (root: Json, p: Path): Json => p.reduce<Json>((x, k) => (x as Record<string | number, Json>)[k], root);
const parentOf = (root: Json, p: Path) => ({ parent: get(root, p.slice(0, -1)) as Obj | Json[], key: p[p.length - 1] });

function replace(root: Json, p: Path, v: Json): void {
  const { parent, key } = parentOf(root, p);
  if (Array.isArray(parent)) parent[key as number] = v;
  else setOwn(parent, key as string, v);
}

/** An object with `key` renamed to `to` in place, keeping key order (a clash overwrites). */
function renameKey(o: Obj, key: string, to: string): void {
  const entries = Object.keys(o).map((k) => [k === key ? to : k, o[k]] as const);
  for (const k of Object.keys(o)) delete o[k];
  for (const [k, v] of entries) setOwn(o, k, v);
}

const pick = <T>(xs: T[], s: number): T | undefined => (xs.length === 0 ? undefined : xs[s % xs.length]);

/** Applies `op` to `tree` (the creature or the gait) in place; the root itself is never replaced.
 *  A timing op or a rename changes its own field of `creature` / `gait` (a rename both). */
export function applyOp(tree: Obj, op: Op, creature: Obj, gait: Obj): void {
  const all = paths(tree);
  switch (op.kind) {
    case 'number': {
      const p = pick(all.filter((q) => typeof get(tree, q) === 'number'), op.sel);
      if (p) replace(tree, p, place(op.value));
      return;
    }
    case 'timing': {
      if (op.which === 'dt') { if (isObj(creature.simulation)) setOwn(creature.simulation, 'dt', place(op.value)); return; }
      const d = gait.durations;
      if (!Array.isArray(d) || d.length === 0) return;
      if (op.which === 'one') d[op.sel % d.length] = place(op.value);
      else d.fill(place(op.value));
      return;
    }
    case 'delete': {
      const p = pick(all, op.sel);
      if (!p) return;
      const { parent, key } = parentOf(tree, p);
      if (Array.isArray(parent)) parent.splice(key as number, 1);
      else delete parent[key as string];
      return;
    }
    case 'rename': {
      const p = pick(all.filter((q) => typeof q[q.length - 1] === 'string'), op.sel);
      if (p) renameKey(get(tree, p.slice(0, -1)) as Obj, p[p.length - 1] as string, op.name);
      return;
    }
    case 'type': {
      const p = pick(all, op.sel);
      if (p) replace(tree, p, place(op.value));
      return;
    }
    case 'nest': {
      const p = pick(all, op.sel);
      if (!p) return;
      const [open, close] = op.shape === 'array' ? ['[', ']'] : ['{"a":', '}'];
      replace(tree, p, rawMarker(open.repeat(op.depth) + render(get(tree, p)).trimEnd() + close.repeat(op.depth)));
      return;
    }
    case 'long': {
      const strings = all.filter((q) => typeof get(tree, q) === 'string');
      const p = pick(strings.length > 0 ? strings : all, op.sel);
      if (p) replace(tree, p, 'x'.repeat(op.length));
      return;
    }
    case 'repeat': {
      const p = pick(all.filter((q) => typeof q[q.length - 1] === 'number'), op.sel);
      if (!p) return;
      const { parent, key } = parentOf(tree, p);
      const v = (parent as Json[])[key as number];
      (parent as Json[]).splice(key as number, 0, ...Array.from({ length: op.times - 1 }, () => structuredClone(v)));
      return;
    }
    case 'name':
      return op.what === 'joint' ? renameJoint(creature, gait, op.sel, op.name, op.keepInitial) : renameLink(creature, gait, op.sel, op.name);
  }
}

/** A joint renamed in the creature, its initial angle and every pose of the gait. */
function renameJoint(c: Obj, g: Obj, s: number, to: string, keepInitial: boolean): void {
  const joint = pick(Array.isArray(c.joints) ? c.joints.filter(isObj) : [], s);
  if (!joint || typeof joint.name !== 'string') return;
  const from = joint.name;
  setOwn(joint, 'name', to);
  const initial = c.initial;
  if (isObj(initial) && isObj(initial.jointDeg) && Object.hasOwn(initial.jointDeg, from)) {
    if (keepInitial) renameKey(initial.jointDeg, from, to);
    else delete initial.jointDeg[from];
  }
  if (Array.isArray(g.poses)) for (const pose of g.poses) if (isObj(pose) && Object.hasOwn(pose, from)) renameKey(pose, from, to);
}

/** A link renamed in the creature (root, joints' parent and child) and in the gait's events. */
function renameLink(c: Obj, g: Obj, s: number, to: string): void {
  const link = pick(Array.isArray(c.links) ? c.links.filter(isObj) : [], s);
  if (!link || typeof link.name !== 'string') return;
  const from = link.name;
  setOwn(link, 'name', to);
  if (c.root === from) setOwn(c, 'root', to);
  if (Array.isArray(c.joints)) for (const j of c.joints) if (isObj(j)) for (const k of ['parent', 'child']) if (j[k] === from) setOwn(j, k, to);
  if (Array.isArray(g.events)) for (const e of g.events) if (isObj(e) && e.link === from) setOwn(e, 'link', to);
}

// ---- text ---------------------------------------------------------------------------------------

/** The tree as a file (two-space indent like the shipped files), raw literals written in place. */
export function render(tree: Json): string {
  return JSON.stringify(tree, null, 2).replace(/"\\u0001raw:(\d+)\\u0001"/g, (_, i: string) => raws[Number(i)]) + '\n';
}

export function applyTextOp(text: string, op: TextOp): string {
  const i = Math.floor((op.at / 10_000) * text.length);
  switch (op.kind) {
    case 'truncate': return text.slice(0, i);
    case 'flip': return text.slice(0, i) + op.ch + text.slice(i + 1);
    case 'insert': return text.slice(0, i) + op.text + text.slice(i);
    case 'dupLine':
    case 'dropLine': {
      const lines = text.split('\n');
      const k = Math.floor((op.at / 10_000) * lines.length);
      if (op.kind === 'dupLine') lines.splice(k, 0, lines[k]);
      else lines.splice(k, 1);
      return lines.join('\n');
    }
  }
}

export interface MutatedPair { creatureText: string; gaitText: string; creature: Obj; gait: Obj }

/** The case applied to copies of its seed pair. */
export function mutatePair(seed: { creature: Record<string, unknown>; gait: Record<string, unknown> }, c: FileCase): MutatedPair {
  raws.length = 0;
  const creature = structuredClone(seed.creature) as Obj, gait = structuredClone(seed.gait) as Obj;
  for (const op of c.ops) applyOp(c.target === 'creature' ? creature : gait, op, creature, gait);
  let creatureText = render(creature), gaitText = render(gait);
  for (const op of c.text) {
    if (c.target === 'creature') creatureText = applyTextOp(creatureText, op);
    else gaitText = applyTextOp(gaitText, op);
  }
  return { creatureText, gaitText, creature, gait };
}
