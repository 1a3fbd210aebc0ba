// A small software rasteriser for the sprite sheet and the GIF: the creature drawn like the app
// (background, ground band and line, links as round-capped rods or outlined boxes, joints as white
// dots with an outline) into RGBA bytes. No canvas: only + − × / and sqrt (correctly rounded in
// every engine) and the portable cos/sin of draw-style's scene, so Node and every browser give the
// same bytes. Edges are anti-aliased by coverage = clamp(½ − signed distance to the shape, 0, 1)
// at each pixel centre, composited "over" in premultiplied floats, rounded to bytes once.
import { GROUND_FILL, GROUND_LINE, GROUND_LINE_PX, JOINT_FILL, JOINT_OUTLINE_PX, OUTLINE_COLOUR, BOX_OUTLINE_PX, parseHexColour, type DrawScene } from './draw-style.ts';

type RGB = [number, number, number];
const rgb = (hex: string): RGB => parseHexColour(hex)!.map((c) => c / 255) as RGB;
const clamp01 = (v: number) => (v <= 0 ? 0 : v >= 1 ? 1 : v);

/** A pixel rectangle, inclusive: [x0, y0, x1, y1]; empty when x1 < x0. */
export type Rect = [number, number, number, number];

/** One picture being drawn: premultiplied RGBA floats, 0–1, and the rectangle drawn into since
 *  the last reset (a frame differs from the backdrop only there). */
class Canvas {
  readonly px: Float64Array;
  dirty: Rect = [0, 0, -1, -1];
  constructor(readonly w: number, readonly h: number) {
    this.px = new Float64Array(w * h * 4);
  }

  /** Paints `c` over pixel (x, y) with coverage a. */
  blend(x: number, y: number, c: RGB, a: number): void {
    if (a <= 0) return;
    const p = this.px, o = (y * this.w + x) * 4, keep = 1 - a;
    p[o] = c[0] * a + p[o] * keep;
    p[o + 1] = c[1] * a + p[o + 1] * keep;
    p[o + 2] = c[2] * a + p[o + 2] * keep;
    p[o + 3] = a + p[o + 3] * keep;
  }

  /** Visits the pixels of a box (clipped), calling `paint` with each pixel's centre and index. */
  box(x0: number, y0: number, x1: number, y1: number, paint: (cx: number, cy: number, x: number, y: number) => void): void {
    const xa = Math.max(0, Math.floor(x0)), xb = Math.min(this.w - 1, Math.ceil(x1));
    const ya = Math.max(0, Math.floor(y0)), yb = Math.min(this.h - 1, Math.ceil(y1));
    if (xb < xa || yb < ya) return;
    const d = this.dirty;
    if (d[2] < d[0]) this.dirty = [xa, ya, xb, yb];
    else this.dirty = [Math.min(d[0], xa), Math.min(d[1], ya), Math.max(d[2], xb), Math.max(d[3], yb)];
    for (let y = ya; y <= yb; y++) for (let x = xa; x <= xb; x++) paint(x + 0.5, y + 0.5, x, y);
  }
}

/** Draws the static part (background, ground) once; frames start from a copy of it. */
function backdrop(sc: DrawScene): Float64Array {
  const cv = new Canvas(sc.width, sc.height);
  if (sc.background) {
    const c = rgb(sc.background);
    for (let y = 0; y < sc.height; y++) for (let x = 0; x < sc.width; x++) cv.blend(x, y, c, 1);
  }
  const g = sc.groundYPx, band = rgb(GROUND_FILL), line = rgb(GROUND_LINE), hw = GROUND_LINE_PX / 2;
  for (let y = 0; y < sc.height; y++) {
    const fill = clamp01(y + 1 - g); // the part of row [y, y+1] below the ground line
    const stroke = clamp01(Math.min(y + 1, g + hw) - Math.max(y, g - hw));
    for (let x = 0; x < sc.width; x++) {
      cv.blend(x, y, band, fill);
      cv.blend(x, y, line, stroke);
    }
  }
  return cv.px;
}

function drawLinks(cv: Canvas, sc: DrawScene, k: number): void {
  const nL = sc.links.length, outline = rgb(OUTLINE_COLOUR);
  for (let i = 0; i < nL; i++) {
    const at = k * nL + i, l = sc.links[i], c = rgb(l.colour);
    const ox = sc.x[at], oy = sc.y[at], ux = sc.cos[at], uy = -sc.sin[at]; // the link's screen direction
    const L = l.lengthPx, tx = ox + ux * L, ty = oy + uy * L;
    if (l.heightPx > 0) {
      const hh = l.heightPx / 2, pad = hh + BOX_OUTLINE_PX + 1, hw = BOX_OUTLINE_PX / 2;
      cv.box(Math.min(ox, tx) - pad, Math.min(oy, ty) - pad, Math.max(ox, tx) + pad, Math.max(oy, ty) + pad, (px, py, x, y) => {
        const dx = px - ox, dy = py - oy;
        const u = dx * ux + dy * uy, v = -dx * uy + dy * ux;
        const d = Math.max(Math.abs(u - L / 2) - L / 2, Math.abs(v) - hh);
        cv.blend(x, y, c, clamp01(0.5 - d));
        cv.blend(x, y, outline, clamp01(hw + 0.5 - Math.abs(d)));
      });
    } else {
      const r = sc.rodWidthPx / 2, pad = r + 1, L2 = L * L;
      cv.box(Math.min(ox, tx) - pad, Math.min(oy, ty) - pad, Math.max(ox, tx) + pad, Math.max(oy, ty) + pad, (px, py, x, y) => {
        const dx = px - ox, dy = py - oy;
        const s = L2 > 0 ? Math.min(1, Math.max(0, (dx * (tx - ox) + dy * (ty - oy)) / L2)) : 0;
        const ex = dx - s * (tx - ox), ey = dy - s * (ty - oy);
        cv.blend(x, y, c, clamp01(0.5 - (Math.sqrt(ex * ex + ey * ey) - r)));
      });
    }
  }
}

function drawJoints(cv: Canvas, sc: DrawScene, k: number): void {
  const nJ = sc.joints.length, fill = rgb(JOINT_FILL), outline = rgb(OUTLINE_COLOUR);
  const r = sc.jointRadiusPx, hw = JOINT_OUTLINE_PX / 2, pad = r + hw + 1;
  for (let j = 0; j < nJ; j++) {
    const cx = sc.jointX[k * nJ + j], cy = sc.jointY[k * nJ + j];
    cv.box(cx - pad, cy - pad, cx + pad, cy + pad, (px, py, x, y) => {
      const d = Math.sqrt((px - cx) * (px - cx) + (py - cy) * (py - cy)) - r;
      cv.blend(x, y, fill, clamp01(0.5 - d));
      cv.blend(x, y, outline, clamp01(hw + 0.5 - Math.abs(d)));
    });
  }
}

/** Straight-alpha RGBA bytes of the premultiplied floats in rectangle r, into `out` (the same size). */
function toBytes(px: Float64Array, w: number, r: Rect, out: Uint8Array): void {
  for (let y = r[1]; y <= r[3]; y++) {
    for (let x = r[0], i = (y * w + x) * 4; x <= r[2]; x++, i += 4) {
      const a = px[i + 3];
      if (a <= 0) {
        out[i] = out[i + 1] = out[i + 2] = out[i + 3] = 0;
        continue;
      }
      out[i] = Math.round((255 * px[i]) / a);
      out[i + 1] = Math.round((255 * px[i + 1]) / a);
      out[i + 2] = Math.round((255 * px[i + 2]) / a);
      out[i + 3] = Math.round(255 * a);
    }
  }
}

/** Copies rectangle r of `from` into `to` (both w px wide, `n` values a pixel). */
function copyRect<T extends Float64Array | Uint8Array>(from: T, to: T, w: number, r: Rect, n: number): void {
  if (r[2] < r[0]) return;
  for (let y = r[1]; y <= r[3]; y++) to.set(from.subarray((y * w + r[0]) * n, (y * w + r[2] + 1) * n), (y * w + r[0]) * n);
}

/** The backdrop's RGBA bytes (every frame outside its drawn rectangle). */
export function backdropBytes(sc: DrawScene): Uint8Array {
  const out = new Uint8Array(sc.width * sc.height * 4);
  toBytes(backdrop(sc), sc.width, [0, 0, sc.width - 1, sc.height - 1], out);
  return out;
}

/** Draws frames 0 … frames − 1 of the scene. `frame(k, rgba, drawn)` gets each one's RGBA bytes
 *  (a buffer reused from frame to frame) and the rectangle where they differ from backdropBytes. */
export function rasterFrames(sc: DrawScene, frames: number, frame: (k: number, rgba: Uint8Array, drawn: Rect) => void): void {
  const w = sc.width, base = backdrop(sc), cv = new Canvas(w, sc.height);
  const rgba = backdropBytes(sc), baseBytes = rgba.slice();
  cv.px.set(base);
  let prev: Rect = [0, 0, -1, -1];
  for (let k = 0; k < frames; k++) {
    copyRect(base, cv.px, w, prev, 4);
    copyRect(baseBytes, rgba, w, prev, 4);
    cv.dirty = [0, 0, -1, -1];
    drawLinks(cv, sc, k);
    drawJoints(cv, sc, k);
    if (cv.dirty[2] >= cv.dirty[0]) toBytes(cv.px, w, cv.dirty, rgba);
    frame(k, rgba, cv.dirty);
    prev = cv.dirty;
  }
}

/** The colours the drawing is made of (for the GIF's fixed palette): background (if any), ground
 *  band and line, link, fragile link, outline, joint fill; 0–255. */
export function drawingColours(sc: DrawScene): RGB[] {
  const hex = [GROUND_FILL, GROUND_LINE, ...new Set(sc.links.map((l) => l.colour)), OUTLINE_COLOUR, JOINT_FILL];
  if (sc.background) hex.unshift(sc.background);
  return [...new Set(hex.map((h) => h.toLowerCase()))].map((h) => parseHexColour(h)!);
}
