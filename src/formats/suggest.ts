// "did you mean …?": the candidate a misspelt name most likely stands for, by edit distance.
import { MAX_NAME_LENGTH } from '../limits.ts';

/** The candidate nearest `name` (edit distance, ties: the first), if it is near enough to
 *  be a slip: at most a third of the name's length, between 1 and 3 edits. Case differences
 *  alone count as one edit. Bounded: names longer than any valid one get no suggestion. */
export function closest(name: string, candidates: Iterable<string>): string | undefined {
  if (name.length > MAX_NAME_LENGTH) return undefined;
  const limit = Math.min(3, Math.max(1, Math.floor(name.length / 3)));
  let best: string | undefined, bestD = limit + 1;
  for (const c of candidates) {
    if (c === name || c.length > MAX_NAME_LENGTH || Math.abs(c.length - name.length) >= bestD) continue;
    const d = c.toLowerCase() === name.toLowerCase() ? 1 : distance(name, c, bestD);
    if (d < bestD) { best = c; bestD = d; }
  }
  return best;
}

/** Edit distance of a and b, a swap of neighbours counting as one edit ("bsae" → "base";
 *  optimal string alignment), or `stop` as soon as it cannot be below `stop`. */
function distance(a: string, b: string, stop: number): number {
  let before = new Array<number>(b.length + 1), prev = new Array<number>(b.length + 1), row = new Array<number>(b.length + 1);
  for (let j = 0; j <= b.length; j++) prev[j] = j;
  for (let i = 1; i <= a.length; i++) {
    row[0] = i;
    let least = i;
    for (let j = 1; j <= b.length; j++) {
      let d = Math.min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) d = Math.min(d, before[j - 2] + 1);
      row[j] = d;
      if (d < least) least = d;
    }
    if (least >= stop) return stop;
    [before, prev, row] = [prev, row, before];
  }
  return prev[b.length];
}
