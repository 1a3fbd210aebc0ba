// BVH (issue 11, item 3): the planar skeleton as a Biovision hierarchy, which Blender imports
// natively. The sim's plane is BVH's X-Y plane (y up, as BVH expects), z = 0 throughout, and every
// rotation is about Z, the axis normal to the plane (counter-clockwise positive, as in the sim).
//
// One BVH node per link, placed at the point it turns about: the root at its link frame's origin,
// with channels Xposition Yposition Zposition (its world position) and Zrotation (its world angle);
// every other link as a JOINT at its joint's point, Zrotation = the joint angle (child minus
// parent). Every node also carries Xrotation and Yrotation, always 0, in the classic Biovision
// order Zrotation Xrotation Yrotation: Blender's importer reads a rotation channel a node lacks
// from the last column of the motion line, so a Z-only node would import tilted out of the plane. A node's OFFSET is its joint point in the parent node's frame: parentAnchor − the
// parent's own childAnchor (both in the parent link's frame, which the parent node's rotation
// turns into the world). A link with no child joints ends in an End Site at its tip, (length, 0)
// in its link frame. Units: metres and degrees; Frame Time is 1/fps, one motion line per frame.
// Names become BVH-safe identifiers (letters, digits, _; made unique): BVH splits on whitespace,
// and three.js binds tracks by "name.property".
import type { FrameTable } from './frames.ts';

const DEG = 180 / Math.PI;

/** Link names made BVH identifiers: anything but [A-Za-z0-9_] becomes _, duplicates get _2, _3 … */
export function bvhNames(names: readonly string[]): string[] {
  const used = new Set<string>();
  return names.map((n) => {
    const base = n.replace(/[^A-Za-z0-9_]/g, '_') || 'link';
    let name = base;
    for (let k = 2; used.has(name); k++) name = `${base}_${k}`;
    used.add(name);
    return name;
  });
}

/** The BVH text of the table (its travel removed or kept as the table has it). */
export function framesBvh(t: FrameTable): string {
  const names = bvhNames(t.linkNames);
  const childJoints: number[][] = t.linkNames.map(() => []);
  t.jointParent.forEach((p, j) => childJoints[p].push(j));
  const order: number[] = []; // links in the order of their channels (depth first, as declared)
  const lines: string[] = ['HIERARCHY'];
  const anchorIn = (link: number): [number, number] => (t.linkJoint[link] < 0 ? [0, 0] : t.childAnchor[t.linkJoint[link]]);

  const node = (link: number, depth: number) => {
    const pad = '  '.repeat(depth);
    order.push(link);
    if (link === t.rootLink) {
      lines.push(`ROOT ${names[link]}`, '{', `  OFFSET 0 0 0`, `  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation`);
    } else {
      const j = t.linkJoint[link];
      const own = anchorIn(t.jointParent[j]);
      const [ax, ay] = t.parentAnchor[j];
      lines.push(`${pad}JOINT ${names[link]}`, `${pad}{`, `${pad}  OFFSET ${num(ax - own[0])} ${num(ay - own[1])} 0`, `${pad}  CHANNELS 3 Zrotation Xrotation Yrotation`);
    }
    const kids = childJoints[link];
    for (const j of kids) node(t.jointChild[j], depth + 1);
    if (kids.length === 0) {
      const [cx, cy] = anchorIn(link);
      lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${num(t.linkLength[link] - cx)} ${num(-cy)} 0`, `${pad}  }`);
    }
    lines.push(`${pad}}`);
  };
  node(t.rootLink, 0);

  lines.push('MOTION', `Frames: ${t.count}`, `Frame Time: ${num(1 / t.fps)}`);
  const nL = t.linkNames.length, nJ = t.jointNames.length;
  for (let k = 0; k < t.count; k++) {
    const r = k * nL + t.rootLink;
    const cells = [num(t.originX[r]), num(t.originY[r]), '0', num(t.angle[r] * DEG), '0', '0'];
    for (const link of order) if (link !== t.rootLink) cells.push(num(t.jointAngle[k * nJ + t.linkJoint[link]] * DEG), '0', '0');
    lines.push(cells.join(' '));
  }
  return lines.join('\n') + '\n';
}

/** Round-trip precision; −0 as 0. */
const num = (x: number) => (x === 0 ? '0' : String(x));
