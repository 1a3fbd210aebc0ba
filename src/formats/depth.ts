// Nesting depth, measured without recursion: a value nested thousands deep overflows the stack of
// any recursive walk (structuredClone, zod, JSON.stringify), so the loaders measure it first and
// refuse beyond MAX_JSON_DEPTH with one line. The path shown is that of the first few levels.
import { MAX_FILE_BYTES } from '../limits.ts';
import type { Path } from './issues.ts';

/** Levels of the path shown in a "nested deeper than" message: `provenance.settings.log…`. */
const SHOWN = 3;

/** The path (first levels) to the first array or object of `text` nested deeper than `max`, or
 *  null. Reads the text as JSON only as far as it must: brackets outside strings, and object keys
 *  of the first levels for the path. One linear pass, before JSON.parse builds anything. */
export function jsonTextDepth(text: string, max: number): Path | null {
  const isArray: boolean[] = []; // per open level
  const comp: (string | number)[] = []; // per shown level: the key or index being read
  let expectKey = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === 34) { // a string: jump to its closing quote (one not escaped by an odd run of backslashes)
      let j = i;
      for (;;) {
        j = text.indexOf('"', j + 1);
        if (j < 0) return null; // unterminated: JSON.parse will say so
        let b = 0;
        while (text.charCodeAt(j - 1 - b) === 92) b++;
        if (b % 2 === 0) break;
      }
      if (expectKey && isArray.length <= SHOWN) comp[isArray.length - 1] = keyOf(text.slice(i, j + 1));
      expectKey = false;
      i = j;
    } else if (c === 91 || c === 123) { // [ {
      if (isArray.length >= max) return comp.slice(0, Math.min(SHOWN, isArray.length));
      isArray.push(c === 91);
      if (isArray.length <= SHOWN) comp[isArray.length - 1] = 0;
      expectKey = c === 123;
    } else if (c === 93 || c === 125) { // ] }
      isArray.pop();
      expectKey = false;
    } else if (c === 44 && isArray.length > 0) { // ,
      if (isArray[isArray.length - 1]) { if (isArray.length <= SHOWN) (comp[isArray.length - 1] as number)++; }
      else expectKey = true;
    }
  }
  return null;
}

function keyOf(quoted: string): string {
  try {
    return String(JSON.parse(quoted));
  } catch {
    return quoted.slice(1, -1);
  }
}

/** The same for a value already in memory (parsed elsewhere, or built by code): the path to its
 *  first array or object nested deeper than `max`, or null. Values shared between places are
 *  visited once per place, so the visits are capped too (a JSON text cannot exceed the cap). */
export function valueDepth(value: unknown, max: number): { path: Path; reason: 'deep' | 'large' } | null {
  if (typeof value !== 'object' || value === null) return null;
  // Parallel stacks, no closures: this runs over every value of a file before anything else.
  const values: object[] = [value], depths: number[] = [1], paths: Path[] = [[]];
  let visits = 0;
  while (values.length > 0) {
    const v = values.pop()!, depth = depths.pop()!, path = paths.pop()!;
    if (depth > max) return { path, reason: 'deep' };
    if (++visits > MAX_FILE_BYTES) return { path: [], reason: 'large' };
    const short = path.length < SHOWN;
    if (Array.isArray(v)) {
      for (let i = v.length - 1; i >= 0; i--) {
        const x: unknown = v[i];
        if (typeof x !== 'object' || x === null) continue;
        values.push(x); depths.push(depth + 1); paths.push(short ? [...path, i] : path);
      }
    } else {
      const keys = Object.keys(v);
      for (let i = keys.length - 1; i >= 0; i--) {
        const x: unknown = (v as Record<string, unknown>)[keys[i]];
        if (typeof x !== 'object' || x === null) continue;
        values.push(x); depths.push(depth + 1); paths.push(short ? [...path, keys[i]] : path);
      }
    }
  }
  return null;
}
