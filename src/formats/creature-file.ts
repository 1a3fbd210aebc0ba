// Load and save creature files: structure by the zod schema, then the cross-references and the
// joint tree. The semantic checks read the raw input defensively (skipping parts of the wrong
// type, which the schema already reports) so that one pass reports every error in the file.
import { creatureCountIssues, depthError } from './bounds.ts';
import {
  actuatorSchema, creatureSchema, groundSchema, initialSchema, jointSchema, limitsSchema, linkSchema, passiveSchema,
} from './creature-schema.ts';
import { append, didYouMean, EAGER_MATCHES, formatIssue, fromZod, isObject, parseJsonText, quote, toResult, type Issue, type Path } from './issues.ts';
import { closest } from './suggest.ts';
import { CREATURE_FORMAT, GAIT_FORMAT, type CreatureFile, type Result } from './types.ts';

/** Validates already-parsed JSON. On success the value is a deep clone of the input itself, not
 *  zod's output, so key order, absent optional fields and keys such as `__proto__` survive a
 *  round trip exactly. A value nested deeper than MAX_JSON_DEPTH is refused before anything
 *  (structuredClone, zod) walks it. */
export function parseCreature(input: unknown): Result<CreatureFile> {
  const deep = depthError(input);
  if (deep) return { ok: false, errors: [deep] };
  return toResult(creatureIssues(input), () => structuredClone(input) as CreatureFile);
}

/** Every field name of a creature file, for `did you mean` after an unknown one. */
export const CREATURE_KEYS: readonly string[] = [...new Set([creatureSchema, groundSchema, linkSchema, actuatorSchema, passiveSchema, limitsSchema, jointSchema, initialSchema]
  .flatMap((sc) => Object.keys(sc.shape)).concat('dt'))];
const JOINT_KEYS = new Set(Object.keys(jointSchema.shape));

export function parseCreatureText(text: string): Result<CreatureFile> {
  const json = parseJsonText(text);
  return json.ok ? parseCreature(json.value) : json;
}

export function serialiseCreature(c: CreatureFile): string {
  return JSON.stringify(c, null, 2) + '\n';
}

/** All problems of a creature file, unformatted (gait-file.ts re-roots them under `creatureFile`).
 *  The caller has checked the depth (depthError). A file over a count limit gets only those. */
export function creatureIssues(input: unknown): Issue[] {
  const wrongFormat = formatIssue(input, CREATURE_FORMAT, 'creature', { [GAIT_FORMAT]: 'gait' });
  if (wrongFormat.length > 0) return wrongFormat;
  const tooMany = creatureCountIssues(input);
  if (tooMany.length > 0) return tooMany;
  const parsed = creatureSchema.safeParse(input);
  const issues = parsed.success ? [] : fromZod(parsed.error, CREATURE_KEYS);
  if (isObject(input)) append(issues, semanticIssues(input));
  return issues;
}

const str = (x: unknown): string | undefined => (typeof x === 'string' ? x : undefined);
const fin = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);
const list = (x: unknown): unknown[] => (Array.isArray(x) ? x : []);

type Push = (path: Path, message: string, more?: Partial<Issue>) => void;

function semanticIssues(c: Record<string, unknown>): Issue[] {
  const out: Issue[] = [];
  const push: Push = (path, message, more) => out.push({ path, message, ...more });
  const links = list(c.links);
  const joints = list(c.joints);
  // Names cannot be looked up in a list that is not a list; the schema has said so already.
  const linksKnown = Array.isArray(c.links), jointsKnown = Array.isArray(c.joints);

  const linkIndex = uniqueNames(links, 'links', 'link', push);
  const jointByName = new Map<string, Record<string, unknown>>();
  for (const [name, i] of uniqueNames(joints, 'joints', 'joint', push)) jointByName.set(name, joints[i] as Record<string, unknown>);

  const root = str(c.root);
  const rootOk = root !== undefined && linkIndex.has(root);
  const linkNames = () => linkIndex.keys();
  if (root !== undefined && !rootOk && linksKnown) push(['root'], `no link named ${quote(root)}`, { hint: () => didYouMean(root, linkNames()) });

  // parentOf: child link → parent link, from the first joint naming each child. A child whose
  // joint names a missing parent is in `broken`: already reported, not reported again below.
  const parentOf = new Map<string, string>();
  const parentJoint = new Map<string, number>();
  const broken = new Set<string>();
  // A child naming no link (a misspelling, most likely of a link that is now no joint's child):
  // the "not connected" of that link follows from it.
  let childMissing = false;
  const orphans = () => [...linkIndex.keys()].filter((l) => l !== root && !parentJoint.has(l));
  joints.forEach((j, i) => {
    if (!isObject(j)) return;
    if (!linksKnown) return checkJointKind(j, i, push);
    const parent = str(j.parent), child = str(j.child);
    const parentOk = parent !== undefined && linkIndex.has(parent);
    if (parent !== undefined && !parentOk) push(['joints', i, 'parent'], `no link named ${quote(parent)}`, { hint: () => didYouMean(parent, linkNames()) });
    if (child !== undefined && !linkIndex.has(child)) {
      childMissing = true;
      push(['joints', i, 'child'], `no link named ${quote(child)}`, { hint: () => didYouMean(child, orphans()) });
    } else if (child !== undefined && child === root) push(['joints', i, 'child'], `"${child}" is the root link, which cannot be a joint's child`);
    else if (child !== undefined && parentJoint.has(child)) {
      const first = parentJoint.get(child)!;
      const firstName = str((joints[first] as Record<string, unknown>).name) ?? `joints[${first}]`;
      push(['joints', i, 'child'], `link "${child}" is already the child of joint "${firstName}"`);
    } else if (child !== undefined) {
      parentJoint.set(child, i);
      if (parentOk) parentOf.set(child, parent);
      else broken.add(child);
    }
    checkJointKind(j, i, push);
  });

  if (rootOk && jointsKnown) checkTree(linkIndex, root, parentOf, broken, childMissing, push);
  if (jointsKnown) checkInitial(c.initial, jointByName, push);
  return out;
}

/** name → index of its first use; later uses are duplicates. */
function uniqueNames(items: unknown[], field: string, kind: string, push: Push): Map<string, number> {
  const index = new Map<string, number>();
  items.forEach((item, i) => {
    const name = isObject(item) ? str(item.name) : undefined;
    if (name === undefined) return;
    if (index.has(name)) push([field, i, 'name'], `duplicate ${kind} name "${name}"`);
    else index.set(name, i);
  });
  return index;
}

function checkJointKind(j: Record<string, unknown>, i: number, push: Push): void {
  const hasActuator = j.actuator !== undefined, hasPassive = j.passive !== undefined;
  if (hasActuator && hasPassive) push(['joints', i], 'has both actuator and passive; give exactly one');
  // Beside an unknown field ("actuater"), the missing actuator follows from the misspelling.
  let followOn = false;
  for (const k of Object.keys(j).slice(0, EAGER_MATCHES)) if (!JOINT_KEYS.has(k) && closest(k, ['actuator', 'passive'])) followOn = true;
  if (!hasActuator && !hasPassive) push(['joints', i], 'needs an actuator or a passive spring (neither is given)', { followOn });
  checkRange(j.actuator, ['joints', i, 'actuator'], push);
  checkRange(j.limits, ['joints', i, 'limits'], push);
}

function checkRange(x: unknown, path: Path, push: Push): void {
  if (isObject(x) && fin(x.minDeg) && fin(x.maxDeg) && x.minDeg > x.maxDeg)
    push([...path, 'minDeg'], `must be ≤ maxDeg (${x.minDeg} > ${x.maxDeg})`);
}

/** Every link must reach the root by following parents. With at most one parent per link, the
 *  only ways to miss it are a link no joint has as child (the top of a detached piece) and a
 *  cycle; those are reported, and the links hanging below them, which follow, are not. */
function checkTree(
  linkIndex: Map<string, number>, root: string,
  parentOf: Map<string, string>, broken: Set<string>, childMissing: boolean, push: Push,
): void {
  for (const [name, i] of linkIndex)
    if (name !== root && !parentOf.has(name) && !broken.has(name))
      push(['links', i], `link "${name}" is not connected to the root "${root}" (no joint has it as its child)`, { followOn: childMissing });
  const done = new Set<string>();
  for (const start of linkIndex.keys()) {
    const walk: string[] = [];
    let at: string | undefined = start;
    while (at !== undefined && !done.has(at) && !walk.includes(at)) { walk.push(at); at = parentOf.get(at); }
    if (at !== undefined && walk.includes(at)) reportCycle(walk.slice(walk.indexOf(at)), linkIndex, parentOf, push);
    for (const l of walk) done.add(l);
  }
}

/** `joints: cycle through links a → b → a`, parent before child, from the first-listed link. */
function reportCycle(members: string[], linkIndex: Map<string, number>, parentOf: Map<string, string>, push: Push): void {
  const childOf = new Map(members.map((m) => [parentOf.get(m)!, m]));
  const first = members.reduce((a, b) => (linkIndex.get(a)! <= linkIndex.get(b)! ? a : b));
  const names = [first];
  for (let l = childOf.get(first)!; l !== first; l = childOf.get(l)!) names.push(l);
  push(['joints'], `cycle through links ${[...names, first].join(' → ')}`);
}

function checkInitial(initial: unknown, jointByName: Map<string, Record<string, unknown>>, push: Push): void {
  if (!isObject(initial) || !isObject(initial.jointDeg)) return;
  const jointDeg = initial.jointDeg;
  const unnamed = () => [...jointByName.keys()].filter((n) => !Object.hasOwn(jointDeg, n));
  protoValue(jointDeg, ['initial', 'jointDeg'], push);
  for (const [name, deg] of Object.entries(jointDeg)) {
    const path = ['initial', 'jointDeg', name];
    const joint = jointByName.get(name);
    if (!joint) { push(path, `no joint named ${quote(name)}`, { hint: () => didYouMean(name, unnamed()) }); continue; }
    const a = joint.actuator;
    if (fin(deg) && isObject(a) && fin(a.minDeg) && fin(a.maxDeg) && a.minDeg <= a.maxDeg && (deg < a.minDeg || deg > a.maxDeg))
      push(path, `${deg} is outside the joint's range [${a.minDeg}, ${a.maxDeg}]`);
  }
}

/** zod's records skip a `__proto__` key (so as not to set the prototype of what they build), and
 *  with it the check of its value; a joint may be called that, so its angle is checked here. */
export function protoValue(record: Record<string, unknown>, path: Path, push: Push): void {
  if (!Object.hasOwn(record, '__proto__')) return;
  const v = record['__proto__'];
  if (typeof v !== 'number') push([...path, '__proto__'], 'must be a number');
  else if (!Number.isFinite(v)) push([...path, '__proto__'], 'must be a finite number');
}
