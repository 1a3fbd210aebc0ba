// Sharding cost (issue 12): each shard is its own `windup` process (start-up, file loading and
// writing included, as on a cluster), started two ways: the bundled CLI (`node dist/windup.mjs`,
// npm run build:cli, built here into a temp folder) and the TypeScript sources under tsx.
// Figures only: `npm run bench -- shard` or `npx tsx bench/shard-speed.ts [bundle,tsx] [fig6,sweep]`.
//  - start-up: the CPU seconds of a process that does nothing (`windup merge --help`), and of a
//    worker thread (a tiny sweep with --workers 1 against --workers 0);
//  - overhead: N shards with one worker each, run one after another, their CPU seconds summed,
//    against the unsharded run with one worker (target ≤ 5 % extra), and the simulated steps;
//  - scaling: that sum for N = 1, 2, 4 (what N machines would each take is about sum / N);
//  - this 2-core machine: 4 shards, two at a time, one worker each, against the unsharded run with
//    2 workers (target ≤ 1.1×).
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildCliBundle } from '../src/cli/bundle.ts';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const TSX = join(ROOT, 'node_modules/.bin/tsx'), CLI = join(ROOT, 'src/cli/windup.ts');

/** How a `windup` process starts: the command line before the CLI's own arguments. */
type Launcher = string[];

const JOBS: Record<string, string[]> = {
  fig6: ['experiment', 'fig6', '--runs', '4', '--trials', '8', '--extras', 'off', '--dt', '0.0004'],
  sweep: ['sweep', '--creature', join(ROOT, 'public/creatures/cheetah.json'), '--gait', join(ROOT, 'public/gaits/cheetah-bound.json'),
    '--param', 'joints.*.passive.kd', '--from', '0.5', '--to', '2', '--steps', '16', '--duration', '1'],
};

interface Ran { seconds: number; cpu: number; maxRssMB: number; summary: Record<string, unknown> }

/** One `windup` process under /usr/bin/time: wall seconds, CPU seconds (user + system, every thread),
 *  peak resident memory, and its JSON summary. CPU time is the work measure: on a machine shared
 *  with other jobs, wall time mostly measures the others. */
function windup(launch: Launcher, argv: string[]): Promise<Ran> {
  const stats = join(tmpdir(), `windup-time-${process.pid}-${Math.random().toString(36).slice(2)}`);
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const p = spawn('/usr/bin/time', ['-f', '%U %S %M', '-o', stats, ...launch, ...argv], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    p.stdout.on('data', (d) => (out += d));
    p.stderr.on('data', (d) => (err += d));
    p.on('error', reject);
    p.on('exit', (code) => {
      if (code !== 0) return reject(new Error(`windup ${argv.join(' ')}: exit ${code}\n${err.slice(-2000)}`));
      const [u, sys, rss] = readFileSync(stats, 'utf8').trim().split('\n').pop()!.split(' ').map(Number);
      rmSync(stats, { force: true });
      resolve({ seconds: (performance.now() - t0) / 1000, cpu: u + sys, maxRssMB: rss / 1024, summary: out.startsWith('{') ? JSON.parse(out) : {} });
    });
  });
}

const r3 = (x: number) => +x.toFixed(3);

/** Simulated steps a shard file's rows record (experiment runs), to compare work exactly. */
function shardSteps(file: string): number | null {
  const j = JSON.parse(readFileSync(file, 'utf8'));
  if (j.command !== 'experiment') return null;
  return j.rows.reduce((a: number, p: { lines: { result: { steps: number } }[] }) => a + p.lines.reduce((b, l) => b + l.result.steps, 0), 0);
}

export const LAUNCHERS = ['bundle', 'tsx'] as const;

export async function shardSpeed(launchers: readonly string[] = LAUNCHERS, jobs: readonly string[] = Object.keys(JOBS)): Promise<Record<string, unknown>> {
  const dir = mkdtempSync(join(tmpdir(), 'windup-shard-bench-'));
  const out: Record<string, unknown> = { loadAverageAtStart: loadavg().map((x) => +x.toFixed(1)) };
  try {
    await buildCliBundle(join(dir, 'dist'));
    const launch: Record<string, Launcher> = { bundle: [process.execPath, join(dir, 'dist/windup.mjs')], tsx: [TSX, CLI] };
    for (const l of launchers) {
      if (!launch[l]) throw new Error(`unknown launcher ${l} (bundle, tsx)`);
      out[l] = await measure(launch[l], join(dir, l), jobs);
      out[`loadAverageAfter_${l}`] = loadavg().map((x) => +x.toFixed(1));
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return out;
}

async function measure(launch: Launcher, dir: string, jobs: readonly string[]): Promise<Record<string, unknown>> {
  const out: Record<string, unknown> = {};
  const run = (argv: string[]) => windup(launch, argv);
  const startup = await run(['merge', '--help']);
  out.processStart = { seconds: r3(startup.seconds), cpuSeconds: r3(startup.cpu) };
  // A worker thread's own start: a 2-value, 0.1-s Luxo sweep in this thread and with one worker.
  const tiny = ['sweep', '--creature', join(ROOT, 'public/creatures/luxo.json'), '--gait', join(ROOT, 'public/gaits/luxo-hop.json'),
    '--param', 'joints.A2.actuator.kp', '--from', '0.05', '--to', '0.1', '--steps', '2', '--duration', '0.1', '--out', join(dir, 'tiny')];
  const [w0, w1] = [await run([...tiny, '--workers', '0']), await run([...tiny, '--workers', '1'])];
  out.workerThreadStart = { tinySweepCpuSeconds: { workers0: r3(w0.cpu), workers1: r3(w1.cpu) }, cpuSeconds: r3(w1.cpu - w0.cpu) };
  for (const name of jobs) {
    const argv = JOBS[name];
    if (!argv) throw new Error(`unknown job ${name} (${Object.keys(JOBS).join(', ')})`);
    const one = await run([...argv, '--workers', '1', '--out', join(dir, `${name}-one`)]);
    const two = await run([...argv, '--workers', '2', '--out', join(dir, `${name}-two`)]);
    const scaling: Record<string, unknown>[] = [];
    for (const n of [1, 2, 4]) {
      let sum = 0, cpu = 0, max = 0, rss = 0, steps = 0;
      for (let i = 0; i < n; i++) {
        const d = join(dir, `${name}-seq${n}`);
        const s = await run([...argv, '--workers', '1', '--shard', `${i}/${n}`, '--out', d]);
        sum += s.seconds;
        cpu += s.cpu;
        max = Math.max(max, s.seconds);
        rss = Math.max(rss, s.maxRssMB);
        steps += shardSteps(join(d, `shard-${i}-of-${n}.json`)) ?? 0;
      }
      scaling.push({ shards: n, sumSeconds: r3(sum), sumCpuSeconds: r3(cpu), extraCpu: r3(cpu / one.cpu - 1),
        extraCpuWithoutStartUps: r3((cpu - (n - 1) * startup.cpu) / one.cpu - 1), longestShardSeconds: r3(max), peakRssMB: Math.round(rss),
        ...(name === 'fig6' ? { stepsAgainstUnsharded: steps / (one.summary.steps as number) } : {}) });
    }
    // 4 shards on this 2-core machine, two processes at a time (as `xargs -P 2` runs them).
    const t0 = performance.now();
    const queue = [0, 1, 2, 3];
    const lane = async () => {
      for (let i = queue.shift(); i !== undefined; i = queue.shift()) await run([...argv, '--workers', '1', '--shard', `${i}/4`, '--out', join(dir, `${name}-par4`)]);
    };
    await Promise.all([lane(), lane()]);
    const par = (performance.now() - t0) / 1000;
    out[name] = { argv: argv.join(' ').replaceAll(ROOT, ''), unsharded: { oneWorker: { seconds: r3(one.seconds), cpuSeconds: r3(one.cpu), peakRssMB: Math.round(one.maxRssMB) },
      twoWorkers: { seconds: r3(two.seconds), cpuSeconds: r3(two.cpu) } }, scaling, fourShardsTwoAtATimeSeconds: r3(par), againstTwoWorkers: r3(par / two.seconds) };
  }
  return out;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const [launchers, jobs] = [process.argv[2]?.split(','), process.argv[3]?.split(',')];
  console.log(JSON.stringify(await shardSpeed(launchers, jobs), null, 2));
}
