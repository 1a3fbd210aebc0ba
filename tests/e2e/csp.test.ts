// The production build under its Content-Security-Policy (issue 9): built with the project's own
// settings (no override, so the source-map default is what is tested), served by `vite preview`
// with its headers. The app is driven through everything that loads code, workers, images or
// files, and must cause no CSP violation, no console error and no request to another origin; an
// injected inline script, event handler and eval are refused, which shows the policy is real.
import { mkdtemp, readdir, readFile, rm } from 'node:fs/promises';
import type { AddressInfo } from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { BrowserContext, Download, Page } from 'playwright-core';
import { build, preview, resolveConfig, type PreviewServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CSP, cspText } from '../../vite.config.ts';
import { launchBrowser } from './browser.ts';
import { installHelpers, openApp, untilSimTime, type App } from './helpers.ts';

const root = fileURLToPath(new URL('../..', import.meta.url));
let outDir = '';
let server: PreviewServer | undefined;
let url = '';
let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;

beforeAll(async () => {
  outDir = await mkdtemp(path.join(os.tmpdir(), 'windup-csp-'));
  const nodeEnv = process.env.NODE_ENV; // Vitest's NODE_ENV=test would give a development bundle
  process.env.NODE_ENV = 'production';
  try {
    await build({ root, mode: 'production', logLevel: 'error', build: { outDir, emptyOutDir: true, reportCompressedSize: false } });
  } finally {
    if (nodeEnv === undefined) delete process.env.NODE_ENV;
    else process.env.NODE_ENV = nodeEnv;
  }
  server = await preview({ root, mode: 'production', logLevel: 'error', build: { outDir }, preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false } });
  url = `http://127.0.0.1:${(server.httpServer.address() as AddressInfo).port}/`;
  browser = await launchBrowser();
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
  if (outDir) await rm(outDir, { recursive: true, force: true });
}, 60_000);

async function files(dir: string): Promise<string[]> {
  return (await readdir(dir, { recursive: true, withFileTypes: true })).filter((e) => e.isFile()).map((e) => path.join(e.parentPath, e.name));
}

interface Watched { app: App; violations(): Promise<string[]>; foreign: string[]; requests: string[]; workers: { url: string; closed: boolean }[] }

/** A fresh context that records CSP violations in the page and every request the page or its workers make. */
async function watchedContext(): Promise<{ context: BrowserContext; foreign: string[]; requests: string[] }> {
  const context = await browser!.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, acceptDownloads: true });
  await context.addInitScript(installHelpers);
  await context.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __csp: string[] }).__csp = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile}:${e.lineNumber}`));
  });
  const foreign: string[] = [], requests: string[] = [];
  const origin = new URL(url).origin;
  context.on('request', (r) => {
    requests.push(r.url());
    const u = new URL(r.url());
    if (u.origin !== origin && u.protocol !== 'data:' && u.protocol !== 'blob:') foreign.push(r.url());
  });
  return { context, foreign, requests };
}

async function openWatched(pathAndHash = ''): Promise<Watched> {
  const { context, foreign, requests } = await watchedContext();
  const workers: Watched['workers'] = [];
  context.on('page', (page) => page.on('worker', (wk) => {
    const seen = { url: wk.url(), closed: false };
    workers.push(seen);
    wk.on('close', () => (seen.closed = true));
    wk.on('console', (m) => m.type() === 'error' && app.problems.push(`worker console.error: ${m.text()} (${seen.url})`));
  }));
  const app = await openApp(browser!, url, { context, path: pathAndHash });
  const close = app.close;
  app.close = async () => { await close(); await context.close(); };
  return { app, foreign, requests, workers, violations: () => app.page.evaluate(() => (window as unknown as { __csp: string[] }).__csp) };
}

const download = async (page: Page, click: () => Promise<void>): Promise<Buffer> => {
  const [d] = await Promise.all([page.waitForEvent('download'), click()]) as [Download, void];
  return readFile((await d.path())!);
};
const PNG = [0x89, 0x50, 0x4e, 0x47];

describe('the production build', () => {
  it('has no source maps unless asked (WINDUP_SOURCEMAP=1), and declares the policy in the page', async () => {
    const all = await files(outDir);
    expect(all.filter((f) => f.endsWith('.map'))).toEqual([]);
    for (const f of all.filter((f) => /\.(js|css)$/.test(f))) expect(await readFile(f, 'utf8')).not.toMatch(/sourceMappingURL/);
    expect(all.filter((f) => f.endsWith('.js')).length).toBeGreaterThanOrEqual(5); // the app and its four workers
    const html = await readFile(path.join(outDir, 'index.html'), 'utf8');
    expect(html).toContain(`<meta http-equiv="Content-Security-Policy" content="${cspText(CSP, true)}" />`);
    expect(html).not.toMatch(/<script(?![^>]*\ssrc=)[^>]*>/); // every script is a file
    const resolved = async () => (await resolveConfig({ root, logLevel: 'error' }, 'build', 'production')).build.sourcemap;
    expect(await resolved()).toBe(false);
    process.env.WINDUP_SOURCEMAP = '1';
    try {
      expect(await resolved()).toBe(true);
    } finally {
      delete process.env.WINDUP_SOURCEMAP;
    }
  });

  it('vite preview sends the policy (with frame-ancestors) and cross-origin isolation on every response', async () => {
    const policy = cspText(CSP);
    expect(policy).toContain("frame-ancestors 'none'");
    const worker = (await files(path.join(outDir, 'assets'))).find((f) => /eval\.worker/.test(f))!;
    for (const p of ['', 'creatures/index.json', `assets/${path.basename(worker)}`]) {
      const r = await fetch(url + p);
      expect(r.status).toBe(200);
      expect(r.headers.get('content-security-policy')).toBe(policy);
      expect(r.headers.get('x-content-type-options')).toBe('nosniff');
      // Cross-origin isolation, for the shared cancel flag of the search's workers (src/search/protocol.ts).
      expect(r.headers.get('cross-origin-opener-policy')).toBe('same-origin');
      expect(r.headers.get('cross-origin-embedder-policy')).toBe('require-corp');
    }
  });
});

describe('the app under its CSP', () => {
  it('loads, plays, optimises in workers, analyses, imports, shares and exports with no violation, error or foreign request', async () => {
    const w = await openWatched();
    const { page } = w.app;
    try {
      await page.getByTestId('play').click();
      await untilSimTime(page, 0.5);
      await page.getByTestId('play').click();

      // An optimisation in two Web Workers, stopped part-way; its chart exported as PNG (an SVG blob drawn into an <img>).
      await page.getByText('Search space, trial, optimiser settings and workers').click();
      await page.locator('#opt-workers').fill('2');
      await page.locator('#opt-random').fill('8');
      await page.locator('#opt-trials').fill('100000');
      await page.getByTestId('optimise-start').click();
      await page.waitForFunction(() => Number(document.querySelector('[data-testid="score-chart"]')?.getAttribute('data-points')) >= 8, null, { timeout: 60_000 });
      await page.getByTestId('optimise-stop').click();
      await page.waitForFunction(() => /^Stopped/.test(document.querySelector('[data-testid="optimise-status"]')!.textContent ?? ''));
      expect([...(await download(page, () => page.getByRole('button', { name: 'Chart PNG' }).click())).subarray(0, 4)]).toEqual(PNG);

      // A sweep in analysis workers and the phase view (its own worker).
      await page.getByRole('tab', { name: 'Analysis' }).click();
      await page.locator('#an-tab-sweep').click();
      await page.locator('#sweep-param').selectOption('joints.A1.actuator.kp');
      await page.locator('#sweep-steps').fill('2');
      await page.locator('#sweep-duration').fill('0.5');
      await page.getByTestId('sweep-run').click();
      await page.waitForFunction(() => (document.querySelector('[data-testid="sweep-status"]')!.textContent ?? '').startsWith('done'), null, { timeout: 60_000 });
      // The pools' workers (the search's and the sweep's) ran under the policy too, and every one
      // was closed with its pool.
      const pooled = w.workers.filter((x) => /(eval|analysis)\.worker\.web/.test(x.url));
      expect(pooled.filter((x) => /eval\.worker/.test(x.url)).length).toBeGreaterThanOrEqual(2);
      expect(pooled.filter((x) => /analysis\.worker/.test(x.url)).length).toBeGreaterThanOrEqual(1);
      await expect.poll(() => pooled.filter((x) => !x.closed).length, { timeout: 10_000 }).toBe(0);
      await page.locator('#an-tab-phase').click();
      await page.waitForFunction(() => /period|no period|failed/.test(document.querySelector('[data-testid="period-result"]')!.textContent ?? ''), null, { timeout: 60_000 });

      // Import a gait file.
      await page.getByRole('tab', { name: 'Creature' }).click();
      await page.locator('#import-file').setInputFiles('public/gaits/luxo-bifurcation.json');
      await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A1 === 112);

      // The share link, the PNG snapshot and a short WebM recording.
      await page.getByRole('tab', { name: 'Files & sharing' }).click();
      await page.waitForFunction(() => /#w1\./.test(document.querySelector('[data-testid="share-link"]')!.getAttribute('href') ?? ''));
      const href = (await page.getByTestId('share-link').getAttribute('href'))!;
      expect([...(await download(page, () => page.getByRole('button', { name: 'Snapshot PNG' }).click())).subarray(0, 4)]).toEqual(PNG);
      await page.getByTestId('play').click(); // a canvas stream only has frames while the picture changes
      await page.getByTestId('record').click();
      await page.waitForTimeout(1000);
      const webm = await download(page, () => page.getByTestId('record').click());
      await page.getByTestId('play').click();
      expect([...webm.subarray(0, 4)]).toEqual([0x1a, 0x45, 0xdf, 0xa3]); // EBML, the WebM container

      expect(await w.violations()).toEqual([]);
      expect(w.app.problems).toEqual([]);
      expect(w.foreign).toEqual([]);
      console.log(`under the CSP: ${w.requests.length} requests, all to ${new URL(url).origin}; ${w.workers.length} Web Workers started, `
        + `the ${pooled.length} of the search and the sweep all closed; still running: `
        + `${w.workers.filter((x) => !x.closed).map((x) => path.basename(x.url)).join(', ')}; 0 violations`);

      // The share link opens in a fresh page under the same policy.
      const other = await openWatched(new URL(href).hash);
      try {
        expect((await other.app.page.evaluate(() => window.windupApp!.doc().gait.poses[0].A1))).toBe(112);
        expect(await other.violations()).toEqual([]);
        expect(other.app.problems).toEqual([]);
        expect(other.foreign).toEqual([]);
      } finally {
        await other.app.close();
      }
    } finally {
      await w.app.close();
    }
  }, 240_000);

  it('refuses injected inline script, inline event handlers, eval and framing', async () => {
    const w = await openWatched();
    const { page } = w.app;
    try {
      const ran = await page.evaluate(async () => {
        const flags = window as unknown as Record<string, unknown>;
        const s = document.createElement('script');
        s.textContent = 'window.__inlineRan = true';
        document.body.append(s);
        const img = document.createElement('img');
        img.setAttribute('onerror', 'window.__handlerRan = true');
        img.src = '/no-such-image.png';
        document.body.append(img);
        // Later, from a timer: code evaluated by the test driver itself is exempt from the policy.
        const tried = await new Promise<{ evalRan: unknown; fnRan: unknown }>((resolve) => setTimeout(() => {
          const out: { evalRan: unknown; fnRan: unknown } = { evalRan: null, fnRan: null };
          try { out.evalRan = (0, eval)('"eval ran"'); } catch (e) { out.evalRan = (e as Error).name; }
          try { out.fnRan = new Function('return "Function ran"')(); } catch (e) { out.fnRan = (e as Error).name; }
          resolve(out);
        }, 0));
        await new Promise((r) => setTimeout(r, 500));
        return { inline: flags.__inlineRan ?? false, handler: flags.__handlerRan ?? false, ...tried };
      });
      expect(ran).toEqual({ inline: false, handler: false, evalRan: 'EvalError', fnRan: 'EvalError' });
      const v = await w.violations();
      expect(v.some((x) => x.startsWith('script-src-elem blocked inline'))).toBe(true);
      expect(v.some((x) => x.startsWith('script-src-attr blocked inline'))).toBe(true);
      expect(v.some((x) => x.startsWith('script-src blocked eval'))).toBe(true);
      console.log(`violations seen for the injected code:\n  ${v.join('\n  ')}`);

      // frame-ancestors 'none': a page that frames the app gets nothing.
      const framer = await w.app.context.newPage();
      await framer.goto(url + 'creatures/index.json');
      const framed = await framer.evaluate((u) => new Promise<string>((resolve) => {
        const f = document.createElement('iframe');
        f.src = u;
        f.onload = () => { try { resolve(f.contentDocument?.querySelector('#play') ? 'loaded' : 'blocked'); } catch { resolve('blocked'); } };
        document.body.append(f);
      }), url);
      expect(framed).toBe('blocked');
      await framer.close();
    } finally {
      await w.app.close();
    }
  }, 90_000);
});
