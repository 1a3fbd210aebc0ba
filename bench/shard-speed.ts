// Sharding cost (issue 12): each shard is its own `windup` process (tsx start-up, file loading and
// writing included, as on a cluster). Figures only: `npm run bench -- shard` or `npx tsx bench/shard-speed.ts`.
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

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const TSX = join(ROOT, 'node_modules/.bin/tsx'), CLI = join(ROOT, 'src/cli/windup.ts');

const JOBS: Record<string, string[]> = {
  fig6: ['experiment', 'fig6', '--runs', '4', '--trials', '8', '--extras', 'off', '--dt', '0.0004'],
  sweep: ['sweep', '--creature', join(ROOT, 'public/creatures/cheetah.json'), '--gait', join(ROOT, 'public/gaits/cheetah-bound.json'),
    '--param', 'joints.*.passive.kd', '--from', '0.5', '--to', '2', '--steps', '16', '--duration', '1'],
};

interface Ran { seconds: number; cpu: number; maxRssMB: number; summary: Record<string, unknown> }

/** One `windup` process under /usr/bin/time: wall seconds, CPU seconds (user + system, every thread),
 *  peak resident memory, and its JSON summary. CPU time is the work measure: on a machine shared
 *  with other jobs, wall time mostly measures the others. */
function windup(argv: string[]): Promise<Ran> {
  const stats = join(tmpdir(), `windup-time-${process.pid}-${Math.random().toString(36).slice(2)}`);
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const p = spawn('/usr/bin/time', ['-f', '%U %S %M', '-o', stats, TSX, CLI, ...argv], { stdio: ['ignore', 'pipe', 'pipe'] });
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

export async function shardSpeed(): Promise<Record<string, unknown>> {
  const dir = mkdtempSync(join(tmpdir(), 'windup-shard-bench-'));
  const out: Record<string, unknown> = { loadAverageAtStart: loadavg().map((x) => +x.toFixed(1)) };
  try {
    const startup = await windup(['merge', '--help']);
    out.processStart = { seconds: r3(startup.seconds), cpuSeconds: r3(startup.cpu) };
    for (const [name, argv] of Object.entries(JOBS)) {
      const one = await windup([...argv, '--workers', '1', '--out', join(dir, `${name}-one`)]);
      const two = await windup([...argv, '--workers', '2', '--out', join(dir, `${name}-two`)]);
      const scaling: Record<string, unknown>[] = [];
      for (const n of [1, 2, 4]) {
        let sum = 0, cpu = 0, max = 0, rss = 0, steps = 0;
        for (let i = 0; i < n; i++) {
          const d = join(dir, `${name}-seq${n}`);
          const s = await windup([...argv, '--workers', '1', '--shard', `${i}/${n}`, '--out', d]);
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
        for (let i = queue.shift(); i !== undefined; i = queue.shift()) await windup([...argv, '--workers', '1', '--shard', `${i}/4`, '--out', join(dir, `${name}-par4`)]);
      };
      await Promise.all([lane(), lane()]);
      const par = (performance.now() - t0) / 1000;
      out[name] = { argv: argv.join(' ').replaceAll(ROOT, ''), unsharded: { oneWorker: { seconds: r3(one.seconds), cpuSeconds: r3(one.cpu), peakRssMB: Math.round(one.maxRssMB) },
        twoWorkers: { seconds: r3(two.seconds), cpuSeconds: r3(two.cpu) } }, scaling, fourShardsTwoAtATimeSeconds: r3(par), againstTwoWorkers: r3(par / two.seconds) };
    }
    out.loadAverageAtEnd = loadavg().map((x) => +x.toFixed(1));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return out;
}

if (import.meta.url === `file://${process.argv[1]}`) console.log(JSON.stringify(await shardSpeed(), null, 2));
