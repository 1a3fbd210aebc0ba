// The Export panel in Chromium on the cheetah: scrub, step, mark in/out, loop one cycle, preview it;
// the CSV equals the core's framesCsv for the same span byte for byte; the video, read back by
// mediabunny's demuxer, has exactly the loop's frames at the chosen fps; the strobe SVG equals the
// core's, and its PNG (decoded by the browser's own PNG decoder) shows the k copies.
import { readFile, writeFile } from 'node:fs/promises';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import type { Download, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { sampleFrames } from '../../src/export/frames.ts';
import { framesCsv } from '../../src/export/keyframes.ts';
import { strobeSpan, strobeSvg } from '../../src/export/strobe.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { compile, compileGait } from '../../src/sim/index.ts';
import { openApp, readMainThread, SCREENSHOTS, watchMainThread } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const ctx = useServedApp();
const id = (page: Page, t: string) => page.getByTestId(t);
const text = async (d: Download) => (await readFile((await d.path())!)).toString('utf8');
const bytes = async (d: Download) => new Uint8Array(await readFile((await d.path())!));
async function downloadOf(page: Page, testid: string): Promise<Download> {
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 120_000 }), id(page, testid).click()]);
  return d;
}
const spanOf = async (page: Page) => {
  const d = await id(page, 'export-span').evaluate((e) => ({ ...(e as HTMLElement).dataset }));
  return { from: Number(d.from), to: Number(d.to), fps: Number(d.fps), frames: Number(d.frames) };
};
const viewPixels = (page: Page) => id(page, 'export-view').evaluate((c) => {
  const cv = c as HTMLCanvasElement;
  return Array.from(cv.getContext('2d')!.getImageData(0, 0, cv.width, cv.height).data.filter((_, i) => i % 4 === 0));
});
const differ = (a: number[], b: number[]) => a.reduce((n, v, i) => n + (v !== b[i] ? 1 : 0), 0);

/** The columns of a PNG (decoded in the page by Chromium) that hold anything but the white
 *  background above the ground band (the strobe's ground line is at 88 % of the height). */
async function creatureColumns(page: Page, png: Uint8Array): Promise<{ width: number; height: number; cols: boolean[]; opaque: number }> {
  return page.evaluate(async (b64) => {
    const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([data], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height), g = c.getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    const px = g.getImageData(0, 0, bmp.width, bmp.height).data;
    const cols = new Array<boolean>(bmp.width).fill(false);
    let opaque = 0;
    const sky = Math.floor(bmp.height * 0.88) - 3;
    for (let i = 0; i < px.length; i += 4) {
      if (px[i + 3] > 0) opaque++;
      const away = 3 * 255 - px[i] - px[i + 1] - px[i + 2];
      if (i / 4 < sky * bmp.width && away > 60) cols[(i / 4) % bmp.width] = true;
    }
    return { width: bmp.width, height: bmp.height, cols, opaque };
  }, Buffer.from(png).toString('base64'));
}

/** Column ranges of each copy in the strobe SVG, merged where copies overlap. */
function svgGroups(svg: string): [number, number][] {
  const ranges = [...svg.matchAll(/<g class="copy"[^>]*>([\s\S]*?)<\/g>/g)].map((m) => {
    const xs = [...m[1].matchAll(/ (?:x1|x2|cx)="([-0-9.]+)"|(-?[0-9.]+),-?[0-9.]+/g)].map((x) => Number(x[1] ?? x[2]));
    return [Math.min(...xs), Math.max(...xs)] as [number, number];
  }).sort((a, b) => a[0] - b[0]);
  const merged: [number, number][] = [];
  for (const r of ranges) {
    const last = merged[merged.length - 1];
    if (last && r[0] <= last[1] + 8) last[1] = Math.max(last[1], r[1]);
    else merged.push([...r]);
  }
  return merged;
}

describe('Export panel', () => {
  it('cheetah: scrub, mark, loop a cycle, CSV = core, video frame count, strobe SVG and PNG', async () => {
    const app = await openApp(ctx.browser(), ctx.url());
    const { page } = app;
    try {
      await id(page, 'creature-select').selectOption({ label: 'cheetah' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'cheetah');
      const doc = await page.evaluate(() => window.windupApp!.doc()) as { creature: CreatureFile; gait: GaitFile };
      const model = compile(doc.creature), ctrl = compileGait(model, doc.gait);
      await id(page, 'export-tab').click();
      await expect.poll(() => id(page, 'export-scrub').getAttribute('max'), { timeout: 30_000 }).toBe('120'); // 4 s at 30 fps
      await expect(id(page, 'export-panel').isVisible()).resolves.toBe(true);

      // Scrub: drag to frame 60, step with → and the buttons; the preview draws each frame.
      await id(page, 'export-scrub').fill('60');
      await expect.poll(() => id(page, 'export-time').textContent()).toContain('frame 60 of 120');
      const at60 = await viewPixels(page);
      await id(page, 'export-scrub').focus();
      await page.keyboard.press('ArrowRight');
      await expect.poll(() => id(page, 'export-time').textContent()).toContain('frame 61 of 120');
      expect(differ(at60, await viewPixels(page))).toBeGreaterThan(50);
      await id(page, 'export-prev').click();
      await expect.poll(() => id(page, 'export-time').textContent()).toContain('frame 60 of 120');
      expect(differ(at60, await viewPixels(page))).toBe(0); // the same frame draws the same pixels
      await id(page, 'export-view').focus();
      await page.keyboard.press('ArrowLeft');
      await expect.poll(() => id(page, 'export-time').textContent()).toContain('frame 59 of 120');

      // Mark in at frame 30, out at frame 75: the span 1 … 2.5 s.
      await id(page, 'export-scrub').fill('30');
      await id(page, 'export-mark-in').click();
      await id(page, 'export-scrub').fill('75');
      await id(page, 'export-mark-out').click();
      const span = await spanOf(page);
      expect(span).toEqual({ from: 1, to: 2.5, fps: 30, frames: 46 });

      // CSV of the span: the core's bytes.
      await id(page, 'export-format').selectOption('csv');
      const csv = await text(await downloadOf(page, 'export-download'));
      expect(csv).toBe(framesCsv(sampleFrames(doc.creature, model, ctrl, { fps: 30, from: span.from, to: span.to })));
      expect(csv.trimEnd().split('\n')).toHaveLength(47);

      // Loop one cycle: the steady cycle, its loop error shown; the preview loops it.
      await id(page, 'export-cycle').click();
      await expect.poll(() => id(page, 'export-cycle-status').getAttribute('data-found'), { timeout: 60_000 }).toBe('true');
      const loop = await spanOf(page);
      const status = (await id(page, 'export-cycle-status').textContent())!;
      console.log(`cheetah cycle: ${status}`);
      expect(status).toMatch(/^Loop: \d+ control cycles/);
      expect(Number(await id(page, 'export-cycle-status').getAttribute('data-loop-mm'))).toBeLessThan(1);
      expect(Number(await id(page, 'export-scrub').getAttribute('max')) / 30).toBeGreaterThanOrEqual(loop.to - 1e-9);
      await id(page, 'export-play-loop').click();
      const seen = new Set<string>();
      await expect.poll(async () => { seen.add((await id(page, 'export-view').getAttribute('data-loop-frame')) ?? ''); return seen.size; }).toBeGreaterThan(3);
      await id(page, 'export-play-loop').click();
      await page.screenshot({ path: SCREENSHOTS + 'app-export-panel.png' });

      // Video of the loop: exactly its frames (the last, the first again, left out) at 30 fps.
      const formats = await id(page, 'export-format').locator('option').evaluateAll((os) => os.map((o) => ({ v: (o as HTMLOptionElement).value, off: (o as HTMLOptionElement).disabled, t: o.textContent })));
      console.log(`video formats: ${formats.filter((f) => f.v.includes('-')).map((f) => `${f.v}${f.off ? ' (unavailable)' : ''}`).join(', ')}`);
      const vp9 = formats.find((f) => f.v === 'webm-vp9')!;
      expect(vp9.off).toBe(false);
      for (const format of ['webm-vp9', 'mp4-avc']) {
        if (formats.find((f) => f.v === format)!.off) { console.log(`${format}: not available in this Chromium`); continue; }
        await id(page, 'export-format').selectOption(format);
        await watchMainThread(page);
        const video = await bytes(await downloadOf(page, 'export-download'));
        const perf = await readMainThread(page, `${format} export of ${loop.frames - 1} frames`);
        const speed = JSON.parse((await id(page, 'export-panel').getAttribute('data-last-video'))!);
        console.log(`${format}: ${speed.frames} frames in ${speed.seconds.toFixed(2)} s, ${speed.realTime.toFixed(1)}× real time, ${(video.length / 1024).toFixed(0)} kB`);
        const input = new Input({ source: new BufferSource(video), formats: ALL_FORMATS });
        const track = (await input.getPrimaryVideoTrack())!;
        let packets = 0;
        for await (const p of new EncodedPacketSink(track).packets()) { void p; packets++; }
        expect(packets).toBe(loop.frames - 1);
        expect(Math.abs(await input.computeDuration() - (loop.frames - 1) / 30)).toBeLessThan(2e-3);
        expect(await track.getDisplayWidth()).toBe(640);
        // Encoding runs in the video worker: the page stays live. A loose regression bound (on this
        // shared 2-core machine a descheduled page thread shows long tasks of ~150 ms doing nothing).
        expect(perf.longest).toBeLessThan(1000);
      }

      // Cancel mid-video: the work stops, nothing is downloaded.
      let downloads = 0;
      page.on('download', () => downloads++);
      await id(page, 'export-format').selectOption('webm-vp9');
      await id(page, 'export-download').click();
      await expect.poll(() => id(page, 'export-status').textContent()).toMatch(/^Encoding frame/);
      await id(page, 'export-cancel').click();
      await expect.poll(() => id(page, 'export-status').textContent()).toBe('Cancelled.');
      await page.waitForTimeout(500);
      expect(downloads).toBe(0);
      await expect(id(page, 'export-cancel').isDisabled()).resolves.toBe(true);

      // Strobe: 6 copies 1 s apart from the loop's start; the SVG is the core's, the PNG shows 6 copies.
      await id(page, 'export-strobe-count').fill('6');
      await id(page, 'export-strobe-interval').fill('1');
      const svg = await text(await downloadOf(page, 'export-strobe-svg'));
      const coreTable = sampleFrames(doc.creature, model, ctrl, strobeSpan(loop.from, { count: 6, interval: 1 }));
      expect(svg).toBe(strobeSvg(doc.creature, coreTable, { width: 640, height: 360, background: '#ffffff' }));
      const groups = svgGroups(svg);
      expect(groups).toHaveLength(6); // the copies stand apart at this interval
      const pngDl = await downloadOf(page, 'export-strobe-png');
      const png = await bytes(pngDl);
      expect([...png.slice(1, 4)].map((c) => String.fromCharCode(c)).join('')).toBe('PNG');
      const cols = await creatureColumns(page, png);
      expect([cols.width, cols.height]).toEqual([640, 360]);
      if (process.env.WINDUP_SCREENSHOTS === '1') await writeFile(SCREENSHOTS + 'export-strobe-cheetah.png', png);
      expect(cols.opaque).toBe(640 * 360); // a white background, not a blank transparent picture
      // Runs of covered columns (gaps under 8 px closed, as for the SVG's groups): one per copy.
      let runs = 0, gap = Infinity;
      cols.cols.forEach((on) => { if (on) { if (gap > 8) runs++; gap = 0; } else gap++; });
      expect(runs).toBe(6);
      for (const [a, b] of groups) expect(cols.cols.slice(Math.floor(a), Math.ceil(b) + 1).some(Boolean)).toBe(true);
      await id(page, 'export-strobe-preview').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'app-export-strobe.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 300_000);

  it('a chaotic gait: "Loop one cycle" says there is no seamless cycle and keeps the marked span', async () => {
    const app = await openApp(ctx.browser(), ctx.url());
    const { page } = app;
    try {
      await id(page, 'creature-select').selectOption({ label: 'bounder' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'bounder');
      const value = await id(page, 'gait-select').locator('option').evaluateAll((os) => (os as HTMLOptionElement[]).find((o) => o.value.includes('bounder-chaotic'))!.value);
      await id(page, 'gait-select').selectOption(value);
      await page.waitForFunction(() => window.windupApp!.store.canUndo);
      await id(page, 'export-tab').click();
      await expect.poll(() => id(page, 'export-scrub').getAttribute('max'), { timeout: 30_000 }).toBe('120');
      const before = await spanOf(page);
      await id(page, 'export-cycle').click();
      await expect.poll(() => id(page, 'export-cycle-status').getAttribute('data-found'), { timeout: 120_000 }).toBe('false');
      expect(await id(page, 'export-cycle-status').textContent()).toMatch(/^No seamless cycle: no period found .*Exporting the marked span instead\.$/);
      expect(await spanOf(page)).toEqual(before);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 300_000);
});
