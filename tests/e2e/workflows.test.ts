// Browser tests of the app's workflows: editing a pose (and undo), a short optimisation in Web
// Workers while the page keeps painting, share links, importing files, autosave across a reload.
// Each saves a screenshot of the view it exercises (into docs/screenshots/ with WINDUP_SCREENSHOTS=1).
import { readFile } from 'node:fs/promises';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { allErrors, expectSmooth, openApp, readMainThread, SCREENSHOTS, score, scoreChangedFrom, stats, waitForError, watchMainThread } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const doc = (page: Page) => page.evaluate(() => window.windupApp!.doc());
const points = async (page: Page) => Number(await page.getByTestId('score-chart').getAttribute('data-points'));

describe('pose-graph editor', () => {
  it('a slider edit changes the pose, the score and the live view; ctrl-z / ctrl-shift-z undo and redo it', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      expect(await page.getByTestId('pose-state').count()).toBe(3);
      const s0 = await score(page);
      await page.locator('#joint-A2').fill('-100');
      const s1 = await scoreChangedFrom(page, s0);
      expect(Number(s1)).not.toBeNaN();
      expect((await doc(page)).gait.poses[0].A2).toBe(-100);
      // Out-of-range numbers are bounded by the joint's range.
      await page.getByLabel('A1 angle in degrees').fill('500');
      await page.getByLabel('A1 angle in degrees').press('Enter');
      await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A1 === 130);

      await page.locator('#joint-A2').focus();
      await page.keyboard.press('Control+z'); // the A1 edit
      await page.keyboard.press('Control+z'); // the A2 edit
      expect((await doc(page)).gait.poses[0]).toEqual({ A1: 110, A2: -60 });
      expect(await scoreChangedFrom(page, '…')).toBe(s0);
      await page.keyboard.press('Control+Shift+z');
      expect((await doc(page)).gait.poses[0].A2).toBe(-100);

      // Arrow keys walk round the ring.
      await page.getByTestId('pose-state').nth(0).focus();
      await page.keyboard.press('ArrowRight');
      expect(await page.getByTestId('pose-state').nth(1).getAttribute('aria-pressed')).toBe('true');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      expect(await page.getByTestId('pose-state').nth(2).getAttribute('aria-pressed')).toBe('true');

      // Select state 2, add a copy after it, reorder, remove; hold → linear; period T.
      await page.getByTestId('pose-state').nth(1).click();
      expect(await page.getByTestId('pose-state').nth(1).getAttribute('aria-pressed')).toBe('true');
      await page.getByRole('button', { name: 'Add a state after the selected one' }).click();
      expect(await page.getByTestId('pose-state').count()).toBe(4);
      expect((await doc(page)).gait.poses[2]).toEqual((await doc(page)).gait.poses[1]);
      await page.getByRole('button', { name: 'Remove the selected state' }).click();
      expect(await page.getByTestId('pose-state').count()).toBe(3);
      await page.locator('#interpolation').selectOption('linear');
      await page.locator('#period').fill('480');
      await page.locator('#period').press('Enter');
      const d = await doc(page);
      expect(d.gait.interpolation).toBe('linear');
      expect(d.gait.durations).toEqual([0.16, 0.16, 0.16]);
      await page.getByTestId('pose-state').nth(0).click();
      await score(page);
      await page.screenshot({ path: SCREENSHOTS + 'app-editor.png' });
      await page.locator('#strobe').check();
      await page.locator('#play').click();
      await page.waitForFunction(() => Number(document.getElementById('time')!.textContent) >= 1.2);
      await page.locator('#play').click();
      expect((await stats(page)).link).toBeGreaterThan(500);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);

  it('dragging the creature pushes it; dragging a ghost link edits the pose', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const box = (await stats(page)).box!;
      const canvas = page.getByTestId('view');
      const r = (await canvas.boundingBox())!;
      const k = r.width / (await stats(page)).width;
      const x = r.x + ((box.left + box.right) / 2) * k, y = r.y + box.bottom * k - 5;
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + 120, y - 60, { steps: 5 });
      await page.mouse.up();
      const vx = await page.evaluate(() => window.windupApp!.live.state!.qd[0]);
      expect(vx).toBeGreaterThan(0.1);

      // Dragging the ghost's upper arm (state 1's pose) turns joint A2 about its joint, within range.
      const pts = await page.evaluate(() => {
        type Live = { ghostPose(): { q: Float64Array; ox: Float64Array; oy: Float64Array; px: Float64Array; py: Float64Array; cosA: Float64Array; sinA: Float64Array };
          camera: { scale: number; centreX: number; groundY: number }; model: { actBody: Int32Array; length: Float64Array }; canvas: HTMLCanvasElement };
        const L = window.windupApp!.live as unknown as Live;
        const g = L.ghostPose(), cam = L.camera, b = L.model.actBody[1], c = L.canvas, r = c.getBoundingClientRect();
        const jx = g.q[0] + g.px[b], jy = g.q[1] + g.py[b];
        const ex = g.q[0] + g.ox[b] + g.cosA[b] * L.model.length[b] * 0.8, ey = g.q[1] + g.oy[b] + g.sinA[b] * L.model.length[b] * 0.8;
        const a = (-25 * Math.PI) / 180; // clockwise in the world
        const tx = jx + (ex - jx) * Math.cos(a) - (ey - jy) * Math.sin(a), ty = jy + (ex - jx) * Math.sin(a) + (ey - jy) * Math.cos(a);
        const screen = (x: number, y: number) => ({ x: r.left + ((c.width / 2 + (x - cam.centreX) * cam.scale) * r.width) / c.width,
          y: r.top + ((cam.groundY - y * cam.scale) * r.height) / c.height });
        return { from: screen(ex, ey), to: screen(tx, ty) };
      });
      await page.mouse.move(pts.from.x, pts.from.y);
      await page.mouse.down();
      await page.mouse.move(pts.to.x, pts.to.y, { steps: 8 });
      await page.mouse.up();
      const a2 = (await doc(page)).gait.poses[0].A2;
      expect(a2).toBeGreaterThan(-60 - 30);
      expect(a2).toBeLessThan(-60 - 20);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);
});

describe('optimise panel', () => {
  it('a short search in workers grows the chart while the page keeps painting; the best gait applies to the editor', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.locator('#opt-random').fill('12');
      await page.locator('#opt-keep').fill('3');
      await page.locator('#opt-trials').fill('60');
      // The paper's single trial: the scores shown are then the editor's own 4-s score, checked
      // below (under the ensemble default, the app's default, they are means over perturbed starts:
      // trust.test.ts and optimiser.test.ts check those).
      await page.locator('details summary').first().click();
      await page.locator('#opt-objective').selectOption('single');
      await page.locator('details summary').first().click();
      await watchMainThread(page); // while the live view plays and the search runs
      await page.locator('#play').click();
      const before = await points(page);
      expect(before).toBe(0);
      await page.getByTestId('optimise-start').click();
      await page.waitForFunction(() => Number(document.querySelector('[data-testid="score-chart"]')!.getAttribute('data-points')) >= 5);
      const mid = await points(page);
      await page.waitForFunction(() => (document.querySelector('[data-testid="optimise-status"]')!.textContent ?? '').startsWith('done'));
      const after = await points(page);
      expect(after).toBe(60);
      expect(after).toBeGreaterThan(mid);
      expect(await page.getByTestId('gallery-item').count()).toBe(3);
      expectSmooth(await readMainThread(page, 'the search'), expect);

      // The best gait goes to the editor, undoably, and scores what the search said.
      const status = (await page.getByTestId('optimise-status').textContent())!;
      const best = /best (-?\d+\.\d+) m/.exec(status)![1];
      const s0 = await score(page);
      await page.getByTestId('optimise-apply').click();
      expect(await scoreChangedFrom(page, s0 === best ? '' : s0)).toBe(best);
      await page.locator('#undo').click();
      expect(await scoreChangedFrom(page, '…')).toBe(s0);

      // A gallery card loads its gait into the editor; it scores what the card says.
      const card = (await page.getByTestId('gallery-item').nth(1).textContent())!;
      await page.getByTestId('gallery-item').nth(1).click();
      expect(await scoreChangedFrom(page, '…')).toBe(/(-?\d+\.\d+) m/.exec(card)![1]);

      // Phase 2 alone, from the editor's gait: it can only get better than the gait's own score.
      const editorScore = Number(await score(page));
      await page.locator('#opt-from').selectOption('editor');
      await page.locator('#opt-trials').fill('20');
      await page.getByTestId('optimise-start').click();
      await page.waitForFunction((n) => Number(document.querySelector('[data-testid="score-chart"]')!.getAttribute('data-points')) === n + 20
        && (document.querySelector('[data-testid="optimise-status"]')!.textContent ?? '').startsWith('done'), after);
      const fromEditor = Number(/best (-?\d+\.\d+) m/.exec((await page.getByTestId('optimise-status').textContent())!)![1]);
      expect(fromEditor).toBeGreaterThanOrEqual(editorScore);
      const afterEditor = await points(page);

      // A second, long run is paused, resumed and stopped; its series is overlaid on the first.
      await page.locator('#opt-trials').fill('100000');
      await page.getByTestId('optimise-start').click();
      await page.waitForFunction((n) => Number(document.querySelector('[data-testid="score-chart"]')!.getAttribute('data-points')) > n + 5, afterEditor);
      await page.getByTestId('optimise-pause').click();
      await new Promise((r) => setTimeout(r, 300)); // the trial in flight lands
      const held = await points(page);
      await new Promise((r) => setTimeout(r, 500));
      expect(await points(page)).toBe(held);
      await page.getByTestId('optimise-pause').click(); // resume
      await page.waitForFunction((n) => Number(document.querySelector('[data-testid="score-chart"]')!.getAttribute('data-points')) > n + 3, held);
      await page.getByTestId('optimise-stop').click();
      await page.waitForFunction(() => (document.querySelector('[data-testid="optimise-status"]')!.textContent ?? '').startsWith('Stopped'));
      expect(await page.getByTestId('optimise-start').isEnabled()).toBe(true);
      const final = await points(page);
      expect(final).toBeGreaterThan(afterEditor);
      await new Promise((r) => setTimeout(r, 300));
      expect(await points(page)).toBe(final); // nothing more arrives after a stop
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);
});

describe('files, sharing and autosave', () => {
  it('a share link opened in a new page restores exactly the creature and gait', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const firstHref = await page.getByTestId('share-link').getAttribute('href');
      await page.locator('#opt-seed').fill('7');
      await page.locator('#opt-seed').press('Tab');
      await page.waitForFunction((o) => document.querySelector('[data-testid="share-link"]')!.getAttribute('href') !== o, firstHref);
      const oldHref = await page.getByTestId('share-link').getAttribute('href');
      await page.locator('#joint-A1').fill('125.5');
      await page.waitForFunction((o) => document.querySelector('[data-testid="share-link"]')!.getAttribute('href') !== o, oldHref);
      const href = (await page.getByTestId('share-link').getAttribute('href'))!;
      expect(href).toMatch(/#w1\./);
      const original = await doc(page);
      await page.getByRole('tab', { name: 'Files & sharing' }).click();
      await page.screenshot({ path: SCREENSHOTS + 'app-files.png' });

      const other = await openApp(env.browser(), '', { path: href }); // a fresh context: no autosave
      try {
        expect(await doc(other.page)).toEqual(original);
        expect(other.page.url()).not.toContain('#'); // the fragment is consumed
        expect(await score(other.page)).toBe(await score(page));
        expect(await other.page.locator('#opt-seed').inputValue()).toBe('7'); // the settings travel too
        expect(other.problems).toEqual([]);
      } finally {
        await other.close();
      }
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('exports the gait, the creature, the chart and a WebM video of the live view as downloads', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const work = await doc(page);
      const text = async (click: () => Promise<void>) => {
        const [d] = await Promise.all([page.waitForEvent('download'), click()]);
        return { name: d.suggestedFilename(), body: await readFile((await d.path())!) };
      };
      await page.getByRole('tab', { name: 'Files & sharing' }).click();
      const gait = await text(() => page.getByRole('button', { name: 'Gait JSON', exact: true }).click());
      expect(gait.name).toBe('luxo-gait.json');
      expect(JSON.parse(gait.body.toString())).toEqual(work.gait);
      const creature = await text(() => page.getByRole('button', { name: 'Creature JSON', exact: true }).click());
      expect(JSON.parse(creature.body.toString())).toEqual(work.creature);
      const both = await text(() => page.getByRole('button', { name: 'Gait + creature JSON' }).click());
      expect(JSON.parse(both.body.toString()).creatureFile).toEqual(work.creature);
      const png = await text(() => page.getByRole('button', { name: 'Snapshot PNG' }).click());
      expect(png.body.subarray(1, 4).toString()).toBe('PNG');

      await page.locator('#play').click();
      await page.getByTestId('record').click();
      await page.waitForFunction(() => Number(document.getElementById('time')!.textContent) >= 1);
      const video = await text(() => page.getByTestId('record').click());
      expect(video.name).toBe('luxo.webm');
      expect(video.body.length).toBeGreaterThan(1000);
      expect(video.body.subarray(0, 4).toString('hex')).toBe('1a45dfa3'); // the EBML (Matroska/WebM) magic

      await page.getByRole('tab', { name: 'Optimise' }).click();
      const svg = await text(() => page.getByRole('button', { name: 'Chart SVG' }).click());
      expect(svg.body.toString()).toMatch(/^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
      expect(svg.body.toString()).toContain('distance in a 4-s trial (m)');
      const chartPng = await text(() => page.getByRole('button', { name: 'Chart PNG' }).click());
      expect(chartPng.body.subarray(1, 4).toString()).toBe('PNG');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('a tampered link shows the error and keeps the current (autosaved) work', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.locator('#joint-A2').fill('-90');
      const href = await (async () => {
        await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A2 === -90);
        return (await page.getByTestId('share-link').getAttribute('href'))!;
      })();
      const work = await doc(page);
      const tampered = href.slice(0, -6) + (href.endsWith('AAAAAA') ? 'BBBBBB' : 'AAAAAA');
      const second = await openApp(env.browser(), '', { path: tampered, context: app.context, clean: false });
      try {
        await second.page.waitForFunction(() => /share link/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
        expect(await second.page.getByRole('alert').textContent()).toMatch(/damaged/);
        expect(await doc(second.page)).toEqual(work);
        expect(second.problems).toEqual([]);
      } finally {
        await second.close();
      }
    } finally {
      await app.close();
    }
  }, 60_000);

  it('importing a broken file shows the error naming the field and keeps the work; a good gait file loads', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.getByRole('tab', { name: 'Creature' }).click();
      const work = await doc(page);
      const luxo = JSON.parse(await readFile('public/creatures/luxo.json', 'utf8'));
      luxo.joints[0].actuator.kp = -1;
      const input = page.getByTestId('import-file');
      await input.setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(luxo)) });
      await waitForError(page, /kp/);
      const errors = await allErrors(page);
      // Beside its cause: right after the file field, not in the box at the top.
      expect(await page.evaluate(() => document.querySelector('[data-testid="error-near"][data-source="import"]')!.previousElementSibling!.contains(document.querySelector('[data-testid="import-file"]')))).toBe(true);
      expect(await page.getByTestId('errors').textContent()).toBe('');
      expect(errors).toContain('broken.json');
      expect(errors).toContain('joints[0].actuator.kp');
      expect(await doc(page)).toEqual(work);
      await input.setInputFiles({ name: 'garbage.json', mimeType: 'application/json', buffer: Buffer.from('{"format": "windup-gait/1", poses') });
      await waitForError(page, /garbage\.json[^]*JSON/);
      expect(await doc(page)).toEqual(work);

      // The JSON editor validates as one types; invalid JSON is never applied.
      const text = page.getByTestId('creature-json');
      await text.fill((await text.inputValue()).replace('"gravity": 9.81', '"gravity": "strong"'));
      await waitForError(page, /creature JSON[^]*gravity/);
      expect(await page.getByRole('button', { name: 'Apply JSON' }).isDisabled()).toBe(true);
      await page.screenshot({ path: SCREENSHOTS + 'app-creature-errors.png' });
      expect(await doc(page)).toEqual(work);

      const gait = { ...work.gait, poses: work.gait.poses.map((p) => ({ ...p, A1: 120 })) };
      await input.setInputFiles({ name: 'good-gait.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(gait)) });
      await page.waitForFunction(() => window.windupApp!.doc().gait.poses[0].A1 === 120);
      expect(await allErrors(page)).not.toContain('.json'); // the import errors are gone
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('a reload restores the autosaved creature and gait', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.getByTestId('creature-select').selectOption({ label: 'cheetah' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'Cheetah');
      const joint = (await doc(page)).creature.joints.find((j) => j.actuator)!.name;
      await page.locator(`#joint-${joint}`).fill(String((await doc(page)).creature.joints.find((j) => j.name === joint)!.actuator!.minDeg));
      const work = await doc(page);
      await page.locator('#speed').fill('0.5');
      await page.locator('#forces').check();
      await page.getByRole('tab', { name: 'Creature' }).click();
      await page.reload();
      await page.waitForFunction(() => window.windupApp?.doc().creature.name === 'Cheetah');
      expect(await doc(page)).toEqual(work);
      // The view settings come back too.
      expect(await page.locator('#speed-out').textContent()).toBe('0.5×');
      expect(await page.locator('#forces').isChecked()).toBe(true);
      expect(await page.getByRole('tab', { name: 'Creature' }).getAttribute('aria-selected')).toBe('true');
      expect(await page.getByTestId('creature-select').inputValue()).toBe('1');
      await score(page);
      await page.screenshot({ path: SCREENSHOTS + 'app-cheetah.png' });

      // A damaged autosave is reported and kept aside; the newest readable session is restored.
      await page.evaluate(() => localStorage.setItem('windup.session.v1', '{"version": 1, "state": {'));
      await page.reload();
      await page.waitForFunction(() => /could not be restored/.test(document.querySelector('[data-testid="session-notice"]')?.textContent ?? '') && !!window.windupApp);
      expect(await page.getByTestId('session-notice').textContent()).toMatch(/damaged/);
      expect(await doc(page)).toEqual(work);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);
});
