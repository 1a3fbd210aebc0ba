// Lottie (bodymovin JSON, issue 11 item 3): one shape layer per link, keyframed position and
// rotation at every frame, in the creature's colours as the app draws them (draw-style.ts). A rod
// is a round-capped stroke from the link frame's origin to its tip, a box a filled, outlined rect;
// each joint is a white dot on its own layer, parented to its child link's layer at the joint
// point, so it follows with no keyframes of its own. `fr` is the fps, keyframe k sits at frame k,
// and `op − ip` is the number of frames shown: all of them, or, for a seamless loop, all but the
// last (frame N is frame 0 again). Keyframes are linear, so a player running faster than the fps
// interpolates between simulated frames; rotations are unwrapped (no spin across ±180°).
import type { CreatureFile } from '../formats/types.ts';
import { BOX_OUTLINE_PX, drawScene, GROUND_FILL, GROUND_LINE, GROUND_LINE_PX, JOINT_FILL, JOINT_OUTLINE_PX, OUTLINE_COLOUR, parseHexColour, shownFrames, type DrawOptions, type DrawScene } from './draw-style.ts';
import type { FrameTable } from './frames.ts';

/** Pixels and degrees to 1/100: 0.01° moves the tip of a 100-px link by 0.02 px. */
const r2 = (v: number) => Math.round(v * 100) / 100 || 0;
const LINEAR_IN = { x: 1, y: 1 }, LINEAR_OUT = { x: 0, y: 0 };
const LINEAR_IN_1 = { x: [1], y: [1] }, LINEAR_OUT_1 = { x: [0], y: [0] };

const colour = (hex: string) => [...parseHexColour(hex)!.map((c) => r2(c / 255)), 1];
const fixed = (k: unknown) => ({ a: 0, k });
const fill = (hex: string) => ({ ty: 'fl', c: fixed(colour(hex)), o: fixed(100), r: 1 });
const stroke = (hex: string, w: number, cap = 2) => ({ ty: 'st', c: fixed(colour(hex)), o: fixed(100), w: fixed(r2(w)), lc: cap, lj: 2 });
const groupTransform = { ty: 'tr', p: fixed([0, 0]), a: fixed([0, 0]), s: fixed([100, 100]), r: fixed(0), o: fixed(100), sk: fixed(0), sa: fixed(0) };
const group = (nm: string, ...it: unknown[]) => ({ ty: 'gr', nm, it: [...it, groupTransform] });
const path = (v: [number, number][], closed: boolean) => ({ ty: 'sh', ks: fixed({ i: v.map(() => [0, 0]), o: v.map(() => [0, 0]), v, c: closed }) });

function layer(ind: number, nm: string, ln: string, op: number, ks: Record<string, unknown>, shapes: unknown[], parent?: number) {
  const l: Record<string, unknown> = { ddd: 0, ind, ty: 4, nm, ln, sr: 1, ks: { o: fixed(100), a: fixed([0, 0, 0]), s: fixed([100, 100, 100]), ...ks }, ao: 0, shapes, ip: 0, op, st: 0, bm: 0 };
  if (parent !== undefined) l.parent = parent;
  return l;
}

function linkShapes(sc: DrawScene, i: number): unknown[] {
  const l = sc.links[i];
  if (l.heightPx > 0) {
    const rect = { ty: 'rc', p: fixed([r2(l.lengthPx / 2), 0]), s: fixed([r2(l.lengthPx), r2(l.heightPx)]), r: fixed(0) };
    return [group('box', rect, stroke(OUTLINE_COLOUR, BOX_OUTLINE_PX, 1), fill(l.colour))];
  }
  return [group('rod', path([[0, 0], [r2(l.lengthPx), 0]], false), stroke(l.colour, sc.rodWidthPx))];
}

/** Keyframes of one link: position [x, y] and rotation (°) at every frame. */
function linkMotion(sc: DrawScene, i: number): Record<string, unknown> {
  const nL = sc.links.length, p: unknown[] = [], r: unknown[] = [];
  if (sc.count === 1) return { p: fixed([r2(sc.x[i]), r2(sc.y[i])]), r: fixed(r2(sc.rotDeg[i])) };
  for (let k = 0; k < sc.count; k++) {
    const at = k * nL + i, last = k === sc.count - 1;
    p.push(last ? { t: k, s: [r2(sc.x[at]), r2(sc.y[at])] } : { t: k, s: [r2(sc.x[at]), r2(sc.y[at])], i: LINEAR_IN, o: LINEAR_OUT });
    r.push(last ? { t: k, s: [r2(sc.rotDeg[at])] } : { t: k, s: [r2(sc.rotDeg[at])], i: LINEAR_IN_1, o: LINEAR_OUT_1 });
  }
  return { p: { a: 1, k: p }, r: { a: 1, k: r } };
}

/** The Lottie JSON of the table drawn at `draw`; `loop`: the table is one seamless cycle. */
export function framesLottie(t: FrameTable, creature: CreatureFile, draw: DrawOptions, loop = false): string {
  const sc = drawScene(t, creature, draw);
  const op = shownFrames(sc.count, loop), nL = sc.links.length;
  const still = { p: fixed([0, 0]), r: fixed(0) };
  const layers: unknown[] = [];
  // Top first: joints over links, later links over earlier ones (the app's order), the ground, the background.
  for (let j = sc.joints.length - 1; j >= 0; j--) {
    const jt = sc.joints[j], rj = sc.jointRadiusPx;
    const dot = { ty: 'el', p: fixed([0, 0]), s: fixed([r2(2 * rj), r2(2 * rj)]) };
    layers.push(layer(1 + nL + j, `joint ${jt.name}`, `windup-joint-${j}`, op, { p: fixed([r2(jt.anchorPx[0]), r2(jt.anchorPx[1])]), r: fixed(0) },
      [group('dot', dot, stroke(OUTLINE_COLOUR, JOINT_OUTLINE_PX), fill(JOINT_FILL))], 1 + jt.child));
  }
  for (let i = nL - 1; i >= 0; i--) layers.push(layer(1 + i, sc.links[i].name, `windup-link-${i}`, op, linkMotion(sc, i), linkShapes(sc, i)));
  const gy = r2(sc.groundYPx), w = sc.width, h = sc.height;
  const band = { ty: 'rc', p: fixed([w / 2, r2((gy + h) / 2)]), s: fixed([w, r2(h - gy)]), r: fixed(0) };
  layers.push(layer(100000, 'ground', 'windup-ground', op, still, [
    group('line', path([[0, gy], [w, gy]], false), stroke(GROUND_LINE, GROUND_LINE_PX, 1)),
    group('band', band, fill(GROUND_FILL)),
  ]));
  if (sc.background) {
    const bg = { ty: 'rc', p: fixed([w / 2, h / 2]), s: fixed([w, h]), r: fixed(0) };
    layers.push(layer(100001, 'background', 'windup-background', op, still, [group('fill', bg, fill(sc.background))]));
  }
  return JSON.stringify({ v: '5.7.4', fr: sc.fps, ip: 0, op, w, h, nm: `${creature.name} (Windup)`, ddd: 0, assets: [], layers, markers: [] });
}
