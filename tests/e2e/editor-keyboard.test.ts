// Browser tests of issue 10 items 4 and 5 (and the Gait menu's "custom"): after every edit the
// number fields, the sliders and the document agree; refused input changes nothing and says why;
// durations stay within the editor's limits; a search's full-precision angle is shown rounded and
// marked, never rounded in the gait. The live view takes the focus: arrow keys push and nudge the
// selected joint (one undo step per burst); its hint is readable.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openApp, pressed, SCREENSHOTS } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const field = (page: Page, joint: string) => page.locator(`[data-joint="${joint}"] [data-testid="joint-field"]`);
const slider = (page: Page, joint: string) => page.locator(`[data-joint="${joint}"] [data-testid="joint-slider"]`);
const message = (page: Page) => page.getByTestId('editor-message').textContent();

/** Every joint row of the selected state: [stored angle, field text, slider value]. */
const rows = (page: Page) => page.evaluate(() => {
  const k = Number(/State (\d+)/.exec(document.querySelector('.pose-side h3')!.textContent!)![1]) - 1;
  const pose = window.windupApp!.doc().gait.poses[k];
  return [...document.querySelectorAll<HTMLElement>('.joint')].map((row) => {
    const [s, n] = row.querySelectorAll('input');
    return { joint: row.dataset.joint!, stored: pose[row.dataset.joint!], field: n.value, slider: s.value, approx: n.classList.contains('approx'), title: n.title };
  });
});

/** Field, slider and document agree, exactly (a user's numbers are stored as they are shown). */
async function expectAgreement(page: Page): Promise<void> {
  for (const r of await rows(page)) {
    expect(Number(r.field), `${r.joint} field`).toBe(r.stored);
    expect(Number(r.slider), `${r.joint} slider`).toBe(r.stored);
    expect(r.approx).toBe(false);
  }
}

async function typeInto(page: Page, locator: ReturnType<Page['locator']>, text: string): Promise<void> {
  await locator.fill(text);
  await locator.press('Enter');
}

describe('pose editor numbers and keyboard in Chromium', () => {
  it('fields, sliders and the gait agree after every edit; bad input is refused with a message', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const doc = () => page.evaluate(() => window.windupApp!.doc());
      await expectAgreement(page);
      // −500 → clamped to −150, shown in the field and the slider, with a message (bug 4).
      await typeInto(page, field(page, 'A2'), '-500');
      expect((await doc()).gait.poses[0].A2).toBe(-150);
      await expectAgreement(page);
      expect(await field(page, 'A2').inputValue()).toBe('-150');
      expect(await message(page)).toMatch(/A2 set to -150° \(its range is -150…-60°\)/);
      await page.locator('#undo').focus(); // the field loses the focus: still the same
      await expectAgreement(page);
      await page.screenshot({ path: SCREENSHOTS + 'editor-clamped.png', clip: { x: 0, y: 440, width: 860, height: 300 } });
      // Empty → refused, no change, no undo step (bug 5).
      const steps = await page.evaluate(() => window.windupApp!.store.historySteps);
      await typeInto(page, field(page, 'A2'), '');
      expect((await doc()).gait.poses[0].A2).toBe(-150);
      expect(await field(page, 'A2').inputValue()).toBe('-150');
      expect(await message(page)).toMatch(/A2: enter a number of degrees; kept -150/);
      expect(await page.evaluate(() => window.windupApp!.store.historySteps)).toBe(steps);
      // A typed angle is stored rounded to 0.01°, and shown exactly so.
      await typeInto(page, field(page, 'A2'), '-100.126');
      expect((await doc()).gait.poses[0].A2).toBe(-100.13);
      await expectAgreement(page);
      // The slider moves the field and the gait together.
      await slider(page, 'A1').fill('120.5');
      expect((await doc()).gait.poses[0].A1).toBe(120.5);
      await expectAgreement(page);

      // Durations (bug 6): 0 and 100000 ms are clamped visibly; T = 1 ms never gives a state under its floor.
      const duration = page.locator('#state-duration'), period = page.locator('#period');
      await typeInto(page, duration, '0');
      expect((await doc()).gait.durations[0]).toBe(0.001);
      expect(await duration.inputValue()).toBe('1');
      expect(await message(page)).toMatch(/Duration set to 1 ms \(allowed 1…10000 ms: at least 10 time steps/);
      await typeInto(page, duration, '100000');
      expect((await doc()).gait.durations[0]).toBe(10);
      expect(await duration.inputValue()).toBe('10000');
      await typeInto(page, duration, '123.456');
      expect((await doc()).gait.durations[0]).toBe(0.12346);
      expect(await duration.inputValue()).toBe('123.46');
      await typeInto(page, period, '1');
      const d = (await doc()).gait.durations;
      // Asked for 1 ms, T becomes its floor of 3 × 1 ms, shared as before (state 1 is the longer).
      expect(d).toEqual([0.00102, 0.001, 0.001]);
      expect(Math.min(...d)).toBeGreaterThanOrEqual((await doc()).creature.simulation.dt);
      expect(await period.inputValue()).toBe('3.02');
      expect(await duration.inputValue()).toBe('1.02');
      expect(await message(page)).toMatch(/Period T set to 3.02 ms: each state lasts 1…10000 ms/);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);

  it('a search\'s full-precision angles stay in the gait, shown rounded and marked; the Gait menu says custom', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const full = 110.59966845437884, full2 = -68.53712345678901;
      await page.evaluate(([a, b]) => window.windupApp!.store.edit('optimised gait', (d) => { d.gait.poses[0].A1 = a; d.gait.poses[0].A2 = b; }), [full, full2]);
      const [a1, a2] = await rows(page);
      expect(a1).toMatchObject({ stored: full, field: '110.6', slider: '110.6', approx: true });
      expect(a1.title).toContain(String(full));
      expect(a2).toMatchObject({ stored: full2, field: '-68.54', slider: '-68.54', approx: true });
      expect(await page.getByTestId('precision-note').isVisible()).toBe(true);
      await page.screenshot({ path: SCREENSHOTS + 'editor-full-precision.png', clip: { x: 0, y: 440, width: 860, height: 300 } });
      expect(await page.locator('#gait-select option:checked').textContent()).toBe('custom');
      // Showing, selecting other states and coming back never rounds the gait.
      await page.locator('[data-testid="pose-state"]').nth(1).click();
      await page.locator('[data-testid="pose-state"]').nth(0).click();
      expect(await page.evaluate(() => window.windupApp!.doc().gait.poses[0])).toEqual({ A1: full, A2: full2 });
      // Editing one angle stores that one rounded and leaves the other at full precision.
      await typeInto(page, field(page, 'A1'), '115.555');
      expect(await page.evaluate(() => window.windupApp!.doc().gait.poses[0])).toEqual({ A1: 115.56, A2: full2 });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('the live view takes the focus: arrows push and nudge the selected joint, one undo step per burst', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const pose = () => page.evaluate(() => window.windupApp!.doc().gait.poses[0]);
      // Focused without a click, as by Tab: the ring shows as for a keyboard user.
      await page.locator('#view').focus();
      const ring = await page.locator('#view').evaluate((el) => ({ visible: el.matches(':focus-visible'), style: getComputedStyle(el).outlineStyle, width: getComputedStyle(el).outlineWidth }));
      expect(ring).toEqual({ visible: true, style: 'solid', width: '3px' });
      expect(await page.evaluate(() => window.windupApp!.live.keyJointName)).toBe('A1');
      await page.keyboard.press(']');
      expect(await page.evaluate(() => window.windupApp!.live.keyJointName)).toBe('A2');
      const before = await page.evaluate(() => window.windupApp!.store.historySteps);
      for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowDown');
      await page.keyboard.press('Shift+ArrowDown');
      expect(await pose()).toEqual({ A1: 110, A2: -73 });
      await expectAgreement(page);
      expect(await page.evaluate(() => window.windupApp!.store.historySteps)).toBe(before + 1);
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('Shift+ArrowUp');
      await page.keyboard.press('Shift+ArrowUp'); // clamped at the top of A2's range
      expect((await pose()).A2).toBe(-60);
      await page.screenshot({ path: SCREENSHOTS + 'canvas-focused.png', clip: { x: 0, y: 40, width: 860, height: 420 } });
      await page.keyboard.press('Control+z');
      expect(await pose()).toEqual({ A1: 110, A2: -60 });
      expect(await page.evaluate(() => window.windupApp!.store.canUndo)).toBe(false);
      await page.keyboard.press('[');
      await page.keyboard.press('ArrowUp');
      expect(await pose()).toEqual({ A1: 111, A2: -60 });
      // ←/→ push the root by KEY_PUSH_SPEED, paused or playing; the page does not scroll.
      const vx = () => page.evaluate(() => window.windupApp!.live.state!.qd[0]);
      const v0 = await vx();
      await page.keyboard.press('ArrowRight');
      expect(await vx()).toBeCloseTo(v0 + 0.3, 12);
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      expect(await vx()).toBeCloseTo(v0 - 0.3, 12);
      expect(await page.evaluate(() => window.scrollY)).toBe(0);
      // Space on the focused canvas plays and pauses (it is no control of its own).
      await page.keyboard.press('Space');
      expect(await pressed(page)).toBe('true');
      await page.keyboard.press('Space');
      expect(await pressed(page)).toBe('false');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('an error of the live view is shown beside the view, can be dismissed, and comes back only when it happens again', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const near = page.getByTestId('error-near');
      await page.evaluate(() => window.windupApp!.live.onBlowUp!(1.234));
      expect(await near.textContent()).toContain('the simulation blew up at t = 1.234 s');
      expect(await page.getByTestId('errors').textContent()).toBe(''); // not in the box at the top
      expect(await near.evaluate((el) => el.previousElementSibling?.classList.contains('view-wrap'))).toBe(true);
      await near.getByRole('button', { name: 'Dismiss the live view message' }).click();
      expect(await near.count()).toBe(0);
      await page.locator('#step').click(); // other work does not bring it back
      expect(await near.count()).toBe(0);
      await page.evaluate(() => window.windupApp!.live.onBlowUp!(2.5));
      expect(await near.textContent()).toContain('t = 2.500 s');
      expect(await near.count()).toBe(1);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('hint text is at least 12 px with a contrast of at least 4.5:1', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const measured = await page.evaluate(() => {
        const rgb = (c: string) => (c.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number);
        const lum = ([r, g, b]: number[]) => {
          const f = (x: number) => { x /= 255; return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4; };
          return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
        };
        // The nearest opaque background up the tree (the canvas under the view hint is white).
        const bg = (el: Element | null): number[] => {
          for (; el; el = el.parentElement) {
            const n = (getComputedStyle(el).backgroundColor.match(/[\d.]+/g) ?? []).map(Number);
            if ((n[3] ?? 1) >= 0.85) return n.slice(0, 3);
          }
          return [255, 255, 255];
        };
        return [...document.querySelectorAll('.view-hint, .hint, .joint .range')].filter((e) => (e as HTMLElement).offsetParent).map((e) => {
          const s = getComputedStyle(e);
          const a = lum(rgb(s.color)), b = lum(bg(e));
          return { cls: e.className, px: parseFloat(s.fontSize), ratio: (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05) };
        });
      });
      expect(measured.length).toBeGreaterThan(2);
      for (const m of measured) {
        expect(m.px, m.cls).toBeGreaterThanOrEqual(12);
        expect(m.ratio, m.cls).toBeGreaterThanOrEqual(4.5);
      }
      console.log('hint contrast', measured.map((m) => `${m.cls} ${m.px}px ${m.ratio.toFixed(2)}:1`).join('; '));
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);
});
