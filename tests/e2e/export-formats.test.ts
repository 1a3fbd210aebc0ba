// The drawn exports in their real readers in Chromium (issue 11): the Lottie file loads and plays
// in lottie-web (its SVG renderer), the animated SVG plays by itself when opened as a file, and at
// several frames every link (origin and tip) and joint is where the frame table, mapped through the
// export's camera, says: within 1 px. Read from the players' own transforms (getCTM of lottie's
// layer elements; the computed CSS transform of the SVG's groups at a set animation time). And the
// drawn exports made in the page (bundled by Vite) are the very bytes Node makes.
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { Browser, Page } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { findCycle } from '../../src/export/cycle.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { removeTravel } from '../../src/export/cycle.ts';
import { EXPORT_FORMATS, type DrawOptions } from '../../src/export/registry.ts';
import { expectedEnds, tableOf } from '../export/drawn.ts';
import { scene } from '../export/files.ts';
import { launchBrowser } from './browser.ts';

const LOTTIE_JS = fileURLToPath(new URL('../../node_modules/lottie-web/build/player/lottie.min.js', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'windup-export-formats-'));
let browser: Browser;
beforeAll(async () => { browser = await launchBrowser(); }, 90_000);
afterAll(async () => { await browser?.close(); });

type M = [number, number, number, number, number, number]; // a b c d e f
const apply = (m: M, x: number, y: number): [number, number] => [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
const far = (p: [number, number], q: [number, number]) => Math.hypot(p[0] - q[0], p[1] - q[1]);

/** The largest distance (px) of any link end or joint from the table's, and which. */
function worst(got: { links: M[]; joints: M[] }, want: ReturnType<typeof expectedEnds>): { px: number; what: string } {
  let px = 0, what = '';
  want.links.forEach((l, i) => {
    for (const [name, p, q] of [['origin', apply(got.links[i], 0, 0), l.origin], ['tip', apply(got.links[i], l.length, 0), l.tip]] as const) {
      if (far(p, q) > px) { px = far(p, q); what = `link ${i} ${name}`; }
    }
  });
  want.joints.forEach((j, i) => {
    const p = apply(got.joints[i], 0, 0);
    if (far(p, j) > px) { px = far(p, j); what = `joint ${i}`; }
  });
  return { px, what };
}

async function newPage(): Promise<{ page: Page; errors: string[] }> {
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  return { page, errors };
}

const CASES = [
  { creature: 'cheetah', gait: 'cheetah-bound', draw: { width: 640, height: 360, background: '#ffffff' }, from: 1, to: 2, inPlace: false },
  { creature: 'luxo', gait: 'luxo-hop', draw: { width: 320, height: 240, background: null }, from: 0, to: 1, inPlace: true },
  { creature: 'biped', gait: 'biped-walk', draw: { width: 400, height: 300, background: '#eef' }, from: 0.5, to: 1.5, inPlace: false },
];
const FRAMES = [0, 7, 18, 30];

describe('drawn exports in their real readers (Chromium)', () => {
  it.each(CASES)('lottie-web loads and plays $gait, and every layer is where the table says (≤ 1 px)', async ({ creature, gait, draw, from, to, inPlace }) => {
    const { table, creature: c } = tableOf(creature, gait, 30, from, to, inPlace);
    const json = EXPORT_FORMATS.get('lottie')!.encode({ creature: c, table, meta: {}, draw: draw as DrawOptions }) as string;
    const { page, errors } = await newPage();
    try {
      await page.setContent(`<!doctype html><body style="margin:0"><div id="c" style="width:${draw.width}px;height:${draw.height}px"></div></body>`);
      await page.addScriptTag({ path: LOTTIE_JS });
      const info = await page.evaluate((data) => {
        const w = window as unknown as { lottie: any; anim: any };
        w.anim = w.lottie.loadAnimation({ container: document.getElementById('c'), renderer: 'svg', loop: true, autoplay: true, animationData: JSON.parse(data) });
        return new Promise<{ frames: number; fr: number }>((done) => w.anim.addEventListener('DOMLoaded', () => done({ frames: w.anim.totalFrames, fr: w.anim.frameRate })));
      }, json);
      expect(info).toEqual({ frames: table.count, fr: 30 });
      // It plays: the current frame advances by itself.
      await page.waitForFunction(() => (window as unknown as { anim: any }).anim.currentFrame > 2, null, { timeout: 20_000 });
      for (const k of FRAMES) {
        const got = await page.evaluate(([k, nL, nJ]) => {
          const w = window as unknown as { anim: any };
          w.anim.goToAndStop(k, true);
          const m = (id: string) => { const e = document.getElementById(id) as unknown as SVGGraphicsElement; const t = e.getCTM()!; return [t.a, t.b, t.c, t.d, t.e, t.f]; };
          return { links: Array.from({ length: nL }, (_, i) => m(`windup-link-${i}`)), joints: Array.from({ length: nJ }, (_, j) => m(`windup-joint-${j}`)) };
        }, [k, table.linkNames.length, table.jointNames.length] as const);
        const off = worst(got as { links: M[]; joints: M[] }, expectedEnds(table, c, draw as DrawOptions, k));
        expect(off.px, `frame ${k}: ${off.what}`).toBeLessThanOrEqual(1);
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  }, 90_000);

  it.each(CASES)('the animated SVG of $gait plays by itself, looping, and its groups are where the table says (≤ 1 px)', async ({ creature, gait, draw, from, to, inPlace }) => {
    const { table, creature: c } = tableOf(creature, gait, 30, from, to, inPlace);
    const file = join(dir, `${gait}.svg`);
    writeFileSync(file, EXPORT_FORMATS.get('svg')!.encode({ creature: c, table, meta: {}, draw: draw as DrawOptions }));
    const { page, errors } = await newPage();
    try {
      await page.goto(pathToFileURL(file).href);
      const nL = table.linkNames.length, nJ = table.jointNames.length;
      // Running by itself, for ever, one animation per link and per joint dot.
      await page.waitForFunction(() => document.getAnimations().some((a) => (a.currentTime as number) > 100), null, { timeout: 20_000 });
      const anims = await page.evaluate(() => document.getAnimations().map((a) => ({ state: a.playState, iterations: a.effect!.getTiming().iterations, duration: a.effect!.getTiming().duration })));
      expect(anims).toHaveLength(nL + nJ);
      for (const a of anims) expect(a).toEqual({ state: 'running', iterations: Infinity, duration: ((table.count - 1) / 30) * 1000 });
      for (const k of FRAMES) {
        const got = await page.evaluate(([ms, nL, nJ]) => {
          for (const a of document.getAnimations()) { a.pause(); a.currentTime = ms; }
          const m = (id: string) => { const t = new DOMMatrix(getComputedStyle(document.getElementById(id)!).transform); return [t.a, t.b, t.c, t.d, t.e, t.f]; };
          return { links: Array.from({ length: nL }, (_, i) => m(`link-${i}`)), joints: Array.from({ length: nJ }, (_, j) => m(`joint-${j}`)) };
        }, [k === table.count - 1 ? ((k / 30) * 1000) - 0.01 : (k / 30) * 1000, nL, nJ] as const); // at the period's end the loop is frame 0 again
        // A joint's group carries its child link's motion; its dot sits at the joint point in it.
        const want = expectedEnds(table, c, draw as DrawOptions, k);
        const joints = await page.evaluate((n) => Array.from({ length: n }, (_, j) => { const e = document.querySelector(`#joint-${j} circle`)!; return [Number(e.getAttribute('cx')), Number(e.getAttribute('cy'))]; }), nJ);
        const moved = (got.joints as M[]).map((m, j) => { const [x, y] = apply(m, joints[j][0], joints[j][1]); return [1, 0, 0, 1, x, y] as M; });
        const off = worst({ links: got.links as M[], joints: moved }, want);
        expect(off.px, `frame ${k}: ${off.what}`).toBeLessThanOrEqual(1);
      }
      // Looping: one period later the picture is the same frame again.
      const period = ((table.count - 1) / 30) * 1000;
      const a = await page.evaluate((ms) => { for (const x of document.getAnimations()) x.currentTime = ms; return getComputedStyle(document.getElementById('link-0')!).transform; }, 7000 / 30);
      const b = await page.evaluate((ms) => { for (const x of document.getAnimations()) x.currentTime = ms; return getComputedStyle(document.getElementById('link-0')!).transform; }, 7000 / 30 + period);
      expect(b).toBe(a);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  }, 90_000);

  it('a seamless Lottie loop shows its closing frame once: op − ip is the loop’s frames, and its last keyframe is its first', () => {
    const s = scene('luxo', 'luxo-hop');
    const cyc = findCycle(s.model, s.ctrl, 30);
    if (!cyc.found) throw new Error(cyc.reason);
    const table = removeTravel(sampleFrames(s.creature, s.model, s.ctrl, { fps: 30, from: cyc.from, to: cyc.to }));
    const draw = { width: 320, height: 240, background: null };
    const loop = JSON.parse(EXPORT_FORMATS.get('lottie')!.encode({ creature: s.creature, table, meta: {}, draw, loop: true }) as string);
    const span = JSON.parse(EXPORT_FORMATS.get('lottie')!.encode({ creature: s.creature, table, meta: {}, draw }) as string);
    expect(loop.op - loop.ip).toBe(table.count - 1);
    expect(span.op - span.ip).toBe(table.count);
    expect(loop.fr).toBe(30);
    const base = loop.layers.find((l: { ln: string }) => l.ln === 'windup-link-0');
    const p = base.ks.p.k;
    expect(p).toHaveLength(table.count);
    expect(Math.hypot(p[0].s[0] - p.at(-1).s[0], p[0].s[1] - p.at(-1).s[1])).toBeLessThan(0.05);
  });
});

describe('drawn exports are the same bytes in Chromium as in Node', () => {
  it('lottie, svg, gif and sprites of the cheetah, made in the page from the same files', async () => {
    const entry = fileURLToPath(new URL('./export-entry.ts', import.meta.url));
    const built = await build({ configFile: false, logLevel: 'error', build: { write: false, minify: false, lib: { entry, formats: ['iife'], name: 'windupExport', fileName: () => 'export.js' } } });
    const code = (Array.isArray(built) ? built[0] : built as { output: { code?: string }[] }).output[0].code!;
    const root = fileURLToPath(new URL('../../public/', import.meta.url));
    const creatureText = readFileSync(join(root, 'creatures/cheetah.json'), 'utf8'), gaitText = readFileSync(join(root, 'gaits/cheetah-bound.json'), 'utf8');
    const draw = { width: 160, height: 90, background: '#ffffff' };
    const { page, errors } = await newPage();
    try {
      await page.setContent('<!doctype html><body></body>');
      await page.addScriptTag({ content: code });
      const web = await page.evaluate(([c, g, d]) => (window as unknown as { windupExport: typeof import('./export-entry.ts') }).windupExport.drawnExports(c, g, 1, d), [creatureText, gaitText, draw] as const);
      const { table, creature } = tableOf('cheetah', 'cheetah-bound', 30, 0, 1);
      for (const id of ['lottie', 'svg', 'gif', 'sprites']) {
        const data = EXPORT_FORMATS.get(id)!.encode({ creature, table, meta: {}, draw });
        const node = Buffer.from(typeof data === 'string' ? new TextEncoder().encode(data) : data);
        expect(Buffer.from(web[id]).equals(node), id).toBe(true);
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  }, 120_000);
});
