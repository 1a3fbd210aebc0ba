// The toys of issue 10 item 2 in the app: each is in the header's creature menu (built from
// public/creatures/index.json), loads with its shipped gait and no error, is drawn whole inside the
// view, and moves when played. A screenshot of each, a second into its gait, goes to
// docs/screenshots/app-<toy>.png with WINDUP_SCREENSHOTS=1.
import { stat } from 'node:fs/promises';
import { describe, expect, it } from 'vitest';
import { allErrors, distance, openApp, SCREENSHOTS, stats, untilSimTime } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();
const TOYS = ['inchworm', 'pogo', 'biped', 'trotter', 'snake'];

describe('the new toys in the app', () => {
  it('each loads from the creature menu, is drawn whole and moves when played', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const labels = await page.getByTestId('creature-select').locator('option').allTextContents();
      for (const toy of TOYS) expect(labels).toContain(toy);
      for (const toy of TOYS) {
        await page.getByTestId('creature-select').selectOption({ label: toy });
        await page.waitForFunction((t) => window.windupApp!.doc().creature.name.toLowerCase() === t, toy);
        expect(await allErrors(page)).toBe(''); // none at the top nor beside the Creature menu
        const s = await stats(page);
        expect(s.link + s.fragile, toy).toBeGreaterThan(100);
        const box = s.box!;
        expect(box.left, toy).toBeGreaterThan(0);
        expect(box.right, toy).toBeLessThan(s.width);
        expect(box.top, toy).toBeGreaterThan(0);
        expect(box.bottom, toy).toBeLessThan(s.height);
        await page.getByTestId('play').click();
        await untilSimTime(page, 1);
        await page.getByTestId('play').click();
        expect(Math.abs(Number(await distance(page))), toy).toBeGreaterThan(0.005); // m: it moved
        const file = `${SCREENSHOTS}app-${toy}.png`;
        await page.screenshot({ path: file });
        expect((await stat(file)).size).toBeGreaterThan(5_000);
      }
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 180_000);
});
