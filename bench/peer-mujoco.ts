// Windup against MuJoCo's official WebAssembly build (npm mujoco-js) on the same creature and gait,
// side by side in one process: the machine-independent form of "about 10× MuJoCo's WebAssembly
// build on the same lamp". The MuJoCo model is generated from the compiled Windup model (masses,
// inertias, anchors, contact points, joint limits, PD gains, passive springs, initial pose), so
// both simulate one body tree; MuJoCo keeps its own contact model (soft constraints, default
// solver), so their trajectories are alike, not equal. Timed-hold gaits only (MuJoCo is given the
// targets of the pose graph by time; it cannot end a state on a touchdown).
import { readFileSync } from 'node:fs';
import loadMujoco from 'mujoco-js';
import { parseCreatureText, parseGaitText } from '../src/formats/index.ts';
import type { GaitFile } from '../src/formats/types.ts';
import { compile, compileGait, createState, JOINT_PASSIVE, runTrial, type Model } from '../src/sim/index.ts';

const DEG = Math.PI / 180;
const CONTACT_RADIUS = 5e-4; // m: a small sphere stands for each of Windup's contact points

const f = (v: number) => v.toPrecision(12);

/**
 * MJCF of a compiled Windup model (the x–y plane is MuJoCo's x–z plane, angles about −y), and the
 * Windup body of each MuJoCo joint after the root's three: MJCF nests bodies depth first, Windup
 * numbers them breadth first.
 */
export function mjcf(m: Model): { xml: string; jointBodies: number[] } {
  const children: number[][] = Array.from({ length: m.nBody }, () => []);
  for (let b = 1; b < m.nBody; b++) children[m.parent[b]].push(b);
  const jointBodies: number[] = [];
  const body = (b: number, indent: string): string => {
    const lines: string[] = [];
    if (b > 0) jointBodies.push(b);
    const px = b === 0 ? 0 : m.anchorPX[b] - m.anchorCX[b], pz = b === 0 ? 0 : m.anchorPY[b] - m.anchorCY[b];
    lines.push(`${indent}<body name="b${b}" pos="${f(px)} 0 ${f(pz)}">`);
    if (b === 0) {
      lines.push(`${indent}  <joint name="rootx" type="slide" axis="1 0 0"/>`, `${indent}  <joint name="rooty" type="slide" axis="0 0 1"/>`,
        `${indent}  <joint name="rootth" type="hinge" axis="0 -1 0"/>`);
    } else {
      const attrs = [`name="j${b}" type="hinge" axis="0 -1 0" pos="${f(m.anchorCX[b])} 0 ${f(m.anchorCY[b])}"`];
      if (m.limitOn[b]) attrs.push(`limited="true" range="${f(m.limitMin[b])} ${f(m.limitMax[b])}"`);
      if (m.jointType[b] === JOINT_PASSIVE) attrs.push(`stiffness="${f(m.kp[b])}" damping="${f(m.kd[b])}" springref="${f(m.rest[b])}"`);
      lines.push(`${indent}  <joint ${attrs.join(' ')}/>`);
    }
    const I = m.inertia[b];
    lines.push(`${indent}  <inertial pos="${f(m.comX[b])} 0 ${f(m.comY[b])}" mass="${f(m.mass[b])}" diaginertia="${f(I)} ${f(I)} ${f(I)}"/>`);
    for (let c = 0; c < m.nContact; c++) {
      if (m.contactBody[c] === b) lines.push(`${indent}  <geom type="sphere" size="${CONTACT_RADIUS}" pos="${f(m.contactX[c])} 0 ${f(m.contactY[c])}"/>`);
    }
    for (const child of children[b]) lines.push(body(child, indent + '  '));
    lines.push(`${indent}</body>`);
    return lines.join('\n');
  };
  const actuators: string[] = [];
  for (let a = 0; a < m.nAct; a++) {
    const b = m.actBody[a];
    const limit = Number.isFinite(m.maxTorque[b]) ? ` forcelimited="true" forcerange="${f(-m.maxTorque[b])} ${f(m.maxTorque[b])}"` : '';
    actuators.push(`    <general joint="j${b}" gainprm="${f(m.kp[b])}" biastype="affine" biasprm="0 ${f(-m.kp[b])} ${f(-m.kd[b])}"${limit}/>`);
  }
  const xml = `<mujoco model="${m.name.replace(/[^A-Za-z0-9 _-]/g, '')}">
  <compiler angle="radian"/>
  <option timestep="${m.dt}" gravity="0 0 ${-m.gravity}"/>
  <worldbody>
    <geom name="ground" type="plane" size="50 1 0.1" friction="${m.friction} 0.005 0.0001"/>
${body(0, '    ')}
  </worldbody>
  <actuator>
${actuators.join('\n')}
  </actuator>
</mujoco>`;
  return { xml, jointBodies };
}

// The Emscripten module, loaded once (about 11 MB of JavaScript and WebAssembly). Typed loosely: its
// declarations type most fields `any`, and the file system (FS, MEMFS) is not declared at all.
type Mujoco = any;
let loaded: Promise<Mujoco> | null = null;
export function mujoco(): Promise<Mujoco> {
  loaded ??= loadMujoco().then((mj: Mujoco) => {
    mj.FS.mkdir('/windup');
    mj.FS.mount(mj.MEMFS, { root: '.' }, '/windup');
    return mj;
  });
  return loaded;
}

/** A MuJoCo twin of a Windup creature under a timed-hold gait: run(steps) from the initial pose. */
export async function mujocoTwin(m: Model, gait: GaitFile) {
  if (gait.interpolation !== 'hold' || gait.events) throw new Error(`${m.name}: the MuJoCo twin drives timed hold gaits only`);
  const mj = await mujoco();
  const path = `/windup/${m.name.replace(/\W/g, '_')}.xml`;
  const { xml, jointBodies } = mjcf(m);
  mj.FS.writeFile(path, xml);
  const model = mj.MjModel.loadFromXML(path);
  const data = new mj.MjData(model);
  const targets = gait.poses.map((p) => m.actNames.map((n) => p[n] * DEG));
  const ends: number[] = []; // cumulative state end times, s
  gait.durations.reduce((t, d) => (ends.push(t + d), t + d), 0);
  const period = ends[ends.length - 1];
  const stepFn = mj.mj_step;
  return {
    model, data,
    /** Runs `steps` steps from the initial state; the root's x and the mean number of active contacts. */
    run(steps: number, countContacts = false) {
      mj.mj_resetData(model, data);
      const qpos = data.qpos, qvel = data.qvel, ctrl = data.ctrl;
      for (let i = 0; i < 3; i++) { qpos[i] = m.q0[i]; qvel[i] = m.qd0[i]; }
      jointBodies.forEach((b, k) => { qpos[3 + k] = m.q0[2 + b]; qvel[3 + k] = m.qd0[2 + b]; });
      let state = -1, contacts = 0;
      for (let i = 0; i < steps; i++) {
        const t = (i * m.dt) % period;
        let s = 0;
        while (s < ends.length - 1 && t >= ends[s]) s++;
        if (s !== state) { for (let a = 0; a < m.nAct; a++) ctrl[a] = targets[s][a]; state = s; }
        stepFn(model, data);
        if (countContacts) contacts += data.ncon;
      }
      return { x: data.qpos[0] as number, y: data.qpos[1] as number, contacts: contacts / steps };
    },
    close() { data.delete(); model.delete(); },
  };
}

function cpuSeconds(fn: () => void): number {
  const t0 = process.cpuUsage();
  fn();
  const d = process.cpuUsage(t0);
  return (d.user + d.system) / 1e6;
}

const read = (path: string) => readFileSync(new URL(`../public/${path}`, import.meta.url), 'utf8');

/** The creatures and timed gaits compared: the paper's three (the cheetah's default gait is event-driven). */
export const PEER_CASES: readonly (readonly [string, string])[] = [['luxo', 'luxo-hop'], ['bounder', 'bounder-bound'], ['cheetah', 'cheetah-calm-synth']];

/** A shipped creature (public/creatures/NAME.json) compiled, with one of its gaits (public/gaits/GAIT.json). */
export function loadCase(creature: string, gaitName: string): { model: Model; gait: GaitFile } {
  const c = parseCreatureText(read(`creatures/${creature}.json`));
  if (!c.ok) throw new Error(`${creature}: ${c.errors.join('; ')}`);
  const g = parseGaitText(read(`gaits/${gaitName}.json`), c.value);
  if (!g.ok) throw new Error(`${gaitName}: ${g.errors.join('; ')}`);
  return { model: compile(c.value), gait: g.value };
}

/** Both simulators on each creature, 4-s trials alternated `rounds` times in this process (CPU time). */
export async function peerMujoco(cases = PEER_CASES, rounds = 5) {
  const out = [];
  for (const [creature, gaitName] of cases) {
    const { model: m, gait } = loadCase(creature, gaitName);
    const ctrl = compileGait(m, gait);
    const steps = Math.round(4 / m.dt);
    const twin = await mujocoTwin(m, gait);
    try {
      const state = createState(m);
      const ours = runTrial(m, ctrl, { state });
      const theirs = twin.run(steps, true);
      const ratios: number[] = [], wSps: number[] = [], mSps: number[] = [];
      for (let r = 0; r < rounds; r++) {
        const reps = 10; // Windup trials per MuJoCo trial, so that both time a similar span
        const w = cpuSeconds(() => { for (let k = 0; k < reps; k++) runTrial(m, ctrl, { state }); }) / reps;
        const j = cpuSeconds(() => twin.run(steps));
        wSps.push(steps / w); mSps.push(steps / j); ratios.push(j / w);
      }
      const median = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1];
      out.push({
        creature, gait: gaitName, dt: m.dt, links: m.nBody, contacts: m.nContact,
        windupStepsPerSecond: Math.round(median(wSps)), mujocoStepsPerSecond: Math.round(median(mSps)),
        windupOverMujoco: +median(ratios).toFixed(1), ratioRange: [+Math.min(...ratios).toFixed(1), +Math.max(...ratios).toFixed(1)],
        distance4s: { windup: +ours.distance.toFixed(3), mujoco: +theirs.x.toFixed(3) },
        mujocoMeanActiveContacts: +theirs.contacts.toFixed(2),
      });
    } finally {
      twin.close();
    }
  }
  return out;
}
