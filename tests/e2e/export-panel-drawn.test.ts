// Issue 11's "Done means", through the Export panel in Chromium: an animator picks the cheetah's
// shipped bound, scrubs to a stride, loops one cycle in place and exports it as Lottie and as BVH.
// The panel's Lottie is the core's bytes for that span (framesLottie via the registry, in Node) and
// plays in lottie-web, showing the loop's frames without the closing one, every layer within 1 px
// of the frame table; the BVH is the core's bytes and three's BVHLoader reads its frames, the root
// where the table has it. The sprite sheet (both parts) and the GIF made by the panel at a size and
// background of the picture fields are the core's bytes too, encoded in the export worker while
// the page stays live; a format that draws nothing greys those fields out and ignores them.
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import type { Download, Page } from 'playwright-core';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { describe, expect, it } from 'vitest';
import { removeTravel } from '../../src/export/cycle.ts';
import { sampleFrames } from '../../src/export/frames.ts';
import { EXPORT_FORMATS, type DrawOptions, type ExportInput } from '../../src/export/registry.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { compile, compileGait } from '../../src/sim/index.ts';
import { expectedEnds } from '../export/drawn.ts';
import { scene } from '../export/files.ts';
import { openApp, readMainThread, SCREENSHOTS, watchMainThread } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const LOTTIE_JS = fileURLToPath(new URL('../../node_modules/lottie-web/build/player/lottie.min.js', import.meta.url));
const ctx = useServedApp();
const id = (page: Page, t: string) => page.getByTestId(t);
const bytes = async (d: Download) => new Uint8Array(await readFile((await d.path())!));
const text = async (d: Download) => Buffer.from(await bytes(d)).toString('utf8');
const asBytes = (d: string | Uint8Array) => Buffer.from(typeof d === 'string' ? new TextEncoder().encode(d) : d);

/** Every download one click on `testid` starts, once `n` of them have arrived. */
async function downloadsOf(page: Page, testid: string, n = 1): Promise<Download[]> {
  const got: Download[] = [];
  const on = (d: Download) => got.push(d);
  page.on('download', on);
  try {
    await id(page, testid).click();
    await expect.poll(() => got.length, { timeout: 120_000 }).toBe(n);
    return got;
  } finally {
    page.off('download', on);
  }
}

type M = [number, number, number, number, number, number];
const apply = (m: M, x: number, y: number): [number, number] => [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];

describe('Export panel: the drawn formats (issue 11, "Done means")', () => {
  it('cheetah-bound: a stride, one cycle in place, as Lottie (plays in lottie-web), BVH (BVHLoader), sprites and GIF = the core', async () => {
    const app = await openApp(ctx.browser(), ctx.url());
    const { page } = app;
    try {
      await id(page, 'creature-select').selectOption({ label: 'cheetah' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'cheetah');
      const gaitValue = await id(page, 'gait-select').locator('option').evaluateAll((os) => (os as HTMLOptionElement[]).find((o) => o.value.includes('cheetah-bound'))!.value);
      await id(page, 'gait-select').selectOption(gaitValue);
      await expect.poll(() => page.evaluate(() => JSON.stringify(window.windupApp!.doc().gait))).toBe(JSON.stringify(scene('cheetah', 'cheetah-bound').gait));
      const doc = await page.evaluate(() => window.windupApp!.doc()) as { creature: CreatureFile; gait: GaitFile };
      const model = compile(doc.creature), ctrl = compileGait(model, doc.gait);
      await id(page, 'export-tab').click();
      await expect.poll(() => id(page, 'export-scrub').getAttribute('max'), { timeout: 30_000 }).toBe('120');

      // Scrub to a stride, then loop one cycle, in place.
      await id(page, 'export-scrub').fill('57');
      await expect.poll(() => id(page, 'export-time').textContent()).toContain('frame 57 of 120');
      await id(page, 'export-in-place').check();
      await id(page, 'export-cycle').click();
      await expect.poll(() => id(page, 'export-cycle-status').getAttribute('data-found'), { timeout: 60_000 }).toBe('true');
      const d = await id(page, 'export-span').evaluate((e) => ({ ...(e as HTMLElement).dataset }));
      const loop = { from: Number(d.from), to: Number(d.to), frames: Number(d.frames) };
      expect(d.inPlace).toBe('true');
      expect(d.cycle).toBe('true');
      const table = removeTravel(sampleFrames(doc.creature, model, ctrl, { fps: 30, from: loop.from, to: loop.to }));
      expect(table.count).toBe(loop.frames);
      const core = (format: string, draw: DrawOptions, base?: string) => {
        const input: ExportInput = { creature: doc.creature, table, meta: {}, draw, loop: true };
        const f = EXPORT_FORMATS.get(format)!;
        return base !== undefined ? f.parts!(input, base) : f.encode(input);
      };

      // Lottie at the default picture: the core's bytes.
      await id(page, 'export-format').selectOption('lottie');
      await expect(id(page, 'export-picture').getAttribute('data-used')).resolves.toBe('true');
      const draw = { width: 640, height: 360, background: '#ffffff' };
      const [lottieDl] = await downloadsOf(page, 'export-download');
      expect(lottieDl.suggestedFilename()).toMatch(/^cheetah-.*-in-place\.json$/);
      const lottie = await text(lottieDl);
      expect(lottie).toBe(core('lottie', draw));
      console.log(`Lottie: ${(lottie.length / 1024).toFixed(1)} kB, ${loop.frames} frames in the table; status: ${await id(page, 'export-status').textContent()}`);

      // … and it plays in lottie-web: the loop's frames without the closing one, layers where the table says.
      const player = await ctx.browser().newPage();
      try {
        await player.setContent(`<!doctype html><body style="margin:0"><div id="c" style="width:${draw.width}px;height:${draw.height}px"></div></body>`);
        await player.addScriptTag({ path: LOTTIE_JS });
        const info = await player.evaluate((data) => {
          const w = window as unknown as { lottie: any; anim: any };
          w.anim = w.lottie.loadAnimation({ container: document.getElementById('c'), renderer: 'svg', loop: true, autoplay: true, animationData: JSON.parse(data) });
          return new Promise<{ frames: number; fr: number }>((done) => w.anim.addEventListener('DOMLoaded', () => done({ frames: w.anim.totalFrames, fr: w.anim.frameRate })));
        }, lottie);
        expect(info).toEqual({ frames: loop.frames - 1, fr: 30 });
        await player.waitForFunction(() => (window as unknown as { anim: any }).anim.currentFrame > 2, null, { timeout: 20_000 });
        for (const k of [0, 101, loop.frames - 2]) {
          const got = await player.evaluate(([k, nL, nJ]) => {
            const w = window as unknown as { anim: any };
            w.anim.goToAndStop(k, true);
            const m = (el: string) => { const t = (document.getElementById(el) as unknown as SVGGraphicsElement).getCTM()!; return [t.a, t.b, t.c, t.d, t.e, t.f]; };
            return { links: Array.from({ length: nL }, (_, i) => m(`windup-link-${i}`)), joints: Array.from({ length: nJ }, (_, j) => m(`windup-joint-${j}`)) };
          }, [k, table.linkNames.length, table.jointNames.length] as const);
          const want = expectedEnds(table, doc.creature, draw, k);
          let px = 0;
          want.links.forEach((l, i) => {
            const m = got.links[i] as M;
            px = Math.max(px, Math.hypot(...apply(m, 0, 0).map((v, c) => v - l.origin[c]) as [number, number]), Math.hypot(...apply(m, l.length, 0).map((v, c) => v - l.tip[c]) as [number, number]));
          });
          want.joints.forEach((j, i) => { px = Math.max(px, Math.hypot(...apply(got.joints[i] as M, 0, 0).map((v, c) => v - j[c]) as [number, number])); });
          console.log(`lottie-web frame ${k}: farthest link end or joint ${px.toFixed(3)} px from the table`);
          expect(px, `frame ${k}`).toBeLessThanOrEqual(1);
        }
      } finally {
        await player.close();
      }

      // BVH: a format that draws nothing greys the picture out and ignores it (a bad width is no error).
      await id(page, 'export-format').selectOption('bvh');
      await expect(id(page, 'export-picture').getAttribute('data-used')).resolves.toBe('false');
      await expect(id(page, 'export-picture').getAttribute('class')).resolves.toContain('unused');
      await id(page, 'export-width').fill('10');
      const bvh = await text((await downloadsOf(page, 'export-download'))[0]);
      expect(bvh).toBe(EXPORT_FORMATS.get('bvh')!.encode({ creature: doc.creature, table, meta: {}, draw }));
      const { skeleton, clip } = new BVHLoader().parse(bvh);
      const rootTrack = clip.tracks.find((t) => t.name.endsWith('.position'))!;
      expect(rootTrack.times).toHaveLength(loop.frames); // data files keep the closing frame
      const nL = table.linkNames.length, r = table.rootLink;
      for (const k of [0, 101, loop.frames - 1]) {
        expect(Math.abs(rootTrack.values[3 * k] - table.originX[k * nL + r])).toBeLessThan(1e-6);
        expect(Math.abs(rootTrack.values[3 * k + 1] - table.originY[k * nL + r])).toBeLessThan(1e-6);
      }
      console.log(`BVH: ${skeleton.bones.length} bones, ${rootTrack.times.length} frames, ${(bvh.length / 1024).toFixed(1)} kB`);

      // A drawn format refuses that width with the core's own message (checkDraw), naming the field.
      await id(page, 'export-format').selectOption('gif');
      await id(page, 'export-download').click();
      await expect.poll(() => id(page, 'export-status').textContent()).toBe('width: must be a whole number of pixels in [16, 4096] (got 10)');
      // An empty field and an fps of 0 are refused saying what is wanted (found walking the app:
      // "got NaN", and "[0, 1000]" for an fps that refuses 0).
      await id(page, 'export-width').fill('');
      await id(page, 'export-download').click();
      await expect.poll(() => id(page, 'export-status').textContent()).toBe('width: required, a whole number of pixels');
      await id(page, 'export-width').fill('10');

      // Sprites at 160 × 90, transparent: both parts, the atlas naming the PNG; the core's bytes.
      const small = { width: 160, height: 90 };
      await id(page, 'export-width').fill(String(small.width));
      await id(page, 'export-height').fill(String(small.height));
      await id(page, 'export-background').selectOption('transparent');
      await id(page, 'export-format').selectOption('sprites');
      const parts = await downloadsOf(page, 'export-download', 2);
      const names = parts.map((p) => p.suggestedFilename());
      expect(names[0]).toMatch(/\.png$/);
      const base = names[0].replace(/\.png$/, '');
      expect(names).toEqual([`${base}.png`, `${base}.json`]);
      const want = core('sprites', { ...small, background: null }, base) as { data: string | Uint8Array }[];
      expect(asBytes(await bytes(parts[0])).equals(asBytes(want[0].data))).toBe(true);
      const atlasText = await text(parts[1]);
      expect(atlasText).toBe(want[1].data);
      expect(JSON.parse(atlasText).meta.image).toBe(`${base}.png`);
      expect(await id(page, 'export-links').locator('a').evaluateAll((as) => as.map((a) => a.getAttribute('download')))).toEqual(names);

      // GIF at 160 × 90 on a colour: the core's bytes, encoded in the export worker, the page live.
      await id(page, 'export-background').selectOption('colour');
      await id(page, 'export-bg-colour').fill('#fdf3dc');
      await id(page, 'export-format').selectOption('gif');
      await watchMainThread(page);
      const gif = await bytes((await downloadsOf(page, 'export-download'))[0]);
      const perf = await readMainThread(page, `GIF export of ${loop.frames - 1} frames at 160 × 90`);
      expect(asBytes(gif).equals(asBytes(core('gif', { ...small, background: '#fdf3dc' }) as Uint8Array))).toBe(true);
      console.log(`GIF: ${(gif.length / 1024).toFixed(0)} kB; sprites: ${names.join(', ')}; status: ${await id(page, 'export-status').textContent()}`);
      expect(perf.longest).toBeLessThan(1000); // a loose regression bound on a shared machine (export-panel.test.ts)

      // A video refuses an odd size, naming the field.
      await id(page, 'export-width').fill('161');
      await id(page, 'export-format').selectOption('webm-vp9');
      await id(page, 'export-download').click();
      await expect.poll(() => id(page, 'export-status').textContent()).toBe('width: a video needs an even number of pixels (4:2:0 colour; got 161)');
      await id(page, 'export-width').fill('160');
      await id(page, 'export-format').selectOption('gif');
      await id(page, 'export-status').evaluate((e) => { e.textContent = ''; e.classList.remove('error'); });
      await id(page, 'export-picture').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'app-export-drawn.png' });
      // Last, as a new fps resamples the timeline: 0 is refused saying the range is open at 0.
      await id(page, 'export-fps').fill('0');
      await id(page, 'export-download').click();
      await expect.poll(() => id(page, 'export-status').textContent()).toBe('fps: frames / s: must be a number in (0, 1000] (got "0")');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 300_000);
});
