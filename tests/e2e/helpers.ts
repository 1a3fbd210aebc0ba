// Shared helpers of the browser tests: pixel statistics of the live view installed in the page
// before any script runs, and opening the app in a fresh browser context (its own storage).
import { mkdirSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser, BrowserContext, Page } from 'playwright-core';

/**
 * Where the tests save their screenshots: docs/screenshots/ when WINDUP_SCREENSHOTS=1 (to refresh
 * the committed ones), else a temporary folder, so that an ordinary test run leaves the tree clean.
 */
export const SCREENSHOTS = process.env.WINDUP_SCREENSHOTS === '1'
  ? fileURLToPath(new URL('../../docs/screenshots/', import.meta.url))
  : path.join(os.tmpdir(), 'windup-screenshots') + path.sep;
mkdirSync(SCREENSHOTS, { recursive: true });
export const WAIT = 30_000; // longest wait on any one condition in the page

/** Pixel statistics of the `view` canvas, computed in the page by the helper installed below. */
export interface CanvasStats {
  width: number;
  height: number;
  link: number; // pixels exactly the link colour #3f6fb5
  fragile: number; // … the fragile-link colour #d9822b
  contactOn: number; // … a touching contact #c0392b
  contactOff: number; // … a free contact #7f8c8d
  /** Bounding box of the creature's link pixels (both colours), or null when there are none. */
  box: { left: number; top: number; right: number; bottom: number } | null;
}
export interface E2E {
  stats(): CanvasStats;
  /** Keeps a copy of the canvas pixels for `changed`. */
  keep(): void;
  /** How many pixels differ from the kept copy. */
  changed(): number;
  /** Resolves after n animation frames. */
  frames(n: number): Promise<void>;
  /** ms: the longest animation-frame callback since the last reset (the app's per-frame work). */
  rafMax: number;
  rafTimes: number[]; // ms, every animation-frame callback since the last reset
}
export type E2EWindow = Window & { __e2e: E2E };

// Installed before any page script runs; must be self-contained (it is serialised into the page).
export function installHelpers(): void {
  let kept: Uint8ClampedArray | null = null;
  const pixels = () => {
    const c = document.querySelector<HTMLCanvasElement>('[data-testid="view"]')!;
    return { c, d: c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data };
  };
  const e2e: E2E = {
    stats() {
      const { c, d } = pixels();
      const s: CanvasStats = { width: c.width, height: c.height, link: 0, fragile: 0, contactOn: 0, contactOff: 0, box: null };
      let left = Infinity, top = Infinity, right = -Infinity, bottom = -Infinity;
      for (let i = 0; i < d.length; i += 4) {
        const rgb = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
        let body = false;
        if (rgb === 0x3f6fb5) { s.link++; body = true; }
        else if (rgb === 0xd9822b) { s.fragile++; body = true; }
        else if (rgb === 0xc0392b) s.contactOn++;
        else if (rgb === 0x7f8c8d) s.contactOff++;
        if (body) {
          const p = i / 4, x = p % c.width, y = (p - x) / c.width;
          left = Math.min(left, x); right = Math.max(right, x);
          top = Math.min(top, y); bottom = Math.max(bottom, y);
        }
      }
      if (right >= left) s.box = { left, top, right, bottom };
      return s;
    },
    keep() {
      kept = pixels().d.slice();
    },
    changed() {
      const { d } = pixels();
      if (!kept || kept.length !== d.length) return d.length / 4;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (d[i] !== kept[i] || d[i + 1] !== kept[i + 1] || d[i + 2] !== kept[i + 2] || d[i + 3] !== kept[i + 3]) n++;
      }
      return n;
    },
    rafMax: 0,
    rafTimes: [],
    frames(n) {
      return new Promise((resolve) => {
        const tick = () => (--n <= 0 ? resolve() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      });
    },
  };
  // Time every animation-frame callback: the app's own main-thread work per frame.
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((t) => {
    const start = performance.now();
    try {
      cb(t);
    } finally {
      const took = performance.now() - start;
      e2e.rafMax = Math.max(e2e.rafMax, took);
      e2e.rafTimes.push(took);
    }
  });
  (window as unknown as E2EWindow).__e2e = e2e;
}

export interface App {
  page: Page;
  /** Console errors and uncaught page errors seen so far. */
  problems: string[];
  close(): Promise<void>;
  context: BrowserContext;
}

export interface OpenOptions {
  /** Path and fragment after the app's base URL. */
  path?: string;
  /** Reuse a context (its storage): for reloads and new tabs. */
  context?: BrowserContext;
  /** Wait for a clean start (no errors shown); default true. */
  clean?: boolean;
}

/** Opens the app and waits until the first creature is loaded and drawn. */
export async function openApp(browser: Browser, url: string, options: OpenOptions = {}): Promise<App> {
  const own = !options.context;
  const context: BrowserContext = options.context ?? await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  if (own) await context.addInitScript(installHelpers);
  const page = await context.newPage();
  page.setDefaultTimeout(WAIT);
  const problems: string[] = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() !== 'error') return;
    // index.html declares no icon, so Chromium's automatic /favicon.ico request 404s; that is the
    // browser's doing, not the app's. Anything else counts.
    if (m.location().url.endsWith('/favicon.ico')) return;
    problems.push(`console.error: ${m.text()} (${m.location().url})`);
  });
  await page.goto(url + (options.path ?? ''));
  const clean = options.clean ?? true;
  await page.waitForFunction((clean) => {
    const select = document.querySelector<HTMLSelectElement>('[data-testid="creature-select"]');
    const errors = document.querySelector('[data-testid="errors"]');
    return !!select && select.options.length > 0 && (!clean || (errors?.textContent ?? '') === '')
      && (window as unknown as E2EWindow).__e2e.stats().link > 0 && !!window.windupApp
      && /^-?\d/.test(document.querySelector('[data-testid="score"]')?.textContent ?? '');
  }, clean, { timeout: WAIT }).catch(async (e) => {
    const errors = await page.locator('[data-testid="errors"]').textContent().catch(() => null);
    throw new Error(`app did not become ready: ${e}\nerrors box: ${errors}\nproblems: ${problems.join('\n')}`);
  });
  return { page, problems, context, close: () => (own ? context.close() : page.close()) };
}

export const stats = (page: Page) => page.evaluate(() => (window as unknown as E2EWindow).__e2e.stats());
export const frames = (page: Page, n: number) => page.evaluate((k) => (window as unknown as E2EWindow).__e2e.frames(k), n);
export const simTime = async (page: Page) => Number(await page.locator('#time').textContent());
/** The live distance read-out (m). */
export const distance = (page: Page) => page.locator('[data-testid="distance"]').textContent();
/** The current gait's 4-s trial score (m), once computed. */
export async function score(page: Page): Promise<string> {
  await page.waitForFunction(() => /^-?\d|failed/.test(document.querySelector('[data-testid="score"]')!.textContent ?? ''));
  return (await page.locator('[data-testid="score"]').textContent())!;
}
/** Waits until the 4-s score differs from `old` (and is computed). */
export async function scoreChangedFrom(page: Page, old: string): Promise<string> {
  await page.waitForFunction((o) => {
    const t = document.querySelector('[data-testid="score"]')!.textContent ?? '';
    return t !== o && /^-?\d|failed/.test(t);
  }, old);
  return score(page);
}

export const pressed = (page: Page) => page.getByTestId('play').getAttribute('aria-pressed');

/** Waits until the simulated time shown has reached `t` seconds. */
export function untilSimTime(page: Page, t: number): Promise<unknown> {
  return page.waitForFunction((min) => Number(document.getElementById('time')!.textContent) >= min, t, { timeout: WAIT });
}

/** Starts watching the main thread: gaps between animation frames, long tasks, frame-callback times. */
export async function watchMainThread(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { gaps: number[]; longTasks: number[] };
    w.gaps = [];
    w.longTasks = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) w.longTasks.push(e.duration); }).observe({ type: 'longtask' });
    let last = performance.now();
    const tick = (t: number) => { w.gaps.push(t - last); last = t; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
    const e2e = (window as unknown as E2EWindow).__e2e;
    e2e.rafMax = 0;
    e2e.rafTimes = [];
  });
}

export interface MainThread { frames: number; maxGap: number; longest: number; longTasks: number; raf: number; raf95: number }

/** What watchMainThread saw, logged (the figures are the point; the bounds below only catch regressions). */
export async function readMainThread(page: Page, during: string): Promise<MainThread> {
  const perf = await page.evaluate(() => {
    const w = window as unknown as { gaps: number[]; longTasks: number[] };
    const e2e = (window as unknown as E2EWindow).__e2e;
    const sorted = [...e2e.rafTimes].sort((a, b) => a - b);
    return { frames: w.gaps.length, maxGap: Math.max(...w.gaps.slice(1)), longest: Math.max(0, ...w.longTasks), longTasks: w.longTasks.length,
      raf: e2e.rafMax, raf95: sorted[Math.floor(0.95 * (sorted.length - 1))] ?? 0 };
  });
  console.log(`main thread during ${during}: ${perf.frames} frames, longest frame gap ${perf.maxGap.toFixed(1)} ms, `
    + `animation-frame callbacks: 95th percentile ${perf.raf95.toFixed(1)} ms, longest ${perf.raf.toFixed(1)} ms; `
    + `${perf.longTasks} long tasks (> 50 ms), longest ${perf.longest.toFixed(0)} ms`);
  return perf;
}

/**
 * The page stays smooth. Timing targets are measured, not unit-tested, on a shared 2-core machine
 * (one stray 53 ms frame was seen in CI while two workers used both cores), so these are
 * regression bounds: the app's own work per frame under 50 ms for 95 % of frames and under 150 ms
 * for every one, and no freeze: no frame gap over 1.5 s. The gap between frames is the OS's
 * scheduling as much as ours: with the machine's load average at 10–25, gaps of 317–867 ms were
 * seen while the app's own frame work stayed under 40 ms, so a tighter gap bound failed on load,
 * not on the app. The frame-rate figures themselves are bench/browser-search.ts's (docs/benchmarks.md).
 */
export function expectSmooth(perf: MainThread, expect: (v: number) => { toBeLessThan(n: number): void; toBeGreaterThan(n: number): void }): void {
  expect(perf.raf95).toBeLessThan(50);
  expect(perf.raf).toBeLessThan(150);
  expect(perf.frames).toBeGreaterThan(10);
  expect(perf.maxGap).toBeLessThan(1500);
}

/** Every error message shown: the box at the top and those beside the control that caused them. */
export async function allErrors(page: Page): Promise<string> {
  return page.evaluate(() => [...document.querySelectorAll('[data-testid="errors"], [data-testid="error-near"]')].map((e) => e.textContent ?? '').join('\n'));
}

/** Waits until some error message (top box or beside its cause) matches `re`. */
export async function waitForError(page: Page, re: RegExp): Promise<void> {
  await page.waitForFunction(([src, flags]) => new RegExp(src, flags).test(
    [...document.querySelectorAll('[data-testid="errors"], [data-testid="error-near"]')].map((e) => e.textContent ?? '').join('\n')), [re.source, re.flags], { timeout: WAIT });
}

/** Sets the Optimise form's budget: random gaits, modes kept, modify-and-test trials. */
export async function searchBudget(page: Page, b: { random: number; keep: number; trials: number }): Promise<void> {
  await page.locator('#opt-random').fill(String(b.random));
  await page.locator('#opt-keep').fill(String(b.keep));
  await page.locator('#opt-trials').fill(String(b.trials));
}
