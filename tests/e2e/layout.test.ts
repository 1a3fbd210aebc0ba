// The page's layout (issue 10, item 6): at 1280 × 720 the optimiser's score chart stays above the
// fold with the Optimise tab open, even after a search has filled the gallery; at 1440 × 900 the
// page uses the window's height (no empty band under it); no select cuts off its option labels in
// any tab; in a narrow window (760 × 1000, 390 × 844) the page is one column and no control is cut
// off by the window or by a scrolling box; the live view's force key clears the hint line and its
// marks keep their screen size at any width. Screenshots at every size.
import type { Browser, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { installHelpers, openApp, SCREENSHOTS, type App } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

async function openAt(browser: Browser, url: string, width: number, height: number): Promise<App> {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
  await context.addInitScript(installHelpers);
  const app = await openApp(browser, url, { context });
  return { ...app, close: () => context.close() };
}

/** A short search, so that the gallery and the chart are filled as a user sees them. */
async function shortSearch(page: Page): Promise<void> {
  await page.locator('#opt-random').fill('6');
  await page.locator('#opt-keep').fill('6');
  await page.locator('#opt-trials').fill('12');
  await page.getByTestId('optimise-start').click();
  await page.waitForFunction(() => /^done/.test(document.querySelector('[data-testid="optimise-status"]')!.textContent ?? ''), null, { timeout: 90_000 });
}

/**
 * Selects whose option labels do not fit: each option's text, measured in the select's own font,
 * plus its padding and the drop-down arrow, must fit in the select's inner width. Only visible
 * selects are measured (the caller opens each tab).
 */
function truncatedSelects(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const ARROW = 20; // px Chromium draws the menu arrow in, inside the padding box
    const ctx = document.createElement('canvas').getContext('2d')!;
    const out: string[] = [];
    for (const s of document.querySelectorAll('select')) {
      if (!s.checkVisibility()) continue;
      const cs = getComputedStyle(s);
      ctx.font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
      const room = s.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - ARROW;
      for (const o of s.options) {
        const w = ctx.measureText(o.text).width;
        if (w > room + 0.5) { out.push(`#${s.id || s.getAttribute('aria-label')}: "${o.text}" needs ${w.toFixed(0)} px, has ${room.toFixed(0)}`); break; }
      }
    }
    return out;
  });
}

/** Opens every tab and sub-tab (and the optimiser's folded settings) in turn, collecting truncated selects. */
async function truncatedEverywhere(page: Page): Promise<string[]> {
  const found: string[] = [];
  await page.locator('#panel-optimise details').evaluate((d) => ((d as HTMLDetailsElement).open = true));
  for (const tab of await page.locator('.tabs [role="tab"]').all()) {
    await tab.click();
    const subs = await page.locator('.tabpanel:not([hidden]) .subtabs [role="tab"]').all();
    if (subs.length === 0) found.push(...await truncatedSelects(page));
    for (const sub of subs) {
      await sub.click();
      found.push(...await truncatedSelects(page));
    }
  }
  found.push(...await truncatedSelects(page)); // the header's menus
  return [...new Set(found)];
}

/**
 * Visible controls that lie outside the window sideways or are cut off by an ancestor that clips
 * (overflow other than visible): the editor's sliders squeezed out of a narrow column, say.
 */
function clippedControls(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const vw = document.documentElement.clientWidth;
    for (const el of document.querySelectorAll<HTMLElement>('input, select, button, textarea')) {
      if (!el.checkVisibility()) continue;
      const r = el.getBoundingClientRect();
      if (r.width === 0) continue;
      const name = el.id || el.dataset.testid || el.getAttribute('aria-label') || el.textContent?.trim() || el.tagName;
      if (r.left < -1 || r.right > vw + 1) { out.push(`${name}: ${Math.round(r.left)}…${Math.round(r.right)} px, window ${vw}`); continue; }
      for (let p = el.parentElement; p; p = p.parentElement) {
        if (getComputedStyle(p).overflowX === 'visible') continue;
        const pr = p.getBoundingClientRect();
        if (r.left < pr.left - 1 || r.right > pr.right + 1) { out.push(`${name}: cut off by .${p.className || p.tagName}`); break; }
      }
    }
    return out;
  });
}

describe('layout', () => {
  it('at 1280 × 720 the score chart is above the fold after a search; no select is truncated', async () => {
    const app = await openAt(env.browser(), env.url(), 1280, 720);
    try {
      const { page } = app;
      await shortSearch(page);
      await page.waitForFunction(() => document.querySelectorAll('.gallery .card').length > 0);
      const box = await page.locator('#panel-optimise .score-chart').boundingBox();
      expect(box).not.toBeNull();
      expect(box!.y).toBeGreaterThanOrEqual(0);
      expect(box!.y + box!.height).toBeLessThanOrEqual(720);
      // Its export buttons too, and the page itself does not scroll sideways.
      const svgButton = await page.getByRole('button', { name: 'Chart SVG' }).boundingBox();
      expect(svgButton!.y + svgButton!.height).toBeLessThanOrEqual(720);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(1280);
      await page.screenshot({ path: SCREENSHOTS + 'layout-1280x720.png' });
      expect(await truncatedEverywhere(page)).toEqual([]);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 150_000);

  it('at 1440 × 900 the page fills the window: no empty band below it, no scrolling', async () => {
    const app = await openAt(env.browser(), env.url(), 1440, 900);
    try {
      const { page } = app;
      await shortSearch(page);
      const m = await page.evaluate(() => {
        const bottom = (sel: string) => document.querySelector(sel)!.getBoundingClientRect().bottom;
        return { stage: bottom('.stage'), side: bottom('.side'), scroll: document.documentElement.scrollHeight, width: document.querySelector('main')!.getBoundingClientRect().width };
      });
      // Both columns reach the bottom of the window (within the page's own margin), and nothing overflows it.
      expect(m.stage).toBeGreaterThan(900 - 30);
      expect(m.side).toBeGreaterThan(900 - 30);
      expect(m.scroll).toBeLessThanOrEqual(900);
      expect(m.width).toBeGreaterThan(1280); // the wider window is used, not a 1280-px column in the middle
      await page.screenshot({ path: SCREENSHOTS + 'layout-1440x900.png' });
      expect(await truncatedEverywhere(page)).toEqual([]);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 150_000);

  it.each([[760, 1000], [390, 844]])('at %i × %i one column: the view, the pose graph, then the panels; no control cut off', async (width, height) => {
    const app = await openAt(env.browser(), env.url(), width, height);
    try {
      const { page } = app;
      const box = (sel: string) => page.locator(sel).first().boundingBox();
      const stage = (await box('.stage'))!, side = (await box('.side'))!;
      expect(side.y).toBeGreaterThanOrEqual(stage.y + stage.height); // stacked, not side by side
      expect(side.width).toBeGreaterThan(width - 40);
      expect((await box('[data-testid="view"]'))!.height).toBeGreaterThan(200);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(width);
      await page.screenshot({ path: SCREENSHOTS + `layout-${width}x${height}.png`, fullPage: true });
      expect(await clippedControls(page)).toEqual([]);
      await page.locator('#panel-optimise details').evaluate((d) => ((d as HTMLDetailsElement).open = true));
      for (const tab of await page.locator('.tabs [role="tab"]').all()) {
        await tab.click();
        const subs = await page.locator('.tabpanel:not([hidden]) .subtabs [role="tab"]').all();
        for (const sub of subs.length ? subs : [null]) {
          await sub?.click();
          expect(await clippedControls(page)).toEqual([]);
        }
      }
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 150_000);
  it.each([[1280, 720], [390, 844]])('at %i × %i the force key is drawn clear of the hint line, and the contact dots keep their screen size', async (width, height) => {
    const app = await openAt(env.browser(), env.url(), width, height);
    try {
      const { page } = app;
      await page.locator('#forces').check();
      await page.waitForTimeout(300); // a few frames with the forces on (Luxo at rest at t = 0: no arrows, only the key)
      const m = await page.evaluate(() => {
        const c = document.querySelector<HTMLCanvasElement>('[data-testid="view"]')!;
        const r = c.getBoundingClientRect(), k = c.width / r.width; // canvas px per CSS px
        const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
        let keyBottom = -1, dots = 0;
        for (let y = 0; y < c.height; y++) {
          for (let x = 0; x < c.width; x++) {
            const o = 4 * (y * c.width + x), rgb = (d[o] << 16) | (d[o + 1] << 8) | d[o + 2];
            if (rgb === 0x2a9d55 && x < 0.3 * c.width) keyBottom = y; // the key's bar and label, at the left
            if (rgb === 0x7f8c8d || rgb === 0xc0392b) dots++; // contact dots, off or on the ground
          }
        }
        const hint = document.querySelector('.view-hint');
        const hr = hint && hint.checkVisibility() ? hint.getBoundingClientRect() : null;
        return { k, keyBottomCss: keyBottom < 0 ? -1 : r.top + keyBottom / k, hintTop: hr && hr.height > 0 ? hr.top : null, dotCssPx: dots / (k * k) / 4 };
      });
      expect(m.keyBottomCss).toBeGreaterThan(0); // the key is drawn
      if (m.hintTop !== null) expect(m.keyBottomCss).toBeLessThan(m.hintTop); // and above the hint, not under it
      // Luxo's 4 contact dots, 2.5 screen px in radius at any window width (about 20 CSS px² each;
      // on the phone they were 1 px in radius, under 4 px² each, before they were scaled).
      expect(m.dotCssPx).toBeGreaterThan(8);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);
});
