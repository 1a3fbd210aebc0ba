// Kinds of violation the fuzz properties tolerate (count, not fail). Empty: every finding of issue 9
// is fixed, and known.fuzz.test.ts keeps one shrunk counterexample of each as a regression test.
// A new finding that cannot be fixed at once goes here with the issue that will fix it, and its
// counterexample into known.fuzz.test.ts as `it.fails` (red as soon as the fix lands).
import type { Figures, Kind, Violation } from './checks.ts';

export const KNOWN_KINDS: readonly Kind[] = [];

const ALL: readonly Kind[] = ['throw', 'stack-overflow', 'error-format', 'too-many-problems', 'timing-limit', 'size-limit', 'depth-limit',
  'non-finite-success', 'round-trip', 'names-not-data', 'storage-changed', 'cli-exit', 'cli-hang', 'cli-output', 'control-chars'];

/** FUZZ_STRICT=1: nothing is tolerated. FUZZ_KNOWN=all or a comma list: exactly those (to survey
 *  every finding in one run, or to shrink one kind at a time). */
export const KNOWN: ReadonlySet<Kind> = new Set(
  process.env.FUZZ_STRICT ? [] : process.env.FUZZ_KNOWN === 'all' ? ALL
    : process.env.FUZZ_KNOWN !== undefined ? (process.env.FUZZ_KNOWN.split(',').filter(Boolean) as Kind[]) : KNOWN_KINDS,
);

/** Seeded runs: the same cases every run (FUZZ_SEED overrides, to explore further by hand). */
export const SEED = process.env.FUZZ_SEED ? Number(process.env.FUZZ_SEED) : 9;

/** Records a case's violations; throws (fails the property) on any kind not known. */
export function judge(fig: Figures, violations: Violation[], startMs: number): void {
  fig.maxCaseMs = Math.max(fig.maxCaseMs, performance.now() - startMs);
  for (const v of violations) {
    fig.violations[v.kind] = (fig.violations[v.kind] ?? 0) + 1;
    fig.examples[v.kind] ??= v.detail.slice(0, 160);
    if (KNOWN.has(v.kind)) fig.known[v.kind] = (fig.known[v.kind] ?? 0) + 1;
  }
  const bad = violations.filter((v) => !KNOWN.has(v.kind));
  if (bad.length > 0) throw new Error(bad.map((v) => `${v.kind}: ${v.detail}`).join('\n'));
}
