// Browser tests of the app shell: the production build, served by `vite preview`, driven in the
// system's headless Chromium. They wait on conditions in the page (simulated time, pixels) rather
// than on fixed sleeps, so that they hold on a slow shared machine.
import { mkdir, stat } from 'node:fs/promises';
import { describe, expect, it } from 'vitest';
import { distance, frames, openApp as open, pressed, SCREENSHOTS, simTime, stats, untilSimTime, WAIT, type E2EWindow } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const openApp = () => open(env.browser(), env.url());

describe('app shell in Chromium', () => {
  it('loads without errors and draws the creature, whole and at a readable size', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      await frames(page, 5);
      expect(await page.getByTestId('creature-select').locator('option').allTextContents()).toContain('luxo');
      expect(await page.getByTestId('play').textContent()).toBe('Play');
      expect(await distance(page)).toBe('0.000');
      expect(Number(await page.getByTestId('score').textContent())).toBeGreaterThan(0.05); // the shipped hop moves forward
      expect(await page.getByTestId('errors').textContent()).toBe('');
      await expect(page.getByRole('alert').isHidden()).resolves.toBe(true);

      const s = await stats(page);
      // Luxo: a blue base and lower arm, an orange (fragile) upper arm; not just background.
      expect(s.link).toBeGreaterThan(500);
      expect(s.fragile).toBeGreaterThan(200);
      // Fully in view, away from the edges, and not a speck.
      const box = s.box!;
      expect(box).not.toBeNull();
      expect(box.left).toBeGreaterThan(10);
      expect(box.top).toBeGreaterThan(10);
      expect(box.right).toBeLessThan(s.width - 10);
      expect(box.bottom).toBeLessThan(s.height - 10);
      expect(box.bottom - box.top).toBeGreaterThan(0.2 * s.height);
      // The whole app fits a 1280 × 800 laptop screen without scrolling.
      expect(await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.scrollHeight])).toEqual([1280, 800]);
      // First paint of a local build (DESIGN §7 target: under 1 s; asserted loosely, the machine is shared).
      const fcp = await page.evaluate(() => performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN);
      console.log(`first contentful paint: ${fcp.toFixed(0)} ms`);
      expect(fcp).toBeLessThan(3000);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('play advances the simulation: the distance changes and the picture moves', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      const before = await distance(page);
      expect(await simTime(page)).toBe(0);
      await page.evaluate(() => (window as unknown as E2EWindow).__e2e.keep());

      await page.getByTestId('play').click();
      expect(await pressed(page)).toBe('true');
      expect(await page.getByTestId('play').textContent()).toBe('Pause');
      await untilSimTime(page, 1.5);

      const after = await distance(page);
      expect(after).not.toBe(before);
      expect(Number(after)).not.toBeNaN();
      const changed = await page.evaluate(() => (window as unknown as E2EWindow).__e2e.changed());
      expect(changed).toBeGreaterThan(100);
      const s = await stats(page);
      expect(s.link + s.fragile).toBeGreaterThan(500); // still drawn, not blown away
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('keeps the hopping creature whole in view while it plays', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      await page.getByTestId('play').click();
      // Watch every frame for 3 s of simulated time (several hops) and keep the extremes.
      const seen = await page.evaluate(() => new Promise<{ top: number; left: number; right: number; width: number; frames: number; lost: number }>((resolve) => {
        const e2e = (window as unknown as E2EWindow).__e2e;
        const out = { top: Infinity, left: Infinity, right: -Infinity, width: 0, frames: 0, lost: 0 };
        const tick = () => {
          const s = e2e.stats();
          out.width = s.width;
          out.frames++;
          if (!s.box || s.link + s.fragile < 500) out.lost++;
          else {
            out.top = Math.min(out.top, s.box.top);
            out.left = Math.min(out.left, s.box.left);
            out.right = Math.max(out.right, s.box.right);
          }
          if (Number(document.getElementById('time')!.textContent) >= 3) resolve(out);
          else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }));
      expect(seen.lost).toBe(0);
      // The stretched pose at the top of a hop must keep some headroom (the rounded end of the
      // upper arm is the highest point); the camera follows sideways.
      expect(seen.top).toBeGreaterThanOrEqual(20);
      expect(seen.left).toBeGreaterThan(0);
      expect(seen.right).toBeLessThan(seen.width - 1);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('step advances one frame; the speed slider slows the simulation down', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      await page.locator('#step').click();
      expect(await simTime(page)).toBe(0.02); // 1/60 s
      await page.locator('#speed').fill('0.1');
      expect(await page.locator('#speed-out').textContent()).toBe('0.1×');
      await page.locator('#restart').click();
      await page.getByTestId('play').click();
      const t0 = Date.now();
      await untilSimTime(page, 0.1);
      expect(Date.now() - t0).toBeGreaterThan(800); // 0.1 s of simulated time takes 1 s at 0.1×
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('the gait menu loads a shipped gait of the current creature, undoably', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      const options = await page.getByTestId('gait-select').locator('option').allTextContents();
      expect(options).toEqual(['shipped gaits…', 'luxo-hop', 'luxo-synth', 'luxo-bifurcation']);
      await page.getByTestId('gait-select').selectOption('luxo-bifurcation.json');
      await page.waitForFunction(() => (window as any).windupApp.doc().gait.poses[0].A1 === 112);
      const gait = await page.evaluate(() => (window as any).windupApp.doc().gait);
      expect(gait.poses).toEqual([{ A1: 112, A2: -101 }, { A1: 126, A2: -148 }, { A1: 113, A2: -75 }]);
      await page.keyboard.press('Control+z');
      await page.waitForFunction(() => (window as any).windupApp.doc().gait.poses[0].A1 === 110);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('the space key toggles play, also right after the play button was clicked', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      expect(await page.evaluate(() => document.activeElement === document.body)).toBe(true);

      await page.keyboard.press('Space');
      expect(await pressed(page)).toBe('true');
      await untilSimTime(page, 0.2);

      await page.keyboard.press('Space');
      expect(await pressed(page)).toBe('false');
      expect(await page.getByTestId('play').textContent()).toBe('Play');
      const frozen = await simTime(page);
      await page.evaluate(() => (window as unknown as E2EWindow).__e2e.keep());
      await frames(page, 15);
      expect(await simTime(page)).toBe(frozen);
      expect(await page.evaluate(() => (window as unknown as E2EWindow).__e2e.changed())).toBe(0);

      await page.keyboard.press('Space');
      expect(await pressed(page)).toBe('true');
      await untilSimTime(page, frozen + 0.2);

      // With the focus on the play button, space must toggle once, not once as a key and once
      // more as a click on the focused button.
      await page.getByTestId('play').click(); // pause, focus stays on the button
      expect(await pressed(page)).toBe('false');
      await page.keyboard.press('Space');
      await frames(page, 3);
      expect(await pressed(page)).toBe('true');
      await page.keyboard.press('Space');
      await frames(page, 3);
      expect(await pressed(page)).toBe('false');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('screenshots: Luxo at rest (t = 0) and mid-hop, the bounder with strobe and forces', async () => {
    const app = await openApp();
    try {
      const { page } = app;
      await mkdir(SCREENSHOTS, { recursive: true });
      await frames(page, 5);
      expect(await simTime(page)).toBe(0);
      const restBottom = (await stats(page)).box!.bottom; // the base plate resting on the ground
      const rest = SCREENSHOTS + 'app-luxo.png';
      await page.screenshot({ path: rest, fullPage: true });

      // Play until Luxo is clearly in the air (no contact touching the ground and its lowest
      // pixel 20 px above where it rested), then pause in that very frame so the screenshot shows
      // the flight phase of a hop.
      await page.getByTestId('play').click();
      await page.waitForFunction((restY) => {
        if (Number(document.getElementById('time')!.textContent) < 0.3) return false;
        const s = (window as unknown as E2EWindow).__e2e.stats();
        if (s.contactOn > 0 || s.contactOff === 0 || !s.box || s.box.bottom > restY - 20) return false;
        document.querySelector<HTMLButtonElement>('[data-testid="play"]')!.click();
        return true;
      }, restBottom, { polling: 'raf', timeout: WAIT });
      expect(await pressed(page)).toBe('false');
      const s = await stats(page);
      expect(s.contactOn).toBe(0);
      expect(s.box!.bottom).toBeLessThanOrEqual(restBottom - 20);
      expect(s.link + s.fragile).toBeGreaterThan(500);
      const hop = SCREENSHOTS + 'app-luxo-playing.png';
      await page.screenshot({ path: hop, fullPage: true });

      // The bounder, a second into its shipped gait, with the strobe (a copy every 100 ms, as in
      // the paper's Figs. 9 and 10) and the ground forces on.
      await page.getByTestId('creature-select').selectOption({ label: 'bounder' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'bounder');
      await page.locator('#strobe').check();
      await page.locator('#forces').check();
      await page.getByTestId('play').click();
      await untilSimTime(page, 1);
      await page.getByTestId('play').click();
      expect((await stats(page)).link + (await stats(page)).fragile).toBeGreaterThan(300);
      const bounder = SCREENSHOTS + 'app-bounder.png';
      await page.screenshot({ path: bounder, fullPage: true });

      for (const file of [rest, hop, bounder]) expect((await stat(file)).size).toBeGreaterThan(5_000);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);
});

describe('search workers in Chromium', () => {
  it('Web Workers give bit-identical scores to worker_threads and the in-thread evaluator', async () => {
    const { readFileSync } = await import('node:fs');
    const { compile } = await import('../../src/sim/index.ts');
    const { evaluateThreeWays } = await import('./three-evaluators.ts');
    const { makeSpace, randomPoint } = await import('../../src/search/space.ts');
    const { stream } = await import('../../src/search/rng.ts');
    const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
    const job = { creature, space: { nState: 3, interpolation: 'hold' as const, duration: 0.12, timing: 'fixed' as const },
      trial: { duration: 1, metric: 'distance' as const, fallGuard: false } };
    const space = makeSpace(compile(creature), job.space);
    const points = Array.from({ length: 6 }, (_, i) => Array.from(randomPoint(space, stream(4, 'random', i))));
    const { inline, threads, web, pageErrors } = await evaluateThreeWays(env.browser(), env.url(), job, points);
    expect(pageErrors).toEqual([]);
    expect(web.map((r) => r.score)).toEqual(inline.map((r) => r.score));
    expect(threads.map((r) => r.score)).toEqual(inline.map((r) => r.score));
    expect(web.map((r) => r.effort)).toEqual(inline.map((r) => r.effort));
  }, 60_000);
});
