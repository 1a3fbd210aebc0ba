// Browser regression tests of the optimiser's bookkeeping (docs: the app walk of 2026-12-15, bugs
// 1, 2, 9, 10, 12): a search belongs to the creature it started on; Stop keeps the best found so
// far; the chart and its export hold every finished trial; the rate ignores paused time; no stale
// status; a clear message for N = 0.
import { readFile } from 'node:fs/promises';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { DEFAULT_ENSEMBLE, Evaluation } from '../../src/search/evaluation.ts';
import { fromGaitFile, makeSpace } from '../../src/search/space.ts';
import type { SynthSettings } from '../../src/search/synth.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';
import { openApp, SCREENSHOTS, score } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const doc = (page: Page) => page.evaluate(() => window.windupApp!.doc());
const status = async (page: Page) => (await page.getByTestId('optimise-status').textContent()) ?? '';
const untilStatus = (page: Page, re: RegExp, timeout = 60_000) =>
  page.waitForFunction((src) => new RegExp(src).test(document.querySelector('[data-testid="optimise-status"]')!.textContent ?? ''), re.source, { timeout });
const chartAttr = async (page: Page, name: string) => Number(await page.getByTestId('score-chart').getAttribute(name));

async function pickCreature(page: Page, label: string): Promise<void> {
  await page.getByTestId('creature-select').selectOption({ label });
  await page.waitForFunction((l) => window.windupApp!.doc().creature.name.toLowerCase() === l, label);
}

/** Marks in the exported chart's dot paths: successful trials and failed ones. */
function marks(svg: string, role: string): number {
  let n = 0;
  for (const m of svg.matchAll(new RegExp(`<path[^>]*data-role="${role}"[^>]*>`, 'g'))) {
    const d = /\sd="([^"]*)"/.exec(m[0])?.[1] ?? '';
    n += (d.match(/M/g) ?? []).length;
  }
  return n;
}

describe('optimiser in Chromium', () => {
  it('switching creature during a search stops it; its results are never applied to the other creature (bug 1)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await pickCreature(page, 'bounder');
      await page.locator('#opt-random').fill('40');
      await page.locator('#opt-trials').fill('20');
      await page.getByTestId('optimise-start').click();
      await page.waitForFunction(() => !document.querySelector<HTMLButtonElement>('[data-testid="optimise-stop"]')!.disabled);
      await pickCreature(page, 'luxo');
      await untilStatus(page, /^Stopped/);
      expect(await status(page)).toMatch(/Bounder/);
      await new Promise((r) => setTimeout(r, 1500)); // nothing of the bounder's search lands later
      const d = await doc(page);
      expect(d.creature.name).toBe('Luxo');
      expect(Object.keys(d.gait.poses[0]).sort()).toEqual(['A1', 'A2']);
      expect(await page.getByTestId('optimise-apply').isDisabled()).toBe(true);
      for (const card of await page.getByTestId('gallery-item').all()) expect(await card.isDisabled()).toBe(true);
      expect(Number(await score(page))).not.toBeNaN();

      // The same with an undo that brings the previous creature back, after phase 1 has filled
      // the gallery: the gallery is labelled with its creature and cannot be applied elsewhere.
      await page.locator('#opt-random').fill('6');
      await page.locator('#opt-keep').fill('3');
      await page.locator('#opt-trials').fill('100000');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^modify-and-test/);
      expect(await page.getByTestId('gallery-item').count()).toBe(3);
      await page.locator('#undo').click(); // back to the bounder
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'Bounder');
      await untilStatus(page, /^Stopped/);
      expect(await page.getByTestId('gallery-caption').textContent()).toMatch(/Luxo/);
      for (const card of await page.getByTestId('gallery-item').all()) expect(await card.isDisabled()).toBe(true);
      expect(await page.getByTestId('optimise-apply').isDisabled()).toBe(true);
      await page.screenshot({ path: SCREENSHOTS + 'optimiser-other-creature.png' });
      // Redo returns to Luxo, where they apply again.
      await page.locator('#redo').click();
      await page.waitForFunction(() => window.windupApp!.doc().creature.name === 'Luxo');
      expect(await page.getByTestId('optimise-apply').isEnabled()).toBe(true);
      expect(await page.getByTestId('gallery-item').first().isEnabled()).toBe(true);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);

  // Under the ensemble objective (the default) racing scores candidates member by member: the best
  // kept for Stop must be a whole point's objective, which Node recomputes from the applied gait.
  for (const strategy of ['cmaes', 'random-delta'] as const) {
    it(`Stop keeps the best gait phase 2 found (${strategy}, ensemble objective); Apply best gives it (bug 2)`, async () => {
      const app = await openApp(env.browser(), env.url());
      try {
        const { page } = app;
        await page.locator('#opt-random').fill('12');
        await page.locator('#opt-keep').fill('3');
        await page.locator('#opt-strategy').selectOption(strategy);
        await page.locator('#opt-trials').fill('100000');
        await page.getByTestId('optimise-start').click();
        await page.waitForFunction(() => Number(document.querySelector('[data-testid="score-chart"]')!.getAttribute('data-points')) >= 40, undefined, { timeout: 60_000 });
        await page.getByTestId('optimise-stop').click();
        await untilStatus(page, /^Stopped/);
        const text = await status(page);
        const best = new RegExp(`best so far (-?\\d+\\.\\d+) m \\(mean of ${DEFAULT_ENSEMBLE.members}\\)`).exec(text)?.[1];
        expect(best, text).toBeDefined();
        const card = Number(/(-?\d+\.\d+) m/.exec((await page.getByTestId('gallery-item').first().textContent())!)![1]);
        expect(Number(best)).toBeGreaterThan(card); // phase 2 improved on the best random gait, and that is kept
        // At least the search's own best so far (a speculated point scored in full may be better still).
        expect(Number(best)).toBeGreaterThanOrEqual(Number((await chartAttr(page, 'data-best')).toFixed(3)));
        await page.getByTestId('optimise-apply').click();
        await page.waitForFunction(() => window.windupApp!.doc().gait.provenance?.createdBy === 'windup app');
        const applied = await doc(page);
        const prov = applied.gait.provenance as unknown as { settings: SynthSettings; objective: number; members: number };
        expect(prov.members).toBe(DEFAULT_ENSEMBLE.members);
        const sp = makeSpace(compile(applied.creature), prov.settings.space);
        const r = new Evaluation({ creature: applied.creature, space: prov.settings.space, trial: prov.settings.trial }).evaluate(fromGaitFile(sp, applied.gait));
        expect(r.members).toBe(DEFAULT_ENSEMBLE.members);
        expect(r.score.toFixed(3)).toBe(best);
        expect(r.score).toBe(prov.objective);
        // `score` is the nominal trial's, as the CLI records it: what `windup simulate` reproduces.
        const nominal = runTrial(compile(applied.creature), compileGait(compile(applied.creature), applied.gait), { duration: prov.settings.trial.duration, dt: prov.settings.trial.dt });
        expect((prov as unknown as { score: number }).score).toBe(nominal.distance);
        expect(app.problems).toEqual([]);
      } finally {
        await app.close();
      }
    }, 120_000);
  }

  it('the chart and its export hold every finished trial at "done"; failed trials are drawn apart (bug 9)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await pickCreature(page, 'bounder');
      await page.locator('#opt-random').fill('12');
      await page.locator('#opt-keep').fill('3');
      await page.locator('#opt-trials').fill('30');
      await page.locator('#opt-strategy').selectOption('fixed-range'); // wide steps: some trials fall
      await page.locator('details summary').first().click();
      await page.locator('#opt-fall').selectOption('on');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done/);
      // At once, no waiting for a redraw.
      const [drawn, failed] = [await chartAttr(page, 'data-drawn'), await chartAttr(page, 'data-failed')];
      expect(drawn).toBe(30);
      const reported = Number(/(\d+) of 30 trials failed/.exec(await status(page))?.[1] ?? 0);
      expect(failed).toBe(reported);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Chart SVG' }).click()]);
      const svg = (await readFile((await dl.path())!)).toString();
      expect(marks(svg, 'trials') + marks(svg, 'failed')).toBe(30);
      expect(marks(svg, 'failed')).toBe(reported);
      if (reported > 0) expect(svg).toContain('>failed<');
      await page.getByTestId('score-chart').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'optimiser-failed-trials.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);

  it('an empty chart says where the search is, and that a search stopped during the random gaits drew nothing', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const empty = () => page.getByTestId('score-chart-empty').textContent();
      await page.waitForFunction(() => document.querySelector('[data-testid="score-chart-empty"]') !== null);
      expect(await empty()).toBe('Start an optimisation to see the scores climb');
      await page.locator('#opt-random').fill('2000');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^random gaits: [1-9]/);
      await page.waitForFunction(() => /^Random gaits first/.test(document.querySelector('[data-testid="score-chart-empty"]')?.textContent ?? ''));
      await page.getByTestId('optimise-stop').click();
      await untilStatus(page, /^Stopped/);
      await page.waitForFunction(() => /^Stopped during the random gaits: no improving trials to draw$/.test(document.querySelector('[data-testid="score-chart-empty"]')?.textContent ?? ''));
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);

  it('no stale status at a new start; paused time is left out of trials/s and the ETA (bug 10); N = 0 is refused clearly (bug 12)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.locator('#opt-from').selectOption('editor');
      await page.locator('#opt-trials').fill('10');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done/);
      await page.locator('#opt-trials').fill('100000');
      await page.getByTestId('optimise-start').click();
      expect(await status(page)).not.toMatch(/^done/);
      await untilStatus(page, /^modify-and-test: \d{2,}/);
      await page.getByTestId('optimise-pause').click();
      await new Promise((r) => setTimeout(r, 2500));
      expect(await status(page)).toMatch(/paused/);
      await page.getByTestId('optimise-pause').click();
      await new Promise((r) => setTimeout(r, 500));
      // One snapshot of the status line and the times it was computed from.
      const snap = await page.getByTestId('optimise-status').evaluate((e) => ({ text: e.textContent ?? '', active: Number((e as HTMLElement).dataset.activeS),
        wall: Number((e as HTMLElement).dataset.wallS) }));
      expect(snap.wall - snap.active).toBeGreaterThan(2.3); // the pause is not counted
      const m = /: (\d+) \/ \d+ trials · (\d+) trials\/s/.exec(snap.text)!;
      expect(Math.abs(Number(m[2]) - Number(m[1]) / snap.active)).toBeLessThanOrEqual(0.51); // the rate is over the active time (shown rounded)
      // Stop while paused: the search wakes up to stop, and keeps its best.
      await page.getByTestId('optimise-pause').click();
      await page.getByTestId('optimise-stop').click();
      await untilStatus(page, /^Stopped after \d+ trials; best so far/);
      expect(await page.getByTestId('optimise-start').isEnabled()).toBe(true);

      // Pause holds phase 1 too (its random gaits go to the workers in chunks).
      await page.locator('#opt-from').selectOption('random');
      await page.locator('#opt-random').fill('2000');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^random gaits: [1-9]/);
      await page.getByTestId('optimise-pause').click();
      // The chunk in flight lands (under the ensemble objective a chunk is points × members, on a
      // shared machine that can take a while), then nothing more moves.
      let held = await status(page);
      for (let i = 0; i < 20; i++) {
        await new Promise((r) => setTimeout(r, 500));
        const now = await status(page);
        if (now === held) break;
        held = now;
      }
      await new Promise((r) => setTimeout(r, 1000));
      expect(await status(page)).toBe(held);
      expect(held).toMatch(/paused/);
      await page.getByTestId('optimise-stop').click();
      await untilStatus(page, /^Stopped/);

      await page.locator('#opt-random').fill('0');
      await page.getByTestId('optimise-start').click();
      // The message sits right after the field that caused it (not in the box at the top).
      await page.waitForFunction(() => /Random gaits N/.test(document.querySelector('[data-testid="error-near"]')?.textContent ?? ''));
      expect(await page.getByTestId('error-near').textContent()).not.toMatch(/all 0 random gaits failed/);
      expect(await page.evaluate(() => document.querySelector('[data-testid="error-near"]')!.previousElementSibling?.contains(document.getElementById('opt-random')))).toBe(true);
      expect(await page.getByTestId('errors').textContent()).toBe('');
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);
});
