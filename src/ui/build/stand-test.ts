// The stand test of Build mode (issue 10 item 1): a 2-s trial of the creature with the gait's first
// pose held. It stands when its root moves under 1 mm and no fragile link touches the ground (the
// test of the shipped toys, tests/sim/new-toys.test.ts); otherwise the first thing to go wrong is
// named: a fragile link touching, a link end with no contact point sinking through the ground, a
// root tipping, or the root drifting. A failure says when the gait's first pose is not the drawn one. DOM-free; a 3-link toy takes a few ms.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { compile, compileGait, createState, JOINT_ACTUATED, JOINT_PASSIVE, step } from '../../sim/index.ts';

export const STAND_SECONDS = 2;
export const STAND_ROOT_MOVE = 1e-3; // m
const SINK_DEPTH = 2e-3; // m: a link end this far under the ground has gone through it
const TIP_DEG = 10; // a link whose world angle turns this far has tipped
const GIVE_WAY_DEG = 3; // a joint this far from the angle it holds has given way
const DEG = Math.PI / 180;

export interface StandResult {
  stands: boolean;
  message: string;
  link?: string; // the link that failed first
  joint?: string; // the joint that gave way, when one did
  rootMove: number; // m, the most the root's origin moved
}

export function standTest(creature: CreatureFile, gait: GaitFile): StandResult {
  const m = compile(creature);
  const pose = gait.poses[0] ?? {};
  note = poseNote(creature, pose);
  const ctrl = compileGait(m, { ...gait, format: 'windup-gait/1', events: undefined, poses: [pose], durations: [STAND_SECONDS + 1], interpolation: 'hold' });
  const s = createState(m);
  const x0 = s.q[0], y0 = s.q[1];
  const steps = Math.round(STAND_SECONDS / m.dt);
  let rootMove = 0;
  step(m, s, ctrl); // kinematics of the start
  const angle0 = Float64Array.from(s.angle);
  // A link end is held by a contact at that point of any link (a knee: the thigh's tip contact holds
  // the shin's start), found at the start; a joint keeps the two together.
  const held = (b: number, end: number) => {
    const x = s.ox[b] + s.cosA[b] * end, y = s.oy[b] + s.sinA[b] * end;
    for (let i = 0; i < m.nContact; i++) if (Math.hypot(s.contactRx[i] - x, s.contactRy[i] - y) < 1e-6) return true;
    return false;
  };
  const hasContact = Array.from({ length: m.nBody }, (_, b) => [held(b, 0), held(b, m.length[b])]);
  const hasContactAt = (b: number, end: number) => hasContact[b][end === 0 ? 0 : 1];
  // Drawn into the ground: said as such, not as the jump the ground's spring then gives it.
  for (let b = 0; b < m.nBody; b++) {
    let low = Infinity;
    for (const end of [0, m.length[b]]) low = Math.min(low, s.oy[b] + s.sinA[b] * end);
    for (let i = 0; i < m.nContact; i++) if (m.contactBody[i] === b) low = Math.min(low, s.contactRy[i]);
    if (y0 + low < -SINK_DEPTH) return fail(`${m.linkNames[b]} starts ${(-(y0 + low) * 1000).toFixed(1)} mm under the ground`, m.linkNames[b], 0);
  }
  let drop = 0; // m: how far the root went down
  const giveWay = new Float64Array(m.nBody); // rad: how far each joint has been from what it holds
  /** The root went down, sideways or over: the joint that gave way most is the likely culprit. */
  const failWith = (what: string): StandResult => {
    let worst = 0;
    for (let b = 1; b < m.nBody; b++) if (giveWay[b] > giveWay[worst]) worst = b;
    if (worst > 0 && giveWay[worst] >= GIVE_WAY_DEG * DEG)
      return fail(`${what}: ${m.jointNames[worst]} (${m.linkNames[worst]}) gives way ${(giveWay[worst] / DEG).toFixed(0)}° — stiffen it (kp) or add a contact`, m.linkNames[worst], rootMove, m.jointNames[worst]);
    return fail(what, m.linkNames[0], rootMove);
  };
  for (let k = 1; k < steps; k++) {
    step(m, s, ctrl);
    rootMove = Math.max(rootMove, Math.hypot(s.q[0] - x0, s.q[1] - y0));
    drop = Math.max(drop, y0 - s.q[1]);
    for (let b = 1; b < m.nBody; b++) {
      const held = m.jointType[b] === JOINT_ACTUATED ? s.target[b] : m.jointType[b] === JOINT_PASSIVE ? m.rest[b] : s.q[2 + b];
      giveWay[b] = Math.max(giveWay[b], Math.abs(s.q[2 + b] - held));
    }
    const t = s.t.toFixed(2);
    for (let i = 0; i < m.nContact; i++) {
      const b = m.contactBody[i];
      if (m.fragile[b] && s.contactOn[i]) return fail(`${m.linkNames[b]} (fragile) touches the ground at ${t} s`, m.linkNames[b], rootMove);
    }
    for (let b = 0; b < m.nBody; b++) {
      for (const end of [0, m.length[b]]) {
        const y = s.q[1] + s.oy[b] + s.sinA[b] * end;
        if (y < -SINK_DEPTH && !hasContactAt(b, end)) return fail(`${m.linkNames[b]} sinks into the ground at ${t} s (no contact point at its ${end === 0 ? 'start' : 'end'})`, m.linkNames[b], rootMove);
      }
    }
    // Only the root tips: the other links are meant to move to the held pose.
    if (Math.abs(s.angle[0] - angle0[0]) > TIP_DEG * DEG) return failWith(`${m.linkNames[0]} tips over (turns ${TIP_DEG}°) at ${t} s`);
  }
  if (!Number.isFinite(rootMove)) return fail('the simulation blew up: try a smaller time step or softer gains', undefined, rootMove);
  if (rootMove >= STAND_ROOT_MOVE) return failWith(`the root ${m.linkNames[0]} ${drop >= rootMove / 2 ? 'sinks' : 'moves'} ${(rootMove * 1000).toFixed(1)} mm in ${STAND_SECONDS} s`);
  return { stands: true, message: `stands: the root moves ${(rootMove * 1000).toFixed(2)} mm in ${STAND_SECONDS} s`, rootMove };
}

function fail(message: string, link: string | undefined, rootMove: number, joint?: string): StandResult {
  return { stands: false, message: `falls: ${message}${note}`, link, rootMove, ...(joint ? { joint } : {}) };
}

/** Said after a failure: how far the held pose is from the drawn one (the joints then move). */
let note = '';
function poseNote(creature: CreatureFile, pose: Record<string, number>): string {
  let worst = 0, name = '';
  for (const j of creature.joints) {
    if (!j.actuator || typeof pose[j.name] !== 'number') continue;
    const drawn = creature.initial.jointDeg?.[j.name] ?? 0;
    const d = Math.abs(pose[j.name] - drawn);
    if (d > worst) { worst = d; name = j.name; }
  }
  return worst >= 1 ? ` (the gait's first pose differs from the drawn one: ${name} by ${worst.toFixed(0)}°)` : '';
}

/** Runs the stand test for the latest document in a worker (inline where workers fail) and calls
 *  `show` with its answer; stale answers are dropped. */
export function makeStandTester(show: (r: StandResult, ms: number) => void, delayMs = 150): (c: CreatureFile, g: GaitFile) => void {
  let worker: Worker | null = null;
  try {
    worker = new Worker(new URL('./stand.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  let latest = 0;
  let last: [CreatureFile, GaitFile] | null = null;
  const inline = (c: CreatureFile, g: GaitFile) => { const t0 = performance.now(); const r = standTest(c, g); show(r, performance.now() - t0); };
  worker?.addEventListener('message', (e: MessageEvent<{ id: number; result: StandResult; ms: number }>) => {
    if (e.data.id === latest) show(e.data.result, e.data.ms);
  });
  worker?.addEventListener('error', (e) => {
    e.preventDefault();
    worker = null;
    if (last) inline(...last);
  });
  let timer: ReturnType<typeof setTimeout> | null = null;
  return (c, g) => {
    const id = ++latest;
    last = [c, g];
    if (timer) clearTimeout(timer);
    timer = setTimeout(() => {
      timer = null;
      if (worker) worker.postMessage({ id, creature: c, gait: g });
      else if (id === latest) inline(c, g);
    }, delayMs);
  };
}
