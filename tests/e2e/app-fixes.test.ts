// Browser regression tests of the app walk of 2026-12-15, bugs 7, 8, 11, 12 and 13: Space on a
// focused button or checkbox; a cancelled sweep keeps and draws its rows; errors can be dismissed
// and a bad link is removed from the address; the gait format message; the Gait menu names the
// loaded gait and marks it modified.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { allErrors, openApp, pressed, SCREENSHOTS, waitForError } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const errorsText = allErrors;
const gaitShown = (page: Page) => page.locator('#gait-select option:checked').textContent();

describe('app fixes in Chromium', () => {
  it('Space presses a focused button and ticks a focused checkbox instead of toggling play (bug 7)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.getByRole('button', { name: 'Add a state after the selected one' }).focus();
      await page.keyboard.press('Space');
      await page.waitForFunction(() => document.querySelectorAll('[data-testid="pose-state"]').length === 4);
      expect(await pressed(page)).toBe('false');
      await page.locator('#strobe').focus();
      await page.keyboard.press('Space');
      expect(await page.locator('#strobe').isChecked()).toBe(true);
      expect(await pressed(page)).toBe('false');
      await page.locator('#strobe').blur();
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await page.keyboard.press('Space'); // elsewhere it still plays
      expect(await pressed(page)).toBe('true');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('a cancelled sweep keeps and draws the rows it finished (bug 8)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.getByRole('tab', { name: 'Analysis' }).click();
      await page.locator('#an-tab-sweep').click();
      await page.locator('#sweep-param').selectOption('joints.A1.actuator.kp');
      await page.locator('#sweep-from').fill('5');
      await page.locator('#sweep-to').fill('30');
      await page.locator('#sweep-steps').fill('200');
      await page.locator('#sweep-duration').fill('60'); // long enough that Cancel comes well before the end
      await page.getByTestId('sweep-run').click();
      await page.waitForFunction(() => /^([4-9]|\d\d+) \//.test(document.querySelector('[data-testid="sweep-status"]')!.textContent ?? ''));
      await page.getByTestId('sweep-cancel').click();
      await page.waitForFunction(() => /^Cancelled/.test(document.querySelector('[data-testid="sweep-status"]')!.textContent ?? ''))
        .catch(async (e) => { throw new Error(`${e}; status: ${await page.getByTestId('sweep-status').textContent()}`); });
      const run = (await page.evaluate(() => window.windupAnalysis!.sweep))!;
      const kept = run.result!.rows.length;
      expect(kept).toBeGreaterThanOrEqual(3);
      expect(kept).toBeLessThan(200);
      expect(await page.getByTestId('sweep-status').textContent()).toContain(`${kept} of 200`);
      const chart = await page.getByTestId('chart-sweep').evaluate((e) => e.outerHTML);
      expect(chart).not.toContain('Running…');
      expect(chart).toContain('>speed<');
      await page.getByTestId('chart-sweep').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'sweep-cancelled.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);

  it('a bad share link is reported once: dismissable, and removed from the address (bug 11)', async () => {
    const app = await openApp(env.browser(), env.url(), { path: '#w1.AAAA', clean: false });
    try {
      const { page } = app;
      await page.waitForFunction(() => /share link/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
      expect(new URL(page.url()).hash).toBe('');
      await page.getByRole('button', { name: /Dismiss/ }).first().click();
      expect(await errorsText(page)).toBe('');
      await page.reload();
      await page.waitForFunction(() => !!window.windupApp);
      expect(await errorsText(page)).toBe('');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('a gait file of another format version names the gait format (bug 12)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.getByRole('tab', { name: 'Creature' }).click();
      const gait = { ...(await page.evaluate(() => window.windupApp!.doc().gait)), format: 'windup-gait/9' };
      await page.getByTestId('import-file').setInputFiles({ name: 'future.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(gait)) });
      await waitForError(page, /future\.json/);
      const text = await errorsText(page);
      expect(text).toContain('windup-gait/1');
      expect(text).not.toContain('windup-creature/1');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('the Gait menu names the loaded gait and marks it modified (bug 13)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.waitForFunction(() => document.querySelector('#gait-select option:checked')?.textContent === 'luxo-hop');
      await page.locator('#joint-A2').fill('-90');
      await page.locator('#joint-A2').press('Enter');
      await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A2 === -90);
      expect(await gaitShown(page)).toMatch(/luxo-hop.*modified/);
      await page.locator('#undo').click();
      await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A2 === -60);
      expect(await gaitShown(page)).toBe('luxo-hop');
      await page.locator('#gait-select').selectOption('luxo-synth.json');
      await page.waitForFunction(() => document.querySelector('#gait-select option:checked')?.textContent === 'luxo-synth');
      await page.screenshot({ path: SCREENSHOTS + 'gait-menu.png', clip: { x: 0, y: 0, width: 900, height: 60 } });
      // After a reload the autosaved gait is recognised again.
      await page.reload();
      await page.waitForFunction(() => document.querySelector('#gait-select option:checked')?.textContent === 'luxo-synth');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);
});
