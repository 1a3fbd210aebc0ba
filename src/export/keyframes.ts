// Keyframe data (issue 11, item 3): the frame table as CSV and as JSON. The CSV has exactly the
// columns of `simulate --trace` (DESIGN §4: t; per link <link>.x, <link>.y of its centre of mass
// and <link>.angle; per joint <joint>.angle, <joint>.target, empty for a passive joint, and
// <joint>.torque), one row per frame, numbers in round-trip precision, so an export made without
// --in-place equals the trace rows at the same steps character for character. The JSON carries the
// whole table (link frame origins too) with its units in a header.
import { csvRow } from '../formats/csv.ts';
import type { FrameTable } from './frames.ts';

/** The trace header of DESIGN §4 for this table's links and joints (names are RFC 4180 fields). */
export function csvHeader(t: FrameTable): string {
  const cols = ['t'];
  for (const l of t.linkNames) cols.push(`${l}.x`, `${l}.y`, `${l}.angle`);
  for (const j of t.jointNames) cols.push(`${j}.angle`, `${j}.target`, `${j}.torque`);
  return csvRow(cols);
}

/** Row k, as `simulate --trace` writes the same state (String() of each number, `target` empty
 *  for a passive joint). */
export function csvFrame(t: FrameTable, k: number): string {
  const nL = t.linkNames.length, nJ = t.jointNames.length;
  const cells: string[] = [String(t.time[k])];
  for (let i = 0; i < nL; i++) cells.push(String(t.comX[k * nL + i]), String(t.comY[k * nL + i]), String(t.angle[k * nL + i]));
  for (let j = 0; j < nJ; j++) {
    const at = k * nJ + j;
    cells.push(String(t.jointAngle[at]), t.jointActuated[j] ? String(t.jointTarget[at]) : '', String(t.jointTorque[at]));
  }
  return cells.join(',');
}

/** The whole CSV: header, then one line per frame, each ending in '\n'. */
export function framesCsv(t: FrameTable): string {
  const lines = [csvHeader(t)];
  for (let k = 0; k < t.count; k++) lines.push(csvFrame(t, k));
  return lines.join('\n') + '\n';
}

export const FRAMES_FORMAT = 'windup-frames/1';

/** The JSON export: a header (format, timing, units, the skeleton) and one object per frame.
 *  `meta` (the creature's name, the cycle found, …) is copied into the header as given. */
export function framesJson(t: FrameTable, meta: Record<string, unknown> = {}): string {
  const nL = t.linkNames.length, nJ = t.jointNames.length;
  const frames = [];
  for (let k = 0; k < t.count; k++) {
    const links = [], joints = [];
    for (let i = 0; i < nL; i++) {
      const at = k * nL + i;
      links.push([t.originX[at], t.originY[at], t.angle[at], t.comX[at], t.comY[at]]);
    }
    for (let j = 0; j < nJ; j++) {
      const at = k * nJ + j;
      joints.push([t.jointAngle[at], t.jointActuated[j] ? t.jointTarget[at] : null, t.jointTorque[at], t.pivotX[at], t.pivotY[at]]);
    }
    frames.push({ k, t: t.time[k], step: t.step[k], shiftX: t.shiftX[k], links, joints });
  }
  const header = {
    format: FRAMES_FORMAT,
    ...meta,
    fps: t.fps,
    frameTime: 1 / t.fps,
    dt: t.dt,
    from: t.from,
    to: t.to,
    count: t.count,
    frameRule: 'frame k is the simulated state at step round((from + k/fps) / dt); t is that step\'s exact time (step·dt)',
    units: { t: 's', step: 'integration steps', shiftX: 'm', x: 'm', y: 'm', angle: 'rad', torque: 'N·m', target: 'rad' },
    columns: {
      links: ['x', 'y', 'angle', 'comX', 'comY'],
      joints: ['angle', 'target', 'torque', 'x', 'y'],
      note: 'links: world position of the link frame origin (proximal end), world angle, centre of mass; joints: angle (child minus parent), clamped target (null: passive), torque over the following step, world position of the joint point; shiftX: horizontal travel removed from every x (in place)',
    },
    links: t.linkNames.map((name, i) => ({ name, parent: t.linkParent[i] < 0 ? null : t.linkNames[t.linkParent[i]], length: t.linkLength[i] })),
    joints: t.jointNames.map((name, j) => ({ name, parent: t.linkNames[t.jointParent[j]], child: t.linkNames[t.jointChild[j]],
      actuated: t.jointActuated[j], parentAnchor: t.parentAnchor[j], childAnchor: t.childAnchor[j] })),
  };
  return JSON.stringify({ ...header, frames }) + '\n';
}
