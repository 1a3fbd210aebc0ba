// compile(creature file) → Model: the immutable half of the simulator (like MuJoCo's mjModel).
// Everything the step needs is a flat typed array indexed by *body* in topological order
// (parent before child, body 0 is the root). Body b ≥ 1 is the child of exactly one joint, so
// joint data live at index b too, and that joint's angle is generalised coordinate 2 + b:
// q = [root x, root y, root θ, joint of body 1, joint of body 2, …].
import type { CreatureFile, JointSpec, LinkSpec } from '../formats/types.ts';

export const JOINT_ROOT = 0;
export const JOINT_ACTUATED = 1;
export const JOINT_PASSIVE = 2;

/** Default hard-limit spring and damper (N·m/rad, N·m·s/rad). Treated implicitly, so stiff is safe. */
export const DEFAULT_LIMIT_STIFFNESS = 2;
export const DEFAULT_LIMIT_DAMPING = 0.02;

const DEG = Math.PI / 180;

export interface Model {
  readonly name: string;
  readonly nBody: number; // links
  readonly nDof: number; // nBody + 2
  readonly nAct: number; // actuated joints
  readonly nContact: number;

  readonly parent: Int32Array; // (nBody) parent body, −1 for the root
  readonly anchorPX: Float64Array; // m, (nBody) joint point in the parent's frame
  readonly anchorPY: Float64Array;
  readonly anchorCX: Float64Array; // m, (nBody) joint point in the body's own frame
  readonly anchorCY: Float64Array;
  readonly mass: Float64Array; // kg, (nBody)
  readonly inertia: Float64Array; // kg·m², (nBody) about the COM
  readonly comX: Float64Array; // m, (nBody) link frame
  readonly comY: Float64Array;
  /** m, (6·nBody) copies of anchorPX, anchorPY, anchorCX, anchorCY, comX, comY, body b's from 6·b on:
   *  the kinematics reads one array, not six (optimised code re-checks every array a loop touches on
   *  every iteration). */
  readonly bodyGeom: Float64Array;
  readonly length: Float64Array; // m, (nBody) for drawing
  readonly height: Float64Array; // m, (nBody) 0 for a rod

  readonly jointType: Uint8Array; // (nBody) JOINT_ROOT | JOINT_ACTUATED | JOINT_PASSIVE
  readonly kp: Float64Array; // N·m/rad, (nBody) PD or passive stiffness
  readonly kd: Float64Array; // N·m·s/rad, (nBody)
  readonly maxTorque: Float64Array; // N·m, (nBody) Infinity when unlimited
  readonly rangeMin: Float64Array; // rad, (nBody) actuator target range
  readonly rangeMax: Float64Array;
  readonly rest: Float64Array; // rad, (nBody) passive rest angle
  readonly limitOn: Uint8Array; // (nBody) 1 when hard limits are set
  readonly limitMin: Float64Array; // rad, (nBody)
  readonly limitMax: Float64Array;
  readonly limitK: Float64Array; // N·m/rad, (nBody)
  readonly limitD: Float64Array; // N·m·s/rad, (nBody)

  readonly actIndex: Int32Array; // (nBody) index into a pose vector, −1 unless actuated
  readonly actBody: Int32Array; // (nAct) body of each actuated joint, in file order

  readonly contactBody: Int32Array; // (nContact)
  readonly contactX: Float64Array; // m, (nContact) link frame
  readonly contactY: Float64Array;
  readonly contactXY: Float64Array; // m, (2·nContact) contactX, contactY interleaved: one array for the step, as bodyGeom
  readonly fragile: Uint8Array; // (nBody)

  readonly gravity: number; // m/s², along −y
  readonly dt: number; // s
  readonly groundK: number; // N/m per contact, normal
  readonly groundD: number; // N·s/m per contact, normal
  readonly groundKt: number; // N/m, tangential anchor spring
  readonly groundDt: number; // N·s/m, tangential damper
  readonly friction: number; // Coulomb μ
  readonly totalMass: number; // kg

  readonly q0: Float64Array; // (nDof) initial generalised coordinates
  readonly qd0: Float64Array; // (nDof) initial generalised velocities

  readonly linkNames: readonly string[]; // (nBody)
  readonly jointNames: readonly string[]; // (nBody) '' for the root
  readonly actNames: readonly string[]; // (nAct) actuated joint names, file order
  readonly jointBody: ReadonlyMap<string, number>; // joint name → body
  readonly linkBody: ReadonlyMap<string, number>; // link name → body
}

/**
 * Compiles a *validated* creature file (see formats/creature-file.ts) into a Model.
 * Throws only on structural impossibilities the validator already refuses.
 */
export function compile(c: CreatureFile): Model {
  const linkByName = new Map<string, LinkSpec>(c.links.map((l) => [l.name, l]));
  const jointByChild = new Map<string, JointSpec>(c.joints.map((j) => [j.child, j]));
  const children = new Map<string, JointSpec[]>();
  for (const j of c.joints) {
    const list = children.get(j.parent) ?? [];
    list.push(j);
    children.set(j.parent, list);
  }
  // Breadth-first order from the root: parents come before children, as the ABA passes need.
  const order: string[] = [c.root];
  for (let i = 0; i < order.length; i++) {
    for (const j of children.get(order[i]) ?? []) order.push(j.child);
  }
  if (order.length !== c.links.length) throw new Error('compile: links do not form a tree from the root');

  const n = order.length;
  const f64 = () => new Float64Array(n);
  const m = {
    parent: new Int32Array(n), anchorPX: f64(), anchorPY: f64(), anchorCX: f64(), anchorCY: f64(),
    mass: f64(), inertia: f64(), comX: f64(), comY: f64(), length: f64(), height: f64(),
    jointType: new Uint8Array(n), kp: f64(), kd: f64(), maxTorque: f64(), rangeMin: f64(), rangeMax: f64(),
    rest: f64(), limitOn: new Uint8Array(n), limitMin: f64(), limitMax: f64(), limitK: f64(), limitD: f64(),
    actIndex: new Int32Array(n).fill(-1), fragile: new Uint8Array(n),
  };
  const bodyOf = new Map<string, number>(order.map((name, b) => [name, b]));
  const jointNames: string[] = [''];
  const contactBody: number[] = [], contactX: number[] = [], contactY: number[] = [];

  for (let b = 0; b < n; b++) {
    const link = linkByName.get(order[b])!;
    const h = link.height ?? 0;
    m.mass[b] = link.mass;
    m.length[b] = link.length;
    m.height[b] = h;
    m.comX[b] = link.com ? link.com[0] : link.length / 2;
    m.comY[b] = link.com ? link.com[1] : 0;
    m.inertia[b] = link.inertia ?? (link.mass * (link.length * link.length + h * h)) / 12;
    m.fragile[b] = link.fragile ? 1 : 0;
    for (const p of link.contacts ?? []) {
      contactBody.push(b);
      contactX.push(p[0]);
      contactY.push(p[1]);
    }
    m.maxTorque[b] = Infinity;
    if (b === 0) {
      m.parent[0] = -1;
      m.jointType[0] = JOINT_ROOT;
      continue;
    }
    const j = jointByChild.get(order[b])!;
    jointNames.push(j.name);
    m.parent[b] = bodyOf.get(j.parent)!;
    m.anchorPX[b] = j.parentAnchor[0];
    m.anchorPY[b] = j.parentAnchor[1];
    m.anchorCX[b] = j.childAnchor ? j.childAnchor[0] : 0;
    m.anchorCY[b] = j.childAnchor ? j.childAnchor[1] : 0;
    if (j.actuator) {
      m.jointType[b] = JOINT_ACTUATED;
      m.kp[b] = j.actuator.kp;
      m.kd[b] = j.actuator.kd;
      m.rangeMin[b] = j.actuator.minDeg * DEG;
      m.rangeMax[b] = j.actuator.maxDeg * DEG;
      m.maxTorque[b] = j.actuator.maxTorque ?? Infinity;
    } else if (j.passive) {
      m.jointType[b] = JOINT_PASSIVE;
      m.kp[b] = j.passive.kp;
      m.kd[b] = j.passive.kd;
      m.rest[b] = j.passive.restDeg * DEG;
    }
    if (j.limits) {
      m.limitOn[b] = 1;
      m.limitMin[b] = j.limits.minDeg * DEG;
      m.limitMax[b] = j.limits.maxDeg * DEG;
      m.limitK[b] = j.limits.stiffness ?? DEFAULT_LIMIT_STIFFNESS;
      m.limitD[b] = j.limits.damping ?? DEFAULT_LIMIT_DAMPING;
    }
  }

  // Actuated joints keep the file's order so that pose vectors read like the file.
  const actNames = c.joints.filter((j) => j.actuator).map((j) => j.name);
  const jointBody = new Map<string, number>(c.joints.map((j) => [j.name, bodyOf.get(j.child)!]));
  const actBody = new Int32Array(actNames.map((name) => jointBody.get(name)!));
  actBody.forEach((b, i) => (m.actIndex[b] = i));

  const nDof = n + 2;
  const q0 = new Float64Array(nDof);
  const qd0 = new Float64Array(nDof);
  q0[0] = c.initial.rootPosition[0];
  q0[1] = c.initial.rootPosition[1];
  q0[2] = c.initial.rootAngleDeg * DEG;
  // Names are data: a joint called "constructor" or "__proto__" must not find Object.prototype's.
  const jointDeg = c.initial.jointDeg;
  for (let b = 1; b < n; b++) {
    const given = jointDeg !== undefined && Object.hasOwn(jointDeg, jointNames[b]) ? jointDeg[jointNames[b]] : undefined;
    q0[2 + b] = given !== undefined ? given * DEG : m.jointType[b] === JOINT_PASSIVE ? m.rest[b] : 0;
  }
  qd0[0] = c.initial.rootVelocity?.[0] ?? 0;
  qd0[1] = c.initial.rootVelocity?.[1] ?? 0;
  qd0[2] = (c.initial.rootAngularVelocityDeg ?? 0) * DEG;

  const bodyGeom = new Float64Array(6 * n);
  for (let b = 0; b < n; b++) {
    bodyGeom.set([m.anchorPX[b], m.anchorPY[b], m.anchorCX[b], m.anchorCY[b], m.comX[b], m.comY[b]], 6 * b);
  }

  let totalMass = 0;
  for (let b = 0; b < n; b++) totalMass += m.mass[b];

  return Object.freeze({
    name: c.name, nBody: n, nDof, nAct: actNames.length, nContact: contactBody.length,
    ...m, actBody, bodyGeom,
    contactBody: new Int32Array(contactBody), contactX: new Float64Array(contactX), contactY: new Float64Array(contactY),
    contactXY: new Float64Array(contactX.flatMap((x, i) => [x, contactY[i]])),
    gravity: c.gravity, dt: c.simulation.dt,
    groundK: c.ground.stiffness, groundD: c.ground.damping,
    groundKt: c.ground.tangentialStiffness ?? c.ground.stiffness,
    groundDt: c.ground.tangentialDamping ?? c.ground.damping,
    friction: c.ground.friction, totalMass, q0, qd0,
    linkNames: order, jointNames, actNames, jointBody, linkBody: bodyOf,
  });
}

/** A copy of the model with some scalar fields replaced (e.g. a dt override, a sweep value). */
export function withOverrides(model: Model, overrides: Partial<Pick<Model, 'dt' | 'gravity' | 'friction'>>): Model {
  return Object.freeze({ ...model, ...overrides });
}
