// Build mode in Chromium (issue 10 items 1 and 3): from a blank page, with the mouse, draw a lamp —
// a base on the ground, an arm from its middle, a forearm from the arm's tip — add a contact, make
// one joint passive, see the stand test pass, wind it up (a random gallery appears), export the
// creature (byte for byte the document's), reload (the autosave restores it) and open its share
// link in a fresh context (the same creature). Screenshots: build-*.png in SCREENSHOTS.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { readFile } from 'node:fs/promises';
import { openApp, SCREENSHOTS, WAIT } from './helpers.ts';
import { useServedApp } from './served-app.ts';
import { buildCamera, toPage } from './build-camera.ts';

const env = useServedApp();

// The blank page's camera (build-canvas.ts): 2000 px/m, x = 0.19 m at the centre of the 960-px wide canvas,
// the ground 78 % down; toPage reads the camera the canvas shows.
const SCALE = 2000, CENTRE_X = 0.19, GROUND = 0.78;

async function drag(page: Page, from: [number, number], to: [number, number]): Promise<void> {
  const a = await toPage(page, from), b = await toPage(page, to);
  await page.mouse.move(...a);
  await page.mouse.down();
  await page.mouse.move((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, { steps: 4 });
  await page.mouse.move(...b, { steps: 4 });
  await page.mouse.up();
}
async function click(page: Page, at: [number, number]): Promise<void> {
  await page.mouse.click(...await toPage(page, at));
}
const creatureJson = (page: Page) => page.evaluate(() => JSON.stringify(window.windupApp!.doc().creature, null, 2) + '\n');
const steps = (page: Page) => page.evaluate(() => window.windupApp!.store.historySteps);
async function standStatus(page: Page): Promise<string> {
  await page.waitForFunction(() => /^(stands|falls)$/.test(document.querySelector('[data-testid="stand-test"]')!.getAttribute('data-status') ?? ''));
  return (await page.getByTestId('stand-test').getAttribute('data-status'))!;
}

/** The CSS boxes and pixel sizes of the live view's canvas and the build canvas over it. */
const canvases = (page: Page) => page.evaluate(() => ['view', 'build-canvas'].map((id) => {
  const c = document.querySelector<HTMLCanvasElement>(`[data-testid="${id}"]`)!, r = c.getBoundingClientRect();
  return { x: r.x, y: r.y, width: r.width, height: r.height, px: [c.width, c.height] };
}));
/** The build canvas's link pixels (#3f6fb5), as CSS px from the canvas box's top centre. */
const linkOnScreen = (page: Page) => page.evaluate(() => {
  const c = document.querySelector<HTMLCanvasElement>('[data-testid="build-canvas"]')!, r = c.getBoundingClientRect();
  const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
  let left = Infinity, right = -Infinity, top = Infinity, bottom = -Infinity;
  for (let i = 0; i < d.length; i += 4) {
    if (((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]) !== 0x3f6fb5) continue;
    const p = i / 4, x = p % c.width, y = (p - x) / c.width;
    left = Math.min(left, x); right = Math.max(right, x); top = Math.min(top, y); bottom = Math.max(bottom, y);
  }
  const kx = r.width / c.width, ky = r.height / c.height;
  return { left: (left - c.width / 2) * kx, right: (right - c.width / 2) * kx, top: top * ky, bottom: bottom * ky, boxHeight: r.height, page: [r.x + ((left + right) / 2) * kx, r.y + ((top + bottom) / 2) * ky] as [number, number] };
});

describe('Build mode', () => {
  it('draws a three-link toy with the mouse, stands it, winds it up, exports, autosaves and shares it', async () => {
    const app = await openApp(env.browser(), env.url());
    const { page } = app;
    try {
      await page.getByTestId('build').click();
      await page.getByTestId('build-new').click();
      expect(await page.getByTestId('build-canvas').isVisible()).toBe(true);
      const cam = await buildCamera(page); // the blank page's view
      expect([cam.scale, cam.centreX, cam.groundY / cam.height]).toEqual([SCALE, expect.closeTo(CENTRE_X, 12), expect.closeTo(GROUND, 12)]);
      const before = await steps(page);

      // The root: 6 cm along the ground.
      await drag(page, [0.05, 0], [0.11, 0.003]); // snapped to 15° and 1 cm: flat
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'my toy');
      // An arm up from the base's middle; then (nothing selected) a forearm from the arm's tip.
      await drag(page, [0.08, 0.002], [0.081, 0.06]);
      await click(page, [0.3, 0.1]);
      await drag(page, [0.08, 0.06], [0.13, 0.062]);
      let doc = await page.evaluate(() => window.windupApp!.doc().creature);
      expect(doc.links.map((l) => [l.name, l.length])).toEqual([['body', 0.06], ['link1', 0.06], ['link2', 0.05]]);
      expect(doc.initial.jointDeg).toEqual({ joint1: 90, joint2: -90 });
      expect(await steps(page)).toBe(before + 3); // one undo step per link

      // A contact on the forearm's middle: select it, click it again.
      await click(page, [0.105, 0.06]);
      await click(page, [0.105, 0.06]);
      doc = await page.evaluate(() => window.windupApp!.doc().creature);
      expect(doc.links[2].contacts).toEqual([[0.05, 0], [0.025, 0]]);

      // Delete the contact with the keyboard (click it, Delete), and Undo brings it back.
      await click(page, [0.105, 0.06]);
      await page.keyboard.press('Delete');
      await page.waitForFunction(() => window.windupApp!.doc().creature.links[2].contacts!.length === 1);
      await page.getByRole('button', { name: /Undo/ }).click();
      await page.waitForFunction(() => window.windupApp!.doc().creature.links[2].contacts!.length === 2);

      // Joint 1's range: select it, drag the arc's max handle from 135° to 150° (28 px from the joint).
      await click(page, [0.08, 0]);
      const arc = 28 / SCALE, at = (deg: number): [number, number] => [0.08 + arc * Math.cos(deg * Math.PI / 180), arc * Math.sin(deg * Math.PI / 180)];
      await drag(page, at(135), at(150));
      await page.waitForFunction(() => window.windupApp!.doc().creature.joints[0].actuator!.maxDeg === 150);
      await page.screenshot({ path: `${SCREENSHOTS}build-joint-range.png` });

      // Joint 2 passive: click its dot, pick "passive" in the form.
      await click(page, [0.08, 0.06]);
      await page.getByTestId('build-field-kind').selectOption('passive');
      await page.waitForFunction(() => !!window.windupApp!.doc().creature.joints[1].passive);
      expect(await standStatus(page)).toBe('stands');
      expect(await page.getByTestId('stand-test').textContent()).toMatch(/^stands: the root moves \d\.\d\d mm/);
      console.log(`stand test: ${await page.getByTestId('stand-test').textContent()} in ${await page.getByTestId('stand-test').getAttribute('data-ms')} ms`);
      await page.screenshot({ path: `${SCREENSHOTS}build-lamp.png` });

      // A bad value is refused next to its field, and the document does not change.
      const kept = await creatureJson(page);
      await page.getByTestId('build-field-kd').fill('-1');
      await page.getByTestId('build-field-kd').press('Tab');
      await page.waitForFunction(() => /joint “joint2”.*not applied/.test(document.querySelector('[data-testid="build-error"]')!.textContent ?? ''));
      expect(await creatureJson(page)).toBe(kept);
      await page.screenshot({ path: `${SCREENSHOTS}build-error.png` });

      // Export: byte for byte the document's creature.
      const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-creature').click()]);
      expect(await readFile((await dl.path())!, 'utf8')).toBe(kept);

      // Wind it up: the Optimise tab, with a gallery of random gaits for this creature.
      await page.getByTestId('wind-up').click();
      await page.waitForFunction(() => document.querySelectorAll('[data-testid="gallery-item"]').length > 0, null, { timeout: 120_000 });
      expect(await page.getByTestId('gallery-caption').textContent()).toMatch(/my toy/);
      expect(await page.locator('#panel-optimise').isVisible()).toBe(true);
      await page.screenshot({ path: `${SCREENSHOTS}build-wound-up.png` });

      // Reload: the autosave brings the same creature back.
      await page.waitForTimeout(1000); // past the autosave's delay
      const share = await page.getByTestId('share-link').getAttribute('href');
      await page.reload();
      await page.waitForFunction(() => window.windupApp?.doc().creature.name === 'my toy', null, { timeout: WAIT });
      expect(await creatureJson(page)).toBe(kept);

      // Its share link, in a fresh context: the same creature.
      const other = await openApp(env.browser(), share!);
      try {
        expect(await creatureJson(other.page)).toBe(kept);
      } finally {
        await other.close();
      }
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 240_000);

  it('tells which link fails the stand test, highlights it, and Undo brings the standing toy back', async () => {
    const app = await openApp(env.browser(), env.url());
    const { page } = app;
    try {
      await page.getByTestId('build').click();
      await page.getByTestId('build-new').click();
      await drag(page, [0.05, 0], [0.11, 0]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'my toy');
      expect(await standStatus(page)).toBe('stands');
      // A second blank page over it makes a toy of another name.
      await page.getByTestId('build-new').click();
      await drag(page, [0.05, 0], [0.11, 0]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'my toy 2');
      expect(await standStatus(page)).toBe('stands');
      // A leg from the base's end straight down, 3 cm into the ground: it has no business there.
      await drag(page, [0.11, 0], [0.11, -0.03]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.links.length === 2);
      expect(await standStatus(page)).toBe('falls');
      const said = await page.getByTestId('stand-test').textContent();
      expect(said).toMatch(/^falls: link1 starts 30\.\d mm under the ground/);
      console.log(`stand test of a leg in the ground: ${said}`);
      await page.screenshot({ path: `${SCREENSHOTS}build-falls.png` });
      await page.getByRole('button', { name: /Undo/ }).click();
      await page.waitForFunction(() => window.windupApp!.doc().creature.links.length === 1);
      expect(await standStatus(page)).toBe('stands');

      // A shipped toy opens in Build mode too, at its initial pose.
      await page.getByTestId('creature-select').selectOption({ label: 'trotter' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'trotter');
      expect(['stands', 'falls']).toContain(await standStatus(page));
      await page.screenshot({ path: `${SCREENSHOTS}build-trotter.png` });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);
  it('keeps the build canvas over the live view when the window is resized, the toy where it was drawn', async () => {
    const app = await openApp(env.browser(), env.url());
    const { page } = app;
    try {
      await page.getByTestId('build').click();
      await page.getByTestId('build-new').click();
      await drag(page, [0.05, 0], [0.11, 0]);
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'my toy');
      const [view0, build0] = await canvases(page);
      expect(build0).toEqual(view0);
      const link0 = await linkOnScreen(page), cam0 = await buildCamera(page);
      expect(link0.right - link0.left).toBeGreaterThan(50); // the 6-cm root is drawn
      let shownHeight = view0.px[1];
      for (const height of [1000, 640]) {
        await page.setViewportSize({ width: 1280, height });
        // The live view's canvas takes its box's height (a ResizeObserver); the build canvas follows.
        await page.waitForFunction((h0) => {
          const [v, b] = ['view', 'build-canvas'].map((id) => document.querySelector<HTMLCanvasElement>(`[data-testid="${id}"]`)!);
          return v.height !== h0 && b.height === v.height && b.width === v.width;
        }, shownHeight, { timeout: WAIT });
        const [view, build] = await canvases(page);
        shownHeight = view.px[1];
        console.log(`window 1280×${height}: live view ${view.width}×${view.height} px at (${view.x}, ${view.y}), canvas ${view.px.join('×')}; build canvas ${build.width}×${build.height} at (${build.x}, ${build.y}), canvas ${build.px.join('×')}`);
        expect(build).toEqual(view);
        expect(view.height).not.toBeCloseTo(view0.height, 0);
        // The camera keeps its scale and the ground's row (the toy stays under the pointer), unless
        // the ground would sink into the view's bottom tenth: then it rides up to 90 % of the height.
        const cam = await buildCamera(page), link = await linkOnScreen(page);
        const ground = Math.min(cam0.groundY, 0.9 * cam.height), ky = link.boxHeight / cam.height;
        expect([cam.scale, cam.centreX, cam.groundY]).toEqual([cam0.scale, cam0.centreX, ground]);
        const shift = (ground - cam0.groundY) * ky; // CSS px
        console.log(`  the toy: ${shift === 0 ? 'in place' : `${(-shift).toFixed(1)} px up`}; its edges off by ${Math.max(...(['left', 'right'] as const).map((e) => Math.abs(link[e] - link0[e])), ...(['top', 'bottom'] as const).map((e) => Math.abs(link[e] - link0[e] - shift))).toFixed(2)} px`);
        for (const side of ['left', 'right'] as const) expect(Math.abs(link[side] - link0[side])).toBeLessThan(1.5);
        for (const side of ['top', 'bottom'] as const) expect(Math.abs(link[side] - link0[side] - shift)).toBeLessThan(1.5);
        // Pointer and drawing agree: a click on the link's middle selects it (its form appears).
        await page.mouse.click(...link.page);
        await page.getByTestId('build-field-mass').waitFor({ timeout: WAIT });
        await page.mouse.click(build.x + 5, build.y + 5); // empty sky: nothing selected
        await page.getByTestId('build-field-mass').waitFor({ state: 'detached', timeout: WAIT });
      }
      await page.screenshot({ path: `${SCREENSHOTS}build-resized.png` });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);
});
