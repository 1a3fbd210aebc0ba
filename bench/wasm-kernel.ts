// How much would compiled WebAssembly gain over the TypeScript simulator on this machine? The two
// heaviest stages of a step (kinematics and forward dynamics, about half its time) are ported to
// AssemblyScript (bench/wasm-kernel/kin-dyn.as.ts), compiled here at -O3, run on a copy of a real
// mid-gait state, checked bit for bit against the TypeScript, and timed alternately with it in one
// process. The ratio bounds what a WebAssembly simulator core could give (docs/benchmarks.md).
import { readFileSync } from 'node:fs';
import asc from 'assemblyscript/asc';
import { compileGait, createState, step, type Model, type State } from '../src/sim/index.ts';
import { updateKinematics } from '../src/sim/kinematics.ts';
import { forwardDynamics } from '../src/sim/dynamics.ts';
import { loadShipped } from '../tests/shipped.ts';

const SOURCE = new URL('./wasm-kernel/kin-dyn.as.ts', import.meta.url);

/** Compiles the kernel (optimised as a release build would be); throws with asc's messages on an error. */
export async function compileKernel(): Promise<WebAssembly.Module> {
  const r = await asc.compileString({ 'kin-dyn.ts': readFileSync(SOURCE, 'utf8') },
    { optimizeLevel: 3, shrinkLevel: 0, noAssert: true, runtime: 'stub', initialMemory: 1 });
  if (r.error || !r.binary) throw new Error(`kin-dyn.as.ts did not compile: ${r.error?.message ?? ''}\n${r.stderr.toString()}`);
  return new WebAssembly.Module(new Uint8Array(r.binary)); // a copy on its own ArrayBuffer (BufferSource)
}

type Typed = Float64Array | Int32Array | Uint8Array;

/** The arrays the two stages read or write, in setLayout's order. */
function arrays(m: Model, s: State): Typed[] {
  return [m.parent, m.bodyGeom, s.q, s.qd, s.angle, s.cosA, s.sinA, s.ox, s.oy, s.px, s.py, s.cx, s.cy, s.v,
    m.mass, m.inertia, s.abi, s.cImpl, s.tauExp, m.contactBody, s.contactMode, s.contactRx, s.contactRy, s.contactTerms, s.qdd];
}
/** The stages' outputs, by name (compared bit for bit). */
function outputs(s: State): Record<string, Float64Array> {
  return { angle: s.angle, cosA: s.cosA, sinA: s.sinA, ox: s.ox, oy: s.oy, px: s.px, py: s.py, cx: s.cx, cy: s.cy, v: s.v, abi: s.abi, qdd: s.qdd };
}

export interface Kernel {
  run(): void; // one evaluation, one call
  loop(reps: number): void; // reps evaluations in one call
  /** Indices of output elements that differ in bits from the state's (after the TypeScript stages ran on it). */
  mismatches(s: State): string[];
}

/** A kernel instance holding a copy of (m, s): inputs are copied in once, so it evaluates that state. */
export function kernelFor(mod: WebAssembly.Module, m: Model, s: State): Kernel {
  const inst = new WebAssembly.Instance(mod, { env: { abort: () => { throw new Error('kin-dyn: abort'); } } });
  const ex = inst.exports as { memory: WebAssembly.Memory; setLayout(n: number, nc: number, g: number, p: number): void; kinDyn(): void; kinDynLoop(r: number): void };
  const list = arrays(m, s);
  let top = 64 + 4 * list.length; // the layout table sits at 64
  const bytes = list.reduce((k, a) => k + a.byteLength + 8, top);
  if (bytes > ex.memory.buffer.byteLength) ex.memory.grow(Math.ceil((bytes - ex.memory.buffer.byteLength) / 65536));
  const addr: number[] = [];
  for (const a of list) {
    top = (top + 7) & ~7;
    addr.push(top);
    new Uint8Array(ex.memory.buffer, top, a.byteLength).set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength));
    top += a.byteLength;
  }
  new Int32Array(ex.memory.buffer, 64, list.length).set(addr);
  ex.setLayout(m.nBody, m.nContact, m.gravity, 64);
  return {
    run: () => ex.kinDyn(),
    loop: (reps) => ex.kinDynLoop(reps),
    mismatches(st) {
      const out: string[] = [];
      const mine = outputs(st), theirs = outputs(s); // s's arrays locate each output's copy in the module
      for (const name of Object.keys(mine)) {
        const js = mine[name];
        const w = new Float64Array(ex.memory.buffer, addr[list.indexOf(theirs[name])], js.length);
        for (let k = 0; k < js.length; k++) if (!Object.is(js[k], w[k])) out.push(`${name}[${k}]: ${js[k]} vs ${w[k]}`);
      }
      return out;
    },
  };
}

/** A creature's shipped gait run for `steps`: a state with contacts on and the controller mid-cycle. */
export function midGait(name: string, steps: number): { m: Model; s: State; step(): void } {
  const c = loadShipped().find((x) => x.name.toLowerCase() === name);
  if (!c) throw new Error(`no shipped creature ${name}`);
  const ctrl = compileGait(c.model, c.gait);
  const s = createState(c.model);
  for (let i = 0; i < steps; i++) step(c.model, s, ctrl);
  return { m: c.model, s, step: () => step(c.model, s, ctrl) };
}

function cpu(fn: () => void): number {
  const t0 = process.cpuUsage();
  fn();
  const d = process.cpuUsage(t0);
  return (d.user + d.system) / 1e6;
}
const median = (x: number[]) => [...x].sort((a, b) => a - b)[x.length >> 1];

export async function wasmKernel(rounds = 5, reps = 400_000) {
  const mod = await compileKernel();
  return ['luxo', 'bounder', 'cheetah'].map((name) => {
    const g = midGait(name, 5000);
    const k = kernelFor(mod, g.m, g.s);
    const js = () => { updateKinematics(g.m, g.s); forwardDynamics(g.m, g.s); };
    js();
    k.run();
    const bad = k.mismatches(g.s);
    if (bad.length) throw new Error(`${name}: the WebAssembly kernel is not bit-identical (${bad.slice(0, 3).join('; ')})`);
    // The whole TypeScript step, from a copy of the state so the kernels' state stays put.
    const whole = midGait(name, 5000);
    const t = { js: [] as number[], wasmLoop: [] as number[], wasmCall: [] as number[], step: [] as number[] };
    for (let r = 0; r <= rounds; r++) {
      const tj = cpu(() => { for (let i = 0; i < reps; i++) js(); });
      const tl = cpu(() => k.loop(reps));
      const tc = cpu(() => { for (let i = 0; i < reps; i++) k.run(); });
      const ts = cpu(() => { for (let i = 0; i < reps; i++) whole.step(); });
      if (r === 0) continue; // warm-up
      t.js.push(tj / reps * 1e9);
      t.wasmLoop.push(tl / reps * 1e9);
      t.wasmCall.push(tc / reps * 1e9);
      t.step.push(ts / reps * 1e9);
    }
    const [j, l, c, s] = [median(t.js), median(t.wasmLoop), median(t.wasmCall), median(t.step)];
    // If the rest of the step sped up by the same ratio (an estimate, not a measurement).
    const share = j / s;
    return {
      creature: name, bitIdentical: true,
      nsTypeScript: +j.toFixed(0), nsWasmLoop: +l.toFixed(0), nsWasmCalledPerStep: +c.toFixed(0),
      speedupInLoop: +(j / l).toFixed(2), speedupCalledPerStep: +(j / c).toFixed(2),
      nsWholeStepTypeScript: +s.toFixed(0), kinDynShareOfStep: +share.toFixed(2),
      projectedStepsPerSecondAllWasm: Math.round(1e9 / (s * l / j)),
    };
  });
}
