// A digest of everything a simulator observably computes, for checking that a speed change moved
// no bit: `npx tsx bench/sim-digest.ts [sim-dir]` prints one hash per scenario, run for the old and
// the new src/sim (a copy kept elsewhere) and compared. Scenarios: every shipped gait, perturbed
// starts, other time steps, low friction (slips), random gaits and sensor-driven (event) gaits;
// each hashes, at every step, q, q̇, q̈, torques, targets, contact forces, anchors and flags.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { parseCreatureText, parseGaitText } from '../src/formats/index.ts';
import type { TransitionEvent } from '../src/formats/types.ts';
import type * as SimModule from '../src/sim/index.ts';
import type { Controller, Model, State } from '../src/sim/index.ts';

const dir = resolve(process.argv[2] ?? 'src/sim');
const sim = (await import(pathToFileURL(`${dir}/index.ts`).href)) as typeof SimModule;

const read = (p: string) => readFileSync(`public/${p}`, 'utf8');
const manifest = JSON.parse(read('creatures/index.json')) as { creatures: { file: string; gaits: string[] }[] };

// 32-bit FNV-1a over the words of the doubles, two lanes with different offsets.
let h1 = 0x811c9dc5, h2 = 0x01000193 ^ 0x5bd1e995;
const f1 = new Float64Array(1), w1 = new Uint32Array(f1.buffer);
function mixNum(x: number): void {
  f1[0] = x;
  h1 = Math.imul(h1 ^ w1[0], 16777619);
  h1 = Math.imul(h1 ^ w1[1], 16777619);
  h2 = Math.imul(h2 ^ w1[1], 0x01000193 + 2);
  h2 = Math.imul(h2 ^ w1[0], 0x01000193 + 2);
}
function mixArr(a: ArrayLike<number>): void {
  for (let i = 0; i < a.length; i++) mixNum(a[i]);
}
function sample(s: State): void {
  mixNum(s.t);
  mixArr(s.q); mixArr(s.qd); mixArr(s.qdd); mixArr(s.torque); mixArr(s.target);
  mixArr(s.contactFx); mixArr(s.contactFy); mixArr(s.contactAnchor); mixArr(s.contactOn);
  mixNum(s.ctrlIndex); mixNum(s.ctrlTime); mixNum(s.ctrlCycles); mixNum(s.effort); mixArr(s.work);
}
function digest(): string {
  const r = (h1 >>> 0).toString(16).padStart(8, '0') + (h2 >>> 0).toString(16).padStart(8, '0');
  h1 = 0x811c9dc5;
  h2 = 0x01000193 ^ 0x5bd1e995;
  return r;
}

// A small LCG for scenario parameters (not the simulator's randomness, which has none).
let seed = 12345;
const rnd = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);

const out: Record<string, string> = {};
function run(name: string, m: Model, ctrl: Controller | null, opts: { duration?: number; dt?: number; onStart?: (s: State) => void } = {}): void {
  const r = sim.runTrial(m, ctrl, { ...opts, onSample: sample, traceEvery: 1 });
  mixNum(r.distance); mixNum(r.effort); mixNum(r.steps); mixArr(r.work);
  out[name] = `${digest()} ${r.distance.toFixed(6)} ${r.reason ?? ''}`;
}

for (const { file, gaits } of manifest.creatures) {
  const c = parseCreatureText(read(`creatures/${file}`));
  if (!c.ok) throw new Error(file);
  const m = sim.compile(c.value);
  const cname = file.replace('.json', '');
  for (const gfile of gaits) {
    const g = parseGaitText(read(`gaits/${gfile}`), c.value);
    if (!g.ok) throw new Error(gfile);
    const ctrl = sim.compileGait(m, g.value);
    run(gfile, m, ctrl);
    for (let k = 0; k < 3; k++) {
      const dq = (rnd() - 0.5) * 0.0175, dv = (rnd() - 0.5) * 0.02;
      run(`${gfile} perturbed ${k}`, m, ctrl, { duration: 2, onStart: (s) => { for (let b = 1; b < m.nBody; b++) s.q[2 + b] += dq * (b % 2 ? 1 : -1); s.qd[0] += dv; } });
    }
    if (gfile === gaits[0]) {
      for (const dt of [2e-4, 5e-4, 1e-3, 2e-3]) run(`${gfile} dt ${dt}`, m, ctrl, { dt });
      for (const mu of [0.2, 0.5]) run(`${gfile} mu ${mu}`, sim.withOverrides(m, { friction: mu }), ctrl, { duration: 2 });
      run(`${cname} no controller`, m, null, { duration: 1 });
      // Event gaits: the shipped poses, every other state ending on a touchdown or lift-off.
      const feet = c.value.links.filter((l) => l.contacts && l.contacts.length > 0).map((l) => l.name);
      const events: (TransitionEvent | null)[] = g.value.poses.map((_, k) =>
        k % 2 === 0 ? { on: k % 4 === 0 ? 'touchdown' : 'liftoff', link: feet[k % feet.length] } : null);
      const ev = sim.compileGait(m, { ...g.value, format: 'windup-gait/2', events } as typeof g.value);
      run(`${gfile} events`, m, ev, { duration: 2 });
    }
  }
  // Random gaits: 2–4 states, poses anywhere in the actuators' ranges, 0.05–0.4 s each.
  for (let k = 0; k < 12; k++) {
    const nState = 2 + Math.floor(rnd() * 3);
    const poses = new Float64Array(nState * m.nAct), durations = new Float64Array(nState);
    for (let j = 0; j < nState; j++) {
      durations[j] = 0.05 + 0.35 * rnd();
      for (let i = 0; i < m.nAct; i++) {
        const b = m.actBody[i];
        poses[j * m.nAct + i] = m.rangeMin[b] + (m.rangeMax[b] - m.rangeMin[b]) * rnd();
      }
    }
    run(`${cname} random ${k}`, m, sim.makeController(m, poses, durations, rnd() < 0.3), { duration: 2 });
  }
}
console.log(JSON.stringify(out, null, 1));
