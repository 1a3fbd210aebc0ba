// Build mode, the rest of item 1: the root choice (the same pose in the world, to 1e-12 m, and the
// same motion), hard limits, mass by density, a link's start dragged, and the stand test naming the
// joint that gives way. Every result passes the creature schema.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseCreature, parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import type { CreatureFile, GaitFile, Vec2 } from '../../src/formats/types.ts';
import { compile, compileGait, createState, forward, step } from '../../src/sim/index.ts';
import { addChild, densityOf, linkPoses, moveEnd, moveStart, newCreature, setJoint, setLink, toWorld, type Edit } from '../../src/ui/build/designer.ts';
import { reroot, rerootGait } from '../../src/ui/build/reroot.ts';
import { standTest } from '../../src/ui/build/stand-test.ts';
import { fitGait } from '../../src/ui/files/fit-gait.ts';

const ok = (e: Edit): CreatureFile => {
  if (!e.ok) throw new Error(e.error);
  const r = parseCreature(e.creature);
  expect(r.ok, r.ok ? '' : r.errors.join('; ')).toBe(true);
  return e.creature;
};
function lamp(): CreatureFile {
  let c = ok(newCreature('lamp', [0, 0], [0.06, 0]));
  c = ok(addChild(c, 'body', [0.03, 0.001], [0.03, 0.06]));
  c = ok(addChild(c, 'link1', [0.03, 0.06], [0.08, 0.06]));
  return c;
}
function shipped(name: string): { creature: CreatureFile; gait: GaitFile } {
  const index = JSON.parse(readFileSync('public/creatures/index.json', 'utf8')) as { creatures: { file: string; gait: string }[] };
  const entry = index.creatures.find((e) => e.file === `${name}.json`)!;
  const c = parseCreatureText(readFileSync(`public/creatures/${entry.file}`, 'utf8'));
  const g = parseGaitText(readFileSync(`public/gaits/${entry.gait}`, 'utf8'));
  if (!c.ok || !g.ok) throw new Error(`${name}: does not parse`);
  return { creature: c.value, gait: g.value };
}

/** World position of every link's frame origin and its angle after `n` steps, by link name. */
function world(c: CreatureFile, gait: GaitFile, n: number): Map<string, [number, number, number]> {
  const m = compile(c), s = createState(m), ctrl = compileGait(m, gait);
  for (let k = 0; k < n; k++) step(m, s, ctrl);
  forward(m, s, ctrl, m.dt); // the kinematics of the next step's start (q not yet moved)
  return new Map(m.linkNames.map((l, b) => [l, [s.q[0] + s.ox[b], s.q[1] + s.oy[b], s.angle[b]]]));
}
function worstGap(a: Map<string, [number, number, number]>, b: Map<string, [number, number, number]>): { pos: number; angle: number } {
  let pos = 0, angle = 0;
  for (const [l, [x, y, th]] of a) {
    const [x2, y2, th2] = b.get(l)!;
    pos = Math.max(pos, Math.abs(x - x2), Math.abs(y - y2));
    angle = Math.max(angle, Math.abs(th - th2));
  }
  return { pos, angle };
}

const LATER = 2000; // steps: 0.2 s at the shipped dt

describe('choosing the root', () => {
  it('re-roots the lamp at its forearm: joints turned round, same pose in the world', () => {
    const c = ok(reroot(lamp(), 'link2'));
    expect(c.root).toBe('link2');
    expect(c.joints.map((j) => [j.name, j.parent, j.child])).toEqual([['joint1', 'link1', 'body'], ['joint2', 'link2', 'link1']]);
    expect(c.joints[0]).toMatchObject({ parentAnchor: [0, 0], childAnchor: [0.03, 0] });
    expect(c.initial.jointDeg).toEqual({ joint1: -90, joint2: 90 });
    expect(c.joints[1].actuator).toMatchObject({ minDeg: 45, maxDeg: 135 }); // [−135, −45] turned round
    const before = linkPoses(lamp()), after = linkPoses(c);
    for (const [name, p] of before) {
      const q = after.get(name)!;
      for (const u of [0, p.length]) {
        const [a, b] = [toWorld(p, [u, 0]), toWorld(q, [u, 0])];
        expect(Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1])).toBeLessThan(1e-12);
      }
    }
    expect(reroot(c, 'link2')).toMatchObject({ ok: false, link: 'link2' });
    expect(reroot(c, 'nope').ok).toBe(false);
    // And back: the file it started from (gains, ranges, anchors; angles to float dust).
    expect(ok(reroot(c, 'body'))).toEqual(lamp());
  });

  for (const toy of ['luxo', 'cheetah', 'bounder', 'biped', 'trotter', 'snake', 'pogo', 'inchworm']) {
    it(`${toy}: every link as the root starts every link where it was (1e-12 m) and moves the same`, () => {
      const { creature, gait } = shipped(toy);
      const ref0 = world(creature, gait, 0);
      const ref = world(creature, gait, LATER);
      let worst = 0, worstLater = { pos: 0, angle: 0 };
      for (const l of creature.links) {
        if (l.name === creature.root) continue;
        const c = ok(reroot(creature, l.name));
        const g = rerootGait(creature, l.name, gait);
        const gap0 = worstGap(ref0, world(c, g, 0));
        expect(gap0.pos, `${toy} rooted at ${l.name}`).toBeLessThanOrEqual(1e-12);
        expect(gap0.angle).toBeLessThanOrEqual(1e-12);
        worst = Math.max(worst, gap0.pos);
        // The same mechanism, written from another link, moves the same: not to the bit, because
        // semi-implicit Euler integrates the new root's position linearly where it was a turning
        // point of the old root (another discretisation). Measured 1e-5–2.5e-4 m after 0.2 s; a
        // gait not turned round with the joints is 2e-2–1.4e-1 m off.
        const later = worstGap(ref, world(c, g, LATER));
        expect(later.pos, `${toy} rooted at ${l.name} after ${LATER} steps`).toBeLessThan(1e-3);
        worstLater = { pos: Math.max(worstLater.pos, later.pos), angle: Math.max(worstLater.angle, later.angle) };
      }
      console.log(`${toy}: re-rooted at each of ${creature.links.length - 1} links: worst gap at t = 0 ${worst.toExponential(1)} m; after ${LATER} steps ${worstLater.pos.toExponential(1)} m, ${worstLater.angle.toExponential(1)} rad`);
    });
  }
});

describe('hard limits, density, start point', () => {
  it('turns hard limits on (the motor range), edits and removes them; a drawn angle outside is refused', () => {
    let c = ok(setJoint(lamp(), 'joint1', { limits: {} }));
    expect(c.joints[0].limits).toEqual({ minDeg: 45, maxDeg: 135 });
    c = ok(setJoint(c, 'joint1', { limits: { minDeg: 30, stiffness: 5, damping: 0.05 } }));
    expect(c.joints[0].limits).toEqual({ minDeg: 30, maxDeg: 135, stiffness: 5, damping: 0.05 });
    c = ok(setJoint(c, 'joint1', { limits: { stiffness: null } }));
    expect(c.joints[0].limits).toEqual({ minDeg: 30, maxDeg: 135, damping: 0.05 });
    expect(setJoint(c, 'joint1', { limits: { maxDeg: 80 } })).toMatchObject({ ok: false, joint: 'joint1', link: 'link1', error: expect.stringMatching(/drawn angle 90° is outside the hard limits \[30, 80\]/) });
    expect(setJoint(c, 'joint1', { limits: { minDeg: 140 } })).toMatchObject({ ok: false, joint: 'joint1' }); // min > max: the schema's
    expect(setJoint(c, 'joint1', { limits: { damping: -1 } })).toMatchObject({ ok: false, joint: 'joint1' });
    const passive = ok(setJoint(ok(setJoint(lamp(), 'joint2', { actuated: false })), 'joint2', { limits: {} }));
    expect(passive.joints[1].limits).toEqual({ minDeg: -135, maxDeg: -45 }); // rest ± 45°
    expect('limits' in ok(setJoint(c, 'joint1', { limits: null })).joints[0]).toBe(false);
  });

  it('the hard limit holds a limp joint: the sim pushes back beyond it', () => {
    // A limp forearm hanging off the lamp falls to −90° relative; limited to [−30, 30] it stops there.
    let c = ok(setJoint(lamp(), 'joint2', { actuated: false, kp: 0, kd: 0 }));
    c = ok(moveEnd(c, 'link2', [0.08, 0.06]));
    const hang = (x: CreatureFile) => { const m = compile(x), s = createState(m); for (let k = 0; k < 5000; k++) step(m, s, null); return s.q[2 + m.jointBody.get('joint2')!] * 180 / Math.PI; };
    const free = hang(c);
    const stopped = hang(ok(setJoint(c, 'joint2', { restDeg: -90, limits: { minDeg: -120, maxDeg: -60, stiffness: 5 } })));
    console.log(`limp forearm after 0.5 s: ${free.toFixed(1)}° free, ${stopped.toFixed(1)}° with hard limits [−120, −60]`);
    expect(free).toBeLessThan(-100);
    expect(stopped).toBeGreaterThan(-125);
  });

  it('mass by density: kg/m for rods, kg/m² for boxes; the mass follows the length in density mode', () => {
    let c = ok(setLink(lamp(), 'link1', { density: 0.5 }));
    expect(c.links[1].mass).toBeCloseTo(0.03, 12); // 0.5 kg/m × 6 cm
    c = ok(setLink(c, 'body', { height: 0.01, density: 20 }));
    expect(c.links[0].mass).toBeCloseTo(0.012, 12); // 20 kg/m² × 6 cm × 1 cm
    expect(densityOf(c.links[0])).toBeCloseTo(20, 9);
    const longer = ok(moveEnd(c, 'link1', [0.03, 0.09], densityOf(c.links[1])));
    expect(longer.links[1].mass).toBeCloseTo(0.045, 12);
    expect(ok(moveEnd(c, 'link1', [0.03, 0.09])).links[1].mass).toBe(0.03); // not in density mode: kept
    expect(setLink(c, 'link1', { density: -1 })).toMatchObject({ ok: false, link: 'link1' });
    expect(setLink(c, 'link1', { density: Number.NaN })).toMatchObject({ ok: false, link: 'link1' });
  });

  it("drags a child's start along its parent (its subtree rides at the same angles) and the root's start moves the toy", () => {
    const c = ok(moveStart(lamp(), 'link1', [0.05, 0.02])); // projected onto the base's axis
    expect(c.joints[0].parentAnchor).toEqual([0.05, 0]);
    const p = linkPoses(c);
    expect(p.get('link2')!.angle).toBeCloseTo(linkPoses(lamp()).get('link2')!.angle, 12);
    expect(toWorld(p.get('link2')!, [0.05, 0])[0]).toBeCloseTo(0.1, 9); // 2 cm further along
    expect(ok(moveStart(lamp(), 'link1', [0.5, 0])).joints[0].parentAnchor).toEqual([0.06, 0]); // clamped to the end
    const moved = ok(moveStart(lamp(), 'body', [0.1, 0.02]));
    expect(moved.initial.rootPosition).toEqual([0.1, 0.02]);
    const d: Vec2 = [0.1, 0.02];
    for (const [name, q] of linkPoses(moved)) {
      const o = linkPoses(lamp()).get(name)!;
      expect(q.x - o.x).toBeCloseTo(d[0], 12);
      expect(q.y - o.y).toBeCloseTo(d[1], 12);
    }
  });
});

describe('the stand test names the joint that gives way', () => {
  it('a heavy body on knees of the default stiffness sinks; stiffer knees hold it', () => {
    // Body 10 cm at 6 cm (2 kg/m: 200 g), four legs of a 3-cm thigh and a 4-cm shin, knees pointing
    // out (the e2e toy). Stiffening the joint the test names, one at a time, makes it stand.
    const d2r = Math.PI / 180, pt = (p: Vec2, l: number, deg: number): Vec2 => [p[0] + l * Math.cos(deg * d2r), p[1] + l * Math.sin(deg * d2r)];
    let c = ok(newCreature('q', [0.05, 0.06], [0.15, 0.06]));
    for (const x of [0.06, 0.08, 0.12, 0.14]) {
      const knee = pt([x, 0.06], 0.03, x > 0.1 ? -60 : -120);
      c = ok(addChild(c, 'body', [x, 0.06], knee));
      c = ok(addChild(c, c.links.at(-1)!.name, knee, pt(knee, 0.04, x > 0.1 ? -120 : -60)));
    }
    c = ok(setLink(c, 'body', { density: 2 }));
    let r = standTest(c, fitGait(c, null));
    console.log(`heavy quadruped: ${r.message}`);
    expect(r).toMatchObject({ stands: false, joint: 'joint2', link: 'link2', message: expect.stringMatching(/^falls: the root body sinks \d+\.\d mm in 2 s: joint2 \(link2\) gives way/) });
    const heavy = c, fixed: string[] = [];
    for (let i = 0; i < c.joints.length && !r.stands; i++) {
      c = ok(setJoint(c, r.joint!, { kp: 0.5 }));
      fixed.push(r.joint!);
      r = standTest(c, fitGait(c, null));
    }
    console.log(`after stiffening ${fixed.join(', ')} to kp 0.5: ${r.message}`);
    expect(r.stands, r.message).toBe(true);
    // The same legs under a light body (0.5 kg/m) stand at the default stiffness: it was the weight.
    expect(standTest(ok(setLink(heavy, 'body', { density: 0.5 })), fitGait(heavy, null)).stands).toBe(true);
  });
});
