// Side-by-side speed of two simulators (say, src/sim and a copy of it before a change), for a
// noisy shared machine: `npx tsx bench/sim-ab.ts <dirA> <dirB> [rounds]` runs each in a fresh
// process, alternately, `rounds` times (default 5), and prints per creature the median steps/s of
// each and their ratio B/A. Each process times 4-s trials of the shipped creatures' own gaits
// (runTrial, state reused) in CPU time, the best of a few batches after a warm-up; with a fourth
// argument `step` it times bare steps instead, as `npm run bench -- speed` does (200 000 per batch).
// SIM_AB_CREATURES=luxo,cheetah limits the creatures timed.
// Keep the copy under a folder whose package.json says "type": "module" (or inside this repo):
// elsewhere tsx loads it as CommonJS, which alone made identical code 25 % slower.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const args = process.argv.slice(2);

if (args[0] === '--child') {
  const sim = (await import(pathToFileURL(`${resolve(args[1])}/index.ts`).href)) as typeof import('../src/sim/index.ts');
  const { parseCreatureText, parseGaitText } = await import('../src/formats/index.ts');
  const read = (p: string) => readFileSync(`public/${p}`, 'utf8');
  const manifest = JSON.parse(read('creatures/index.json')) as { creatures: { file: string; gait: string }[] };
  const res: Record<string, number> = {};
  const only = process.env.SIM_AB_CREATURES?.split(','); // e.g. luxo,cheetah,bounder
  for (const { file, gait } of manifest.creatures) {
    if (only && !only.includes(file.replace('.json', ''))) continue;
    const c = parseCreatureText(read(`creatures/${file}`));
    if (!c.ok) throw new Error(file);
    const g = parseGaitText(read(`gaits/${gait}`), c.value);
    if (!g.ok) throw new Error(gait);
    const m = sim.compile(c.value), ctrl = sim.compileGait(m, g.value), state = sim.createState(m);
    const trials = file.startsWith('luxo') ? 8 : 4;
    const bare = args[2] === 'step';
    let best = Infinity, steps = 0;
    for (let batch = 0; batch < 6; batch++) {
      const t0 = process.cpuUsage();
      steps = 0;
      if (bare) for (; steps < 200_000; steps++) sim.step(m, state, ctrl);
      else for (let i = 0; i < trials; i++) steps += sim.runTrial(m, ctrl, { state }).steps;
      const dt = process.cpuUsage(t0);
      if (batch > 0) best = Math.min(best, (dt.user + dt.system) / 1e6); // batch 0 warms up
    }
    res[file.replace('.json', '')] = steps / best;
  }
  console.log(JSON.stringify(res));
} else {
  const [a, b] = [args[0] ?? 'src/sim', args[1] ?? 'src/sim'];
  const rounds = Number(args[2] ?? 5);
  const mode = args[3] === 'step' ? ['step'] : [];
  const self = fileURLToPath(import.meta.url);
  const runs: Record<string, number>[][] = [[], []];
  for (let r = 0; r < rounds; r++) {
    for (const [k, dir] of (r % 2 ? [[1, b], [0, a]] : [[0, a], [1, b]]) as [number, string][]) {
      const outp = execFileSync(process.execPath, ['--import', 'tsx', self, '--child', dir, ...mode], { encoding: 'utf8' });
      runs[k].push(JSON.parse(outp));
    }
  }
  const median = (x: number[]) => { const s = [...x].sort((p, q) => p - q); return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2; };
  const table: Record<string, unknown> = {};
  for (const name of Object.keys(runs[0][0])) {
    const ma = median(runs[0].map((x) => x[name])), mb = median(runs[1].map((x) => x[name]));
    const ratios = runs[0].map((x, i) => runs[1][i][name] / x[name]);
    table[name] = { A: Math.round(ma), B: Math.round(mb), ratioOfMedians: +(mb / ma).toFixed(3), medianPairRatio: +median(ratios).toFixed(3), pairRatios: ratios.map((x) => +x.toFixed(3)) };
  }
  console.log(JSON.stringify({ A: a, B: b, rounds, mode: mode[0] ?? 'trial', table }, null, 1));
}
