// Errors of the header's Creature and Gait menus (issue 10 item 5): a shipped file that does not
// parse is named beside the menu that asked for it (not in the box at the top), the document and
// the menu stay on what is loaded, and the × dismisses the message.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { allErrors, openApp, SCREENSHOTS, waitForError } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

/** The message beside a menu: right after the menu, in the header, hanging under it (the header keeps its height). */
const besideMenu = (page: Page, menu: string) => page.evaluate((id) => {
  const near = document.querySelector('[data-testid="error-near"]');
  const menu = document.getElementById(id)!, m = menu.getBoundingClientRect(), n = near?.getBoundingClientRect();
  return { text: near?.textContent ?? '', after: near?.previousElementSibling === menu, inHeader: !!near?.closest('header'),
    under: !!n && n.top >= m.bottom && Math.abs(n.left - m.left) < 120, headerHeight: document.querySelector('header')!.getBoundingClientRect().height };
}, menu);

describe('header menu errors', () => {
  it('shows a creature or gait that fails to load beside its menu, keeps what is loaded, and dismisses it', async () => {
    const app = await openApp(env.browser(), env.url());
    const { page } = app;
    try {
      const loaded = await page.evaluate(() => JSON.stringify(window.windupApp!.doc()));
      const headerHeight = await page.evaluate(() => document.querySelector('header')!.getBoundingClientRect().height);
      // The trotter's file arrives broken (a 200 with no creature in it: no console error of a failed request).
      await page.route('**/creatures/trotter.json', (r) => r.fulfill({ status: 200, contentType: 'application/json', body: '{"name": "trotter"}' }));
      await page.getByTestId('creature-select').selectOption({ label: 'trotter' });
      await waitForError(page, /creatures\/trotter\.json/);
      let near = await besideMenu(page, 'creature-select');
      console.log(`beside the Creature menu: ${near.text.replace(/\s+/g, ' ')}`);
      expect(near).toMatchObject({ after: true, inHeader: true, under: true, headerHeight });
      expect(near.text).toMatch(/^×creature:/);
      expect(await page.getByTestId('errors').textContent()).toBe(''); // not in the box at the top
      expect(await page.evaluate(() => JSON.stringify(window.windupApp!.doc()))).toBe(loaded);
      expect(await page.locator('#creature-select option:checked').textContent()).toBe('luxo'); // the menu shows what is loaded
      await page.screenshot({ path: `${SCREENSHOTS}menu-error-creature.png` });
      // A click on the message's text does not open the menu; its × dismisses it.
      await page.getByTestId('error-near').locator('span').click();
      expect(await page.evaluate(() => document.activeElement?.id)).not.toBe('creature-select');
      await page.getByRole('button', { name: 'Dismiss the creature message' }).click();
      expect(await allErrors(page)).toBe('');

      // A shipped gait that does not parse: beside the Gait menu, which goes back to the loaded gait.
      await page.route('**/gaits/luxo-synth.json', (r) => r.fulfill({ status: 200, contentType: 'application/json', body: '{"poses": 3}' }));
      await page.waitForFunction(() => (document.getElementById('gait-select') as HTMLSelectElement).value !== ''); // the shipped gaits are recognised
      const gait = await page.getByTestId('gait-select').inputValue();
      await page.getByTestId('gait-select').selectOption('luxo-synth.json');
      await waitForError(page, /gaits\/luxo-synth\.json/);
      near = await besideMenu(page, 'gait-select');
      console.log(`beside the Gait menu: ${near.text.replace(/\s+/g, ' ')}`);
      expect(near).toMatchObject({ after: true, inHeader: true, under: true, headerHeight });
      expect(near.text).toMatch(/^×gait:/);
      expect(await page.getByTestId('errors').textContent()).toBe('');
      expect(await page.getByTestId('gait-select').inputValue()).toBe(gait);
      expect(await page.evaluate(() => JSON.stringify(window.windupApp!.doc()))).toBe(loaded);
      await page.getByRole('button', { name: 'Dismiss the gait message' }).click();
      expect(await allErrors(page)).toBe('');

      // A good load after a failed one clears its message.
      await page.getByTestId('gait-select').selectOption('luxo-synth.json');
      await waitForError(page, /gaits\/luxo-synth\.json/);
      await page.unroute('**/gaits/luxo-synth.json');
      await page.getByTestId('gait-select').selectOption('luxo-bifurcation.json');
      await page.waitForFunction(() => !document.querySelector('[data-testid="error-near"]'));
      expect(await allErrors(page)).toBe('');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);
});
