// Forward kinematics: positions and spatial velocities of every body from (q, q̇).
// Positions are stored relative to O, the point that coincides with the root frame's origin at
// this instant; world coordinates are q[0] + x, q[1] + y. Keeping the numbers small (a creature
// spans centimetres while it may run metres) keeps the inertias about O well conditioned; a fixed
// world origin would cancel digits in m·|c|² against a link's own tiny inertia.
import { sincosAt } from './fmath.ts';
import type { Model } from './model.ts';
import type { State } from './state.ts';

export function updateKinematics(m: Model, s: State): void {
  const n = m.nBody;
  const q = s.q, qd = s.qd;
  // Model arrays in locals: a property load per use inside the loop is measurably slower. The
  // geometry comes packed (model.bodyGeom: parent anchor x, y, own anchor x, y, COM x, y).
  const parent = m.parent, geom = m.bodyGeom;
  const ang = s.angle, cosA = s.cosA, sinA = s.sinA, ox = s.ox, oy = s.oy, px = s.px, py = s.py, cx = s.cx, cy = s.cy, v = s.v;

  // One loop and one call of sincos for all bodies (the root's formulas kept apart in branches):
  // a second inlined copy of sincos left the optimiser no budget to inline its kernels.
  for (let b = 0; b < n; b++) {
    const p = parent[b], o = 6 * b;
    let angle = q[2], jx = 0, jy = 0;
    if (b > 0) {
      const pc = cosA[p], ps = sinA[p], apx = geom[o], apy = geom[o + 1];
      // Joint point: parent's origin plus its anchor rotated into the world.
      jx = ox[p] + pc * apx - ps * apy;
      jy = oy[p] + ps * apx + pc * apy;
      angle = ang[p] + q[2 + b];
    }
    // Portable trigonometry, not Math.*: the browser and Node must agree to the bit (fmath.ts).
    sincosAt(angle, sinA, cosA, b);
    const cs = cosA[b], sn = sinA[b], comX = geom[o + 4], comY = geom[o + 5];
    ang[b] = angle;
    px[b] = jx;
    py[b] = jy;
    if (b === 0) {
      ox[0] = 0;
      oy[0] = 0;
      cx[0] = cs * comX - sn * comY;
      cy[0] = sn * comX + cs * comY;
      v[0] = qd[2];
      v[1] = qd[0];
      v[2] = qd[1];
      continue;
    }
    const acx = geom[o + 2], acy = geom[o + 3];
    const bx = jx - (cs * acx - sn * acy);
    const by = jy - (sn * acx + cs * acy);
    ox[b] = bx;
    oy[b] = by;
    cx[b] = bx + cs * comX - sn * comY;
    cy[b] = by + sn * comX + cs * comY;
    // v_b = v_parent + S_b·q̇_b with S_b = (1, py, −px): a unit rotation about the joint point seen at O.
    const w = qd[2 + b];
    v[3 * b] = v[3 * p] + w;
    v[3 * b + 1] = v[3 * p + 1] + jy * w;
    v[3 * b + 2] = v[3 * p + 2] - jx * w;
  }
}
