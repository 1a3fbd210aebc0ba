// The live view: simulates the current gait in real time (or slower) on the main canvas, with a
// following camera, a strobe of earlier frames, optional contact forces, the selected state's
// pose as a ghost, and click-drag to push the creature. It only simulates what it shows. It can
// take the focus: ←/→ push, [ and ] pick a joint, ↑/↓ nudge it in the selected state (bindKeys).
import { VIEW_MAX_HEIGHT_PX, VIEW_MIN_HEIGHT_PX } from '../../limits.ts';
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { KEY_PUSH_SPEED, NUDGE_DEG, NUDGE_LARGE_DEG, userAngle } from '../editor/editor-input.ts';
import { centreOfMass, compile, compileGait, createState, forward, integrate, updateKinematics, type Controller, type Model, type State } from '../../sim/index.ts';
import { drawScene, fitCamera, snapshot, screenScaleOf, type Camera } from './render-creature.ts';

const DEG = Math.PI / 180;
const MAX_FRAME_S = 0.05; // a stalled tab never makes the sim jump more than this per frame
const STROBE_FRAMES = 40;
const PUSH_GAIN = 4; // 1/s: a drag of d metres gives the root a velocity change of 4·d m/s

export interface LiveInfo {
  t: number; // s
  distance: number; // m, centre of mass x from the start
  playing: boolean;
}

export class LiveView {
  model: Model | null = null;
  private ctrl: Controller | null = null;
  private gait: GaitFile | null = null;
  private creature: CreatureFile | null = null;
  state: State | null = null;
  private ghost: State | null = null;
  private camera: Camera | null = null;
  private startX = 0;
  private readonly com = new Float64Array(2);
  private strobeFrames: Float64Array[] = [];
  private lastStrobe = -Infinity;
  private carry = 0; // s of simulated time not yet stepped (slow motion)
  private screenScale = 1; // canvas px per CSS px, kept by followBox (marks drawn at a fixed size keep it on screen)
  private last = 0;
  private drag: { x: number; y: number; px: number; py: number } | null = null;
  private readonly ctx: CanvasRenderingContext2D;

  playing = false;
  speed = 1; // × real time, 0.1–2
  strobe = false;
  strobeMs = 100; // ms of simulated time between strobe copies
  forces = false;
  ghostState: number | null = null; // gait state drawn as a ghost

  constructor(readonly canvas: HTMLCanvasElement, private readonly onInfo: (info: LiveInfo) => void) {
    this.ctx = canvas.getContext('2d')!;
    this.followBox();
    this.bindPointer();
    this.bindKeys();
    const frame = (now: number) => {
      this.frame(now);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  /** Shows a (validated) creature and gait; restarts the trial. Keeps the camera if `keepCamera`. */
  setDoc(creature: CreatureFile, gait: GaitFile, keepCamera = false): void {
    const model = compile(creature);
    const sameShape = this.model !== null && this.model.nBody === model.nBody;
    this.model = model;
    this.creature = creature;
    this.gait = gait;
    this.ctrl = compileGait(model, gait);
    this.ghost = createState(model);
    this.restart(!(keepCamera && sameShape));
  }

  /**
   * The canvas keeps its width in pixels (960) and takes the height of the box the page gives it,
   * so that a taller window shows a larger view instead of an empty band under the page. The
   * camera is scaled with the height: the creature keeps its place and its size relative to it.
   */
  private followBox(): void {
    if (typeof ResizeObserver === 'undefined') return;
    new ResizeObserver(() => {
      const { clientWidth: w, clientHeight: h } = this.canvas;
      if (w === 0 || h === 0) return;
      this.screenScale = screenScaleOf(this.canvas);
      const height = Math.round(Math.min(VIEW_MAX_HEIGHT_PX, Math.max(VIEW_MIN_HEIGHT_PX, (this.canvas.width * h) / w)));
      if (height === this.canvas.height) { this.render(); return; }
      const k = height / this.canvas.height;
      this.canvas.height = height;
      if (this.camera) { this.camera.scale *= k; this.camera.groundY *= k; }
      this.render();
    }).observe(this.canvas);
  }

  restart(refit = true): void {
    if (!this.model) return;
    this.state = createState(this.model);
    forward(this.model, this.state, this.ctrl, this.model.dt);
    const cam = fitCamera(this.model, this.state, this.canvas.width, this.canvas.height);
    if (refit || !this.camera) this.camera = cam;
    else this.camera.centreX = cam.centreX;
    centreOfMass(this.model, this.state, this.com);
    this.startX = this.com[0];
    this.strobeFrames = [];
    this.lastStrobe = -Infinity;
    this.carry = 0;
    this.render();
  }

  setPlaying(on: boolean): void {
    this.playing = on;
    this.render();
  }

  /** Advances by one frame's worth of simulated time (1/60 s × speed), even when paused. */
  stepOnce(): void {
    this.advance(1 / 60);
    this.render();
  }

  private advance(seconds: number): void {
    const m = this.model, s = this.state;
    if (!m || !s) return;
    this.carry += seconds;
    const dt = m.dt;
    const steps = Math.floor(this.carry / dt + 1e-9);
    this.carry -= steps * dt;
    for (let k = 0; k < steps; k++) {
      forward(m, s, this.ctrl, dt);
      integrate(m, s, this.ctrl, dt);
      if (this.strobe && s.t - this.lastStrobe >= this.strobeMs / 1000 - 1e-9) {
        updateKinematics(m, s);
        this.strobeFrames.push(snapshot(m, s));
        if (this.strobeFrames.length > STROBE_FRAMES) this.strobeFrames.shift();
        this.lastStrobe = s.t;
      }
    }
    forward(m, s, this.ctrl, dt);
    if (!Number.isFinite(s.q[0] + s.q[1] + s.q[2])) {
      // A blow-up (an extreme parameter): stop here rather than draw nothing for ever.
      this.playing = false;
      this.onBlowUp?.(s.t);
    }
  }

  /** Called when the live simulation stops being finite, with the time (s). */
  onBlowUp: ((t: number) => void) | null = null;

  private frame(now: number): void {
    if (this.playing && this.model && this.state) {
      this.advance(Math.min(MAX_FRAME_S, (now - this.last) / 1000) * this.speed);
      this.render();
    }
    this.last = now;
  }

  render(): void {
    const m = this.model, s = this.state, cam = this.camera;
    if (!m || !s || !cam) return;
    centreOfMass(m, s, this.com);
    // Follow the creature once it nears the edge of the view.
    const half = this.canvas.width / 2 / cam.scale;
    if (this.com[0] > cam.centreX + half * 0.4) cam.centreX = this.com[0] - half * 0.4;
    if (this.com[0] < cam.centreX - half * 0.4) cam.centreX = this.com[0] + half * 0.4;
    drawScene(this.ctx, m, s, cam, { ghost: this.ghostPose(), strobe: this.strobe ? this.strobeFrames : undefined, forces: this.forces, screenScale: this.screenScale });
    if (this.drag) this.drawDrag(cam);
    this.drawKeyFocus(cam);
    this.onInfo({ t: s.t, distance: this.com[0] - this.startX, playing: this.playing });
  }

  /** The selected state's pose on the live creature's root and passive joints. */
  private ghostPose(): State | null {
    const m = this.model, s = this.state, g = this.ghost, gait = this.gait;
    if (this.ghostState === null || !m || !s || !g || !gait) return null;
    const pose = gait.poses[this.ghostState];
    if (!pose) return null;
    g.q.set(s.q);
    for (let i = 0; i < m.nAct; i++) g.q[2 + m.actBody[i]] = pose[m.actNames[i]] * DEG;
    updateKinematics(m, g);
    // Lifted so that no part of it is under the ground: the pose on the live root would often put
    // the legs through the floor, where they cannot be read or grabbed.
    g.q[1] += Math.max(0, -lowestPoint(m, g));
    return g;
  }

  private toWorld(e: PointerEvent): { x: number; y: number; px: number; py: number } | null {
    const cam = this.camera;
    if (!cam) return null;
    const r = this.canvas.getBoundingClientRect();
    const px = ((e.clientX - r.left) / r.width) * this.canvas.width;
    const py = ((e.clientY - r.top) / r.height) * this.canvas.height;
    return { x: cam.centreX + (px - this.canvas.width / 2) / cam.scale, y: (cam.groundY - py) / cam.scale, px, py };
  }

  /** Screen distance (px) from p to body b's segment in state st, or Infinity. */
  private linkDistance(st: State, b: number, p: { x: number; y: number }): number {
    const m = this.model!, cam = this.camera!;
    const ax = st.q[0] + st.ox[b], ay = st.q[1] + st.oy[b];
    const dx = st.cosA[b] * m.length[b], dy = st.sinA[b] * m.length[b];
    const u = Math.max(0, Math.min(1, ((p.x - ax) * dx + (p.y - ay) * dy) / (dx * dx + dy * dy || 1)));
    const half = m.height[b] / 2;
    return Math.max(0, Math.hypot(ax + u * dx - p.x, ay + u * dy - p.y) - half) * cam.scale;
  }

  private bindPointer(): void {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      c.focus({ preventScroll: true }); // the keys act on what was last clicked
      const p = this.toWorld(e);
      const m = this.model, s = this.state;
      if (!p || !m || !s || !this.camera) return;
      // The nearest live link (a push) or ghost link of an actuated joint (a pose edit), within 20 px.
      let best = 20, kind: 'push' | 'pose' | null = null, body = -1;
      for (let b = 0; b < m.nBody; b++) {
        const d = this.linkDistance(s, b, p);
        if (d < best) { best = d; kind = 'push'; body = b; }
      }
      const g = this.ghostPose();
      if (g && this.onPoseDrag) {
        for (let b = 1; b < m.nBody; b++) {
          if (m.actIndex[b] < 0) continue;
          const d = this.linkDistance(g, b, p);
          if (d <= best) { best = d; kind = 'pose'; body = b; }
        }
      }
      if (!kind) return;
      if (kind === 'pose') {
        const jx = g!.q[0] + g!.px[body], jy = g!.q[1] + g!.py[body];
        const name = m.jointNames[body];
        this.poseDrag = { body, name, jx, jy, from: Math.atan2(p.y - jy, p.x - jx), start: this.gait!.poses[this.ghostState!][name] };
      } else {
        this.drag = { ...p };
        this.dragTo = p;
      }
      c.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      const pd = this.poseDrag;
      if (pd) {
        const p = this.toWorld(e);
        if (!p || !this.model) return;
        let delta = (Math.atan2(p.y - pd.jy, p.x - pd.jx) - pd.from) / DEG;
        delta = ((delta + 540) % 360) - 180;
        const b = pd.body, m = this.model;
        const deg = Math.min(m.rangeMax[b] / DEG, Math.max(m.rangeMin[b] / DEG, pd.start + delta));
        this.onPoseDrag?.(pd.name, Math.round(deg * 2) / 2);
        return;
      }
      if (!this.drag) return;
      this.dragTo = this.toWorld(e);
      if (!this.playing) this.render();
    });
    const end = (e: PointerEvent) => {
      if (this.poseDrag) { this.poseDrag = null; return; }
      const d = this.drag, p = this.toWorld(e), s = this.state;
      this.drag = null;
      if (!d || !p || !s) return;
      this.push((p.x - d.x) * PUSH_GAIN, (p.y - d.y) * PUSH_GAIN);
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', () => { this.drag = null; this.poseDrag = null; this.render(); });
  }

  /** Called while a ghost link is dragged: the joint and its new angle for the selected state (deg). */
  onPoseDrag: ((joint: string, deg: number) => void) | null = null;
  private poseDrag: { body: number; name: string; jx: number; jy: number; from: number; start: number } | null = null;
  private dragTo: { x: number; y: number; px: number; py: number } | null = null;

  /** Adds a velocity (m/s) to the root: the whole creature is shoved. */
  push(vx: number, vy: number): void {
    if (!this.state || !this.model) return;
    this.state.qd[0] += vx;
    this.state.qd[1] += vy;
    forward(this.model, this.state, this.ctrl, this.model.dt);
    this.render();
  }

  // ---- keyboard: the focused canvas ----

  /** Index into the model's actuated joints of the joint that ↑/↓ nudge. */
  keyJoint = 0;

  /** The joint ↑/↓ nudge, or null without a model or actuated joints. */
  get keyJointName(): string | null {
    const m = this.model;
    if (!m || m.nAct === 0) return null;
    return m.actNames[Math.min(this.keyJoint, m.nAct - 1)];
  }

  private bindKeys(): void {
    const c = this.canvas;
    c.tabIndex = 0;
    c.setAttribute('aria-label', `${c.getAttribute('aria-label') ?? 'Live view'}. Focused, the arrow keys push it left and right, [ and ] pick a joint and up and down turn it in the selected state`);
    c.setAttribute('aria-keyshortcuts', 'ArrowLeft ArrowRight ArrowUp ArrowDown [ ] Shift+ArrowUp Shift+ArrowDown');
    c.addEventListener('focus', () => this.render());
    c.addEventListener('blur', () => this.render());
    c.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const m = this.model;
      if (!m) return;
      if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') this.push((e.key === 'ArrowLeft' ? -1 : 1) * KEY_PUSH_SPEED, 0);
      else if (e.key === '[' || e.key === ']') {
        if (m.nAct === 0) return;
        this.keyJoint = (Math.min(this.keyJoint, m.nAct - 1) + (e.key === ']' ? 1 : m.nAct - 1)) % m.nAct;
        this.render();
      } else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
        const dir = e.key === 'ArrowUp' ? 1 : -1;
        if (!this.nudge(dir * (e.shiftKey ? NUDGE_LARGE_DEG : NUDGE_DEG))) this.push(0, dir * KEY_PUSH_SPEED);
      } else return;
      e.preventDefault(); // no page scroll
    });
  }

  /** Turns the picked joint of the ghost's state by `deg`, within its range; false with no ghost. */
  private nudge(deg: number): boolean {
    const m = this.model, name = this.keyJointName, pose = this.ghostState === null ? undefined : this.gait?.poses[this.ghostState];
    if (!m || !name || !pose || !this.onPoseDrag) return false;
    // The range in degrees as the file gives it (the model's radians would come back as -59.99999…).
    const act = this.creature?.joints.find((j) => j.name === name)?.actuator;
    if (!act) return false;
    this.onPoseDrag(name, Math.min(act.maxDeg, Math.max(act.minDeg, userAngle(pose[name] + deg))));
    return true;
  }

  /** While focused: a ring on the picked joint of the ghost and a one-line key hint. */
  private drawKeyFocus(cam: Camera): void {
    if (document.activeElement !== this.canvas) return;
    const m = this.model!, g = this.ghostPose(), name = this.keyJointName;
    const ctx = this.ctx;
    ctx.save();
    let text = '←/→ push';
    if (g && name) {
      const b = m.actBody[m.actNames.indexOf(name)];
      const x = this.canvas.width / 2 + (g.q[0] + g.px[b] - cam.centreX) * cam.scale, y = cam.groundY - (g.q[1] + g.py[b]) * cam.scale;
      ctx.strokeStyle = '#b25b00';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(x, y, 9, 0, 2 * Math.PI);
      ctx.stroke();
      text = `joint ${name} ${userAngle(this.gait!.poses[this.ghostState!][name])}° · [ ] pick joint · ↑/↓ ±${NUDGE_DEG}° (Shift ±${NUDGE_LARGE_DEG}°) · ${text}`;
    }
    // Top right, clear of the readouts (top left) and the page's hint (bottom right); 15 canvas px
    // is ≥ 12 px on screen down to a canvas drawn at 80 % of its width.
    ctx.font = '15px system-ui, sans-serif';
    const w = ctx.measureText(text).width, x = this.canvas.width - w - 14;
    ctx.fillStyle = 'rgba(255, 255, 255, 0.94)';
    ctx.fillRect(x - 6, 6, w + 12, 22);
    ctx.fillStyle = '#3b2a00';
    ctx.fillText(text, x, 22);
    ctx.restore();
  }

  private drawDrag(cam: Camera): void {
    const d = this.drag, to = this.dragTo;
    if (!d || !to) return;
    void cam;
    const ctx = this.ctx;
    ctx.save();
    ctx.strokeStyle = '#b03a2e';
    ctx.setLineDash([5, 4]);
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(d.px, d.py);
    ctx.lineTo(to.px, to.py);
    ctx.stroke();
    ctx.restore();
  }
}

/** The lowest y (world, m) of any link end, box corner or contact point of a state. */
export function lowestPoint(m: Model, s: State): number {
  let low = Infinity;
  for (let b = 0; b < m.nBody; b++) {
    const c = s.cosA[b], sn = s.sinA[b], len = m.length[b], h = m.height[b] / 2;
    for (const [lx, ly] of [[0, -h], [0, h], [len, -h], [len, h]]) low = Math.min(low, s.oy[b] + sn * lx + c * ly);
  }
  for (let i = 0; i < m.nContact; i++) low = Math.min(low, s.contactRy[i]);
  return s.q[1] + low;
}
