// The BVH export read by a real reader, three.js's BVHLoader: its skeleton, posed at several
// frames from the clip's own tracks, puts every joint, the root and every End Site where the
// simulation has them, within 1e-6 m.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { Vector3, type Bone } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { bvhNames, framesBvh } from '../../src/export/bvh.ts';
import { findCycle, removeTravel } from '../../src/export/cycle.ts';
import { sampleFrames, type FrameTable } from '../../src/export/frames.ts';
import { compile, compileGait } from '../../src/sim/index.ts';
import { scene } from './files.ts';

afterEach(() => vi.restoreAllMocks());

/** Parses `text` (failing on any complaint of the loader) and returns a function that poses the
 *  skeleton at frame k and gives each bone's world position by name (End Sites: "<parent>/end"). */
function load(text: string) {
  const complaints = [vi.spyOn(console, 'error'), vi.spyOn(console, 'warn')];
  const { skeleton, clip } = new BVHLoader().parse(text);
  for (const c of complaints) expect(c).not.toHaveBeenCalled();
  const bones = new Map<string, Bone>(skeleton.bones.filter((b) => b.name !== 'ENDSITE').map((b) => [b.name, b]));
  const pose = (k: number): Map<string, Vector3> => {
    for (const track of clip.tracks) {
      const [name, prop] = track.name.split('.');
      const bone = bones.get(name)!;
      if (prop === 'position') bone.position.fromArray(track.values, 3 * k);
      else bone.quaternion.fromArray(track.values, 4 * k);
    }
    skeleton.bones[0].updateMatrixWorld(true);
    const at = new Map<string, Vector3>();
    for (const b of skeleton.bones) {
      const name = b.name === 'ENDSITE' ? `${b.parent!.name}/end` : b.name;
      at.set(name, b.getWorldPosition(new Vector3()));
    }
    return at;
  };
  return { skeleton, clip, pose };
}

/** Largest distance, over the frames given, of a BVH point from the simulation's. */
function worstError(t: FrameTable, frames: number[]): number {
  const { skeleton, clip, pose } = load(framesBvh(t));
  const names = bvhNames(t.linkNames);
  const nL = t.linkNames.length, nJ = t.jointNames.length;
  expect(clip.tracks[0].times.length).toBe(t.count);
  expect(clip.tracks[0].times[1]).toBeCloseTo(1 / t.fps, 6); // Frame Time = 1/fps
  expect(skeleton.bones.filter((b) => b.name !== 'ENDSITE')).toHaveLength(nL);
  let worst = 0;
  const off = (p: Vector3 | undefined, x: number, y: number) => {
    expect(p).toBeDefined();
    worst = Math.max(worst, Math.hypot(p!.x - x, p!.y - y), Math.abs(p!.z));
  };
  for (const k of frames) {
    const at = pose(k);
    const r = k * nL + t.rootLink;
    off(at.get(names[t.rootLink]), t.originX[r], t.originY[r]);
    for (let j = 0; j < nJ; j++) off(at.get(names[t.jointChild[j]]), t.pivotX[k * nJ + j], t.pivotY[k * nJ + j]);
    for (let i = 0; i < nL; i++) {
      if (t.jointParent.includes(i)) continue; // End Sites: the leaves' tips
      const a = t.angle[k * nL + i], len = t.linkLength[i];
      off(at.get(`${names[i]}/end`), t.originX[k * nL + i] + Math.cos(a) * len, t.originY[k * nL + i] + Math.sin(a) * len);
    }
  }
  return worst;
}

describe('BVH read by three.js BVHLoader', () => {
  it('Luxo: root, joints and tip where the simulation has them (within 1e-6 m)', () => {
    const s = scene('luxo', 'luxo-hop');
    const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 30, from: 0, to: 4 });
    expect(worstError(t, [0, 1, 17, 60, 120])).toBeLessThan(1e-6);
  });

  it('the cheetah (a branching tree), a seamless loop in place', () => {
    const s = scene('cheetah', 'cheetah-bound');
    const c = findCycle(s.model, s.ctrl, 24);
    if (!c.found) throw new Error(c.reason);
    const t = removeTravel(sampleFrames(s.creature, s.model, s.ctrl, { fps: 24, from: c.from, to: c.to }));
    expect(worstError(t, [0, 5, Math.floor(t.count / 2), t.count - 1])).toBeLessThan(1e-6);
  });

  it('more shipped toys read back too (snake: 10 links; biped: child anchors; trotter: branches)', () => {
    for (const [c, g] of [['snake', 'snake-wriggle'], ['biped', 'biped-walk'], ['trotter', 'trotter-walk']]) {
      const s = scene(c, g);
      const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 25, from: 0, to: 2 });
      expect(worstError(t, [0, 10, 50])).toBeLessThan(1e-6);
    }
  });

  it('a joint whose child link turns about a point off its origin, on a link with a child (OFFSET = anchor − own child anchor)', () => {
    const s = scene('luxo', 'luxo-hop');
    const creature = structuredClone(s.creature);
    for (const j of creature.joints) if (j.child === 'lower') j.childAnchor = [0.01, 0.004];
    const model = compile(creature);
    const t = sampleFrames(creature, model, compileGait(model, s.gait), { fps: 30, from: 0, to: 1 });
    expect(worstError(t, [0, 7, 30])).toBeLessThan(1e-6);
  });

  it('a wrong skeleton would be caught: posing frame 60 with frame 0 positions is off by centimetres', () => {
    const s = scene('luxo', 'luxo-hop');
    const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 30, from: 0, to: 4 });
    const { pose } = load(framesBvh(t));
    const p = pose(0).get('upper')!;
    expect(Math.hypot(p.x - t.pivotX[60 * 2 + 1], p.y - t.pivotY[60 * 2 + 1])).toBeGreaterThan(1e-2);
  });

  it('the header and channels as Blender reads them: every node has all three rotations, each motion line every value', () => {
    const s = scene('trotter', 'trotter-walk');
    const t = sampleFrames(s.creature, s.model, s.ctrl, { fps: 24, from: 0, to: 1 });
    const lines = framesBvh(t).trimEnd().split('\n').map((l) => l.trim());
    const channels = lines.filter((l) => l.startsWith('CHANNELS')).map((l) => l.split(/\s+/).slice(2));
    expect(channels).toHaveLength(t.linkNames.length);
    // Blender's import_bvh takes a rotation channel a node lacks from the line's last column.
    for (const c of channels) expect([...c].filter((x) => x.endsWith('rotation')).sort()).toEqual(['Xrotation', 'Yrotation', 'Zrotation']);
    const motion = lines.indexOf('MOTION');
    expect(lines[motion + 1]).toBe(`Frames: ${t.count}`);
    expect(Number(lines[motion + 2].split(/\s+/)[2])).toBe(1 / 24);
    const values = channels.reduce((n, c) => n + c.length, 0);
    const data = lines.slice(motion + 3);
    expect(data).toHaveLength(t.count);
    for (const l of data) expect(l.split(' ').map(Number).filter(Number.isFinite)).toHaveLength(values);
  });

  it('names become unique BVH identifiers', () => {
    expect(bvhNames(['knee, left', 'knee_ left', 'a.b', '', 'x y'])).toEqual(['knee__left', 'knee__left_2', 'a_b', 'link', 'x_y']);
  });
});
