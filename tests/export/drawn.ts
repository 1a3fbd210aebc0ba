// Where the frame table says each link and joint is on the picture of a drawn export: the link
// frame's origin and tip, and the joint points, mapped through the export's camera (x right from
// the picture's centre, y up from the ground line). Computed here from the table with Math.cos/sin,
// not from the encoders' scene, so a test compares a real reader's output with the simulation.
import type { CreatureFile } from '../../src/formats/types.ts';
import { exportCamera, type DrawOptions } from '../../src/export/draw-style.ts';
import { sampleFrames, type FrameTable } from '../../src/export/frames.ts';
import { removeTravel } from '../../src/export/cycle.ts';
import { scene } from './files.ts';

export interface Ends { links: { origin: [number, number]; tip: [number, number]; length: number }[]; joints: [number, number][] }

export function expectedEnds(t: FrameTable, creature: CreatureFile, draw: DrawOptions, k: number): Ends {
  const cam = exportCamera(t, creature, draw), nL = t.linkNames.length, nJ = t.jointNames.length;
  const X = (x: number) => draw.width / 2 + (x - cam.centreX) * cam.scale, Y = (y: number) => cam.groundY - y * cam.scale;
  const links = t.linkNames.map((_, i) => {
    const at = k * nL + i, a = t.angle[at], L = t.linkLength[i];
    const ox = t.originX[at], oy = t.originY[at];
    return { origin: [X(ox), Y(oy)] as [number, number], tip: [X(ox + Math.cos(a) * L), Y(oy + Math.sin(a) * L)] as [number, number], length: L * cam.scale };
  });
  const joints = t.jointNames.map((_, j) => [X(t.pivotX[k * nJ + j]), Y(t.pivotY[k * nJ + j])] as [number, number]);
  return { links, joints };
}

/** A shipped gait's frames: a span, or (inPlace) the span made in place. */
export function tableOf(creatureFile: string, gaitFile: string, fps: number, from: number, to: number, inPlace = false) {
  const s = scene(creatureFile, gaitFile);
  const table = sampleFrames(s.creature, s.model, s.ctrl, { fps, from, to });
  if (inPlace) removeTravel(table);
  return { ...s, table };
}
