// Build mode's remaining edits in Chromium (issue 10 item 1), on a drawn lamp: drag a child's start
// along its parent and the root's start (the whole toy moves), mass from density following a dragged
// length, hard limits set in the joint form, a refused limit that changes nothing and rings the
// joint, and "Make root" (the pose stays where it is; Undo brings the old root back). Each edit is
// one undo step. Screenshots: build-edits-*.png in SCREENSHOTS.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { CreatureFile, Vec2 } from '../../src/formats/types.ts';
import { linkPoses, toWorld } from '../../src/ui/build/designer.ts';
import { openApp, SCREENSHOTS } from './helpers.ts';
import { useServedApp } from './served-app.ts';
import { toPage } from './build-camera.ts';

const env = useServedApp();

async function drag(page: Page, from: Vec2, to: Vec2): Promise<void> {
  const a = await toPage(page, from), b = await toPage(page, to);
  await page.mouse.move(...a);
  await page.mouse.down();
  await page.mouse.move((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, { steps: 4 });
  await page.mouse.move(...b, { steps: 4 });
  await page.mouse.up();
}
const click = async (page: Page, at: Vec2) => page.mouse.click(...await toPage(page, at));
const creature = (page: Page) => page.evaluate(() => window.windupApp!.doc().creature) as Promise<CreatureFile>;
const steps = (page: Page) => page.evaluate(() => window.windupApp!.store.historySteps);
const json = (page: Page) => page.evaluate(() => JSON.stringify(window.windupApp!.doc()));
/** Runs `act`, which must change the document, and checks that it was one undo step: one Undo
 *  brings back the document before it, one Redo the one after. */
async function oneStep(page: Page, act: () => Promise<void>): Promise<void> {
  const before = await json(page);
  await act();
  await page.waitForFunction((b) => JSON.stringify(window.windupApp!.doc()) !== b, before);
  const after = await json(page);
  await page.locator('#undo').click();
  await page.waitForFunction((b) => JSON.stringify(window.windupApp!.doc()) === b, before);
  await page.locator('#redo').click();
  await page.waitForFunction((a) => JSON.stringify(window.windupApp!.doc()) === a, after);
}
/** Every link's two ends in the world. */
const ends = (c: CreatureFile) => [...linkPoses(c).values()].map((p) => [p.name, toWorld(p, [0, 0]), toWorld(p, [p.length, 0])] as const).sort();

describe('Build mode edits', () => {
  it('drags starts, follows a density, sets hard limits, refuses a bad one, and re-roots', async () => {
    const app = await openApp(env.browser(), env.url());
    const { page } = app;
    try {
      await page.getByTestId('build').click();
      await page.getByTestId('build-new').click();
      await drag(page, [0.05, 0], [0.11, 0]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'my toy');
      await drag(page, [0.08, 0.002], [0.08, 0.06]);
      await drag(page, [0.08, 0.06], [0.13, 0.06]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.links.length === 3);

      // The forearm's start slides down the arm: select the forearm, drag its round start handle.
      await click(page, [0.105, 0.06]);
      await oneStep(page, () => drag(page, [0.08, 0.06], [0.09, 0.04]));
      let c = await creature(page);
      expect(c.joints[1].parentAnchor).toEqual([0.04, 0]); // projected onto the arm, 4 cm up
      // The arm's start slides along the base, from its middle to 2 cm along.
      await click(page, [0.08, 0.02]);
      await oneStep(page, () => drag(page, [0.08, 0], [0.07, 0.004]));
      c = await creature(page);
      expect(c.joints[0].parentAnchor).toEqual([0.02, 0]);

      // Mass from density on the arm (1/6 kg/m at first, 10 g); dragging its end to 9 cm: 15 g.
      await page.getByTestId('build-field-by-density').check();
      await page.getByTestId('build-field-density').fill('0.5');
      await page.getByTestId('build-field-density').press('Tab');
      await page.waitForFunction(() => window.windupApp!.doc().creature.links[1].mass === 0.03);
      await oneStep(page, () => drag(page, [0.07, 0.06], [0.07, 0.09]));
      c = await creature(page);
      expect([c.links[1].length, c.links[1].mass]).toEqual([0.09, 0.045]);

      // Hard limits on joint1: the checkbox takes the motor's range; a maximum below the drawn 90° is refused.
      await click(page, [0.07, 0]);
      await oneStep(page, () => page.getByTestId('build-field-limits').check());
      c = await creature(page);
      expect(c.joints[0].limits).toEqual({ minDeg: 45, maxDeg: 135 });
      await oneStep(page, async () => { await page.getByTestId('build-field-limit-max').fill('120'); await page.getByTestId('build-field-limit-max').press('Tab'); });
      expect((await creature(page)).joints[0].limits).toEqual({ minDeg: 45, maxDeg: 120 });
      const kept = JSON.stringify(await creature(page));
      const n = await steps(page);
      await page.getByTestId('build-field-limit-max').fill('80');
      await page.getByTestId('build-field-limit-max').press('Tab');
      await page.waitForFunction(() => /joint “joint1”: the drawn angle 90° is outside the hard limits \[45, 80\] — not applied/.test(document.querySelector('[data-testid="build-error"]')!.textContent ?? ''));
      expect(JSON.stringify(await creature(page))).toBe(kept);
      expect(await steps(page)).toBe(n);
      expect(await page.getByTestId('build-field-limit-max').inputValue()).toBe('120'); // the form shows the document again
      await page.screenshot({ path: `${SCREENSHOTS}build-edits-limits.png` });

      // Make the forearm the root: the same pose in the world, the joints turned round; Undo.
      const before = await creature(page);
      await click(page, [0.095, 0.06]); // the forearm, which rode up with the arm (its anchor scaled with it)
      await oneStep(page, () => page.getByTestId('build-make-root').click());
      c = await creature(page);
      expect(c.root).toBe('link2');
      expect(c.joints.map((j) => [j.parent, j.child])).toEqual([['link1', 'body'], ['link2', 'link1']]);
      const [e0, e1] = [ends(before), ends(c)];
      for (let i = 0; i < e0.length; i++) for (const k of [1, 2] as const) for (const xy of [0, 1]) expect(Math.abs(e0[i][k][xy] - e1[i][k][xy])).toBeLessThan(1e-12);
      expect(await page.getByTestId('build-make-root').isDisabled()).toBe(true); // it is the root now
      await page.screenshot({ path: `${SCREENSHOTS}build-edits-reroot.png` });
      await page.getByRole('button', { name: /Undo/ }).click();
      await page.waitForFunction(() => window.windupApp!.doc().creature.root === 'body');
      expect(JSON.stringify(await creature(page))).toBe(JSON.stringify(before));

      // The root's start moves the whole toy: select the base, drag its start 2 cm right and 1 cm up.
      await click(page, [0.09, 0]);
      await oneStep(page, () => drag(page, [0.05, 0], [0.07, 0.01]));
      c = await creature(page);
      expect(c.initial.rootPosition).toEqual([0.07, 0.01]);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);
});
