// Browser tests of the Analysis tab: the joint plots and energy table of Luxo's gait; a small
// bifurcation diagram and a sweep computed in Web Workers equal, number for number, what the Node
// library computes for the same inputs, while the page keeps painting; clicking a column loads the
// value undoably; the phase diagram and periodicity. Screenshots as in helpers.ts (SCREENSHOTS).
import { readFile } from 'node:fs/promises';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { bifurcationColumn } from '../../src/analysis/bifurcation.ts';
import { linspace, type Files } from '../../src/analysis/parameter-path.ts';
import { sweepRow } from '../../src/analysis/sweep.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';
import { expectSmooth, openApp, readMainThread, SCREENSHOTS, watchMainThread } from './helpers.ts';
import { useServedApp } from './served-app.ts';

const env = useServedApp();

const doc = (page: Page) => page.evaluate(() => structuredClone(window.windupApp!.doc()) as Files);
const hook = <K extends keyof NonNullable<Window['windupAnalysis']>>(page: Page, k: K) =>
  page.evaluate((key) => window.windupAnalysis![key], k) as Promise<NonNullable<Window['windupAnalysis']>[K]>;

async function openAnalysis(page: Page, view: string): Promise<void> {
  await page.getByRole('tab', { name: 'Analysis' }).click();
  await page.locator(`#an-tab-${view}`).click();
}


describe('analysis tab', () => {
  it('joint plots of Luxo (desired, actual, torque; hold and linear) and the energy table', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await openAnalysis(page, 'joints');
      await page.waitForFunction(() => !!window.windupAnalysis?.joints);
      const files = await doc(page);
      expect(files.creature.name.toLowerCase()).toBe('luxo');
      const tr = (await hook(page, 'joints'))!;
      // The energy table's work is the trial's own, joint by joint.
      const m = compile(files.creature);
      const r = runTrial(m, compileGait(m, files.gait), { duration: 2, traceEvery: 1 });
      for (const row of tr.energy) expect(row.work).toBe(r.work[m.jointBody.get(row.joint)!]);
      expect(tr.effort).toBeCloseTo(r.effort, 6);
      expect(tr.energy.reduce((a, x) => a + x.workShare, 0)).toBeCloseTo(1, 12);
      expect(await page.getByTestId('energy-table').locator('tr').count()).toBe(2 + files.creature.joints.length);
      expect(tr.joints.A1.t.length).toBeGreaterThan(500);
      const angle = page.getByTestId('chart-joint-angle');
      await expect.poll(() => angle.locator('path[stroke-dasharray="5 3"]').count()).toBe(1);
      await page.locator('#an-compare').check();
      await expect.poll(() => angle.locator('path[stroke-dasharray="5 3"]').count()).toBe(2);
      console.log(`joint plots, hold and linear: ${await page.getByTestId('joints-status').getAttribute('data-ms')} ms in the main thread`);
      const svg = await angle.evaluate((e) => e.outerHTML);
      expect(svg).toContain('A1 angle (deg)');
      expect(svg).toContain('desired (linear)');
      expect(svg).toContain('time (s)');
      // Exports as a standalone SVG.
      const [d] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-joint-angle').click()]);
      expect(d.suggestedFilename()).toBe('windup-joint-angle.svg');
      expect((await readFile((await d.path())!)).toString()).toMatch(/^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
      await page.screenshot({ path: SCREENSHOTS + 'app-analysis-joints.png' });

      // The other creatures: a passive joint has work but no effort.
      for (const name of ['cheetah', 'bounder']) {
        await page.getByTestId('creature-select').selectOption({ label: name });
        await page.waitForFunction((n) => window.windupApp!.doc().creature.name.toLowerCase() === n
          && Object.keys(window.windupAnalysis!.joints!.joints).length === window.windupApp!.doc().creature.joints.length, name);
        const other = (await hook(page, 'joints'))!;
        for (const row of other.energy) if (row.kind === 'passive') expect(row.effort).toBe(0);
        expect(await page.getByTestId('energy-table').locator('tr').count()).toBe(2 + other.energy.length);
      }
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 60_000);

  it('a small bifurcation run in workers equals bifurcationColumn, the page keeps painting, a click loads a column', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await openAnalysis(page, 'bifurcation');
      await page.locator('#bif-param').selectOption('period');
      await page.locator('#bif-from').fill('0.3');
      await page.locator('#bif-to').fill('0.4');
      await page.locator('#bif-steps').fill('4');
      await page.locator('#bif-cycles').fill('12');
      await page.locator('#bif-transient').fill('6');
      await page.locator('#bif-var').selectOption('root.y');
      await watchMainThread(page);
      await page.locator('#play').click();
      await page.getByTestId('bif-run').click();
      await page.waitForFunction(() => (document.querySelector('[data-testid="bif-status"]')!.textContent ?? '').startsWith('done'));
      const run = (await hook(page, 'bifurcation'))!;
      const files = await doc(page);
      expect(run.values).toEqual(linspace(0.3, 0.4, 4));
      for (const [i, v] of run.values.entries()) {
        const node = bifurcationColumn(files, 'period', v, { cycles: 12, transient: 6, variable: 'root.y' });
        expect(run.columns[i]).toEqual(node);
        expect(node.samples.length).toBe(7);
      }

      // The CSV has the CLI's columns, a row per kept sample.
      const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-bifurcation-csv').click()]);
      const lines = (await readFile((await dl.path())!)).toString().trim().split('\n');
      expect(lines[0]).toBe('value,status,period,cycle,root.y');
      expect(lines.length).toBe(1 + 4 * 7);
      expect(lines[1]).toBe(`0.3,ok,${run.columns[0]!.period ?? ''},6,${run.columns[0]!.samples[0]}`);

      // A long run is cancelled: the queued values are dropped and the panel is free again.
      await page.locator('#bif-steps').fill('400');
      await page.getByTestId('bif-run').click();
      await page.waitForFunction(() => /^[1-9]\d* \/ 400 values/.test(document.querySelector('[data-testid="bif-status"]')!.textContent ?? ''));
      await page.getByTestId('bif-cancel').click();
      await page.waitForFunction(() => (document.querySelector('[data-testid="bif-status"]')!.textContent ?? '').startsWith('Cancelled after'));
      expect(await page.getByTestId('bif-run').isEnabled()).toBe(true);

      // A bigger diagram for the picture, while the live view plays.
      await page.locator('#bif-from').fill('0.08');
      await page.locator('#bif-steps').fill('40');
      await page.locator('#bif-cycles').fill('150');
      await page.locator('#bif-transient').fill('100');
      await page.locator('#bif-var').selectOption('upper.y');
      await page.getByTestId('bif-run').click();
      await page.waitForFunction(() => (document.querySelector('[data-testid="bif-status"]')!.textContent ?? '').startsWith('done: 40 values'), null, { timeout: 90_000 });
      const perf = await readMainThread(page, 'the bifurcation runs');
      console.log(`longest redraw of the bifurcation chart: ${await page.getByTestId('chart-bifurcation').getAttribute('data-draw-ms')} ms`);
      expectSmooth(perf, expect);
      await page.locator('#play').click();
      const chart = page.getByTestId('chart-bifurcation');
      await chart.scrollIntoViewIfNeeded();
      expect(await chart.evaluate((e) => e.outerHTML)).toContain('period 1');
      await page.screenshot({ path: SCREENSHOTS + 'app-analysis-bifurcation.png' });

      // Click the column at the right end (period 0.4): it loads into the editor, undoably.
      const before = await doc(page);
      const box = (await chart.boundingBox())!;
      await page.mouse.click(box.x + box.width * (1 - 14 / 420), box.y + box.height / 2);
      await page.waitForFunction(() => Math.abs(window.windupApp!.doc().gait.durations.reduce((a, b) => a + b, 0) - 0.4) < 1e-12);
      await page.locator('#undo').click();
      expect(await doc(page)).toEqual(before);
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 150_000);

  it('a sweep in workers equals sweepRow, normalised to the nominal row; falls are marked', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await openAnalysis(page, 'sweep');
      await runSweep(page, 'joints.A1.actuator.kp', 0, 30, 4, 1);
      await page.waitForFunction(() => (document.querySelector('[data-testid="sweep-status"]')!.textContent ?? '').startsWith('done'));
      const run = (await hook(page, 'sweep'))!;
      const files = await doc(page);
      const strip = ({ speedN: _a, effortN: _b, shareN: _c, ...rest }: Record<string, unknown>) => rest;
      for (const [i, v] of run.values.entries()) {
        const node = sweepRow(files, 'joints.A1.actuator.kp', v, { duration: 1 });
        expect(strip(run.result!.rows[i] as unknown as Record<string, unknown>)).toEqual(strip(node as unknown as Record<string, unknown>));
      }
      const nominal = sweepRow(files, 'joints.A1.actuator.kp', files.creature.joints[0].actuator!.kp, { duration: 1 });
      expect(run.result!.nominal.speed).toBe(nominal.speed);
      expect(run.result!.nominal.speedN).toBe(1);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-sweep-csv').click()]);
      const lines = (await readFile((await dl.path())!)).toString().trim().split('\n');
      expect(lines[0]).toBe('value,status,distance,speed,effort,share,speedN,effortN,shareN,work.A1,work.A2,reason');
      expect(lines.length).toBe(5);

      // The cheetah's back stiffness (Fig. 12), with the robust gait synthesised at the nominal back
      // (docs/analysis.md): kp = 0 falls, every stiffer back stands.
      await page.getByTestId('creature-select').selectOption({ label: 'cheetah' });
      await page.waitForFunction(() => window.windupApp!.doc().creature.name.toLowerCase() === 'cheetah');
      await page.getByRole('tab', { name: 'Creature' }).click();
      await page.locator('#import-file').setInputFiles('public/gaits/cheetah-calm-synth.json');
      await page.waitForFunction(() => window.windupApp!.doc().gait.provenance?.createdBy === 'windup synth');
      await page.getByRole('tab', { name: 'Analysis' }).click();
      expect(await page.locator('#sweep-param').inputValue()).toBe('joints.*.passive.kd');
      await runSweep(page, 'joints.*.passive.kp', 0, 0.5, 16, 4);
      await page.waitForFunction(() => (document.querySelector('[data-testid="sweep-status"]')!.textContent ?? '').startsWith('done: 16 values'), null, { timeout: 90_000 });
      const backRun = (await hook(page, 'sweep'))!;
      const back = backRun.result!;
      expect(back.shareOf).toEqual(['B1', 'B2']);
      expect(back.rows.map((x) => x.status)).toEqual(['fell', ...Array(15).fill('ok')]);
      expect(await page.getByTestId('chart-sweep').evaluate((e) => e.outerHTML)).toContain('>fell<');
      await page.getByTestId('chart-sweep').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'app-analysis-sweep.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 150_000);

  it('a sweep with perturbed starts (Starts M) equals sweepRow with members; mean and min–max are drawn and exported', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await openAnalysis(page, 'sweep');
      await runSweep(page, 'joints.A1.actuator.kp', 0.03, 0.07, 3, 1, 3);
      await page.waitForFunction(() => (document.querySelector('[data-testid="sweep-status"]')!.textContent ?? '').startsWith('done'));
      const run = (await hook(page, 'sweep'))!;
      const files = await doc(page);
      for (const [i, v] of run.values.entries()) {
        const node = sweepRow(files, 'joints.A1.actuator.kp', v, { duration: 1, members: 3 });
        expect(run.result!.rows[i].ensemble).toEqual(node.ensemble === undefined ? undefined : { ...node.ensemble, ...pickN(run.result!.rows[i].ensemble!) });
        expect(run.result!.rows[i].ensemble!.speed).toEqual(node.ensemble!.speed);
      }
      const svg = await page.getByTestId('chart-sweep').evaluate((e) => e.outerHTML);
      expect(svg).toContain('mean of 3, min–max');
      const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-sweep-csv').click()]);
      const lines = (await readFile((await dl.path())!)).toString().trim().split('\n');
      expect(lines[0].split(',').slice(11, 15)).toEqual(['members', 'up', 'fell', 'failed']);
      expect(lines[0].split(',')).toContain('speedN.max');
      expect(lines.length).toBe(4);
      await page.getByTestId('chart-sweep').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'app-analysis-sweep-ensemble.png' });
      // A count out of range runs clamped, and the field and the status say what ran.
      await page.locator('#sweep-members').fill('-3');
      await page.getByTestId('sweep-run').click();
      await page.waitForFunction(() => (document.querySelector('[data-testid="sweep-status"]')!.textContent ?? '').includes('done'));
      expect(await page.getByTestId('sweep-status').textContent()).toMatch(/^Starts M -3 → 0 \(a whole number in 0–64\) · done/);
      expect(await page.locator('#sweep-members').inputValue()).toBe('0');
      expect((await hook(page, 'sweep'))!.result!.nominal.ensemble).toBeUndefined();
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 150_000);

  it('phase diagram and periodicity of the current gait (in a worker)', async () => {
    const app = await openApp(env.browser(), env.url());
    try {
      const { page } = app;
      await openAnalysis(page, 'phase');
      expect(await page.locator('#phase-x').inputValue()).toBe('base.angle');
      expect(await page.locator('#phase-y').inputValue()).toBe('base.y');
      await page.waitForFunction(() => /period|no period|failed/.test(document.querySelector('[data-testid="period-result"]')!.textContent ?? '')
        && !!window.windupAnalysis?.phase, null, { timeout: 60_000 });
      const p = (await hook(page, 'period'))!;
      expect(p.samples.length).toBe(201);
      expect(Number.isFinite(p.lyapunov.perSecond)).toBe(true);
      await page.screenshot({ path: SCREENSHOTS + 'app-analysis-phase.png' });

      // The hop at T = 170 ms (the chaotic band of docs/analysis.md): the views follow the editor.
      await page.locator('#period-var').selectOption('upper.y');
      await page.locator('#period').fill('170');
      await page.locator('#period').press('Enter');
      await page.waitForFunction(() => {
        const p = window.windupAnalysis?.period;
        return !!p && p.variable === 'upper.y' && Math.abs(window.windupApp!.doc().gait.durations.reduce((a, b) => a + b, 0) - 0.17) < 1e-5
          && /period|no period/.test(document.querySelector('[data-testid="period-result"]')!.textContent ?? '')
          && (window.windupAnalysis!.phase?.t.length ?? 0) > 0;
      }, null, { timeout: 20_000 }).catch(async (e) => {
        console.log(await page.evaluate(() => JSON.stringify({ v: window.windupAnalysis?.period?.variable, d: window.windupApp!.doc().gait.durations,
          r: document.querySelector('[data-testid="period-result"]')!.textContent, errors: document.querySelector('[data-testid="errors"]')!.textContent })));
        throw e;
      });
      await page.waitForFunction(() => !/computing/.test(document.querySelector('[data-testid="period-result"]')!.textContent ?? ''), null, { timeout: 60_000 });
      console.log(`periodicity at T = 170 ms: ${await page.getByTestId('period-result').textContent()}`);
      await page.getByTestId('chart-return-map').scrollIntoViewIfNeeded();
      await page.screenshot({ path: SCREENSHOTS + 'app-analysis-period.png' });
      expect(app.problems).toEqual([]);
    } finally {
      await app.close();
    }
  }, 90_000);
});

/** The normalised bands of a row (they depend on the nominal row, which sweepRow alone does not know). */
function pickN(e: { speedN: unknown; effortN: unknown; shareN: unknown }) {
  return { speedN: e.speedN, effortN: e.effortN, shareN: e.shareN };
}

/** Fills the sweep form and starts the sweep (members: Starts M, absent = the single trial). */
async function runSweep(page: Page, param: string, from: number, to: number, steps: number, duration: number, members?: number): Promise<void> {
  await page.locator('#sweep-param').selectOption(param);
  for (const [id, v] of [['from', from], ['to', to], ['steps', steps], ['duration', duration], ['members', members ?? 0]] as const)
    await page.locator(`#sweep-${id}`).fill(String(v));
  await page.getByTestId('sweep-run').click();
}
