// Findings of issue 9 that are fixed on other branches (src/formats, src/sim, src/cli, src/ui):
// until they are merged, the fuzz properties count a violation of these kinds instead of failing.
// The coordinator empties this list after the merge (FUZZ_STRICT=1 ignores it already), and
// known.fuzz.test.ts holds one shrunk counterexample of each as `it.fails`, which turns red as
// soon as the fix is in, as a reminder to remove the kind here and make it a plain `it`.
import type { Figures, Kind, Violation } from './checks.ts';

export const KNOWN_KINDS: readonly Kind[] = [
  'cli-hang', // src/cli + src/formats: --dt 1e-12 runs for ever, /dev/zero is read without end (findings 1, 5)
  'cli-output', // src/cli: `work[j.name] = …` drops a joint named __proto__ (finding 7)
  'control-chars', // src/cli: names, paths and flags reach stderr unescaped (finding 8)
];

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
