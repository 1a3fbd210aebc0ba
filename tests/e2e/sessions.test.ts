// Browser tests of the autosave's sessions (issue 9): two tabs of one browser never overwrite each
// other; a share link opens over the saved session as one undoable step, a bad one changes nothing
// stored; an entry that cannot be restored is kept aside, offered as a download, and survives edits.
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { allErrors, installHelpers, openApp, SCREENSHOTS, waitForError } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const doc = (page: Page) => page.evaluate(() => window.windupApp!.doc());
/** Every autosave entry in localStorage: key → text. */
const stored = (page: Page) => page.evaluate(() => Object.fromEntries(Object.entries(localStorage).filter(([k]) => k.startsWith('windup.session.'))));
/** The saved sessions' first-pose A2, by key (entries that are not JSON sessions are left out). */
async function savedA2(page: Page): Promise<Record<string, number>> {
  const out: Record<string, number> = {};
  for (const [k, v] of Object.entries(await stored(page))) {
    try { out[k] = JSON.parse(v).state.gait.poses[0].A2; } catch { /* kept aside */ }
  }
  return out;
}
/** Sets A2 of the first pose in the editor and waits until the autosave holds it. */
async function setA2(page: Page, deg: number): Promise<void> {
  await page.locator('#joint-A2').fill(String(deg));
  await page.locator('#joint-A2').press('Enter');
  await page.waitForFunction((d) => window.windupApp!.doc().gait.poses[0].A2 === d, deg);
  await page.waitForFunction((d) => Object.entries(localStorage).some(([k, v]) => {
    if (!k.startsWith('windup.session.v2.')) return false;
    try { return JSON.parse(v).state.gait.poses[0].A2 === d; } catch { return false; }
  }), deg);
}
const sessionItems = (page: Page) => page.getByTestId('sessions-list').locator('li.session');

describe('autosave sessions in Chromium', () => {
  it('two tabs: each is told of the other, each saves its own session, and both survive a reload', async () => {
    const a = await openApp(env.browser(), env.url());
    try {
      await setA2(a.page, -90);
      const b = await openApp(env.browser(), '', { context: a.context, path: env.url(), clean: false });
      try {
        for (const p of [a.page, b.page])
          await p.getByTestId('session-notice').filter({ hasText: 'Another Windup tab is open; this tab saves as a separate session.' }).waitFor();
        await b.page.screenshot({ path: SCREENSHOTS + 'sessions-other-tab.png', clip: { x: 0, y: 0, width: 1280, height: 160 } });
        expect((await doc(b.page)).gait.poses[0].A2).toBe(-90); // the second tab starts from a copy of the newest work
        await setA2(b.page, -100);
        await setA2(a.page, -95);
        await setA2(b.page, -105);
        // Tabs see each other's writes to localStorage a moment later (Chromium syncs them between processes).
        for (const p of [a.page, b.page]) await expect.poll(async () => Object.values(await savedA2(p)).sort((x, y) => x - y)).toEqual([-105, -95]);

        await a.page.reload();
        await a.page.waitForFunction(() => !!window.windupApp);
        await b.page.reload();
        await b.page.waitForFunction(() => !!window.windupApp);
        expect((await doc(a.page)).gait.poses[0].A2).toBe(-95);
        expect((await doc(b.page)).gait.poses[0].A2).toBe(-105);
        await a.page.getByRole('tab', { name: 'Files & sharing' }).click();
        await expect.poll(() => sessionItems(a.page).count()).toBe(2);
        const text = await a.page.getByTestId('sessions-list').textContent();
        expect(text).toContain('this tab');
        expect(text).toContain('another tab');
        expect(text).toMatch(/Luxo · hop \(edited\)/);
        expect(Object.values(await savedA2(a.page)).sort((x, y) => x - y)).toEqual([-105, -95]);
        await a.page.getByTestId('sessions-list').screenshot({ path: SCREENSHOTS + 'sessions-two-tabs.png' });
        expect([...a.problems, ...b.problems]).toEqual([]);
      } finally {
        await b.close();
      }
    } finally {
      await a.close();
    }
  }, 120_000);

  it('without BroadcastChannel, tabs find each other through storage events', async () => {
    const context = await env.browser().newContext({ viewport: { width: 1280, height: 800 } });
    await context.addInitScript(installHelpers);
    await context.addInitScript(() => { delete (window as { BroadcastChannel?: unknown }).BroadcastChannel; });
    try {
      const a = await openApp(env.browser(), env.url(), { context });
      expect(await a.page.evaluate(() => typeof BroadcastChannel)).toBe('undefined');
      await setA2(a.page, -90);
      const b = await openApp(env.browser(), env.url(), { context, clean: false });
      for (const p of [a.page, b.page])
        await p.getByTestId('session-notice').filter({ hasText: 'Another Windup tab is open' }).waitFor();
      await setA2(b.page, -100);
      await setA2(a.page, -95);
      for (const p of [a.page, b.page]) await expect.poll(async () => Object.values(await savedA2(p)).sort((x, y) => x - y)).toEqual([-100, -95]);
      expect([...a.problems, ...b.problems]).toEqual([]);
    } finally {
      await context.close();
    }
  }, 120_000);

  it('a share link opens over the saved session as a new session; Undo goes back to the saved one', async () => {
    const a = await openApp(env.browser(), env.url());
    try {
      await setA2(a.page, -90);
      const href = (await a.page.getByTestId('share-link').getAttribute('href'))!;
      await setA2(a.page, -120); // the saved session now differs from the link
      const before = await stored(a.page);
      const savedKey = Object.keys(before)[0];
      await a.page.close(); // a reload in the same browser: the saved session is there, no tab holds it
      const b = await openApp(env.browser(), env.url(), { context: a.context, path: href.slice(env.url().length) });
      try {
        const { page } = b;
        expect((await doc(page)).gait.poses[0].A2).toBe(-90);
        expect(await page.evaluate(() => location.hash)).toBe('');
        await page.waitForFunction(() => Object.keys(localStorage).filter((k) => k.startsWith('windup.session.v2.')).length === 2);
        const after = await stored(page);
        expect(after[savedKey]).toBe(before[savedKey]); // the saved session is untouched
        expect(Object.values(await savedA2(page)).sort((x, y) => x - y)).toEqual([-120, -90]);
        await page.getByRole('button', { name: /Undo/ }).click();
        expect((await doc(page)).gait.poses[0].A2).toBe(-120);
        await page.getByRole('button', { name: /Redo/ }).click();
        expect((await doc(page)).gait.poses[0].A2).toBe(-90);
        // Restoring the other session from the list is one undoable step too.
        await page.getByRole('tab', { name: 'Files & sharing' }).click();
        await page.getByTestId('sessions-list').getByRole('button', { name: /^Restore / }).click();
        expect((await doc(page)).gait.poses[0].A2).toBe(-120);
        await page.getByRole('button', { name: /Undo/ }).click();
        expect((await doc(page)).gait.poses[0].A2).toBe(-90);
        expect(b.problems).toEqual([]);
      } finally {
        await b.close();
      }
    } finally {
      await a.context.close();
    }
  }, 120_000);

  it('a bad link is reported, taken off the URL, and changes nothing stored', async () => {
    const a = await openApp(env.browser(), env.url());
    try {
      await setA2(a.page, -90);
      const href = (await a.page.getByTestId('share-link').getAttribute('href'))!;
      const before = await stored(a.page);
      await a.page.close();
      const tampered = href.slice(0, -6) + (href.endsWith('AAAAAA') ? 'BBBBBB' : 'AAAAAA');
      const b = await openApp(env.browser(), env.url(), { context: a.context, path: tampered.slice(env.url().length), clean: false });
      try {
        const { page } = b;
        await page.waitForFunction(() => /share link/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
        expect(await page.evaluate(() => location.hash)).toBe('');
        expect((await doc(page)).gait.poses[0].A2).toBe(-90);
        await page.waitForTimeout(1000); // longer than the autosave's delay
        expect(await stored(page)).toEqual(before);
        expect(b.problems).toEqual([]);
      } finally {
        await b.close();
      }
    } finally {
      await a.context.close();
    }
  }, 120_000);

  it('link settings are held to the form limits: too many workers are clamped with a note', async () => {
    const a = await openApp(env.browser(), env.url());
    try {
      const initial = await a.page.getByTestId('share-link').getAttribute('href');
      await a.page.evaluate(() => {
        const w = document.getElementById('opt-workers') as HTMLInputElement;
        w.value = '1000';
        w.dispatchEvent(new Event('change', { bubbles: true }));
        const t = document.getElementById('opt-trials') as HTMLInputElement;
        t.value = '1000000000';
        t.dispatchEvent(new Event('change', { bubbles: true }));
      });
      await a.page.waitForFunction((old) => document.querySelector('[data-testid="share-link"]')!.getAttribute('href') !== old, initial);
      const href = (await a.page.getByTestId('share-link').getAttribute('href'))!;
      const b = await openApp(env.browser(), env.url(), { path: href.slice(env.url().length), clean: false }); // a fresh browser profile
      try {
        const { page } = b;
        await page.waitForFunction(() => /Workers/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
        const cores = await page.evaluate(() => navigator.hardwareConcurrency);
        const workers = Number(await page.locator('#opt-workers').inputValue());
        expect(workers).toBeLessThanOrEqual(cores);
        expect(workers).toBeGreaterThanOrEqual(1);
        const errors = (await page.getByTestId('errors').textContent())!;
        expect(errors).toContain(`Workers: 1000 is more than this machine allows; using ${workers}`);
        expect(errors).toMatch(/Trials \/ run: must be in 0–100000 \(got 1000000000\)/);
        expect(Number(await page.locator('#opt-trials').inputValue())).toBeLessThanOrEqual(100000);
        expect(b.problems).toEqual([]);
      } finally {
        await b.close();
      }
    } finally {
      await a.close();
    }
  }, 120_000);

  it('a damaged and a newer-version session are kept aside, offered as downloads, and survive edits', async () => {
    const a = await openApp(env.browser(), env.url());
    try {
      const { page } = a;
      await setA2(page, -90);
      const damaged = '{"version": 1, "savedAt": "2026-12-15T10:00:00.000Z", "state": {"creature": {"name": "Lu';
      const newer = JSON.stringify({ version: 3, id: 'fromthefuture', savedAt: '2026-12-15T11:00:00.000Z', title: 'Cheetah · gallop', state: {}, extra: [1, 2] });
      await page.evaluate(([d, n]) => {
        localStorage.setItem('windup.session.v1', d);
        localStorage.setItem('windup.session.v2.fromthefuture', n);
      }, [damaged, newer]);
      await page.reload();
      await page.waitForFunction(() => !!window.windupApp);
      const notice = page.getByTestId('session-notice');
      await notice.getByText('could not be restored').first().waitFor();
      expect((await doc(page)).gait.poses[0].A2).toBe(-90); // the newest readable session is restored
      const text = (await notice.textContent())!;
      expect(text).toContain('the saved session is damaged (not JSON');
      expect(text).toContain('“Cheetah · gallop”');
      expect(text).toContain('version 3, newer than this app reads (2)');
      expect(text).toContain('It is kept aside and will not be overwritten.');
      expect(await notice.getByRole('button', { name: 'Download it' }).count()).toBe(2);

      // The offer downloads the stored text as it is.
      const line = notice.locator('.notice', { hasText: 'Cheetah · gallop' });
      const [download] = await Promise.all([page.waitForEvent('download'), line.getByRole('button', { name: 'Download it' }).click()]);
      expect(await readFile((await download.path())!, 'utf8')).toBe(newer);
      await page.getByRole('tab', { name: 'Files & sharing' }).click();
      await page.screenshot({ path: SCREENSHOTS + 'sessions-kept-aside.png' });

      for (const d of [-95, -100, -105]) await setA2(page, d);
      await page.locator('#strobe').check();
      await page.waitForTimeout(600);
      const after = await stored(page);
      expect(after['windup.session.v1']).toBe(damaged);
      expect(after['windup.session.v2.fromthefuture']).toBe(newer);
      expect(await page.getByTestId('sessions-list').locator('li.kept').count()).toBe(2);

      // Reported once per start, not again at each save; discarding removes the entry.
      expect(await notice.locator('.notice').count()).toBe(2);
      await line.getByRole('button', { name: 'Discard it' }).click();
      expect(await page.evaluate(() => localStorage.getItem('windup.session.v2.fromthefuture'))).toBeNull();
      expect(await page.evaluate(() => localStorage.getItem('windup.session.v1'))).toBe(damaged);
      expect(a.problems).toEqual([]);
    } finally {
      await a.close();
    }
  }, 120_000);
});

/** Imports `buffer` as a file named `name` after an edit: the error names the file and contains
 *  `message`, the work is unchanged, and no new state is saved (only the open panel, ui, may be). */
async function importRefused(name: string, buffer: Buffer, message: string): Promise<void> {
  const a = await openApp(env.browser(), env.url());
  try {
    const { page } = a;
    await setA2(page, -90);
    const work = await doc(page);
    const before = await stored(page);
    await page.getByRole('tab', { name: 'Creature' }).click();
    await page.getByTestId('import-file').setInputFiles({ name, mimeType: 'application/json', buffer });
    await waitForError(page, new RegExp(name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')));
    expect(await allErrors(page)).toContain(message);
    expect(await doc(page)).toEqual(work);
    await page.waitForTimeout(600);
    const states = (x: Record<string, string>) => Object.values(x).map((v) => JSON.stringify(JSON.parse(v).state));
    expect(states(await stored(page))).toEqual(states(before));
    expect(a.problems).toEqual([]);
  } finally {
    await a.close();
  }
}

describe('imports the app refuses, the work kept', () => {
  it('a 9 MB file is refused from its size, and nothing is saved', async () => {
    await importRefused('huge.json', Buffer.alloc(9 * 1024 * 1024, 32), 'the file is 9.0 MB, over the 8.0 MB limit of creature and gait files');
  }, 60_000);

  it('a file that is not UTF-8 is refused with the offset of the bad byte (never read with U+FFFD in a name)', async () => {
    const text = readFileSync('public/creatures/luxo.json');
    const at = text.indexOf('"Luxo"') + 2;
    const bytes = Buffer.concat([text.subarray(0, at), Buffer.from([0xff]), text.subarray(at)]);
    await importRefused('latin1.json', bytes, `not UTF-8 text (byte 0xff at offset ${at}); save the file as UTF-8`);
  }, 60_000);
});

describe('a full storage in Chromium', () => {
  it('is reported once, never thrown, and saving resumes when there is room again', async () => {
    const a = await openApp(env.browser(), env.url());
    try {
      const { page } = a;
      await setA2(page, -90);
      const before = await stored(page);
      // Fill the origin's quota to the last character.
      const filled = await page.evaluate(() => {
        let total = 0;
        for (let i = 0, n = 16 * 1024 * 1024; n >= 1; ) {
          try { localStorage.setItem(`filler${i}`, 'x'.repeat(n)); total += n; i++; } catch { n = Math.floor(n / 2); }
        }
        return total;
      });
      console.log(`localStorage took a filler of ${filled} characters`);
      // A larger document (a long description) no longer fits.
      await page.evaluate(() => window.windupApp!.store.edit('long description', (d) => (d.creature.description = 'y'.repeat(200_000))));
      await page.waitForFunction(() => /autosave:\s+storage is full/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
      await page.locator('#joint-A2').fill('-95');
      await page.waitForTimeout(600);
      const errors = (await page.getByTestId('errors').textContent())!;
      expect(errors.match(/storage is full/g)).toHaveLength(1);
      expect(await stored(page)).toEqual(before); // the last good save is still there
      await page.evaluate(() => { for (const k of Object.keys(localStorage)) if (k.startsWith('filler')) localStorage.removeItem(k); });
      await setA2(page, -100);
      await page.waitForFunction(() => !/autosave/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
      expect(a.problems).toEqual([]);
    } finally {
      await a.close();
    }
  }, 120_000);
});
