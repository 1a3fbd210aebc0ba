// The strobe / film strip: k copies at the chosen interval, each a simulated frame drawn to one
// consistent scale; bad settings name their flag; the CLI writes the same bytes as the core.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ExportError, sampleFrames } from '../../src/export/frames.ts';
import { DEFAULT_DRAW, EXPORT_FORMATS } from '../../src/export/registry.ts';
import { STROBE_COLOURS, strobeSpan, strobeSvg } from '../../src/export/strobe.ts';
import { MAX_STROBE_COPIES } from '../../src/limits.ts';
import { expectUserError, ROOT, tempDir, windup } from '../cli/in-process.ts';
import { scene } from './files.ts';

const s = scene('cheetah', 'cheetah-bound');
const nums = (text: string, attr: string) => [...text.matchAll(new RegExp(` ${attr}="([-0-9.]+)"`, 'g'))].map((m) => Number(m[1]));

/** Each copy's rods (x1, y1, x2, y2) and joint dots (cx, cy), in picture px. */
function copies(svg: string) {
  return [...svg.matchAll(/<g class="copy" data-t="([^"]+)">([\s\S]*?)<\/g>/g)].map((m) => ({
    t: Number(m[1]),
    rods: [...m[2].matchAll(/<line x1="([-0-9.]+)" y1="([-0-9.]+)" x2="([-0-9.]+)" y2="([-0-9.]+)"/g)].map((r) => r.slice(1, 5).map(Number)),
    dots: nums(m[2], 'cx').map((cx, i) => [cx, nums(m[2], 'cy')[i]]),
  }));
}

describe('strobe', () => {
  const settings = { count: 6, interval: 0.25 };
  const t = sampleFrames(s.creature, s.model, s.ctrl, strobeSpan(1, settings));
  const svg = strobeSvg(s.creature, t, DEFAULT_DRAW);

  it('k copies, interval apart: each the simulated state at the nearest step', () => {
    expect(t.count).toBe(6);
    const got = copies(svg);
    expect(got).toHaveLength(6);
    got.forEach((c, i) => {
      expect(Math.abs(c.t - (1 + i * 0.25))).toBeLessThanOrEqual(t.dt / 2 + 1e-12);
      expect(c.t).toBe(t.time[i]);
      expect(c.dots).toHaveLength(s.creature.joints.length);
    });
  });

  it('one scale for every rod of every copy, and the copies where the trial put them', () => {
    const rods = s.creature.links.map((l, i) => ({ i, box: (l.height ?? 0) > 0 })).filter((l) => !l.box).map((l) => l.i);
    const got = copies(svg), nL = t.linkNames.length, nJ = t.jointNames.length;
    const scales: number[] = [];
    got.forEach((c) => c.rods.forEach(([x1, y1, x2, y2], r) => scales.push(Math.hypot(x2 - x1, y2 - y1) / t.linkLength[rods[r]])));
    const scale = scales.reduce((a, b) => a + b) / scales.length;
    for (const v of scales) expect(Math.abs(v / scale - 1)).toBeLessThan(1e-3); // coordinates rounded to 0.01 px
    // Every joint dot is the table's joint point, mapped by that scale from the first copy's.
    for (let k = 0; k < t.count; k++) {
      for (let j = 0; j < nJ; j++) {
        const [cx, cy] = got[k].dots[j], [x0, y0] = got[0].dots[0];
        expect(Math.abs(cx - x0 - (t.pivotX[k * nJ + j] - t.pivotX[0]) * scale)).toBeLessThan(0.1);
        expect(Math.abs(-(cy - y0) - (t.pivotY[k * nJ + j] - t.pivotY[0]) * scale)).toBeLessThan(0.1);
      }
    }
    expect(nL).toBeGreaterThan(rods.length - 1);
    // The bound gait travels: the copies march to the right.
    const meanX = got.map((c) => c.dots.reduce((a, d) => a + d[0], 0) / c.dots.length);
    for (let k = 1; k < meanX.length; k++) expect(meanX[k]).toBeGreaterThan(meanX[k - 1]);
  });

  it('fits the picture, keeps the live view colours, background optional', () => {
    for (const x of [...nums(svg, 'cx'), ...nums(svg, 'x1'), ...nums(svg, 'x2')]) expect(x >= 0 && x <= DEFAULT_DRAW.width).toBe(true);
    expect(svg).toContain(STROBE_COLOURS.link);
    expect(svg).toContain(`<rect width="${DEFAULT_DRAW.width}" height="${DEFAULT_DRAW.height}" fill="#ffffff"/>`);
    const clear = strobeSvg(s.creature, t, { ...DEFAULT_DRAW, background: null });
    expect(clear).not.toContain(`<rect width="${DEFAULT_DRAW.width}"`);
    expect(strobeSvg(s.creature, t, DEFAULT_DRAW)).toBe(svg); // deterministic
  });

  it('bad settings name their field', () => {
    const field = (f: () => unknown) => { try { f(); } catch (e) { return (e as ExportError).field; } return null; };
    expect(field(() => strobeSpan(0, { count: 0, interval: 0.1 }))).toBe('strobe-count');
    expect(field(() => strobeSpan(0, { count: 2.5, interval: 0.1 }))).toBe('strobe-count');
    expect(field(() => strobeSpan(0, { count: MAX_STROBE_COPIES + 1, interval: 0.1 }))).toBe('strobe-count');
    expect(field(() => strobeSpan(0, { count: 3, interval: 0 }))).toBe('strobe-interval');
    expect(field(() => strobeSpan(0, { count: 3, interval: NaN }))).toBe('strobe-interval');
    const many = sampleFrames(s.creature, s.model, s.ctrl, { fps: 100, from: 0, to: 1.5 });
    expect(field(() => strobeSvg(s.creature, many, DEFAULT_DRAW))).toBe('strobe-count');
  });

  it('windup export --format strobe-svg: the core\'s bytes; flags checked', async () => {
    const dir = tempDir('strobe'), out = join(dir, 's.svg');
    const args = ['export', '--creature', join(ROOT, 'public/creatures/cheetah.json'), '--gait', join(ROOT, 'public/gaits/cheetah-bound.json'), '--format', 'strobe-svg'];
    const r = await windup(...args, '--from', '1', '--strobe-count', '6', '--strobe-interval', '0.25', '--out', out);
    expect(r.code, r.err.join('\n')).toBe(0);
    expect(JSON.parse(r.out[0]).frames).toBe(6);
    expect(readFileSync(out, 'utf8')).toBe(EXPORT_FORMATS.get('strobe-svg')!.encode({ creature: s.creature, table: t, meta: {}, draw: DEFAULT_DRAW }));
    // Without an interval the copies spread over --from/--to: 5 copies over 1 s are 0.25 s apart.
    const spread = await windup(...args, '--from', '1', '--to', '2', '--strobe-count', '5', '--out', out);
    expect(JSON.parse(spread.out[0]).fps).toBe(4);
    expectUserError(await windup(...args, '--fps', '30', '--out', out), '--fps: strobe-svg takes --strobe-interval');
    expectUserError(await windup(...args, '--strobe-count', '0', '--out', out), '--strobe-count');
    expectUserError(await windup(...args, '--strobe-interval', '1e-9', '--out', out), '--strobe-interval');
    expectUserError(await windup(...args, '--to', '3600', '--strobe-count', '2', '--out', out), '--strobe-interval');
    expectUserError(await windup(...args.slice(0, -1), 'csv', '--strobe-count', '3', '--out', out), '--strobe-count: only for --format strobe-svg');
  });
});
