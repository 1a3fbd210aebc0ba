// Build mode's canvas: an overlay over the live view (same size), drawing the creature at its
// initial pose with the app's renderer, plus the selection, handles and the link at fault. Pointer
// gestures become designer requests: a drag from empty space draws the root (blank page only),
// from a point of a link a child, from the selected link's far end moves it, from one of its
// contacts moves the contact; a click selects a link or joint, and on the selected link adds a
// contact; a selected motor's range arc has two handles to drag. Points snap to a 1-cm grid and
// 15° angles (range handles to 5°) unless Alt is held; Delete removes the selected link or contact.
import type { CreatureFile, Vec2 } from '../../formats/types.ts';
import { compile, createState, updateKinematics } from '../../sim/index.ts';
import { drawScene, fitCamera, screenScaleOf, type Camera } from '../view/render-creature.ts';
import { linkPoses, toLocal, toWorld, type LinkPose } from './designer.ts';
import { ARC_PX, drawLimitArc, drawRangeArc, FAULT, SELECT } from './joint-marks.ts';

export type Selection = { kind: 'link'; name: string } | { kind: 'joint'; name: string } | { kind: 'contact'; link: string; index: number } | null;

export interface CanvasRequests {
  drawRoot(a: Vec2, b: Vec2): void;
  drawChild(parent: string, a: Vec2, b: Vec2): void;
  moveEnd(link: string, b: Vec2): void;
  moveStart(link: string, w: Vec2): void;
  moveContact(link: string, index: number, w: Vec2): void;
  addContact(link: string, w: Vec2): void;
  setRange(joint: string, end: 'minDeg' | 'maxDeg', deg: number): void;
  deleteSelected(): void;
  select(s: Selection): void;
}

const GRID = 0.01; // m
const ANGLE_STEP = 15; // degrees
const HIT_PX = 10; // px: a press this close to a link, joint or handle takes it
const CLICK_PX = 5; // px: a press that moves less is a click
const BLANK_SCALE = 2000; // px/m of a blank page: 48 cm across a 960-px canvas
const RANGE_STEP = 5; // degrees: range handles snap to this unless Alt is held
const GROUND_LOWEST = 0.9; // of the canvas height: a resize never leaves the ground lower than this

type Press = { kind: 'root' | 'child' | 'end' | 'start' | 'contact' | 'select' | 'range'; end?: 'minDeg' | 'maxDeg'; link?: string; joint?: string; index?: number; at: Vec2; px: Vec2; now: Vec2; alt: boolean; moved: boolean };

export class BuildCanvas {
  readonly el: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private creature: CreatureFile | null = null;
  private poses = new Map<string, LinkPose>();
  private camera: Camera;
  private press: Press | null = null;
  selection: Selection = null;
  fault: string | null = null; // the link an error points at
  faultJoint: string | null = null; // … and the joint, when it is one

  constructor(under: HTMLCanvasElement, private readonly req: CanvasRequests) {
    this.el = document.createElement('canvas');
    this.el.width = under.width;
    this.el.height = under.height;
    this.el.className = 'build-canvas';
    this.el.dataset.testid = 'build-canvas';
    this.el.setAttribute('aria-label', 'Build canvas: drag from empty ground to draw the first link, drag from a link to draw a child, click a link or joint to select it');
    this.ctx = this.el.getContext('2d')!;
    this.el.tabIndex = 0; // focusable: Delete removes the selected link (with its subtree) or contact
    this.el.addEventListener('keydown', (e) => {
      if ((e.key === 'Delete' || e.key === 'Backspace') && this.selection) { e.preventDefault(); this.req.deleteSelected(); }
      if (e.code === 'Space') { e.preventDefault(); e.stopPropagation(); } // the live view stays paused under Build
    });
    this.camera = this.blankCamera();
    this.bind();
    this.follow(under);
  }

  /**
   * The live view's canvas takes the height of its box when the window is resized or the pose editor
   * under it grows (view/live-view.ts); this one, over it, takes the same pixel size (its CSS box is
   * the same). Its camera keeps its scale and the ground's row, so a drawn toy stays where it is under
   * the pointer while links are drawn (each joint adds a row to the pose editor), unless the ground
   * would sink into the bottom tenth of the view: then the toy moves up to keep it there. A blank page
   * keeps its own view. Watched by the canvas attributes: it does not matter which observer runs first.
   */
  private follow(under: HTMLCanvasElement): void {
    new MutationObserver(() => {
      const { width, height } = under;
      if (width === this.el.width && height === this.el.height) return;
      this.el.width = width;
      this.el.height = height;
      if (this.creature) this.camera = { ...this.camera, groundY: Math.min(this.camera.groundY, height * GROUND_LOWEST) };
      else this.camera = this.blankCamera();
      this.render();
    }).observe(under, { attributes: true, attributeFilter: ['width', 'height'] });
  }

  /** A blank page's view: 2000 px/m, x = 0 m a little left of the middle, the ground 78 % down. */
  private blankCamera(): Camera {
    return { scale: BLANK_SCALE, centreX: this.el.width / 2 / BLANK_SCALE - 0.05, groundY: this.el.height * 0.78 };
  }

  /** Shows `creature` (null: a blank page, in the blank view); `refit` fits the camera to it. */
  show(creature: CreatureFile | null, refit = false): void {
    if (!creature) this.camera = this.blankCamera();
    this.creature = creature;
    this.poses = creature ? linkPoses(creature) : new Map();
    if (refit && creature) {
      const m = compile(creature), s = createState(m);
      updateKinematics(m, s);
      const cam = fitCamera(m, s, this.el.width, this.el.height);
      this.camera = { ...cam, scale: Math.min(cam.scale, BLANK_SCALE) };
    }
    this.render();
  }

  /** Canvas px ↔ world m. */
  private X = (x: number) => this.el.width / 2 + (x - this.camera.centreX) * this.camera.scale;
  private Y = (y: number) => this.camera.groundY - y * this.camera.scale;
  private world(e: PointerEvent): { w: Vec2; px: Vec2 } {
    const r = this.el.getBoundingClientRect();
    const px: Vec2 = [((e.clientX - r.left) / r.width) * this.el.width, ((e.clientY - r.top) / r.height) * this.el.height];
    return { px, w: [this.camera.centreX + (px[0] - this.el.width / 2) / this.camera.scale, (this.camera.groundY - px[1]) / this.camera.scale] };
  }

  private pxDist(a: Vec2, b: Vec2): number { return Math.hypot(this.X(a[0]) - this.X(b[0]), this.Y(a[1]) - this.Y(b[1])); }

  /** The link nearest to world point w within HIT_PX (boxes count their height), and where on its axis. */
  private hitLink(w: Vec2): { name: string; u: number } | null {
    let best = HIT_PX, hit: { name: string; u: number } | null = null;
    for (const p of this.poses.values()) {
      const [lx, ly] = toLocal(p, w);
      const u = Math.min(p.length, Math.max(0, lx));
      const d = Math.max(0, Math.hypot(lx - u, ly) - p.height / 2) * this.camera.scale;
      if (d < best) { best = d; hit = { name: p.name, u }; }
    }
    return hit;
  }

  private hitJoint(w: Vec2): string | null {
    for (const j of this.creature?.joints ?? []) {
      const p = this.poses.get(j.child)!;
      if (this.pxDist([p.x, p.y], w) < HIT_PX * 0.8) return j.name;
    }
    return null;
  }

  private selectedLink(): string | null {
    const s = this.selection;
    return s?.kind === 'link' ? s.name : s?.kind === 'contact' ? s.link : null;
  }

  /** Snaps a start point: on a link to 1 cm along it (or its ends), else to the grid. */
  private snapStart(w: Vec2, alt: boolean, link?: { name: string; u: number }): Vec2 {
    if (link) {
      const p = this.poses.get(link.name)!;
      let u = link.u;
      if (!alt) u = p.length - u < GRID / 2 ? p.length : Math.round(u / GRID) * GRID;
      return toWorld(p, [Math.min(p.length, u), 0]);
    }
    return alt ? w : [Math.round(w[0] / GRID) * GRID, Math.round(w[1] / GRID) * GRID];
  }

  /** Snaps an end point: length to 1 cm and the direction to 15° from the start. */
  private snapEnd(a: Vec2, b: Vec2, alt: boolean): Vec2 {
    if (alt) return b;
    const len = Math.max(GRID, Math.round(Math.hypot(b[0] - a[0], b[1] - a[1]) / GRID) * GRID);
    const ang = (Math.round(Math.atan2(b[1] - a[1], b[0] - a[0]) / (Math.PI / 180) / ANGLE_STEP) * ANGLE_STEP * Math.PI) / 180;
    return [a[0] + len * Math.cos(ang), a[1] + len * Math.sin(ang)];
  }

  private bind(): void {
    const c = this.el;
    c.addEventListener('pointerdown', (e) => {
      const { w, px } = this.world(e);
      const alt = e.altKey;
      const sel = this.selectedLink();
      let press: Press | null = this.rangePress(w, px, alt);
      if (!press && sel) {
        const p = this.poses.get(sel)!;
        const tip = toWorld(p, [p.length, 0]);
        if (this.pxDist(tip, w) < HIT_PX) press = { kind: 'end', link: sel, at: [p.x, p.y], px, now: w, alt, moved: false };
        // The start handle: a drag slides a child's joint along its parent, or moves the root (the whole toy);
        // a click on it still selects the joint there.
        else if (this.pxDist([p.x, p.y], w) < HIT_PX) press = { kind: 'start', link: sel, joint: this.hitJoint(w) ?? undefined, at: [p.x, p.y], px, now: w, alt, moved: false };
        const contacts = this.creature!.links.find((l) => l.name === sel)?.contacts ?? [];
        contacts.forEach((cp, i) => { if (!press && this.pxDist(toWorld(p, cp), w) < HIT_PX * 0.8) press = { kind: 'contact', link: sel, index: i, at: w, px, now: w, alt, moved: false }; });
      }
      if (!press) {
        const joint = this.hitJoint(w);
        const link = this.hitLink(w);
        // On a joint: a click selects it, a drag draws a child from the joint's point on its parent.
        const on = joint ? this.creature!.joints.find((j) => j.name === joint)! : null;
        const at = on ? { name: on.parent, u: on.parentAnchor[0] } : link;
        if (at) press = { kind: 'child', link: at.name, joint: joint ?? undefined, at: this.snapStart(w, on ? true : alt, at), px, now: w, alt, moved: false };
        else press = { kind: this.creature ? 'select' : 'root', at: this.snapStart(w, alt), px, now: w, alt, moved: false };
      }
      this.press = press;
      c.focus();
      c.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      const p = this.press;
      if (!p) return;
      const { w, px } = this.world(e);
      p.now = w;
      p.alt = e.altKey;
      if (Math.hypot(px[0] - p.px[0], px[1] - p.px[1]) >= CLICK_PX) p.moved = true;
      this.render();
    });
    c.addEventListener('pointerup', (e) => {
      const p = this.press;
      this.press = null;
      if (!p) return;
      const { w } = this.world(e);
      p.alt = e.altKey;
      this.finish(p, w);
      this.render();
    });
    c.addEventListener('pointercancel', () => { this.press = null; this.render(); });
  }

  /** The selected actuated joint: its world position, its parent's angle and its range. */
  private selectedRange(): { joint: string; x: number; y: number; parentAngle: number; min: number; max: number } | null {
    const s = this.selection;
    if (s?.kind !== 'joint') return null;
    const j = this.creature?.joints.find((x) => x.name === s.name);
    const p = j && this.poses.get(j.child), parent = j && this.poses.get(j.parent);
    if (!j?.actuator || !p || !parent) return null;
    return { joint: j.name, x: p.x, y: p.y, parentAngle: parent.angle, min: j.actuator.minDeg, max: j.actuator.maxDeg };
  }

  private handleAt(r: NonNullable<ReturnType<BuildCanvas['selectedRange']>>, deg: number): Vec2 {
    const a = r.parentAngle + (deg * Math.PI) / 180;
    return [this.X(r.x) + ARC_PX * Math.cos(a), this.Y(r.y) - ARC_PX * Math.sin(a)];
  }

  /** A press on one of the selected joint's two range handles. */
  private rangePress(w: Vec2, px: Vec2, alt: boolean): Press | null {
    const r = this.selectedRange();
    if (!r) return null;
    for (const end of ['maxDeg', 'minDeg'] as const) {
      const [hx, hy] = this.handleAt(r, end === 'minDeg' ? r.min : r.max);
      if (Math.hypot(hx - px[0], hy - px[1]) < HIT_PX * 0.8) return { kind: 'range', end, link: r.joint, at: w, px, now: w, alt, moved: false };
    }
    return null;
  }

  /** The joint angle (deg) a range handle dragged to w stands for, nearest the handle's old value. */
  private rangeDeg(w: Vec2, end: 'minDeg' | 'maxDeg', alt: boolean): number | null {
    const r = this.selectedRange();
    if (!r) return null;
    let d = (Math.atan2(w[1] - r.y, w[0] - r.x) - r.parentAngle) / (Math.PI / 180);
    const old = end === 'minDeg' ? r.min : r.max;
    d += 360 * Math.round((old - d) / 360);
    return alt ? Number(d.toFixed(1)) : Math.round(d / RANGE_STEP) * RANGE_STEP;
  }

  /** Where a dragged start goes: a child's on its parent (1 cm along it, or its ends), the root's on the grid. */
  private startAt(link: string, w: Vec2, alt: boolean): Vec2 {
    const j = this.creature?.joints.find((x) => x.child === link);
    if (!j) return this.snapStart(w, alt);
    const parent = this.poses.get(j.parent)!;
    return this.snapStart(w, alt, { name: j.parent, u: Math.min(parent.length, Math.max(0, toLocal(parent, w)[0])) });
  }

  private finish(p: Press, w: Vec2): void {
    if (p.kind === 'range') {
      const d = p.moved ? this.rangeDeg(w, p.end!, p.alt) : null;
      if (d !== null) this.req.setRange(p.link!, p.end!, d);
      return;
    }
    if (p.kind === 'start' && p.moved) return this.req.moveStart(p.link!, this.startAt(p.link!, w, p.alt));
    const end = this.snapEnd(p.at, w, p.alt);
    if (p.moved && p.kind === 'root') return this.req.drawRoot(p.at, end);
    if (p.moved && p.kind === 'child') return this.req.drawChild(p.link!, p.at, end);
    if (p.moved && p.kind === 'end') return this.req.moveEnd(p.link!, end);
    if (p.kind === 'contact') return p.moved ? this.req.moveContact(p.link!, p.index!, w) : this.req.select({ kind: 'contact', link: p.link!, index: p.index! });
    if (p.moved) return;
    // A click.
    if (p.joint) return this.req.select({ kind: 'joint', name: p.joint });
    if (p.kind === 'child' || p.kind === 'end' || p.kind === 'start') {
      const name = p.link!;
      if (this.selectedLink() === name) return this.req.addContact(name, w);
      return this.req.select({ kind: 'link', name });
    }
    this.req.select(null);
  }

  render(): void {
    const ctx = this.ctx, { width, height } = this.el;
    // The camera, for the browser tests (canvas px per metre, world x at the centre, the ground's row).
    Object.assign(this.el.dataset, { scale: String(this.camera.scale), centreX: String(this.camera.centreX), groundY: String(this.camera.groundY) });
    if (this.creature) {
      const m = compile(this.creature), s = createState(m);
      updateKinematics(m, s);
      drawScene(ctx, m, s, this.camera, { screenScale: screenScaleOf(this.el) });
    } else {
      ctx.clearRect(0, 0, width, height);
      ctx.fillStyle = '#ece8df';
      ctx.fillRect(0, this.Y(0), width, height - this.Y(0));
      ctx.strokeStyle = '#6b645a';
      ctx.beginPath(); ctx.moveTo(0, this.Y(0)); ctx.lineTo(width, this.Y(0)); ctx.stroke();
    }
    this.drawGrid();
    this.drawMarks();
    this.drawPress();
  }

  private drawGrid(): void {
    const ctx = this.ctx, step = GRID * this.camera.scale;
    if (step < 6) return;
    ctx.save();
    ctx.fillStyle = 'rgba(60, 70, 90, 0.18)';
    const x0 = this.camera.centreX - this.el.width / 2 / this.camera.scale;
    for (let x = Math.ceil(x0 / GRID) * GRID; this.X(x) < this.el.width; x += GRID)
      for (let y = 0; this.Y(y) > 0; y += GRID) ctx.fillRect(this.X(x) - 1, this.Y(y) - 1, 2, 2);
    ctx.restore();
  }

  private outline(p: LinkPose, colour: string, width: number): void {
    const ctx = this.ctx, h = p.height / 2;
    const pts: Vec2[] = h > 0 ? [[0, -h], [p.length, -h], [p.length, h], [0, h], [0, -h]] : [[0, 0], [p.length, 0]];
    ctx.save();
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.globalAlpha = 0.6;
    ctx.lineCap = 'round';
    ctx.beginPath();
    pts.forEach((q, i) => { const [x, y] = toWorld(p, q); if (i === 0) ctx.moveTo(this.X(x), this.Y(y)); else ctx.lineTo(this.X(x), this.Y(y)); });
    ctx.stroke();
    ctx.restore();
  }

  private drawMarks(): void {
    const ctx = this.ctx;
    if (this.fault && this.poses.has(this.fault)) this.outline(this.poses.get(this.fault)!, FAULT, 12);
    const fj = this.faultJoint && this.creature?.joints.find((j) => j.name === this.faultJoint);
    const fp = fj && this.poses.get(fj.child);
    if (fp) {
      ctx.save();
      ctx.strokeStyle = FAULT;
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.arc(this.X(fp.x), this.Y(fp.y), 11, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.restore();
    }
    const s = this.selection;
    const link = this.selectedLink();
    if (link && this.poses.has(link)) {
      const p = this.poses.get(link)!;
      this.outline(p, SELECT, 9);
      const [tx, ty] = toWorld(p, [p.length, 0]);
      ctx.save();
      ctx.fillStyle = '#fff';
      ctx.strokeStyle = SELECT;
      ctx.lineWidth = 2;
      ctx.fillRect(this.X(tx) - 5, this.Y(ty) - 5, 10, 10);
      ctx.strokeRect(this.X(tx) - 5, this.Y(ty) - 5, 10, 10);
      ctx.beginPath(); // the start handle, round
      ctx.arc(this.X(p.x), this.Y(p.y), 6, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      const contacts = this.creature!.links.find((l) => l.name === link)?.contacts ?? [];
      contacts.forEach((cp, i) => {
        const [x, y] = toWorld(p, cp);
        ctx.beginPath();
        ctx.arc(this.X(x), this.Y(y), s?.kind === 'contact' && s.index === i ? 7 : 5, 0, 2 * Math.PI);
        ctx.stroke();
      });
      ctx.restore();
    }
    if (s?.kind === 'joint') {
      const j = this.creature?.joints.find((x) => x.name === s.name);
      const p = j && this.poses.get(j.child);
      const parent = j && this.poses.get(j.parent);
      if (j && p && parent) {
        let range: [number, number] | null = j.actuator ? [j.actuator.minDeg, j.actuator.maxDeg] : null;
        const pr = this.press;
        if (range && pr?.kind === 'range' && pr.moved) {
          const d = this.rangeDeg(pr.now, pr.end!, pr.alt);
          if (d !== null) range = pr.end === 'minDeg' ? [d, range[1]] : [range[0], d];
        }
        drawRangeArc(this.ctx, this.X(p.x), this.Y(p.y), parent.angle, range);
        if (j.limits) drawLimitArc(this.ctx, this.X(p.x), this.Y(p.y), parent.angle, j.limits.minDeg, j.limits.maxDeg);
      }
    }
  }

  private drawPress(): void {
    const p = this.press;
    if (!p || !p.moved || p.kind === 'select') return;
    const ctx = this.ctx;
    const from = p.kind === 'contact' ? p.now : p.at;
    const to = p.kind === 'contact' ? p.now : p.kind === 'start' ? this.startAt(p.link!, p.now, p.alt) : this.snapEnd(p.at, p.now, p.alt);
    ctx.save();
    ctx.strokeStyle = SELECT;
    ctx.fillStyle = SELECT;
    ctx.setLineDash([6, 4]);
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.moveTo(this.X(from[0]), this.Y(from[1]));
    ctx.lineTo(this.X(to[0]), this.Y(to[1]));
    ctx.stroke();
    ctx.setLineDash([]);
    const len = Math.hypot(to[0] - from[0], to[1] - from[1]);
    const deg = (Math.atan2(to[1] - from[1], to[0] - from[0]) * 180) / Math.PI;
    ctx.font = '12px system-ui, sans-serif';
    if (p.kind !== 'contact' && p.kind !== 'start') ctx.fillText(`${(len * 100).toFixed(1)} cm · ${deg.toFixed(0)}°`, this.X(to[0]) + 8, this.Y(to[1]) - 8);
    ctx.restore();
  }
}
