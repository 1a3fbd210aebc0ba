// `windup export` in-process: the CSV equals `simulate --trace` at the same steps, a loop closes,
// a chaotic gait says it has no cycle, and every bad setting exits 2 naming its flag.
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { EXPORT_FORMATS } from '../../src/export/registry.ts';
import { expectUserError, HOP, LUXO, readCsv, renamedLuxo, ROOT, tempDir, variant, windup } from './in-process.ts';

const dir = tempDir('export');
const BOUNDER = join(ROOT, 'public/creatures/bounder.json');
const exp = (...extra: string[]) => windup('export', '--creature', LUXO, '--gait', HOP, ...extra);
const json = (r: { out: string[] }) => JSON.parse(r.out[0]);

describe('windup export', () => {
  it('csv: exactly the rows of simulate --trace at the same steps (25 fps = every 400 steps)', async () => {
    const trace = join(dir, 'trace.csv'), out = join(dir, 'frames.csv');
    expect((await windup('simulate', '--creature', LUXO, '--gait', HOP, '--duration', '2', '--trace', trace, '--trace-every', '400')).code).toBe(0);
    const r = await exp('--format', 'csv', '--fps', '25', '--to', '2', '--out', out);
    expect(r.code, r.err.join('\n')).toBe(0);
    expect(json(r).frames).toBe(51);
    expect(readFileSync(out, 'utf8')).toBe(readFileSync(trace, 'utf8'));
  });

  it('csv: 30 fps rows are the trace rows of steps round(k/30/dt)', async () => {
    const trace = join(dir, 'trace1.csv'), out = join(dir, 'frames30.csv');
    await windup('simulate', '--creature', LUXO, '--gait', HOP, '--duration', '0.5', '--trace', trace, '--trace-every', '1');
    expect((await exp('--format', 'csv', '--to', '0.5', '--out', out)).code).toBe(0);
    const all = readFileSync(trace, 'utf8').trimEnd().split('\n'), got = readFileSync(out, 'utf8').trimEnd().split('\n');
    expect(got).toHaveLength(17); // the header and frames 0 … 15
    expect(got[0]).toBe(all[0]);
    for (let k = 0; k <= 15; k++) expect(got[k + 1]).toBe(all[1 + Math.round(k / 30 / 1e-4)]);
  });

  it('csv: names are data (a joint called "knee, left" is one quoted header field)', async () => {
    const { creature, gait } = renamedLuxo(dir, 'knee, left');
    const out = join(dir, 'named.csv');
    expect((await windup('export', '--creature', creature, '--gait', gait, '--format', 'csv', '--to', '0.1', '--out', out)).code).toBe(0);
    expect(readCsv(readFileSync(out, 'utf8'))[0]).toContain('knee, left.angle');
  });

  it('--cycle --in-place bvh: a loop that closes, read by three.js', async () => {
    const out = join(dir, 'hop.bvh');
    const r = await exp('--format', 'bvh', '--cycle', '--in-place', '--out', out);
    expect(r.code, r.err.join('\n')).toBe(0);
    const s = json(r);
    expect(s.cycle.found).toBe(true);
    expect(s.inPlace).toBe(true);
    expect(s.frames).toBe(s.cycle.frames + 1);
    expect(s.loopError.position).toBeLessThanOrEqual(1e-3);
    expect(s.loopError.angleDeg).toBeLessThanOrEqual(0.5);
    expect(Math.abs(s.loopError.travel)).toBeLessThan(1e-12);
    const { clip } = new BVHLoader().parse(readFileSync(out, 'utf8'));
    expect(clip.tracks[0].times.length).toBe(s.frames);
  });

  it('--cycle on a chaotic gait: says so and exports the chosen span', async () => {
    const out = join(dir, 'chaos.json');
    const r = await windup('export', '--creature', BOUNDER, '--gait', join(ROOT, 'public/gaits/bounder-chaotic.json'),
      '--format', 'json', '--cycle', '--from', '1', '--to', '2', '--out', out);
    expect(r.code, r.err.join('\n')).toBe(0);
    const s = json(r);
    expect(s.cycle.found).toBe(false);
    expect(s.note).toMatch(/no seamless cycle: no period found/);
    expect(s.frames).toBe(31);
    const file = JSON.parse(readFileSync(out, 'utf8'));
    expect(file.cycle.found).toBe(false);
    expect(file.frames).toHaveLength(31);
  });

  it('bad settings exit 2 naming the flag', async () => {
    const out = join(dir, 'bad.csv');
    for (const f of ['webm', 'mp4']) {
      expectUserError(await exp('--format', f, '--out', out), `--format: ${f} is video, encoded by the browser's WebCodecs: use the app's Export panel`);
    }
    expectUserError(await exp('--format', 'obj', '--out', out), '--format: must be one of bvh, csv, json, lottie, svg, gif, sprites, strobe-svg');
    // The drawn formats' settings.
    for (const v of ['15', '4097', '12.5', 'wide', '-1']) {
      expectUserError(await exp('--format', 'gif', '--out', out, '--width', v), '--width: must be an integer in 16–4096');
      expectUserError(await exp('--format', 'svg', '--out', out, '--height', v), '--height: must be an integer in 16–4096');
    }
    for (const v of ['red', '#12345', 'rgb(0,0,0)', '#ggg']) expectUserError(await exp('--format', 'lottie', '--out', out, '--background', v), '--background: must be a colour #rrggbb or #rgb, or none');
    expectUserError(await exp('--format', 'gif', '--out', out, '--fps', '60'), '--fps: a GIF shows at most 50 frames per second');
    expectUserError(await exp('--format', 'sprites', '--out', out, '--width', '1000', '--height', '1000'), '--width: 121 frames of 1000 × 1000 px make a');
    expectUserError(await exp('--format', 'gif', '--out', out, '--fps', '50', '--to', '600', '--width', '1000'), '--width: 30001 frames of 1000 × 360 px are more than 250000000 pixels');
    expectUserError(await exp('--format', 'csv', '--out', out, '--fps', '0'), '--fps:');
    expectUserError(await exp('--format', 'csv', '--out', out, '--fps', '5000'), '--fps:');
    expectUserError(await exp('--format', 'csv', '--out', out, '--fps', '200', '--dt', '0.01'), '--fps: 200 fps is more than one frame per time step');
    expectUserError(await exp('--format', 'csv', '--out', out, '--from', '2', '--to', '1'), '--to: must be ≥ --from');
    expectUserError(await exp('--format', 'csv', '--out', out, '--from', '-1'), '--from:');
    expectUserError(await exp('--format', 'csv', '--out', out, '--to', '1e9'), '--to:');
    expectUserError(await exp('--format', 'csv', '--out', out, '--fps', '1000', '--to', '3000'), '--to:'); // too many frames
    expectUserError(await exp('--format', 'csv', '--out', out, '--cycle=yes'), '--cycle: takes no value');
    expectUserError(await exp('--format', 'csv', '--out', out, '--dt', '1e-12'), '--dt: must be a number in [0.000001, 0.01] (got 1e-12)');
    for (const v of ['NaN', '0x10', '-30', '1e400']) expectUserError(await exp('--format', 'csv', '--out', out, '--fps', v), '--fps:');
    expectUserError(await exp('--format', 'csv', '--out', out, '--to', '1e400'), '--to:');
    // A trial over the step ceiling is refused before it runs.
    expectUserError(await exp('--format', 'csv', '--out', out, '--fps', '1', '--to', '3600', '--dt', '0.00001'), '--to: 3600 s at dt 0.00001 s is');
    expectUserError(await exp('--format', 'csv', '--out', out, '--in-place', '--in-place'), '--in-place: given more than once');
    expectUserError(await exp('--format', 'csv'), '--out: required');
    expectUserError(await exp('--out', out), '--format: required');
    const folder = join(dir, 'a-folder');
    mkdirSync(folder);
    expectUserError(await exp('--format', 'csv', '--out', folder), 'cannot write');
    expect(existsSync(out)).toBe(false);
  });

  it('drawn formats: lottie and svg as one file each, gif, and sprites as FILE.png + FILE.json written together', async () => {
    const lottie = join(dir, 'hop.lottie.json'), svg = join(dir, 'hop.svg'), gif = join(dir, 'hop.gif'), sheet = join(dir, 'hop-sheet.png');
    const r = await exp('--format', 'lottie', '--cycle', '--in-place', '--width', '320', '--height', '200', '--background', 'none', '--out', lottie);
    expect(r.code, r.err.join('\n')).toBe(0);
    const l = JSON.parse(readFileSync(lottie, 'utf8')), summary = json(r);
    expect([l.fr, l.w, l.h, l.op - l.ip]).toEqual([30, 320, 200, summary.frames - 1]); // a loop shows its closing frame once
    expect(l.layers.some((x: { ln: string }) => x.ln === 'windup-background')).toBe(false);
    expect((await exp('--format', 'svg', '--to', '1', '--background', '#abc', '--out', svg)).code).toBe(0);
    expect(readFileSync(svg, 'utf8')).toMatch(/^<svg xmlns="http:\/\/www.w3.org\/2000\/svg" width="640" height="360"[^]*@keyframes w0[^]*fill="#abc"/);
    expect((await exp('--format', 'gif', '--to', '0.5', '--width', '64', '--height', '48', '--out', gif)).code).toBe(0);
    expect(readFileSync(gif).subarray(0, 6).toString()).toBe('GIF89a');
    const s = await exp('--format', 'sprites', '--to', '0.5', '--width', '64', '--height', '48', '--out', sheet);
    expect(s.code, s.err.join('\n')).toBe(0);
    expect(json(s).files).toEqual([sheet, join(dir, 'hop-sheet.json')]);
    const atlas = JSON.parse(readFileSync(join(dir, 'hop-sheet.json'), 'utf8'));
    expect(atlas.meta.image).toBe('hop-sheet.png');
    expect(Object.keys(atlas.frames)).toHaveLength(16);
    expect(readFileSync(sheet).subarray(1, 4).toString()).toBe('PNG');
  });

  it('sprites: a sheet that cannot be written leaves neither file', async () => {
    const folder = join(dir, 'taken.json');
    mkdirSync(folder); // the atlas's name is a folder: the PNG must not be written either
    expectUserError(await exp('--format', 'sprites', '--to', '0.2', '--width', '32', '--height', '32', '--out', join(dir, 'taken.png')), 'cannot write');
    expect(existsSync(join(dir, 'taken.png'))).toBe(false);
  });

  it('a trial that blows up before the last frame: exit 2 naming the gait, no file', async () => {
    const creature = variant(LUXO, join(dir, 'luxo-fast.json'), (c) => { c.initial.rootVelocity = [100, 0]; });
    const out = join(dir, 'blown.csv');
    expectUserError(await windup('export', '--creature', creature, '--gait', HOP, '--format', 'csv', '--out', out), 'the trial failed before frame 1');
    expect(existsSync(out)).toBe(false);
  });

  it('--help shows the flags', async () => {
    const r = await windup('export', '--help');
    expect(r.code).toBe(0);
    expect(r.out.join('\n')).toContain('--in-place');
  });
});
