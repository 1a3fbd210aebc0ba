// Browser tests of event transitions in the pose-graph editor (issue 8 item 3) and of the editor's
// number fields (app walk 2026-12-15, bugs 4–6): the built app in Chromium.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openApp, SCREENSHOTS, score, scoreChangedFrom } from './helpers.ts';
import { useServedApp } from './served-app.ts';
import { scoreGait } from '../../src/ui/score/trial-score.ts';

const env = useServedApp();

const doc = (page: Page) => page.evaluate(() => window.windupApp!.doc());
const message = (page: Page) => page.getByTestId('editor-message').textContent();

describe('event transitions in the editor', () => {
  it('a state set to end on a touchdown is drawn on the ring, changes the score, undoes, and survives a share link', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const s0 = await score(page);
      await page.getByTestId('pose-state').nth(1).click();
      await page.locator('#state-duration').fill('300');
      await page.locator('#state-duration').press('Enter');
      const s1 = await scoreChangedFrom(page, s0);
      await page.locator('#state-end').selectOption('touchdown|base|0');
      const s2 = await scoreChangedFrom(page, s1);
      const d = await doc(page);
      expect(d.gait.format).toBe('windup-gait/2');
      expect(d.gait.events).toEqual([null, { on: 'touchdown', link: 'base', contact: 0 }, null]);
      // Drawn: the arc of state 2 in the event style with its label; the others timed.
      const arcs = page.getByTestId('pose-arc');
      expect(await arcs.evaluateAll((els) => els.map((e) => e.getAttribute('data-event')))).toEqual(['timed', 'touchdown|base|0', 'timed']);
      const arc = arcs.nth(1);
      expect(await arc.locator('path').getAttribute('stroke-dasharray')).toBeTruthy();
      expect(await arc.locator('text').textContent()).toBe('↓base#0≤300 ms');
      expect(await arc.locator('title').textContent()).toBe('State 2 ends on touchdown of base contact 0, or after 300 ms');
      expect(await page.locator('label:has(#state-duration) span').textContent()).toBe('Timeout (ms)');
      // The app's score (in its Web Worker) is the Node simulator's for the same document.
      expect(Number(s2)).not.toBe(Number(s1));
      expect(s2).toBe(scoreGait(d.creature, d.gait).distance.toFixed(3));
      await page.locator('.pose-editor').screenshot({ path: SCREENSHOTS + 'app-events.png' });

      // The share link carries the event; a fresh context opens the same document and score.
      await page.waitForFunction(() => /#w1\./.test(document.querySelector('[data-testid="share-link"]')!.getAttribute('href') ?? ''));
      await page.waitForTimeout(300); // the link follows the last edit
      const href = (await page.getByTestId('share-link').getAttribute('href'))!;
      const other = await openApp(env.browser(), '', { path: href });
      try {
        expect(await doc(other.page)).toEqual(await doc(page));
        expect(await score(other.page)).toBe(s2);
        expect(await other.page.getByTestId('pose-arc').nth(1).getAttribute('data-event')).toBe('touchdown|base|0');
        expect(other.problems).toEqual([]);
      } finally {
        await other.close();
      }

      // Undo goes back to the timed /1 gait and its score.
      await page.locator('#state-end').focus();
      await page.keyboard.press('Control+z');
      expect((await doc(page)).gait).not.toHaveProperty('events');
      expect((await doc(page)).gait.format).toBe('windup-gait/1');
      expect(await scoreChangedFrom(page, s2)).toBe(s1);
      expect(await arcs.nth(1).getAttribute('data-event')).toBe('timed');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  });
});

describe('editor number fields (bugs 4, 5, 6)', () => {
  it('an out-of-range angle is clamped and the field and slider show the clamped value', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const field = page.getByLabel('A2 angle in degrees');
      await field.fill('-500');
      await field.press('Enter');
      await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A2 === -150);
      expect(await field.inputValue()).toBe('-150');
      expect(await page.locator('#joint-A2').inputValue()).toBe('-150');
      expect(await message(page)).toContain('A2 set to -150° (its range is -150…-60°)');
      await page.locator('#state-end').focus(); // after the field loses focus too
      expect(await field.inputValue()).toBe('-150');
      expect(await page.locator('#joint-A2').inputValue()).toBe('-150');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it('an empty angle field is refused: the value comes back with a short message, nothing is set', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const before = await doc(page);
      const field = page.getByLabel('A2 angle in degrees');
      await field.fill('');
      await field.press('Enter');
      await page.waitForFunction(() => /enter a number/.test(document.querySelector('[data-testid="editor-message"]')!.textContent ?? ''));
      expect(await message(page)).toBe('A2: enter a number of degrees; kept -60.');
      expect(await field.inputValue()).toBe('-60');
      expect(await doc(page)).toEqual(before);
      expect(await page.evaluate(() => window.windupApp!.store.canUndo)).toBe(false);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  });

  it('durations have a floor of max(1 ms, 10 steps) and a ceiling of 10 s; the fields show what was applied', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const dur = page.locator('#state-duration'), period = page.locator('#period');
      const set = async (loc: typeof dur, v: string) => { await loc.fill(v); await loc.press('Enter'); };
      await set(dur, '0');
      expect((await doc(page)).gait.durations[0]).toBe(0.001); // Luxo: dt 0.1 ms, so the floor is 1 ms
      expect(await dur.inputValue()).toBe('1');
      expect(await message(page)).toContain('allowed 1…10000 ms');
      await set(dur, '100000');
      expect((await doc(page)).gait.durations[0]).toBe(10);
      expect(await dur.inputValue()).toBe('10000');
      await set(dur, '');
      expect((await doc(page)).gait.durations[0]).toBe(10);
      expect(await dur.inputValue()).toBe('10000');
      expect(await message(page)).toBe('Duration: enter a number of milliseconds; kept 10000.');
      await set(dur, '120');
      expect((await doc(page)).gait.durations).toEqual([0.12, 0.12, 0.12]);
      expect(await message(page)).toBe('');
      await set(period, '1'); // three states of at least 1 ms each
      expect((await doc(page)).gait.durations).toEqual([0.001, 0.001, 0.001]);
      expect(await period.inputValue()).toBe('3');
      expect(await page.getByTestId('pose-arc').nth(0).locator('text').textContent()).toBe('1 ms');
      await page.locator('.pose-editor').screenshot({ path: SCREENSHOTS + 'app-editor-limits.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  });
});
