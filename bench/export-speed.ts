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
import { findCycle, loopError } from '../src/export/cycle.ts';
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

/** cheetah-synth's loop (no whole number of frames fits its period-5 cycle, docs/export.md): the
 *  loop error of the same N frames started at 24 phases across one control cycle instead of at the
 *  section sample, each still frame k = the state at from + k/fps. Evidence for a fix in cycle.ts. */
export function loopPhase(): Record<string, unknown> {
  const creature = loadCreature(join(ROOT, 'public/creatures/cheetah.json'), '--creature'), model = compile(creature);
  const s = { creature, model, ctrl: compileGait(model, loadGait(join(ROOT, 'public/gaits/cheetah-synth.json'), creature, '--gait')) };
  const fps = 30, c = findCycle(s.model, s.ctrl, fps);
  if (!c.found) return { gait: 'cheetah-synth', reason: c.reason };
  const controlCycle = (c.to - c.from) / c.cycles, dt = s.model.dt, tries: { offsetS: number; mm: number; deg: number }[] = [];
  for (let j = 0; j < 24; j++) {
    const from = Math.round((c.from + (j / 24) * controlCycle) / dt) * dt;
    const e = loopError(sampleFrames(s.creature, s.model, s.ctrl, { fps, from, to: from + c.frames / fps }));
    tries.push({ offsetS: +(from - c.from).toFixed(4), mm: +(e.position * 1e3).toFixed(3), deg: +e.angleDeg.toFixed(3) });
  }
  const score = (t: { mm: number; deg: number }) => Math.max(t.mm / 1, t.deg / 0.5);
  const best = tries.reduce((a, b) => (score(b) < score(a) ? b : a));
  return { gait: 'cheetah-synth', frames: c.frames, atSection: tries[0], best, withinBound: tries.filter((t) => score(t) <= 1).length, of: tries.length };
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  for (const r of await exportSpeed()) console.log(JSON.stringify(r));
  console.log(JSON.stringify(loopPhase()));
}
