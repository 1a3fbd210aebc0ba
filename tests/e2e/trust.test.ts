// Browser tests of the trust verdicts the app shows beside every score (issue 8 items 2 and 7, the
// app walk's bug 3): the editor's score, the gallery cards, the optimiser's best and the chart's
// final point carry robust / knife-edge / chaotic / fell, computed in Web Workers with the same
// numbers as Node's assessTrust; the optimiser's ensemble settings round-trip through a share link.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { assessTrust, trustSummary, VERDICTS, type TrustOptions } from '../../src/analysis/trust.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { shareUrl } from '../../src/formats/share-link.ts';
import { DEFAULT_ENSEMBLE } from '../../src/search/evaluation.ts';
import { openApp, SCREENSHOTS, searchBudget } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();
const luxo: CreatureFile = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
const VERDICT_WAIT = 120_000; // a full verdict is several seconds of one worker on a shared machine

const doc = (page: Page) => page.evaluate(() => window.windupApp!.doc());
/** The settled verdict word of the badge inside `slot` (waits while it is "checking…"). */
async function settled(page: Page, slot: string): Promise<string> {
  const badge = page.locator(`${slot} [data-testid="verdict"]`).first();
  await page.waitForFunction((sel) => {
    const b = document.querySelector(`${sel} [data-testid="verdict"]`);
    return !!b && !b.hasAttribute('hidden') && b.getAttribute('data-verdict') !== 'checking';
  }, slot, { timeout: VERDICT_WAIT });
  return (await badge.getAttribute('data-verdict'))!;
}
const untilStatus = (page: Page, re: RegExp, timeout = 120_000) =>
  page.waitForFunction((src) => new RegExp(src).test(document.querySelector('[data-testid="optimise-status"]')!.textContent ?? ''), re.source, { timeout });
/** JSON round trip, as the badge carries it (−0, Infinity would not survive; the summary has neither). */
const viaJson = <T>(x: T): T => JSON.parse(JSON.stringify(x));

describe('trust verdicts in Chromium', () => {
  it('the editor score carries its verdict: luxo-hop robust, equal bit for bit to Node; T = 150 ms chaotic, marked', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      const hop = await doc(page);
      expect(await settled(page, '[data-testid="score-verdict"]')).toBe('robust');
      const badge = page.locator('[data-testid="score-verdict"] [data-testid="verdict"]');
      expect(await badge.textContent()).toBe('robust');
      const title = (await badge.getAttribute('title'))!;
      for (const word of ['period 1', 'λ', 'dt, dt/2, dt/4', 'mean ± SE', 'Checked with 16 perturbed starts']) expect(title).toContain(word);
      // The browser's verdict (Web Workers, split into tasks) is Node's in-thread one, every number.
      const node = trustSummary(assessTrust(hop.creature, hop.gait, { duration: 4 }));
      expect(JSON.parse((await badge.getAttribute('data-summary'))!)).toEqual(viaJson(node));
      await page.locator('.readout.score').screenshot({ path: SCREENSHOTS + 'app-score-verdict.png' });

      // All three durations 50 ms (T = 150 ms, the chaotic band of the hop's bifurcation diagram).
      await page.evaluate(() => window.windupApp!.store.edit('fast hop', (d) => (d.gait.durations = d.gait.durations.map(() => 0.05))));
      expect(await settled(page, '[data-testid="score-verdict"]')).toBe('chaotic');
      expect(await badge.textContent()).toBe('⚠ chaotic');
      expect(await badge.getAttribute('title')).toMatch(/No period found/);
      await page.locator('.readout.score').screenshot({ path: SCREENSHOTS + 'app-score-chaotic.png' });
      // The hook the app's verdicts run through equals Node on another input and scaled-down options too.
      const fast: GaitFile = { ...hop.gait, durations: hop.gait.durations.map(() => 0.05) };
      const o: TrustOptions = { members: 3, cycles: 40, duration: 1 };
      const web = await page.evaluate(([c, g, opt]) => window.windupTest!.assessTrust(c, g, opt), [hop.creature, fast, o] as const);
      expect(viaJson(web)).toEqual(viaJson(assessTrust(hop.creature, fast, o)));
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 240_000);

  it('gallery cards, the best score and the chart’s final point carry verdicts; the chart marks the best', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await searchBudget(page, { random: 12, keep: 3, trials: 20 });
      expect(await page.locator('#opt-objective').inputValue()).toBe('ensemble'); // the CLI's default
      expect(Number(await page.locator('#opt-members').inputValue())).toBe(DEFAULT_ENSEMBLE.members);
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done/);
      expect(await page.getByTestId('optimise-status').textContent()).toMatch(new RegExp(`best -?\\d+\\.\\d{3} m \\(mean of ${DEFAULT_ENSEMBLE.members}\\)`));
      const best = await settled(page, '[data-testid="best-verdict"]');
      expect(VERDICTS).toContain(best);
      await page.waitForFunction(() => [...document.querySelectorAll('[data-testid="gallery-item"] [data-testid="verdict"]')]
        .every((b) => b.getAttribute('data-verdict') !== 'checking'), undefined, { timeout: VERDICT_WAIT });
      const cards = await page.locator('[data-testid="gallery-item"] [data-testid="verdict"]').all();
      expect(cards).toHaveLength(3);
      for (const c of cards) {
        expect(VERDICTS).toContain(await c.getAttribute('data-verdict'));
        expect(await c.getAttribute('title')).toMatch(/scaled down for gallery cards: 4 starts, 60 cycles/);
        // Not robust is marked by more than a colour.
        if ((await c.getAttribute('data-verdict')) !== 'robust') expect(await c.textContent()).toMatch(/^⚠/);
      }
      await page.waitForFunction((v) => document.querySelector('[data-testid="score-chart"] [data-role="final"]')?.getAttribute('data-verdict') === v, best);
      expect(await page.getByTestId('score-chart').getAttribute('data-final-verdict')).toBe(best);
      await page.locator('.gallery').screenshot({ path: SCREENSHOTS + 'app-gallery-verdicts.png' });
      await page.getByTestId('score-chart').screenshot({ path: SCREENSHOTS + 'app-chart-verdict.png' });
      await page.screenshot({ path: SCREENSHOTS + 'app-optimise.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 300_000);

  it('offers the periodic objective (CLI --objective periodic) and says what the best is the mean of', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await searchBudget(page, { random: 6, keep: 2, trials: 6 });
      await page.locator('details summary').first().click();
      await page.locator('#opt-objective').selectOption('periodic');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done/);
      expect(await page.getByTestId('optimise-status').textContent()).toMatch(new RegExp(`best -?\\d+\\.\\d{3} m \\(periodic mean of ${DEFAULT_ENSEMBLE.members}\\)`));
      expect(await page.getByTestId('score-chart').textContent()).toContain('weighted distance, 4-s trial (m)'); // not a plain distance
      // The label fits inside the chart (the first, longer one was cut at both ends at 1280 × 720).
      const fit = await page.evaluate(() => {
        const svg = document.querySelector('[data-testid="score-chart"]') as SVGSVGElement;
        const t = [...svg.querySelectorAll('text')].find((e) => e.textContent!.startsWith('weighted distance'))!;
        const a = t.getBoundingClientRect(), b = svg.getBoundingClientRect();
        return { inside: a.top >= b.top - 0.5 && a.bottom <= b.bottom + 0.5, hint: t.querySelector('title')?.textContent ?? '' };
      });
      expect(fit.inside).toBe(true);
      expect(fit.hint).toMatch(/repeat weight/);
      await page.reload();
      await page.waitForFunction(() => window.windupApp !== undefined);
      expect(await page.locator('#opt-objective').inputValue()).toBe('periodic'); // autosaved with the other settings
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 240_000);

  it('the ensemble settings round-trip through a share link; out-of-range values are refused by name', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.locator('details summary').first().click();
      await page.locator('#opt-objective').selectOption('single');
      await page.locator('#opt-members').fill('12');
      await page.locator('#opt-members').dispatchEvent('change');
      await page.locator('#opt-race').selectOption('off');
      await page.locator('#opt-require').selectOption('on');
      await page.waitForTimeout(300); // the link follows the last change
      const href = (await page.getByTestId('share-link').getAttribute('href'))!;
      const other = await openApp(env.browser(), '', { path: href });
      try {
        const values = await other.page.evaluate(() => ['objective', 'members', 'race', 'require'].map((k) => document.querySelector<HTMLInputElement>(`#opt-${k}`)!.value));
        expect(values).toEqual(['single', '12', 'off', 'on']);
        expect(other.problems).toEqual([]);
      } finally {
        await other.close();
      }
      // A crafted link with M = 999 and a made-up objective: refused, naming the fields; defaults kept.
      const d = await doc(page);
      const bad = await shareUrl(env.url(), { creature: d.creature, gait: d.gait, settings: { members: '999', objective: 'magic', race: 'off', random: '2.5' } });
      const third = await openApp(env.browser(), '', { path: bad, clean: false });
      try {
        await third.page.waitForFunction(() => /Ensemble M/.test(document.querySelector('[data-testid="errors"]')!.textContent ?? ''));
        const errs = (await third.page.getByTestId('errors').textContent())!;
        expect(errs).toMatch(/Ensemble M: must be in 1–256 \(got 999\)/);
        expect(errs).toMatch(/Objective: no option "magic"/);
        expect(errs).toMatch(/Random gaits N: must be a whole number \(got 2\.5\)/); // a count is never rounded silently
        const values = await third.page.evaluate(() => ['objective', 'members', 'race'].map((k) => document.querySelector<HTMLInputElement>(`#opt-${k}`)!.value));
        expect(values).toEqual(['ensemble', String(DEFAULT_ENSEMBLE.members), 'off']); // the valid one is taken
      } finally {
        await third.close();
      }
      // An old link's "Robust starts" (the legacy perturbed starts) opens as the ensemble of that size.
      const old = await shareUrl(env.url(), { creature: d.creature, gait: d.gait, settings: { robust: '8', objective: undefined } });
      const fourth = await openApp(env.browser(), '', { path: old });
      try {
        const values = await fourth.page.evaluate(() => ['objective', 'members'].map((k) => document.querySelector<HTMLInputElement>(`#opt-${k}`)!.value));
        expect(values).toEqual(['ensemble', '8']);
        expect(await fourth.page.locator('#opt-robust').count()).toBe(0);
      } finally {
        await fourth.close();
      }
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 120_000);

  it('bug 3: improving random card #3 by fixed range, single objective, is not presented as a plain number', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await page.locator('#opt-random').fill('60');
      await page.locator('#opt-trials').fill('60');
      await page.locator('details summary').first().click();
      await page.locator('#opt-objective').selectOption('single'); // as at the time of the app walk
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done/);
      await page.getByTestId('gallery-item').nth(2).click();
      await page.locator('#opt-from').selectOption('editor');
      await page.locator('#opt-strategy').selectOption('fixed-range');
      await page.locator('#opt-trials').fill('120');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done/);
      const verdict = await settled(page, '[data-testid="best-verdict"]');
      const badge = page.locator('[data-testid="best-verdict"] [data-testid="verdict"]');
      const text = (await page.getByTestId('optimise-status').textContent())!;
      const summary = JSON.parse((await badge.getAttribute('data-summary'))!);
      console.log(`bug 3 now: ${text} → ${verdict}; single at dt, dt/2, dt/4 ${summary.single.join(', ')}`);
      expect(verdict).not.toBe('robust');
      expect(await badge.textContent()).toMatch(/^⚠/);
      expect(await page.getByTestId('score-chart').getAttribute('data-final-verdict')).toBe(verdict);
      await page.locator('#panel-optimise').screenshot({ path: SCREENSHOTS + 'app-bug3-verdict.png' });

      // The same search with "require robust": the finalists are checked in order; the result is the
      // first robust one, or the status says none was and the best stays marked.
      await page.locator('#opt-require').selectOption('on');
      await page.getByTestId('optimise-start').click();
      await untilStatus(page, /^done.*(robust finalist \d+ of \d+|no robust gait among the \d+ finalists)/, 400_000);
      const required = (await page.getByTestId('optimise-status').textContent())!;
      const after = await settled(page, '[data-testid="best-verdict"]');
      console.log(`bug 3 with require robust: ${required} → ${after}`);
      if (/robust finalist/.test(required)) expect(after).toBe('robust');
      else expect(after).not.toBe('robust');
      await page.getByTestId('optimise-apply').click();
      await page.waitForFunction(() => window.windupApp!.doc().gait.provenance?.createdBy === 'windup app');
      const prov = (await doc(page)).gait.provenance as unknown as { requireRobust: boolean; trust: { verdict: string }; finalists: unknown[] };
      expect(prov.requireRobust).toBe(true);
      expect(prov.trust.verdict).toBe(after);
      expect(prov.finalists.length).toBeGreaterThan(0);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 900_000);
});
