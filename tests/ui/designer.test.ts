// Build mode's designer operations (issue 10 item 1): every result passes the creature schema, the
// drawn geometry is the initial pose, and bad edits are refused with the link or joint named.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseCreature, parseCreatureText } from '../../src/formats/index.ts';
import type { CreatureFile, Vec2 } from '../../src/formats/types.ts';
import {
  addChild, copyLimb, deleteContact, deleteLink, linkPoses, moveEnd, newCreature, putContact, setJoint, setLink, setWorld, toWorld, type Edit,
} from '../../src/ui/build/designer.ts';
import { standTest } from '../../src/ui/build/stand-test.ts';
import { fitGait } from '../../src/ui/files/fit-gait.ts';

const ok = (e: Edit): CreatureFile => {
  if (!e.ok) throw new Error(e.error);
  expect(parseCreature(e.creature).ok).toBe(true);
  return e.creature;
};
const close = (a: Vec2, b: Vec2) => { expect(a[0]).toBeCloseTo(b[0], 6); expect(a[1]).toBeCloseTo(b[1], 6); };
const end = (c: CreatureFile, name: string): Vec2 => { const p = linkPoses(c).get(name)!; return toWorld(p, [p.length, 0]); };

/** A Luxo-like lamp: a 6-cm base on the ground, an arm up from its middle, a forearm from the arm's tip. */
function lamp(): CreatureFile {
  let c = ok(newCreature('lamp', [0, 0], [0.06, 0]));
  c = ok(addChild(c, 'body', [0.03, 0.001], [0.03, 0.06]));
  c = ok(addChild(c, 'link1', [0.03, 0.06], [0.08, 0.06]));
  return c;
}

describe('designer', () => {
  it('draws a root and children whose initial pose is what was drawn', () => {
    const c = lamp();
    expect(c.links.map((l) => l.name)).toEqual(['body', 'link1', 'link2']);
    expect(c.joints.map((j) => [j.name, j.parent, j.child])).toEqual([['joint1', 'body', 'link1'], ['joint2', 'link1', 'link2']]);
    close(end(c, 'body'), [0.06, 0]);
    close(end(c, 'link1'), [0.03, 0.06]);
    close(end(c, 'link2'), [0.08, 0.06]);
    expect(c.joints[0].parentAnchor).toEqual([0.03, 0]);
    expect(c.initial.jointDeg).toEqual({ joint1: 90, joint2: -90 });
    const a = c.joints[1].actuator!;
    expect([a.minDeg, a.maxDeg]).toEqual([-135, -45]);
    expect(a.kp).toBeGreaterThan(0);
    expect(a.kd).toBeGreaterThan(0);
    // Its gait's first pose is the drawn pose, and it stands (the test of the shipped toys).
    const r = standTest(c, fitGait(c, null));
    expect(r.stands, r.message).toBe(true);
  });

  it('refuses a link shorter than half a centimetre and an unknown parent', () => {
    expect(newCreature('x', [0, 0], [0.001, 0]).ok).toBe(false);
    const r = addChild(lamp(), 'nope', [0, 0], [0.1, 0.1]);
    expect(r.ok).toBe(false);
  });

  it('moving an end changes the length and angle; children and contacts follow', () => {
    const c = ok(moveEnd(lamp(), 'link1', [0.03, 0.09]));
    expect(c.links[1].length).toBeCloseTo(0.09, 9);
    close(end(c, 'link2'), [0.08, 0.09]); // the forearm rides on the arm's tip
    expect(c.links[1].contacts).toEqual([[0.09, 0]]);
    const tilted = ok(moveEnd(c, 'link1', [0.12, 0]));
    expect(tilted.initial.jointDeg!.joint1).toBe(0);
    expect(tilted.joints[0].actuator!.minDeg).toBe(0); // the range widened to take the new angle
    const root = ok(moveEnd(lamp(), 'body', [0.0, 0.05]));
    expect(root.initial.rootAngleDeg).toBe(90);
  });

  it('sets rod/box, mass, fragile; a bad value names the link and changes nothing', () => {
    let c = ok(setLink(lamp(), 'body', { height: 0.01, mass: 0.02 }));
    expect(c.links[0]).toMatchObject({ height: 0.01, mass: 0.02 });
    c = ok(setLink(c, 'link2', { fragile: true }));
    expect(c.links[2].fragile).toBe(true);
    c = ok(setLink(c, 'body', { height: null }));
    expect('height' in c.links[0]).toBe(false);
    const bad = setLink(c, 'link1', { mass: -1 });
    expect(bad).toMatchObject({ ok: false, link: 'link1' });
    expect(!bad.ok && bad.error).toMatch(/link “link1”: links\[1\]\.mass: must be > 0/);
  });

  it('adds contacts snapped to ends and corners, moves and deletes them', () => {
    let c = ok(setLink(lamp(), 'body', { height: 0.01 }));
    c = ok(putContact(c, 'body', -1, [0.058, -0.004])); // near the bottom right corner
    expect(c.links[0].contacts!.at(-1)).toEqual([0.06, -0.005]);
    c = ok(putContact(c, 'link1', -1, [0.031, 0.03])); // halfway up the arm
    expect(c.links[1].contacts!.at(-1)).toEqual([0.03, 0]);
    expect(putContact(c, 'link1', -1, [0.031, 0.03]).ok).toBe(false); // already there
    c = ok(putContact(c, 'link1', 1, [0.03, 0.001])); // moved to the arm's start
    expect(c.links[1].contacts![1]).toEqual([0, 0]);
    c = ok(deleteContact(c, 'link1', 1));
    expect(c.links[1].contacts).toEqual([[0.06, 0]]);
  });

  it('sets a joint passive and back, with gains and range; a bad range names the joint', () => {
    let c = ok(setJoint(lamp(), 'joint2', { actuated: false }));
    expect(c.joints[1].passive).toMatchObject({ restDeg: -90 });
    expect(c.joints[1].actuator).toBeUndefined();
    c = ok(setJoint(c, 'joint2', { kp: 0.3, kd: 0.01, restDeg: -80 }));
    expect(c.joints[1].passive).toEqual({ restDeg: -80, kp: 0.3, kd: 0.01 });
    c = ok(setJoint(c, 'joint2', { actuated: true, maxTorque: 0.05 }));
    expect(c.joints[1].actuator).toEqual({ minDeg: -135, maxDeg: -45, kp: 0.3, kd: 0.01, maxTorque: 0.05 });
    const bad = setJoint(c, 'joint2', { minDeg: -10 });
    expect(bad).toMatchObject({ ok: false, joint: 'joint2', link: 'link2' });
    expect(setJoint(c, 'joint1', { kd: -1 })).toMatchObject({ ok: false, joint: 'joint1' });
  });

  it('deletes a link with its subtree; the root cannot be deleted', () => {
    const c = ok(deleteLink(lamp(), 'link1'));
    expect(c.links.map((l) => l.name)).toEqual(['body']);
    expect(c.joints).toEqual([]);
    expect(c.initial.jointDeg).toEqual({});
    expect(deleteLink(lamp(), 'body')).toMatchObject({ ok: false, link: 'body' });
  });

  it('duplicates a limb in place and mirrors it across its parent (the cheetah rear leg → front leg)', () => {
    const dup = ok(copyLimb(lamp(), 'link1', 'duplicate'));
    expect(dup.links.map((l) => l.name)).toEqual(['body', 'link1', 'link2', 'link3', 'link4']);
    close(end(dup, 'link4'), end(dup, 'link2'));
    for (const toy of ['bounder', 'trotter']) mirrorsLeg(toy);
  });
});

/** Mirrors the rear leg of a shipped toy (the bounder's hips are on its axis, the trotter's on its
 *  box's underside) and checks the copy against the reflection of the original across the body's middle. */
function mirrorsLeg(toy: string): void {
  {
    const file = parseCreatureText(readFileSync(`public/creatures/${toy}.json`, 'utf8'));
    if (!file.ok) throw new Error(file.errors[0]);
    const b = file.value;
    const hip = b.joints.find((j) => j.parentAnchor[0] < b.links.find((l) => l.name === b.root)!.length / 2 && j.parent === b.root)!;
    const m = ok(copyLimb(b, hip.child, 'mirror'));
    const copy = m.joints[m.joints.length - 2];
    expect(copy.parentAnchor[0]).toBeCloseTo(b.links.find((l) => l.name === b.root)!.length - hip.parentAnchor[0], 9);
    expect(m.initial.jointDeg![copy.name]).toBeCloseTo(-180 - b.initial.jointDeg![hip.name], 6); // −70° → −110°
    // Mirrored across the body's middle: each new foot is the old foot reflected in x.
    const mid = linkPoses(m).get(m.root)!;
    const cx = toWorld(mid, [mid.length / 2, 0])[0];
    const oldFoot = end(m, m.joints.find((j) => j.parent === hip.child)!.child);
    const newFoot = end(m, m.joints.at(-1)!.child);
    expect(newFoot[0]).toBeCloseTo(2 * cx - oldFoot[0], 6);
    expect(newFoot[1]).toBeCloseTo(oldFoot[1], 6);
    const newKnee = linkPoses(m).get(m.joints.at(-1)!.child)!, oldKnee = linkPoses(m).get(m.joints.find((j) => j.parent === hip.child)!.child)!;
    expect(newKnee.x).toBeCloseTo(2 * cx - oldKnee.x, 6); // the hips too: reflected, on the same side of the body
    expect(newKnee.y).toBeCloseTo(oldKnee.y, 6);
    expect(copyLimb(b, b.root, 'mirror').ok).toBe(false);
  }
}

describe('designer, continued', () => {

  it('sets gravity, ground and dt within the file limits', () => {
    const c = ok(setWorld(lamp(), { gravity: 3.7, friction: 0.5, stiffness: 4000, damping: 20, dt: 5e-5 }));
    expect([c.gravity, c.ground.friction, c.ground.stiffness, c.ground.damping, c.simulation.dt]).toEqual([3.7, 0.5, 4000, 20, 5e-5]);
    const bad = setWorld(c, { dt: 1 });
    expect(!bad.ok && bad.error).toMatch(/simulation\.dt/);
  });

  it('the stand test names a link that sinks, and a fragile link that touches', () => {
    // A limp arm along the ground with no contact at its tip: it droops through the ground.
    let c = ok(newCreature('t', [0, 0], [0.06, 0]));
    c = ok(addChild(c, 'body', [0.06, 0], [0.12, 0]));
    c = ok(deleteContact(c, 'link1', 0));
    c = ok(setJoint(c, 'joint1', { actuated: false, kp: 0.001, kd: 0.0001 }));
    const sinks = standTest(c, fitGait(c, null));
    expect(sinks).toMatchObject({ stands: false, link: 'link1' });
    expect(sinks.message).toMatch(/link1 sinks/);
    const deep = ok(addChild(ok(newCreature('t', [0, 0], [0.06, 0])), 'body', [0.06, 0], [0.06, -0.03]));
    expect(standTest(deep, fitGait(deep, null))).toMatchObject({ stands: false, link: 'link1', message: expect.stringMatching(/link1 starts 30\.0 mm under the ground/) });
    const fragile = ok(setLink(lamp(), 'body', { fragile: true }));
    expect(standTest(fragile, fitGait(fragile, null))).toMatchObject({ stands: false, link: 'body' });
  });
});
