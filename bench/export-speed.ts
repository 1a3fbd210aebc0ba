// Export cost (issue 11: a 4-s gait at 30 fps in under 2 s for every non-video format): CPU
// seconds of `windup export` in this process (module loading excluded), per shipped gait and
// format (the drawn ones at the default 640 × 360), for the default span and for --cycle
// --in-place, and the file sizes (the sprite sheet's PNG and atlas together); then the size of a
// 1-s in-place Lottie of the 7-link cheetah (issue 11: under 100 kB). A format that refuses a
// setting (a long loop's sprite sheet past the sheet limit) is a row with its message. Figures
// only: `npm run bench -- export` or `npx tsx bench/export-speed.ts`.
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { main } from '../src/cli/main.ts';
import { loopAt, loopError, steadyCycle } from '../src/export/cycle.ts';
import { sampleFrames } from '../src/export/frames.ts';
import { loadCreature, loadGait } from '../src/cli/simulate.ts';
import { compile, compileGait } from '../src/sim/index.ts';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const GAITS = [['luxo', 'luxo-hop'], ['cheetah', 'cheetah-bound'], ['bounder', 'bounder-bound'], ['snake', 'snake-wriggle']];

export async function exportSpeed(): Promise<Record<string, unknown>[]> {
  const dir = mkdtempSync(join(tmpdir(), 'windup-export-bench-'));
  const rows: Record<string, unknown>[] = [];
  try {
    for (const [c, g] of GAITS) {
      for (const format of ['bvh', 'csv', 'json', 'lottie', 'svg', 'gif', 'sprites']) {
        for (const mode of [[], ['--cycle', '--in-place']]) {
          const out = join(dir, `${g}.${format}`);
          const argv = ['export', '--creature', join(ROOT, `public/creatures/${c}.json`), '--gait', join(ROOT, `public/gaits/${g}.json`),
            '--format', format, '--fps', '30', '--out', out, ...mode];
          const lines: string[] = [];
          const t0 = process.cpuUsage(), w0 = performance.now();
          const code = await main(argv, { out: (l) => lines.push(l), err: (l) => lines.push(l) });
          const cpu = process.cpuUsage(t0);
          const modeName = mode.length ? 'cycle, in place' : '0–4 s';
          if (code !== 0) {
            rows.push({ gait: g, format, mode: modeName, refused: lines.at(-1) });
            continue;
          }
          const s = JSON.parse(lines.find((l) => l.startsWith('{'))!);
          const bytes = ((s.files as string[] | undefined) ?? [out]).reduce((n, f) => n + statSync(f).size, 0);
          rows.push({ gait: g, format, mode: modeName, frames: s.frames, cpuSeconds: +((cpu.user + cpu.system) / 1e6).toFixed(3),
            wallSeconds: +((performance.now() - w0) / 1000).toFixed(3), kB: +(bytes / 1024).toFixed(1),
            loopError: mode.length ? { mm: +(s.loopError.position * 1e3).toFixed(4), deg: +s.loopError.angleDeg.toFixed(4) } : undefined });
        }
      }
    }
    const lottie = join(dir, 'cheetah-1s.json'), lines: string[] = [];
    await main(['export', '--creature', join(ROOT, 'public/creatures/cheetah.json'), '--gait', join(ROOT, 'public/gaits/cheetah-bound.json'),
      '--format', 'lottie', '--from', '2', '--to', '3', '--in-place', '--out', lottie], { out: (l) => lines.push(l), err: (l) => lines.push(l) });
    rows.push({ gait: 'cheetah-bound', format: 'lottie', mode: '1 s (2–3 s), in place', frames: JSON.parse(lines[0]).frames, kB: +(statSync(lottie).size / 1024).toFixed(1), targetKB: 100 });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  return rows;
}

/** Loops no whole number of frames closes (docs/export.md, One seamless cycle): cheetah-synth
 *  (period 5, its wrap a touchdown) and the inchworm (period 7) at 30, 24 and 60 fps. Per case the
 *  loop error of the N frames started at the section sample (the old start) and at the start
 *  findCycle chooses among the steps of one control cycle, the starts tried and the CPU seconds of
 *  that choice (loopAt, the period found beforehand). Each error is loopError of sampleFrames. */
export function loopPhase(): Record<string, unknown>[] {
  const rows: Record<string, unknown>[] = [];
  for (const [c, g] of [['cheetah', 'cheetah-synth'], ['inchworm', 'inchworm-crawl']]) {
    const creature = loadCreature(join(ROOT, `public/creatures/${c}.json`), '--creature'), model = compile(creature);
    const ctrl = compileGait(model, loadGait(join(ROOT, `public/gaits/${g}.json`), creature, '--gait'));
    const st = steadyCycle(model, ctrl);
    if (!st.found) {
      rows.push({ gait: g, reason: st.reason });
      continue;
    }
    for (const fps of [30, 24, 60]) {
      const t0 = process.cpuUsage(), r = loopAt(model, ctrl, st, fps), cpu = process.cpuUsage(t0);
      if (!r.found) {
        rows.push({ gait: g, fps, reason: r.reason });
        continue;
      }
      const err = (from: number) => {
        const e = loopError(sampleFrames(creature, model, ctrl, { fps, from, to: from + r.frames / fps }));
        return { mm: +(e.position * 1e3).toFixed(4), deg: +e.angleDeg.toFixed(4) };
      };
      rows.push({ gait: g, fps, cycles: r.cycles, frames: r.frames, mismatchMs: +(r.mismatch * 1e3).toFixed(3), closingFps: r.closingFps && +r.closingFps.toFixed(4),
        atSection: { from: +st.times[r.startCycle].toFixed(4), ...err(st.times[r.startCycle]) },
        chosen: { from: +r.from.toFixed(4), shiftS: +(r.shift ?? 0).toFixed(4), ...err(r.from) }, startsTried: r.phases ?? 1,
        choiceCpuSeconds: +((cpu.user + cpu.system) / 1e6).toFixed(3) });
    }
  }
  return rows;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  for (const r of await exportSpeed()) console.log(JSON.stringify(r));
  for (const r of loopPhase()) console.log(JSON.stringify(r));
}
