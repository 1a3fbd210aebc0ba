// Build mode's operations (issue 10 item 1): pure functions on a creature file, DOM-free. Each
// returns a new creature that passes the file schema (parseCreature), or a one-line error naming
// the link or joint at fault; the input is never changed. Geometry is in world metres at the
// initial pose: what is drawn is the creature's `initial` (rootPosition, rootAngleDeg, jointDeg).
// A blank page has no creature (a file needs a link): the first drawn link makes one.
import { parseCreature } from '../../formats/creature-file.ts';
import { CREATURE_FORMAT, type CreatureFile, type JointSpec, type LinkSpec, type Vec2 } from '../../formats/types.ts';
import { BUILD_MAX_LINK, BUILD_MIN_LINK, MAX_CONTACTS_PER_LINK } from '../../limits.ts';

export type Edit = { ok: true; creature: CreatureFile } | { ok: false; error: string; link?: string; joint?: string };

const DEG = Math.PI / 180;
// Defaults of a drawn toy: the shipped creatures' world (docs/creatures.md) and Luxo's proportions.
const LINEAR_DENSITY = 1 / 6; // kg/m: a 6-cm arm weighs 10 g, as Luxo's
const RANGE_HALF_DEG = 45; // a new joint can swing ±45° about the angle it was drawn at
const HOLD_SAG_RAD = 2 * DEG; // kp holds the new link's own weight with about 2° of sag
const MIN_KP = 0.02; // N·m/rad, so that a tiny link still has a motor
const KD_PER_KP = 0.02; // s: the joint's time constant kd/kp (Luxo's A1: 0.001 / 0.05)
const CORNER_SNAP = 0.01; // m: a contact this close to an end or corner goes there

export interface LinkPose { name: string; x: number; y: number; angle: number; length: number; height: number } // angle in rad

const round = (v: number, digits = 6) => Number(v.toFixed(digits));
const roundDeg = (v: number) => Number(v.toFixed(2));
/** An angle in degrees brought to (−180, 180]. */
export const wrapDeg = (d: number) => { const r = ((((d + 180) % 360) + 360) % 360) - 180; return r === -180 ? 180 : r; };

/** A blank creature's world: gravity, ground and time step as the shipped toys. */
export function blankWorld(name: string): Omit<CreatureFile, 'links' | 'root' | 'joints' | 'initial'> {
  return { format: CREATURE_FORMAT, name, gravity: 9.81, ground: { stiffness: 2000, damping: 10, friction: 1 }, simulation: { dt: 1e-4 } };
}

/** The world frame of every link at the initial pose (root first, then parents before children). */
export function linkPoses(c: CreatureFile): Map<string, LinkPose> {
  const out = new Map<string, LinkPose>();
  const byName = new Map(c.links.map((l) => [l.name, l]));
  const pose = (l: LinkSpec, x: number, y: number, angle: number): LinkPose => ({ name: l.name, x, y, angle, length: l.length, height: l.height ?? 0 });
  const root = byName.get(c.root)!;
  out.set(c.root, pose(root, c.initial.rootPosition[0], c.initial.rootPosition[1], c.initial.rootAngleDeg * DEG));
  const queue = [c.root];
  while (queue.length > 0) {
    const p = out.get(queue.shift()!)!;
    for (const j of c.joints.filter((j) => j.parent === p.name)) {
      const a = p.angle + jointDeg(c, j) * DEG;
      const [ax, ay] = toWorld(p, j.parentAnchor);
      const [cx, cy] = j.childAnchor ?? [0, 0];
      const x = ax - (Math.cos(a) * cx - Math.sin(a) * cy), y = ay - (Math.sin(a) * cx + Math.cos(a) * cy);
      out.set(j.child, pose(byName.get(j.child)!, x, y, a));
      queue.push(j.child);
    }
  }
  return out;
}

export function jointDeg(c: CreatureFile, j: JointSpec): number {
  const given = c.initial.jointDeg && Object.hasOwn(c.initial.jointDeg, j.name) ? c.initial.jointDeg[j.name] : undefined;
  return given ?? j.passive?.restDeg ?? 0;
}

export const toWorld = (p: LinkPose, [lx, ly]: Vec2): Vec2 => [p.x + Math.cos(p.angle) * lx - Math.sin(p.angle) * ly, p.y + Math.sin(p.angle) * lx + Math.cos(p.angle) * ly];
export const toLocal = (p: LinkPose, [wx, wy]: Vec2): Vec2 => {
  const dx = wx - p.x, dy = wy - p.y;
  return [Math.cos(p.angle) * dx + Math.sin(p.angle) * dy, -Math.sin(p.angle) * dx + Math.cos(p.angle) * dy];
};

/** A name not yet used by a link or joint: `base1`, `base2`, … */
export function uniqueName(c: CreatureFile | null, base: string): string {
  const taken = new Set([...(c?.links ?? []).map((l) => l.name), ...(c?.joints ?? []).map((j) => j.name)]);
  for (let i = 1; ; i++) if (!taken.has(`${base}${i}`)) return `${base}${i}`;
}

/** Checks with the file schema; an error names the link or joint its path points at. */
export function checked(c: CreatureFile): Edit {
  const r = parseCreature(c);
  if (r.ok) return { ok: true, creature: c };
  const e = r.errors[0];
  const m = /^(links|joints)\[(\d+)\]/.exec(e);
  const i = m ? Number(m[2]) : -1;
  if (m?.[1] === 'links' && c.links[i]) return { ok: false, error: `link “${c.links[i].name}”: ${e}`, link: c.links[i].name };
  if (m?.[1] === 'joints' && c.joints[i]) return { ok: false, error: `joint “${c.joints[i].name}”: ${e}`, joint: c.joints[i].name, link: c.joints[i].child };
  return { ok: false, error: e };
}

const fail = (error: string, more: { link?: string; joint?: string } = {}): Edit => ({ ok: false, error, ...more });

function span(a: Vec2, b: Vec2): { length: number; angleDeg: number } | string {
  const length = Math.hypot(b[0] - a[0], b[1] - a[1]);
  if (!(length >= BUILD_MIN_LINK)) return `a link must be at least ${BUILD_MIN_LINK * 100} cm long`;
  if (length > BUILD_MAX_LINK) return `a link must be at most ${BUILD_MAX_LINK} m long`;
  return { length: round(length), angleDeg: roundDeg(Math.atan2(b[1] - a[1], b[0] - a[0]) / DEG) };
}

const newLink = (name: string, length: number, contacts: Vec2[]): LinkSpec => ({ name, length, mass: Number((length * LINEAR_DENSITY).toPrecision(3)), contacts });

/** A new creature of one link (the root) from `a` to `b`, world metres, with contacts at both ends. */
export function newCreature(name: string, a: Vec2, b: Vec2): Edit {
  const s = span(a, b);
  if (typeof s === 'string') return fail(s);
  const root = newLink('body', s.length, [[0, 0], [s.length, 0]]);
  return checked({ ...blankWorld(name), links: [root], root: root.name, joints: [], initial: { rootPosition: [round(a[0]), round(a[1])], rootAngleDeg: s.angleDeg, jointDeg: {} } });
}

/** The actuator a new joint gets: ±45° about its drawn angle, kp holding the new link with ~2° of sag. */
function defaultActuator(angleDeg: number, link: LinkSpec, gravity: number) {
  const kp = Number(Math.max(MIN_KP, (link.mass * gravity * link.length) / 2 / HOLD_SAG_RAD).toPrecision(2));
  return { minDeg: roundDeg(angleDeg - RANGE_HALF_DEG), maxDeg: roundDeg(angleDeg + RANGE_HALF_DEG), kp, kd: Number((kp * KD_PER_KP).toPrecision(2)) };
}

/** A child link drawn from world point `a` on link `parent` (projected onto its axis) to `b`. */
export function addChild(c: CreatureFile, parent: string, a: Vec2, b: Vec2): Edit {
  const poses = linkPoses(c), p = poses.get(parent);
  if (!p) return fail(`no link named “${parent}”`);
  const u = Math.min(p.length, Math.max(0, toLocal(p, a)[0]));
  const start = toWorld(p, [u, 0]);
  const s = span(start, b);
  if (typeof s === 'string') return fail(s, { link: parent });
  const out = structuredClone(c);
  const link = newLink(uniqueName(c, 'link'), s.length, [[s.length, 0]]);
  const joint: JointSpec = { name: uniqueName(c, 'joint'), parent, child: link.name, parentAnchor: [round(u), 0] };
  const rel = wrapDeg(s.angleDeg - p.angle / DEG);
  joint.actuator = defaultActuator(rel, link, c.gravity);
  out.links.push(link);
  out.joints.push(joint);
  out.initial.jointDeg = { ...out.initial.jointDeg, [joint.name]: roundDeg(rel) };
  return checked(out);
}

/** Moves link `name`'s far end to world point `b`: its length and initial angle follow; anchors and
 *  contacts along it scale with it, and a joint range widens to take the new angle. */
export function moveEnd(c: CreatureFile, name: string, b: Vec2, density?: number): Edit {
  const p = linkPoses(c).get(name);
  if (!p) return fail(`no link named “${name}”`);
  const s = span([p.x, p.y], b);
  if (typeof s === 'string') return fail(s, { link: name });
  const out = structuredClone(c);
  const k = s.length / p.length;
  const link = out.links.find((l) => l.name === name)!;
  link.length = s.length;
  if (density !== undefined) link.mass = massOfDensity(link, density); // density mode: the mass follows the length
  link.contacts = link.contacts?.map(([x, y]) => [round(x * k), y]);
  if (link.com) link.com = [round(link.com[0] * k), link.com[1]];
  for (const j of out.joints) if (j.parent === name) j.parentAnchor = [round(j.parentAnchor[0] * k), j.parentAnchor[1]];
  const j = out.joints.find((j) => j.child === name);
  if (!j) out.initial.rootAngleDeg = s.angleDeg;
  else {
    const parent = linkPoses(c).get(j.parent)!;
    const rel = roundDeg(wrapDeg(s.angleDeg - parent.angle / DEG));
    out.initial.jointDeg = { ...out.initial.jointDeg, [j.name]: rel };
    if (j.actuator) { j.actuator.minDeg = Math.min(j.actuator.minDeg, rel); j.actuator.maxDeg = Math.max(j.actuator.maxDeg, rel); }
    if (j.limits) { j.limits.minDeg = Math.min(j.limits.minDeg, rel); j.limits.maxDeg = Math.max(j.limits.maxDeg, rel); }
  }
  return checked(out);
}

/** Moves link `name`'s start to world point `w`: a child's joint slides along its parent (projected
 *  onto the parent's axis, its subtree riding with it at the same angles); the root's start moves
 *  the whole creature. */
export function moveStart(c: CreatureFile, name: string, w: Vec2): Edit {
  const poses = linkPoses(c);
  if (!poses.has(name)) return fail(`no link named “${name}”`);
  const out = structuredClone(c);
  const j = out.joints.find((j) => j.child === name);
  if (!j) {
    if (![w[0], w[1]].every(Number.isFinite)) return fail('the start must be a point', { link: name });
    out.initial.rootPosition = [round(w[0]), round(w[1])];
    return checked(out);
  }
  const parent = poses.get(j.parent)!;
  j.parentAnchor = [round(Math.min(parent.length, Math.max(0, toLocal(parent, w)[0]))), j.parentAnchor[1]];
  return checked(out);
}

/** The mass of a link of `density`: kg/m along a rod, kg/m² over a box's length × height. */
export const massOfDensity = (link: Pick<LinkSpec, 'length' | 'height'>, density: number): number =>
  Number((density * link.length * (link.height ?? 1)).toPrecision(6));
/** A link's density from its mass, in the unit massOfDensity takes. */
export const densityOf = (link: Pick<LinkSpec, 'length' | 'height' | 'mass'>): number => Number((link.mass / (link.length * (link.height ?? 1))).toPrecision(6));

export interface LinkProps { mass?: number; density?: number; height?: number | null; fragile?: boolean }

/** Sets a link's mass (or its density: the mass follows from it and the shape), box height (null:
 *  a rod) or fragile flag. */
export function setLink(c: CreatureFile, name: string, props: LinkProps): Edit {
  const out = structuredClone(c);
  const link = out.links.find((l) => l.name === name);
  if (!link) return fail(`no link named “${name}”`);
  if (props.mass !== undefined) link.mass = props.mass;
  if (props.height === null) delete link.height;
  else if (props.height !== undefined) link.height = props.height;
  if (props.density !== undefined) {
    if (!(props.density > 0) || !Number.isFinite(props.density)) return fail(`link “${name}”: density must be a number > 0`, { link: name });
    link.mass = massOfDensity(link, props.density);
  }
  if (props.fragile !== undefined) { if (props.fragile) link.fragile = true; else delete link.fragile; }
  return checked(out);
}

/** Where a contact at world point `w` sits on link `p`: its nearest end or corner within 1 cm, else on the axis. */
export function snapContact(p: LinkPose, w: Vec2): Vec2 {
  const [lx, ly] = toLocal(p, w);
  const h = p.height / 2;
  const spots: Vec2[] = h > 0 ? [[0, -h], [p.length, -h], [p.length, h], [0, h]] : [[0, 0], [p.length, 0]];
  for (const s of spots) if (Math.hypot(s[0] - lx, s[1] - ly) <= CORNER_SNAP) return s;
  return [round(Math.min(p.length, Math.max(0, lx))), h > 0 ? (ly < 0 ? -h : h) : 0];
}

/** Adds a contact (index = -1) or moves contact `index` of link `name` to world point `w`, snapped. */
export function putContact(c: CreatureFile, name: string, index: number, w: Vec2): Edit {
  const p = linkPoses(c).get(name);
  if (!p) return fail(`no link named “${name}”`);
  const out = structuredClone(c);
  const link = out.links.find((l) => l.name === name)!;
  const list = link.contacts ?? [];
  const at = snapContact(p, w);
  if (index < 0) {
    if (list.length >= MAX_CONTACTS_PER_LINK) return fail(`link “${name}” has ${MAX_CONTACTS_PER_LINK} contacts, the most a link may have`, { link: name });
    if (list.some(([x, y]) => x === at[0] && y === at[1])) return fail(`link “${name}” already has a contact there`, { link: name });
    list.push(at);
  } else if (list[index]) list[index] = at;
  else return fail(`link “${name}” has no contact ${index}`, { link: name });
  link.contacts = list;
  return checked(out);
}

export function deleteContact(c: CreatureFile, name: string, index: number): Edit {
  const out = structuredClone(c);
  const link = out.links.find((l) => l.name === name);
  if (!link?.contacts?.[index]) return fail(`link “${name}” has no contact ${index}`, { link: name });
  link.contacts.splice(index, 1);
  return checked(out);
}

/** Hard limits (the file's `limits`): beyond [minDeg, maxDeg] a spring-damper pushes back (the sim's
 *  defaults 2 N·m/rad, 0.02 N·m·s/rad when stiffness, damping are not given). null: remove them. */
export interface LimitsProps { minDeg?: number; maxDeg?: number; stiffness?: number | null; damping?: number | null }
export interface JointProps { actuated?: boolean; kp?: number; kd?: number; minDeg?: number; maxDeg?: number; maxTorque?: number | null; restDeg?: number; limits?: LimitsProps | null }

/** Sets a joint's kind and gains. Actuated → passive keeps kp and kd, rest = the drawn angle; back again, ±45°. */
export function setJoint(c: CreatureFile, name: string, props: JointProps): Edit {
  const out = structuredClone(c);
  const j = out.joints.find((j) => j.name === name);
  if (!j) return fail(`no joint named “${name}”`);
  const angle = jointDeg(c, c.joints.find((x) => x.name === name)!);
  if (props.actuated === false && j.actuator) { j.passive = { restDeg: angle, kp: j.actuator.kp, kd: j.actuator.kd }; delete j.actuator; }
  if (props.actuated === true && j.passive) {
    j.actuator = { minDeg: roundDeg(angle - RANGE_HALF_DEG), maxDeg: roundDeg(angle + RANGE_HALF_DEG), kp: j.passive.kp, kd: j.passive.kd };
    delete j.passive;
  }
  const g = j.actuator ?? j.passive!;
  if (props.kp !== undefined) g.kp = props.kp;
  if (props.kd !== undefined) g.kd = props.kd;
  if (j.actuator) {
    if (props.minDeg !== undefined) j.actuator.minDeg = props.minDeg;
    if (props.maxDeg !== undefined) j.actuator.maxDeg = props.maxDeg;
    if (props.maxTorque === null) delete j.actuator.maxTorque;
    else if (props.maxTorque !== undefined) j.actuator.maxTorque = props.maxTorque;
  }
  if (j.passive && props.restDeg !== undefined) j.passive.restDeg = props.restDeg;
  if (props.limits === null) delete j.limits;
  else if (props.limits) {
    const l = props.limits;
    // Turned on: the motor's range (a spring: ±45° about its rest angle) until the user says otherwise.
    const lim = j.limits ?? (j.actuator ? { minDeg: j.actuator.minDeg, maxDeg: j.actuator.maxDeg } : { minDeg: roundDeg(j.passive!.restDeg - RANGE_HALF_DEG), maxDeg: roundDeg(j.passive!.restDeg + RANGE_HALF_DEG) });
    if (l.minDeg !== undefined) lim.minDeg = l.minDeg;
    if (l.maxDeg !== undefined) lim.maxDeg = l.maxDeg;
    for (const k of ['stiffness', 'damping'] as const) { if (l[k] === null) delete lim[k]; else if (l[k] !== undefined) lim[k] = l[k]; }
    j.limits = lim;
  }
  const r = checked(out);
  // The file allows a start beyond a hard limit, but the limit's spring would kick it at t = 0.
  if (r.ok && j.limits && (angle < j.limits.minDeg || angle > j.limits.maxDeg)) return fail(`joint “${name}”: the drawn angle ${angle}° is outside the hard limits [${j.limits.minDeg}, ${j.limits.maxDeg}]`, { joint: name, link: j.child });
  if (!r.ok && j.actuator && /outside the joint's range/.test(r.error)) return fail(`joint “${name}”: the drawn angle ${angle}° is outside the range [${j.actuator.minDeg}, ${j.actuator.maxDeg}]`, { joint: name, link: j.child });
  return r;
}

/** The links of `name`'s subtree, `name` first. */
export function subtree(c: CreatureFile, name: string): string[] {
  const out = [name];
  for (let i = 0; i < out.length; i++) for (const j of c.joints) if (j.parent === out[i]) out.push(j.child);
  return out;
}

/** Deletes link `name` with every link hanging from it (and their joints). The root cannot go. */
export function deleteLink(c: CreatureFile, name: string): Edit {
  if (name === c.root) return fail(`“${name}” is the root; start again with New instead`, { link: name });
  if (!c.links.some((l) => l.name === name)) return fail(`no link named “${name}”`);
  const gone = new Set(subtree(c, name));
  const out = structuredClone(c);
  out.links = out.links.filter((l) => !gone.has(l.name));
  const dropped = out.joints.filter((j) => gone.has(j.child)).map((j) => j.name);
  out.joints = out.joints.filter((j) => !gone.has(j.child));
  if (out.initial.jointDeg) for (const n of dropped) delete out.initial.jointDeg[n];
  return checked(out);
}

/**
 * Copies the limb hanging from link `name` (its subtree and the joint into it) onto the same
 * parent: `duplicate` at the same place (a near and a far leg), `mirror` reflected across the
 * parent's middle (a rear leg becomes a front leg): the first anchor (x, y) → (length − x, y), its
 * joint's angle θ → 180° − θ, deeper joints θ → −θ; in the copied links (x, y) → (x, −y).
 */
export function copyLimb(c: CreatureFile, name: string, how: 'duplicate' | 'mirror'): Edit {
  const top = c.joints.find((j) => j.child === name);
  if (!top) return fail(`“${name}” is the root; a limb hangs from another link`, { link: name });
  const links = subtree(c, name);
  const out = structuredClone(c);
  const rename = new Map<string, string>();
  const taken = structuredClone(c);
  for (const l of links) { const n = uniqueName(taken, 'link'); rename.set(l, n); taken.links.push({ name: n, length: 1, mass: 1 }); }
  const mirror = how === 'mirror';
  const parentLen = c.links.find((l) => l.name === top.parent)!.length;
  for (const l of links) {
    const copy = structuredClone(c.links.find((x) => x.name === l)!);
    copy.name = rename.get(l)!;
    if (mirror && copy.contacts) copy.contacts = copy.contacts.map(([x, y]) => [x, y === 0 ? 0 : -y]);
    if (mirror && copy.com) copy.com = [copy.com[0], -copy.com[1]];
    out.links.push(copy);
  }
  for (const j of c.joints.filter((j) => links.includes(j.child))) {
    const copy = structuredClone(j);
    const jn = uniqueName(taken, 'joint');
    taken.joints.push({ ...copy, name: jn });
    copy.name = jn;
    copy.child = rename.get(j.child)!;
    const first = j === top;
    if (!first) copy.parent = rename.get(j.parent)!;
    const angle = jointDeg(c, j);
    let flip = (d: number) => d;
    if (mirror) {
      flip = first ? (d) => 180 - d : (d) => -d;
      // The first anchor is in the parent's frame, reflected across its middle (x → L − x); deeper
      // ones are in mirrored links' frames, whose y axis is flipped.
      if (first) copy.parentAnchor = [round(parentLen - j.parentAnchor[0]), j.parentAnchor[1]];
      else copy.parentAnchor = [j.parentAnchor[0], -j.parentAnchor[1]];
      if (copy.childAnchor) copy.childAnchor = [copy.childAnchor[0], -copy.childAnchor[1]];
    }
    // Angles are brought near (−180, 180] as one shift, so a range and the angle in it stay together.
    const shift = mirror ? wrapDeg(flip(angle)) - flip(angle) : 0;
    const f = (d: number) => roundDeg(flip(d) + shift);
    if (copy.actuator) { const [a, b] = [f(j.actuator!.minDeg), f(j.actuator!.maxDeg)]; copy.actuator.minDeg = Math.min(a, b); copy.actuator.maxDeg = Math.max(a, b); }
    if (copy.passive) copy.passive.restDeg = f(j.passive!.restDeg);
    if (copy.limits) { const [a, b] = [f(j.limits!.minDeg), f(j.limits!.maxDeg)]; copy.limits.minDeg = Math.min(a, b); copy.limits.maxDeg = Math.max(a, b); }
    out.joints.push(copy);
    out.initial.jointDeg = { ...out.initial.jointDeg, [jn]: f(angle) };
  }
  return checked(out);
}

export interface WorldProps { gravity?: number; stiffness?: number; damping?: number; friction?: number; dt?: number }

export function setWorld(c: CreatureFile, props: WorldProps): Edit {
  const out = structuredClone(c);
  if (props.gravity !== undefined) out.gravity = props.gravity;
  if (props.stiffness !== undefined) out.ground.stiffness = props.stiffness;
  if (props.damping !== undefined) out.ground.damping = props.damping;
  if (props.friction !== undefined) out.ground.friction = props.friction;
  if (props.dt !== undefined) out.simulation.dt = props.dt;
  return checked(out);
}
