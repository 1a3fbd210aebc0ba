// Draws a creature and the ground on a 2D canvas from a model and a state whose kinematics are
// up to date. Links are rods (or boxes when the file gives a height), joints dots, contacts small
// ticks; the ground carries distance marks so that progress reads at a glance.
import type { Model } from '../../sim/model.ts';
import type { State } from '../../sim/state.ts';
import { FRAGILE_COLOUR, GROUND_FILL, GROUND_LINE, LINK_COLOUR, OUTLINE_COLOUR, jointRadius, rodWidth } from '../../export/draw-style.ts';

export interface Camera {
  scale: number; // px per metre
  centreX: number; // world x at the canvas centre, m
  groundY: number; // canvas y of the ground line, px
}

/**
 * A camera that fits the creature's initial pose into about 40 % of the canvas height. The rest
 * above it is headroom: gaits stretch the creature and hops lift it (at 45 %, Luxo's upper arm
 * came within 9 px of the top edge of a 420 px canvas at the top of every hop).
 */
export function fitCamera(m: Model, s: State, width: number, height: number): Camera {
  let minX = Infinity, maxX = -Infinity, maxY = 0;
  for (let b = 0; b < m.nBody; b++) {
    const ends = [0, m.length[b]];
    for (const e of ends) {
      const x = s.q[0] + s.ox[b] + s.cosA[b] * e;
      const y = s.q[1] + s.oy[b] + s.sinA[b] * e;
      minX = Math.min(minX, x);
      maxX = Math.max(maxX, x);
      maxY = Math.max(maxY, y);
    }
  }
  const size = Math.max(maxY, (maxX - minX) / 2, 0.02);
  return { scale: (0.4 * height) / size, centreX: (minX + maxX) / 2, groundY: height * 0.78 };
}

/** What is drawn besides the creature itself. */
export interface SceneExtras {
  ghost?: State | null; // a pose drawn faintly behind the creature (kinematics up to date)
  strobe?: readonly Float64Array[]; // earlier frames: per link x0, y0, x1, y1 in world metres
  forces?: boolean; // ground reaction arrows at touching contacts
  forceScale?: number; // m per N for the arrows, default 0.5 × the creature's size per weight
  /** Canvas px per CSS px (≥ 1) where the page shows the canvas smaller than its pixels (a narrow
   *  window): the marks drawn at a fixed size (distance labels and spacing, contact dots, joint
   *  outlines and their smallest radius, force arrows and their key) grow by it, so they keep their
   *  size on screen. The creature itself is drawn to the camera's scale. */
  screenScale?: number;
}

/** SceneExtras.screenScale for a canvas as the page shows it: its pixels per CSS pixel, 1 to 4. */
export function screenScaleOf(canvas: HTMLCanvasElement): number {
  const w = canvas.clientWidth;
  return w > 0 ? Math.min(4, Math.max(1, canvas.width / w)) : 1;
}

// The colours and sizes the drawn exports use too (src/export/draw-style.ts), so they look alike.
const LINK = LINK_COLOUR, FRAGILE = FRAGILE_COLOUR, OUTLINE = OUTLINE_COLOUR;

export function drawScene(ctx: CanvasRenderingContext2D, m: Model, s: State, cam: Camera, extras: SceneExtras = {}): void {
  const { width, height } = ctx.canvas;
  const X = (x: number) => width / 2 + (x - cam.centreX) * cam.scale;
  const Y = (y: number) => cam.groundY - y * cam.scale;
  ctx.clearRect(0, 0, width, height);
  const k = extras.screenScale ?? 1;
  drawGround(ctx, cam, width, height, X, Y, k);
  if (extras.strobe) drawStrobe(ctx, m, extras.strobe, cam, X, Y);
  // The ghost goes first so that it never changes the creature's own pixels (tests count them).
  if (extras.ghost) {
    ctx.save();
    ctx.globalAlpha = 0.3;
    drawLinks(ctx, m, extras.ghost, cam, X, Y, '#7a4fb5', '#7a4fb5');
    ctx.restore();
  }
  drawLinks(ctx, m, s, cam, X, Y, LINK, FRAGILE);
  drawJoints(ctx, m, s, cam, X, Y, k);
  // Contact points: red while touching the ground.
  const x0 = s.q[0], y0 = s.q[1];
  for (let i = 0; i < m.nContact; i++) {
    ctx.fillStyle = s.contactOn[i] ? '#c0392b' : '#7f8c8d';
    ctx.beginPath();
    ctx.arc(X(x0 + s.contactRx[i]), Y(y0 + s.contactRy[i]), 2.5 * k, 0, 2 * Math.PI);
    ctx.fill();
  }
  if (extras.forces) drawForces(ctx, m, s, cam, X, Y, extras.forceScale, k);
}

type Map1 = (v: number) => number;

function drawLinks(ctx: CanvasRenderingContext2D, m: Model, s: State, cam: Camera, X: Map1, Y: Map1, colour: string, fragileColour: string): void {
  const x0 = s.q[0], y0 = s.q[1];
  for (let b = 0; b < m.nBody; b++) {
    const c = s.cosA[b], sn = s.sinA[b];
    const ox = x0 + s.ox[b], oy = y0 + s.oy[b];
    const len = m.length[b], h = m.height[b];
    ctx.fillStyle = m.fragile[b] ? fragileColour : colour;
    ctx.strokeStyle = OUTLINE;
    if (h > 0) {
      // A box: the rectangle spanning y from −h/2 to +h/2 in the link frame.
      ctx.beginPath();
      const corners = [[0, -h / 2], [len, -h / 2], [len, h / 2], [0, h / 2]];
      corners.forEach(([lx, ly], i) => {
        const px = X(ox + c * lx - sn * ly), py = Y(oy + sn * lx + c * ly);
        if (i === 0) ctx.moveTo(px, py);
        else ctx.lineTo(px, py);
      });
      ctx.closePath();
      ctx.fill();
      ctx.lineWidth = 1;
      ctx.stroke();
    } else {
      ctx.lineCap = 'round';
      ctx.lineWidth = rodWidth(cam.scale);
      ctx.strokeStyle = ctx.fillStyle;
      ctx.beginPath();
      ctx.moveTo(X(ox), Y(oy));
      ctx.lineTo(X(ox + c * len), Y(oy + sn * len));
      ctx.stroke();
    }
  }
}

function drawJoints(ctx: CanvasRenderingContext2D, m: Model, s: State, cam: Camera, X: Map1, Y: Map1, k: number): void {
  const x0 = s.q[0], y0 = s.q[1];
  ctx.fillStyle = '#ffffff';
  ctx.strokeStyle = OUTLINE;
  ctx.lineWidth = 1.5 * k;
  // jointRadius's floor of 3 px is a screen size: at k = 1 this is jointRadius itself.
  const r = Math.max(jointRadius(cam.scale), 3 * k);
  for (let b = 1; b < m.nBody; b++) {
    ctx.beginPath();
    ctx.arc(X(x0 + s.px[b]), Y(y0 + s.py[b]), r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

/** A snapshot of the links for the strobe: x0, y0, x1, y1 per link, world metres. */
export function snapshot(m: Model, s: State): Float64Array {
  const out = new Float64Array(4 * m.nBody);
  for (let b = 0; b < m.nBody; b++) {
    const ox = s.q[0] + s.ox[b], oy = s.q[1] + s.oy[b];
    out[4 * b] = ox;
    out[4 * b + 1] = oy;
    out[4 * b + 2] = ox + s.cosA[b] * m.length[b];
    out[4 * b + 3] = oy + s.sinA[b] * m.length[b];
  }
  return out;
}

function drawStrobe(ctx: CanvasRenderingContext2D, m: Model, frames: readonly Float64Array[], cam: Camera, X: Map1, Y: Map1): void {
  ctx.save();
  ctx.lineCap = 'round';
  ctx.lineWidth = Math.max(2, 0.006 * cam.scale);
  ctx.strokeStyle = '#8aa0c4';
  frames.forEach((f, i) => {
    ctx.globalAlpha = 0.15 + 0.35 * ((i + 1) / frames.length);
    ctx.beginPath();
    for (let b = 0; b < m.nBody; b++) {
      ctx.moveTo(X(f[4 * b]), Y(f[4 * b + 1]));
      ctx.lineTo(X(f[4 * b + 2]), Y(f[4 * b + 3]));
    }
    ctx.stroke();
  });
  ctx.restore();
}

function drawForces(ctx: CanvasRenderingContext2D, m: Model, s: State, cam: Camera, X: Map1, Y: Map1, scale: number | undefined, px: number): void {
  // An arrow of the creature's weight is about 0.1 m long unless told otherwise.
  const k = scale ?? 0.1 / Math.max(1e-9, m.totalMass * m.gravity);
  ctx.save();
  ctx.strokeStyle = '#2a9d55';
  ctx.lineWidth = 2 * px;
  const head = 6 * px;
  for (let i = 0; i < m.nContact; i++) {
    if (!s.contactOn[i]) continue;
    const x = s.q[0] + s.contactRx[i], y = s.q[1] + s.contactRy[i];
    const ex = x + s.contactFx[i] * k, ey = y + s.contactFy[i] * k;
    ctx.beginPath();
    ctx.moveTo(X(x), Y(y));
    ctx.lineTo(X(ex), Y(ey));
    const a = Math.atan2(Y(ey) - Y(y), X(ex) - X(x));
    ctx.lineTo(X(ex) - head * Math.cos(a - 0.4), Y(ey) - head * Math.sin(a - 0.4));
    ctx.moveTo(X(ex), Y(ey));
    ctx.lineTo(X(ex) - head * Math.cos(a + 0.4), Y(ey) - head * Math.sin(a + 0.4));
    ctx.stroke();
  }
  drawForceKey(ctx, k, m.totalMass * m.gravity, cam, px);
  ctx.restore();
}

/** The arrows' scale: a bar as long as an arrow of the creature's weight, labelled in newtons, at
 *  the left of the ground band under the distance labels (the page's hint line covers its bottom). */
function drawForceKey(ctx: CanvasRenderingContext2D, k: number, weight: number, cam: Camera, px: number): void {
  if (!(weight > 0)) return;
  const len = weight * k * cam.scale, x = 12 * px, y = Math.min(cam.groundY + 40 * px, ctx.canvas.height - 14 * px);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + len, y);
  ctx.moveTo(x + len - 6 * px, y - 4 * px);
  ctx.lineTo(x + len, y);
  ctx.lineTo(x + len - 6 * px, y + 4 * px);
  ctx.stroke();
  ctx.fillStyle = '#2a9d55';
  ctx.font = `${12 * px}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  ctx.fillText(`${weight < 10 ? weight.toFixed(2) : weight.toFixed(1)} N (its weight)`, x + len + 6 * px, y);
}

function drawGround(ctx: CanvasRenderingContext2D, cam: Camera, width: number, height: number,
  X: (x: number) => number, Y: (y: number) => number, k: number): void {
  ctx.fillStyle = GROUND_FILL;
  ctx.fillRect(0, Y(0), width, height - Y(0));
  ctx.strokeStyle = GROUND_LINE;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(0, Y(0));
  ctx.lineTo(width, Y(0));
  ctx.stroke();
  // Distance marks every 1, 2 or 5 × 10^n metres, about 80 px apart on screen (k canvas px per screen px).
  const raw = (80 * k) / cam.scale;
  const pow = 10 ** Math.floor(Math.log10(raw));
  const stepM = [1, 2, 5, 10].map((f) => f * pow).find((v) => v >= raw) ?? raw;
  const left = cam.centreX - width / 2 / cam.scale;
  ctx.fillStyle = '#6b645a';
  ctx.font = `${11 * k}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  for (let x = Math.ceil(left / stepM) * stepM; X(x) < width; x += stepM) {
    ctx.beginPath();
    ctx.moveTo(X(x), Y(0));
    ctx.lineTo(X(x), Y(0) + 6 * k);
    ctx.stroke();
    ctx.fillText(`${+x.toFixed(3)} m`, X(x), Y(0) + 18 * k);
  }
}
