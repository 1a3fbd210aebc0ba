// Draws frame k of a sampled frame table (src/export/frames.ts) with the live view's own drawing
// (render-creature.ts drawScene), never the screen: the table's pose is put back into a sim State
// (root position and angle, every joint angle; kinematics recomputed by the core's own
// updateKinematics) and drawn by the same code as the live view, onto a canvas of the export's size
// and background. Used by the preview, the scrubber and the video encoder alike.
import type { DrawOptions } from '../../export/registry.ts';
import type { FrameTable } from '../../export/frames.ts';
import type { CreatureFile } from '../../formats/types.ts';
import { compile, createState, updateKinematics, type Model, type State } from '../../sim/index.ts';
import { drawScene, fitCamera, type Camera } from '../view/render-creature.ts';

/** 'follow': the camera moves at the span's mean speed (a walk-off stays in view without the
 *  step-to-step surge); 'fixed': it stays where the first frame put it. */
export type CameraMode = 'follow' | 'fixed';

export class FrameDrawer {
  readonly model: Model;
  private readonly state: State;
  private scene: OffscreenCanvas | HTMLCanvasElement | null = null;
  private readonly linkBody: number[];
  private readonly jointBody: number[];
  private cam: Camera | null = null;
  private travel = 0;

  constructor(creature: CreatureFile, private readonly table: FrameTable, private readonly draw: DrawOptions, private readonly camera: CameraMode = 'follow') {
    this.model = compile(creature);
    this.state = createState(this.model);
    this.linkBody = creature.links.map((l) => this.model.linkBody.get(l.name)!);
    this.jointBody = creature.joints.map((j) => this.model.jointBody.get(j.name)!);
    if (table.count > 0) {
      this.pose(0);
      this.cam = fitCamera(this.model, this.state, draw.width, draw.height);
      const nL = table.linkNames.length, r = table.rootLink;
      this.travel = table.originX[(table.count - 1) * nL + r] - table.originX[r];
    }
  }

  get count(): number {
    return this.table.count;
  }

  /** The state of frame k: the table's root transform and joint angles, kinematics recomputed.
   *  Contacts are drawn red where at or below the ground (the table does not keep contact flags). */
  pose(k: number): State {
    const t = this.table, m = this.model, s = this.state;
    const nL = t.linkNames.length, nJ = t.jointNames.length, r = this.linkBody[t.rootLink];
    for (let j = 0; j < nJ; j++) s.q[2 + this.jointBody[j]] = t.jointAngle[k * nJ + j];
    s.q[2 + r] = t.angle[k * nL + t.rootLink];
    s.q[0] = 0;
    s.q[1] = 0;
    updateKinematics(m, s);
    s.q[0] = t.originX[k * nL + t.rootLink] - s.ox[r];
    s.q[1] = t.originY[k * nL + t.rootLink] - s.oy[r];
    for (let i = 0; i < m.nContact; i++) {
      const b = m.contactBody[i], cx = m.contactX[i], cy = m.contactY[i];
      s.contactRx[i] = s.ox[b] + s.cosA[b] * cx - s.sinA[b] * cy;
      s.contactRy[i] = s.oy[b] + s.sinA[b] * cx + s.cosA[b] * cy;
      s.contactOn[i] = s.q[1] + s.contactRy[i] <= 0 ? 1 : 0;
    }
    return s;
  }

  /** Draws frame k onto `ctx` (a canvas of the export's size): the background, then the scene. */
  drawFrame(ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D, k: number): void {
    const { width, height, background } = this.draw;
    const s = this.pose(k), cam = this.cam!;
    const n = Math.max(1, this.table.count - 1);
    const shown: Camera = { ...cam, centreX: cam.centreX + (this.camera === 'follow' ? (this.travel * k) / n : 0) };
    // drawScene clears its canvas: it draws on a scratch canvas laid over the background.
    this.scene ??= typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(width, height) : Object.assign(document.createElement('canvas'), { width, height });
    const sc = this.scene.getContext('2d') as CanvasRenderingContext2D;
    drawScene(sc, this.model, s, shown);
    ctx.clearRect(0, 0, width, height);
    if (background !== null) {
      ctx.fillStyle = background;
      ctx.fillRect(0, 0, width, height);
    }
    ctx.drawImage(this.scene, 0, 0);
  }
}
