// Choosing the root (issue 10 item 1): any link can be the root. The joints on the path from the old
// root to the new one are turned round (parent ↔ child, anchors swapped, angle θ → −θ, so ranges,
// rest angles and hard limits become [−max, −min]); the new root's world frame at the initial pose
// becomes `initial`, so the creature starts exactly where it was. The joints keep their names and
// their place in the file (pose vectors keep their order); the gait's angles for the turned joints
// change sign with `rerootGait`. Scores measured on the root (distance) now follow the new root.
import type { CreatureFile, GaitFile, JointSpec } from '../../formats/types.ts';
import { checked, jointDeg, linkPoses, type Edit } from './designer.ts';

const DEG = Math.PI / 180;
// Sums of angles in degrees carry float dust (29.999999999999996); 10 decimals of a degree move a
// 1-m lever by under 2e-12 m; positions are kept to 1e-15 m.
const cleanDeg = (v: number) => Number(v.toFixed(10)) || 0;
const cleanPos = (v: number) => Number(v.toFixed(15)) || 0;
const negRange = <T extends { minDeg: number; maxDeg: number }>(r: T): T => ({ ...r, minDeg: -r.maxDeg || 0, maxDeg: -r.minDeg || 0 });

/** The joints from the current root down to link `name` (the ones re-rooting turns round). */
export function rootPath(c: CreatureFile, name: string): JointSpec[] {
  const path: JointSpec[] = [];
  for (let at = name; at !== c.root;) {
    const j = c.joints.find((x) => x.child === at);
    if (!j) return [];
    path.unshift(j);
    at = j.parent;
  }
  return path;
}

/** The creature with link `name` as its root, at the same initial pose in the world. */
export function reroot(c: CreatureFile, name: string): Edit {
  if (!c.links.some((l) => l.name === name)) return { ok: false, error: `no link named “${name}”` };
  if (name === c.root) return { ok: false, error: `“${name}” is already the root`, link: name };
  const path = rootPath(c, name);
  if (path.length === 0) return { ok: false, error: `link “${name}” is not connected to the root`, link: name };
  const poses = linkPoses(c), p = poses.get(name)!;
  const out = structuredClone(c);
  const turned = new Set(path.map((j) => j.name));
  const jointDegOut: Record<string, number> = { ...out.initial.jointDeg };
  for (const j of out.joints) {
    if (!turned.has(j.name)) continue;
    const angle = jointDeg(c, c.joints.find((x) => x.name === j.name)!);
    const [parent, child] = [j.child, j.parent];
    const [pa, ca] = [j.childAnchor ?? [0, 0], j.parentAnchor];
    j.parent = parent;
    j.child = child;
    j.parentAnchor = [pa[0], pa[1]];
    if (ca[0] === 0 && ca[1] === 0) delete j.childAnchor;
    else j.childAnchor = [ca[0], ca[1]];
    if (j.actuator) j.actuator = negRange(j.actuator);
    if (j.passive) j.passive = { ...j.passive, restDeg: -j.passive.restDeg || 0 };
    if (j.limits) j.limits = negRange(j.limits);
    jointDegOut[j.name] = -angle || 0;
  }
  out.root = name;
  out.initial = { ...out.initial, rootPosition: [cleanPos(p.x), cleanPos(p.y)], rootAngleDeg: cleanDeg(c.initial.rootAngleDeg + path.reduce((s, j) => s + jointDeg(c, j), 0)), jointDeg: jointDegOut };
  // A spinning start: the new root's origin moves with v + ω × r (every joint starts at rest).
  const w = (c.initial.rootAngularVelocityDeg ?? 0) * DEG;
  if (c.initial.rootVelocity || w !== 0) {
    const [vx, vy] = c.initial.rootVelocity ?? [0, 0];
    const rx = p.x - c.initial.rootPosition[0], ry = p.y - c.initial.rootPosition[1];
    out.initial.rootVelocity = [cleanPos(vx - w * ry), cleanPos(vy + w * rx)];
  }
  return checked(out);
}

/** The gait for the re-rooted creature: the turned joints' angles change sign. */
export function rerootGait(c: CreatureFile, name: string, gait: GaitFile): GaitFile {
  const turned = new Set(rootPath(c, name).map((j) => j.name));
  const out = structuredClone(gait);
  for (const pose of out.poses) for (const k of Object.keys(pose)) if (turned.has(k)) pose[k] = -pose[k] || 0;
  return out;
}
