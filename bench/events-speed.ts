// Steps/s of Luxo's hop, timed against the same poses with event transitions (one module, one
// process, interleaved rounds), and the same timed gait through a controller whose events never
// fire. Figures only: `npx tsx bench/events-speed.ts`.
import { readFileSync } from 'node:fs';
import { compile, compileGait, createState, step } from '../src/sim/index.ts';
import type { GaitFile } from '../src/formats/types.ts';

const load = (p: string) => JSON.parse(readFileSync(new URL(`../public/${p}`, import.meta.url), 'utf8'));
const m = compile(load('creatures/luxo.json'));
const hop: GaitFile = load('gaits/luxo-hop.json');
const gaits: Record<string, GaitFile> = {
  timed: hop,
  events: { ...hop, format: 'windup-gait/2', events: [{ on: 'liftoff', link: 'base' }, { on: 'touchdown', link: 'base' }, null] },
  'never fires': { ...hop, format: 'windup-gait/2', events: [{ on: 'touchdown', link: 'upper' }, null, null] },
};
const N = 200_000;
const run = (g: GaitFile) => {
  const c = compileGait(m, g), s = createState(m);
  const t0 = performance.now();
  for (let i = 0; i < N; i++) step(m, s, c);
  return N / ((performance.now() - t0) / 1000);
};
const rounds: Record<string, number[]> = Object.fromEntries(Object.keys(gaits).map((k) => [k, []]));
for (let r = 0; r < 7; r++) for (const [k, g] of Object.entries(gaits)) rounds[k].push(run(g));
const median = (a: number[]) => [...a].sort((x, y) => x - y)[a.length >> 1];
console.log(JSON.stringify(Object.fromEntries(Object.entries(rounds).map(([k, v]) => [k, +(median(v.slice(2)) / 1e6).toFixed(3)]))), 'M steps/s (median of 5 after 2 warm-up rounds)');
