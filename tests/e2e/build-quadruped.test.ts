// Issue 10's "Done means" in Chromium: from a blank page, with the mouse, draw a four-legged toy (a
// 10-cm body, four legs of thigh and shin); make the body heavy by density (2 kg/m); the stand test
// says it sinks and names the joint that gives way; stiffen the joint it names until it stands;
// wind it up (a random gallery), refine the gallery's pick with a short optimisation from the
// editor's gait, apply it, and open the share link in a fresh context: the same creature and gait,
// byte for byte. Screenshots: build-quadruped-*.png in SCREENSHOTS.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { CreatureFile, Vec2 } from '../../src/formats/types.ts';
import { linkPoses } from '../../src/ui/build/designer.ts';
import { openApp, SCREENSHOTS, WAIT } from './helpers.ts';
import { useServedApp } from './served-app.ts';
import { toPage } from './build-camera.ts';

const env = useServedApp();

const DEG = Math.PI / 180;

async function drag(page: Page, from: Vec2, to: Vec2): Promise<void> {
  const a = await toPage(page, from), b = await toPage(page, to);
  await page.mouse.move(...a);
  await page.mouse.down();
  await page.mouse.move((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, { steps: 4 });
  await page.mouse.move(...b, { steps: 4 });
  await page.mouse.up();
}
const click = async (page: Page, at: Vec2) => page.mouse.click(...await toPage(page, at));
const doc = (page: Page) => page.evaluate(() => window.windupApp!.doc());
const json = (page: Page) => page.evaluate(() => {
  const d = window.windupApp!.doc();
  return { creature: JSON.stringify(d.creature, null, 2) + '\n', gait: JSON.stringify(d.gait, null, 2) + '\n' };
});
const steps = (page: Page) => page.evaluate(() => window.windupApp!.store.historySteps);
/** Waits for a stand-test answer to the document as it is now. */
async function stand(page: Page): Promise<{ status: string; text: string }> {
  await page.waitForFunction(() => /^(stands|falls)$/.test(document.querySelector('[data-testid="stand-test"]')!.getAttribute('data-status') ?? ''), null, { timeout: WAIT });
  const el = page.getByTestId('stand-test');
  return { status: (await el.getAttribute('data-status'))!, text: (await el.textContent())! };
}
const at = (p: Vec2, length: number, deg: number): Vec2 => [p[0] + length * Math.cos(deg * DEG), p[1] + length * Math.sin(deg * DEG)];

describe('Build mode: the four-legged toy of issue 10', () => {
  it('draws it with the mouse, is told it sinks and where, fixes it, winds it up, refines it and shares it', async () => {
    const app = await openApp(env.browser(), env.url());
    const { page } = app;
    const t0 = Date.now();
    const lap = (what: string) => console.log(`${what}: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
    try {
      await page.getByTestId('build').click();
      await page.getByTestId('build-new').click();
      const before = await steps(page);

      // The body: 10 cm, 6 cm above the ground. Then four legs from it: a 3-cm thigh and a 4-cm
      // shin each, 30° off the vertical, knees pointing out (rear legs back, front legs forward).
      const H = 0.06;
      await drag(page, [0.05, H], [0.15, H]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'my toy');
      for (const x of [0.06, 0.08, 0.12, 0.14]) {
        const front = x > 0.1;
        const knee = at([x, H], 0.03, front ? -60 : -120);
        await drag(page, [x, H], knee);
        await drag(page, knee, at(knee, 0.04, front ? -120 : -60));
      }
      let d = await doc(page);
      expect(d.creature.links.map((l) => [l.name, l.length])).toEqual([['body', 0.1], ...[1, 2, 3, 4, 5, 6, 7, 8].map((i) => [`link${i}`, i % 2 ? 0.03 : 0.04])]);
      expect(d.creature.joints.map((j) => j.parent)).toEqual(['body', 'link1', 'body', 'link3', 'body', 'link5', 'body', 'link7']);
      expect(await steps(page)).toBe(before + 9); // one undo step per link
      const drawn = await stand(page);
      console.log(`light toy, as drawn: ${drawn.text}`);
      lap('drawn');

      // A heavy body, by density: select it, "mass from density", 2 kg/m (0.1 m → 200 g).
      await click(page, [0.1, H]);
      await page.getByTestId('build-field-by-density').check();
      await page.getByTestId('build-field-density').fill('2');
      await page.getByTestId('build-field-density').press('Tab');
      await page.waitForFunction(() => window.windupApp!.doc().creature.links[0].mass === 0.2);
      let r = await stand(page);
      console.log(`heavy body: ${r.text}`);
      expect(r.status).toBe('falls');
      expect(r.text).toMatch(/^falls: the root body sinks \d+\.\d mm in 2 s: joint\d+ \(link\d+\) gives way \d+°/);
      await page.screenshot({ path: `${SCREENSHOTS}build-quadruped-sinks.png` });

      // The fix: click the joint the test names (its dot on the canvas), raise its kp, until it stands.
      const stiffened: string[] = [];
      for (let i = 0; i < 8 && r.status === 'falls'; i++) {
        const joint = /(joint\d+) \(link\d+\) gives way/.exec(r.text)?.[1];
        expect(joint, r.text).toBeDefined();
        d = await doc(page);
        const j = d.creature.joints.find((x) => x.name === joint)!;
        const p = linkPoses(d.creature as CreatureFile).get(j.child)!;
        await click(page, [p.x, p.y]);
        await page.getByTestId('build-field-kp').fill('0.5');
        await page.getByTestId('build-field-kp').press('Tab');
        await page.waitForFunction((n) => window.windupApp!.doc().creature.joints.find((x) => x.name === n)!.actuator!.kp === 0.5, joint);
        stiffened.push(joint!);
        r = await stand(page);
      }
      console.log(`after stiffening ${stiffened.join(', ')} (kp 0.5): ${r.text} (${await page.getByTestId('stand-test').getAttribute('data-ms')} ms)`);
      expect(r.status).toBe('stands');
      await page.screenshot({ path: `${SCREENSHOTS}build-quadruped-stands.png` });
      const built = (await json(page)).creature;
      lap('stands');

      // Short budgets for the test: one nominal trial of 2 s per gait (the Optimise panel's
      // details), then back to Build. Wind it up: the random gallery for it.
      await page.locator('#tab-optimise').click();
      await page.locator('#panel-optimise details > summary').click();
      await page.locator('#opt-objective').selectOption('single');
      await page.locator('#opt-trial-s').fill('2');
      await page.getByTestId('build').click();
      await page.getByTestId('wind-up').click();
      await page.waitForFunction(() => document.querySelectorAll('[data-testid="gallery-item"]').length > 0, null, { timeout: 120_000 });
      expect(await page.getByTestId('gallery-caption').textContent()).toMatch(/my toy/);
      await page.waitForFunction(() => !document.querySelector<HTMLButtonElement>('[data-testid="optimise-start"]')!.disabled, null, { timeout: 120_000 });
      lap('gallery');

      // Refine: load the gallery's first pick, improve from the editor's gait for a few trials, apply.
      const picked = await steps(page);
      await page.getByTestId('gallery-item').first().click();
      await page.waitForFunction((n) => window.windupApp!.store.historySteps === n + 1, picked);
      await page.locator('#opt-from').selectOption('editor');
      await page.locator('#opt-trials').fill('12');
      await page.getByTestId('optimise-start').click();
      await page.waitForFunction(() => /^done/.test(document.querySelector('[data-testid="optimise-status"]')!.textContent ?? ''), null, { timeout: 120_000 });
      console.log(`refined: ${await page.getByTestId('optimise-status').textContent()}`);
      await page.getByTestId('optimise-apply').click();
      await page.waitForFunction(() => window.windupApp!.doc().gait.provenance?.createdBy === 'windup app');
      await page.screenshot({ path: `${SCREENSHOTS}build-quadruped-refined.png` });
      const shared = await json(page);
      expect(shared.creature).toBe(built); // refining changes the gait, not the toy
      lap('refined');

      // Share by link; the recipient, in a fresh browser context, gets exactly this toy and gait.
      await page.waitForTimeout(600); // the share link follows the document
      const href = await page.getByTestId('share-link').getAttribute('href');
      expect(href).toMatch(/#/);
      const other = await openApp(env.browser(), href!);
      try {
        await other.page.waitForFunction(() => window.windupApp?.doc().creature.name === 'my toy', null, { timeout: WAIT });
        const got = await json(other.page);
        expect(got.creature).toBe(shared.creature);
        expect(got.gait).toBe(shared.gait);
        expect(other.problems).toEqual([]);
      } finally {
        await other.close();
      }
      lap('shared');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 300_000);
});
