// The shapes of Windup's shareable JSON files (DESIGN §4). SI units; angles in files are
// degrees (names end in `Deg`). These are the *specs* as written on disk: optional fields stay
// absent so that a file round-trips exactly; `sim/model.ts` fills in the defaults when compiling.

export type Vec2 = [number, number];

export const CREATURE_FORMAT = 'windup-creature/1';
export const GAIT_FORMAT = 'windup-gait/1';
/** The gait format with sensor-driven transitions (`events`); files without events stay /1. */
export const GAIT_FORMAT_EVENTS = 'windup-gait/2';
export const GAIT_FORMATS = [GAIT_FORMAT, GAIT_FORMAT_EVENTS] as const;

export interface GroundSpec {
  stiffness: number; // N/m per contact point, normal direction
  damping: number; // N·s/m per contact point, normal direction
  friction: number; // Coulomb μ
  tangentialStiffness?: number; // N/m, default = stiffness
  tangentialDamping?: number; // N·s/m, default = damping
}

export interface LinkSpec {
  name: string;
  length: number; // m, > 0
  mass: number; // kg, > 0
  height?: number; // m: a box of this height instead of a rod
  com?: Vec2; // m, link frame; default [length/2, 0]
  inertia?: number; // kg·m² about the COM; default m(l² + h²)/12
  contacts?: Vec2[]; // m, link frame: the points that touch the ground
  fragile?: boolean; // with the fall guard on, a trial fails when this link touches the ground
}

export interface ActuatorSpec {
  minDeg: number;
  maxDeg: number; // ≥ minDeg
  kp: number; // N·m/rad, ≥ 0
  kd: number; // N·m·s/rad, ≥ 0
  maxTorque?: number; // N·m, > 0
}

export interface PassiveSpec {
  restDeg: number;
  kp: number; // N·m/rad, ≥ 0
  kd: number; // N·m·s/rad, ≥ 0
}

export interface LimitsSpec {
  minDeg: number;
  maxDeg: number;
  stiffness?: number; // N·m/rad of the limit spring, default 2 (see sim/model.ts)
  damping?: number; // N·m·s/rad of the limit damper, default 0.02
}

export interface JointSpec {
  name: string;
  parent: string; // link name
  child: string; // link name
  parentAnchor: Vec2; // m, parent link frame
  childAnchor?: Vec2; // m, child link frame, default [0, 0]
  actuator?: ActuatorSpec; // exactly one of actuator / passive
  passive?: PassiveSpec;
  limits?: LimitsSpec;
}

export interface InitialSpec {
  rootPosition: Vec2; // m, world position of the root link's frame origin
  rootAngleDeg: number;
  jointDeg?: Record<string, number>; // joints not named start at 0 (passive: restDeg)
  rootVelocity?: Vec2; // m/s, default [0, 0]
  rootAngularVelocityDeg?: number; // deg/s, default 0
}

export interface CreatureFile {
  format: typeof CREATURE_FORMAT;
  name: string;
  description?: string;
  gravity: number; // m/s², pointing −y
  ground: GroundSpec;
  simulation: { dt: number }; // s
  links: LinkSpec[];
  root: string;
  joints: JointSpec[];
  initial: InitialSpec;
}

export type Interpolation = 'hold' | 'linear';

export interface Provenance {
  metric: string;
  score: number;
  seed?: number;
  settings?: Record<string, unknown>;
  appVersion?: string;
  [key: string]: unknown;
}

/** A state that ends on a ground contact's edge (paper §6, "transitions based upon sensory data"):
 *  `touchdown` when the point goes from off to on the ground, `liftoff` from on to off. `contact`
 *  is the index into the link's `contacts`; absent, any of the link's contacts will do. The
 *  state's duration remains as a timeout: whichever comes first ends the state. */
export interface TransitionEvent {
  on: 'touchdown' | 'liftoff';
  link: string;
  contact?: number;
}

export interface GaitFile {
  format: (typeof GAIT_FORMATS)[number]; // windup-gait/2 exactly when `events` is present
  creature: string; // the creature's name
  creatureFile?: CreatureFile; // the creature embedded, for sharing
  description?: string;
  interpolation: Interpolation;
  poses: Record<string, number>[]; // actuated joint name → deg, one per state
  durations: number[]; // s, one per pose (the timeout of a state that ends on an event)
  events?: (TransitionEvent | null)[]; // one per pose, null = timed; needs windup-gait/2
  provenance?: Provenance;
}

/** A loader's answer: a value, or errors that each name the field (`joints[2].actuator.kp: must be ≥ 0`). */
export type Result<T> = { ok: true; value: T } | { ok: false; errors: string[] };
