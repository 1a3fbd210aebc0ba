// The look of a drawn export (Lottie, animated SVG, sprite sheet, GIF), shared with the app's
// canvas (src/ui/render-creature.ts imports these constants), and the one camera and scene that
// every drawn format uses, so that they all put a link's pixels in the same place. Pure TS.
//
// A scene is the frame table mapped through a fixed camera: per frame and link, the screen point
// of the link frame's origin and its screen rotation; per joint, its screen point. Screen y points
// down, so a counter-clockwise world angle θ is the screen rotation −θ (SVG's rotate(−θ°)), and a
// point (ax, ay) of a link frame is (ax·s, −ay·s) in the link's screen frame.
import { MAX_DRAW_PX, MIN_DRAW_PX } from '../limits.ts';
import type { CreatureFile } from '../formats/types.ts';
import { cos, sin } from '../sim/fmath.ts';
import type { FrameTable } from './frames.ts';

export const LINK_COLOUR = '#3f6fb5';
export const FRAGILE_COLOUR = '#d9822b';
export const OUTLINE_COLOUR = '#1d2f4d';
export const JOINT_FILL = '#ffffff';
export const GROUND_FILL = '#ece8df';
export const GROUND_LINE = '#6b645a';
export const BOX_OUTLINE_PX = 1;
export const JOINT_OUTLINE_PX = 1.5;
export const GROUND_LINE_PX = 1.5;
/** A rod's stroke width and a joint dot's radius at `scale` px per metre (never thinner than 3 px). */
export const rodWidth = (scale: number) => Math.max(3, 0.008 * scale);
export const jointRadius = (scale: number) => Math.max(3, 0.004 * scale);

/** Drawing settings for the formats that draw the creature (ignored by the data formats). */
export interface DrawOptions {
  width: number; // px
  height: number; // px
  background: string | null; // '#rrggbb' (or '#rgb'), or null for transparent
}

/** Where the ground line sits (fraction of the height from the top, as the app's camera) and the
 *  free margin kept around the motion (fraction of the smaller side). */
const GROUND_AT = 0.78;
const MARGIN = 0.05;
const DEG = 180 / Math.PI;

export interface DrawCamera {
  scale: number; // px per metre
  centreX: number; // world x at the picture's centre, m
  groundY: number; // picture y of the ground line, px
}

/** A '#rgb' or '#rrggbb' colour as [r, g, b] (0–255), or null when it is neither. */
export function parseHexColour(text: string): [number, number, number] | null {
  const m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(text);
  if (!m) return null;
  const h = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
  return [0, 2, 4].map((i) => parseInt(h.slice(i, i + 2), 16)) as [number, number, number];
}

/** A problem with the drawing settings, naming the setting (`width`, `height`, `background`), or null. */
export function checkDraw(d: DrawOptions): string | null {
  for (const key of ['width', 'height'] as const) {
    const v = d[key];
    if (!(Number.isInteger(v) && v >= MIN_DRAW_PX && v <= MAX_DRAW_PX)) return `${key}: must be a whole number of pixels in [${MIN_DRAW_PX}, ${MAX_DRAW_PX}] (got ${v})`;
  }
  if (d.background !== null && !parseHexColour(d.background)) return `background: must be a colour #rrggbb or #rgb, or none (got "${d.background}")`;
  return null;
}

/** One fixed camera for the whole export: every frame's links (the travel kept or removed, as the
 *  table has it) fit inside the picture with a margin, the ground line where the app puts it. */
export function exportCamera(t: FrameTable, creature: CreatureFile, d: DrawOptions): DrawCamera {
  const nL = t.linkNames.length;
  const half = creature.links.map((l) => (l.height ?? 0) / 2);
  let minX = Infinity, maxX = -Infinity, maxY = 0;
  for (let k = 0; k < t.count; k++) {
    for (let i = 0; i < nL; i++) {
      const at = k * nL + i, a = t.angle[at], L = t.linkLength[i];
      const x0 = t.originX[at], y0 = t.originY[at], x1 = x0 + cos(a) * L, y1 = y0 + sin(a) * L;
      minX = Math.min(minX, x0 - half[i], x1 - half[i]);
      maxX = Math.max(maxX, x0 + half[i], x1 + half[i]);
      maxY = Math.max(maxY, y0 + half[i], y1 + half[i]);
    }
  }
  const groundY = GROUND_AT * d.height, margin = MARGIN * Math.min(d.width, d.height);
  const scale = Math.min((d.width - 2 * margin) / Math.max(maxX - minX, 1e-3), (groundY - margin) / Math.max(maxY, 1e-3));
  return { scale, centreX: (minX + maxX) / 2, groundY };
}

export interface DrawnLink {
  name: string;
  colour: string;
  lengthPx: number;
  heightPx: number; // 0: a rod of width rodWidth
}

export interface DrawnJoint {
  name: string;
  child: number; // link index whose frame carries the joint point
  anchorPx: [number, number]; // the joint point in that link's screen frame
}

/** The table mapped through the camera. Per frame and link ([k·links + i]): screen x, y (px) of
 *  the link frame's origin, its screen rotation (degrees, clockwise on screen, unwrapped so that
 *  consecutive frames differ by less than 180°) and its cos/sin (of the world angle); per frame
 *  and joint, the joint's screen point. */
export interface DrawScene {
  width: number;
  height: number;
  background: string | null;
  camera: DrawCamera;
  groundYPx: number;
  rodWidthPx: number;
  jointRadiusPx: number;
  links: DrawnLink[];
  joints: DrawnJoint[];
  count: number;
  fps: number;
  x: Float64Array;
  y: Float64Array;
  rotDeg: Float64Array;
  cos: Float64Array;
  sin: Float64Array;
  jointX: Float64Array;
  jointY: Float64Array;
}

export function drawScene(t: FrameTable, creature: CreatureFile, d: DrawOptions): DrawScene {
  const cam = exportCamera(t, creature, d);
  const s = cam.scale, nL = t.linkNames.length, nJ = t.jointNames.length;
  const X = (x: number) => d.width / 2 + (x - cam.centreX) * s;
  const Y = (y: number) => cam.groundY - y * s;
  const sc: DrawScene = {
    width: d.width, height: d.height, background: d.background, camera: cam, groundYPx: cam.groundY,
    rodWidthPx: rodWidth(s), jointRadiusPx: jointRadius(s),
    links: creature.links.map((l, i) => ({ name: l.name, colour: l.fragile ? FRAGILE_COLOUR : LINK_COLOUR, lengthPx: t.linkLength[i] * s, heightPx: (l.height ?? 0) * s })),
    joints: t.jointNames.map((name, j) => ({ name, child: t.jointChild[j], anchorPx: [t.childAnchor[j][0] * s, -t.childAnchor[j][1] * s] })),
    count: t.count, fps: t.fps,
    x: new Float64Array(t.count * nL), y: new Float64Array(t.count * nL), rotDeg: new Float64Array(t.count * nL),
    cos: new Float64Array(t.count * nL), sin: new Float64Array(t.count * nL),
    jointX: new Float64Array(t.count * nJ), jointY: new Float64Array(t.count * nJ),
  };
  for (let k = 0; k < t.count; k++) {
    for (let i = 0; i < nL; i++) {
      const at = k * nL + i, a = t.angle[at];
      sc.x[at] = X(t.originX[at]);
      sc.y[at] = Y(t.originY[at]);
      sc.cos[at] = cos(a);
      sc.sin[at] = sin(a);
      let r = -a * DEG;
      if (k > 0) {
        const prev = sc.rotDeg[at - nL];
        r -= 360 * Math.round((r - prev) / 360);
      }
      sc.rotDeg[at] = r;
    }
    for (let j = 0; j < nJ; j++) {
      sc.jointX[k * nJ + j] = X(t.pivotX[k * nJ + j]);
      sc.jointY[k * nJ + j] = Y(t.pivotY[k * nJ + j]);
    }
  }
  return sc;
}

/** Frames a looping player shows: all of them, or all but the last when the table is one seamless
 *  cycle whose last frame is its first again (it would show twice at every wrap). */
export const shownFrames = (count: number, loop: boolean) => (loop && count > 1 ? count - 1 : count);
