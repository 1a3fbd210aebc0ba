// One batch of points scored three ways — in this thread, in worker_threads and in the app's Web
// Workers — for the tests that the three are bit-identical (plain scores and ensemble members).
import type { Browser } from 'playwright-core';
import type { EvalJob, EvalResult } from '../../src/search/evaluation.ts';
import { createInlineEvaluator } from '../../src/search/evaluator.ts';
import { createNodePool } from '../../src/search/node-pool.ts';

export interface ThreeWays { inline: EvalResult[]; threads: EvalResult[]; web: EvalResult[]; pageErrors: string[] }

export async function evaluateThreeWays(browser: Browser, url: string, job: EvalJob, points: number[][]): Promise<ThreeWays> {
  const xs = () => points.map((p) => Float64Array.from(p));
  const inline = await createInlineEvaluator(job).evaluate(xs());
  const pool = createNodePool(job, { workers: 2 });
  const threads = await pool.evaluate(xs());
  await pool.close();
  const page = await browser.newPage();
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.windupTest !== undefined);
  const web = await page.evaluate(([j, p]) => window.windupTest!.evaluateInWorkers(j, p, 2), [job, points] as const);
  await page.close();
  return { inline, threads, web, pageErrors };
}
