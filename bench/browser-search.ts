// Browser benchmark, run by hand: how smooth the page stays while the optimiser runs. Builds and
// serves the app as the browser tests do, opens it in Chromium, plays the live view, and for each
// scenario prints the frame rate, the 95th-percentile and worst gap between animation frames, and
// the main thread's long tasks (PerformanceObserver 'longtask', > 50 ms). Scenarios: idle (no
// search), a Luxo search with the default workers (cores − 1) and with one per core, and both
// again while two busy Node processes load the two cores. Figures only; nothing is asserted.
//   npx tsx bench/browser-search.ts [--trials 300] [--random 60] [--creature luxo]
import { spawn, type ChildProcess } from 'node:child_process';
import os from 'node:os';
import type { Page } from 'playwright-core';
import { launchBrowser } from '../tests/e2e/browser.ts';
import { serveApp } from '../tests/e2e/serve.ts';

const arg = (name: string, fallback: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : fallback;
};
const TRIALS = Number(arg('trials', '300'));
const RANDOM = Number(arg('random', '60'));
const CREATURE = arg('creature', 'luxo');
const IDLE_S = 6;
const SEARCH_LIMIT_S = 40;

// Installed before any page script: every gap between animation frames and every long task. A
// string, not a function: tsx would wrap inner functions in a helper the page does not have.
const PROBE = `(() => {
  const probe = { gaps: [], tasks: [], t0: performance.now() };
  window.probe = probe;
  new PerformanceObserver((l) => { for (const e of l.getEntries()) probe.tasks.push(e.duration); }).observe({ type: 'longtask' });
  let last = performance.now();
  const tick = (t) => { probe.gaps.push(t - last); last = t; requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
})();`;

interface Figures { scenario: string; seconds: number; meanFps: number; p95FrameGapMs: number; worstFrameGapMs: number; longTasks: number; longestTaskMs: number; status?: string }

async function reset(page: Page): Promise<void> {
  await page.evaluate(() => {
    const p = (window as unknown as { probe: { gaps: number[]; tasks: number[]; t0: number } }).probe;
    p.gaps.length = 0;
    p.tasks.length = 0;
    p.t0 = performance.now();
  });
}

async function read(page: Page, scenario: string): Promise<Figures> {
  const r = await page.evaluate(() => {
    const p = (window as unknown as { probe: { gaps: number[]; tasks: number[]; t0: number } }).probe;
    const secs = (performance.now() - p.t0) / 1000;
    const g = [...p.gaps].sort((a, b) => a - b);
    return { secs, frames: g.length, p95: g[Math.floor(0.95 * (g.length - 1))] ?? 0, worst: g[g.length - 1] ?? 0, tasks: [...p.tasks] };
  });
  const round = (x: number) => Math.round(x * 10) / 10;
  return { scenario, seconds: round(r.secs), meanFps: round(r.frames / r.secs), p95FrameGapMs: round(r.p95), worstFrameGapMs: round(r.worst),
    longTasks: r.tasks.length, longestTaskMs: round(Math.max(0, ...r.tasks)) };
}

async function search(page: Page, scenario: string, workers: number): Promise<Figures> {
  await page.locator('details summary').first().click();
  await page.locator('#opt-workers').fill(String(workers));
  await page.locator('details summary').first().click();
  await page.locator('#opt-random').fill(String(RANDOM));
  await page.locator('#opt-trials').fill(String(TRIALS));
  await page.getByTestId('optimise-start').click();
  await reset(page);
  await page.waitForFunction(() => /^(done|Stopped|Failed)/.test(document.querySelector('[data-testid="optimise-status"]')!.textContent ?? ''),
    null, { timeout: SEARCH_LIMIT_S * 1000 }).catch(() => page.getByTestId('optimise-stop').click());
  const f = await read(page, scenario);
  f.status = (await page.getByTestId('optimise-status').textContent()) ?? '';
  return f;
}

/** Two busy processes, one per core, that end themselves after `seconds` (and are killed by pid). */
function load(seconds: number): ChildProcess[] {
  return [0, 1].map(() => spawn(process.execPath, ['-e', `const end = Date.now() + ${seconds * 1000}; let x = 0; while (Date.now() < end) x += Math.sqrt(x + 1);`], { stdio: 'ignore' }));
}

async function main(): Promise<void> {
  const served = await serveApp();
  const browser = await launchBrowser();
  const out: Figures[] = [];
  let busy: ChildProcess[] = [];
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    await context.addInitScript({ content: PROBE });
    const page = await context.newPage();
    await page.goto(served.url);
    await page.waitForFunction(() => !!window.windupApp && /^-?\d/.test(document.querySelector('[data-testid="score"]')?.textContent ?? ''));
    if (CREATURE !== 'luxo') await page.getByTestId('creature-select').selectOption({ label: CREATURE });
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    const defaults = Number(await page.locator('#opt-workers').inputValue());
    await page.locator('#play').click();

    await reset(page);
    await page.waitForTimeout(IDLE_S * 1000);
    out.push(await read(page, 'idle, live view playing'));
    out.push(await search(page, `search, ${defaults} worker(s) (default)`, defaults));
    out.push(await search(page, `search, ${cores} workers (one per core)`, cores));

    busy = load(2 * SEARCH_LIMIT_S + IDLE_S + 10);
    await reset(page);
    await page.waitForTimeout(IDLE_S * 1000);
    out.push(await read(page, 'idle under load (2 busy processes)'));
    out.push(await search(page, `search under load, ${defaults} worker(s) (default)`, defaults));
    out.push(await search(page, `search under load, ${cores} workers`, cores));
    console.log(JSON.stringify({ creature: CREATURE, random: RANDOM, trials: TRIALS, cores, hostCores: os.cpus().length, loadAverage: os.loadavg().map((x) => Math.round(x * 100) / 100), results: out }, null, 2));
  } finally {
    for (const p of busy) if (p.pid && p.exitCode === null) process.kill(p.pid);
    await browser.close();
    await served.close();
  }
}

main().catch((e) => { console.error(e); process.exit(1); });
