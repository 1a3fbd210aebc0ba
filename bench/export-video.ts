// Browser benchmark, run by hand: how fast the Export panel encodes video at an exact frame rate,
// against real time (the target: ≥ 4×). Builds and serves the app as the browser tests do,
// loads the cheetah, and for each codec this Chromium can encode exports the whole 4-s trial at
// 30 fps (121 frames) at 640×360 and 1280×720 through the panel itself, then prints frames,
// seconds, × real time, kB and the main thread's longest task (PerformanceObserver 'longtask'),
// with the longest over 5 idle seconds first as the baseline, and the machine's load average.
// Figures only; nothing is asserted.   npx tsx bench/export-video.ts [--codecs webm-vp9,webm-vp8]
import type { Page } from 'playwright-core';
import { launchBrowser } from '../tests/e2e/browser.ts';
import { serveApp } from '../tests/e2e/serve.ts';

const arg = (name: string, fallback: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : fallback;
};
const CODECS = arg('codecs', 'webm-vp9,webm-vp8,mp4-avc,webm-av1').split(',');
const SIZES: [number, number][] = [[640, 360], [1280, 720]];
const IDLE_MS = 5000;
// A string, not a function: tsx would wrap inner functions in a helper the page does not have.
const PROBE = `(() => { window.longTasks = []; new PerformanceObserver((l) => { for (const e of l.getEntries()) window.longTasks.push(e.duration); }).observe({ type: 'longtask' }); })()`;

async function exportOnce(page: Page, codec: string, w: number, h: number) {
  await page.getByTestId('export-width').fill(String(w));
  await page.getByTestId('export-width').dispatchEvent('change');
  await page.getByTestId('export-height').fill(String(h));
  await page.getByTestId('export-height').dispatchEvent('change');
  await page.getByTestId('export-format').selectOption(codec);
  await page.evaluate(() => { (window as unknown as { longTasks: number[] }).longTasks = []; });
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 300_000 }), page.getByTestId('export-download').click()]);
  const size = (await (await import('node:fs/promises')).stat((await d.path())!)).size;
  const v = JSON.parse((await page.getByTestId('export-panel').getAttribute('data-last-video'))!);
  const longest = await page.evaluate(() => Math.max(0, ...(window as unknown as { longTasks: number[] }).longTasks));
  return { codec, size: `${w}x${h}`, frames: v.frames, fps: v.fps, seconds: +v.seconds.toFixed(3), realTime: +v.realTime.toFixed(2), kB: Math.round(size / 1024), longestTaskMs: Math.round(longest) };
}

const served = await serveApp();
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.addInitScript(PROBE);
  await page.goto(served.url);
  await page.waitForFunction(() => !!window.windupApp);
  await page.getByTestId('creature-select').selectOption({ label: 'cheetah' });
  await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'cheetah');
  await page.getByTestId('export-tab').click();
  await page.waitForFunction(() => document.querySelector<HTMLInputElement>('[data-testid=export-scrub]')?.max === '120');
  // The baseline: the page's longest task over a few idle seconds (panel open, nothing running).
  await page.evaluate(() => { (window as unknown as { longTasks: number[] }).longTasks = []; });
  await page.waitForTimeout(IDLE_MS);
  const idleLongestTaskMs = Math.round(await page.evaluate(() => Math.max(0, ...(window as unknown as { longTasks: number[] }).longTasks)));
  const rows = [];
  for (const codec of CODECS) {
    const off = await page.locator(`[data-testid=export-format] option[value="${codec}"]`).evaluate((o) => (o as HTMLOptionElement).disabled);
    if (off) { rows.push({ codec, available: false }); continue; }
    for (const [w, h] of SIZES) rows.push(await exportOnce(page, codec, w, h));
  }
  console.log(JSON.stringify({ chromium: browser.version(), cores: (await import('node:os')).cpus().length, load: (await import('node:os')).loadavg().map((l) => +l.toFixed(1)), idleLongestTaskMs, rows }, null, 2));
} finally {
  await browser.close();
  await served.close();
}
