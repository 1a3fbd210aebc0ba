// The limits a file is held to before anything else reads it (src/limits.ts): nesting depth, and
// the number of links, joints, contacts and poses. A file over one of them is refused with just
// those lines: validating 125,000 links would say the same thing 125,000 times (and zod's own
// issue lists overflow the stack at that size). The free-form parts (a gait's provenance, a share
// link's settings) are held to the depth and string limits too.
import { MAX_CONTACTS_PER_LINK, MAX_FILE_BYTES, MAX_JSON_DEPTH, MAX_LINKS, MAX_NAME_LENGTH, MAX_POSES, MAX_STRING_LENGTH } from '../limits.ts';
import { valueDepth } from './depth.ts';
import { formatPath, isObject, type Issue, type Path } from './issues.ts';

/** The one line for an `input` nested deeper than MAX_JSON_DEPTH (or absurdly large), else null:
 *  `provenance.settings.log…: nested deeper than 64` (the path is cut after its first levels).
 *  Checked on the whole input before anything else walks it, so it needs no re-rooting. */
export function depthError(input: unknown): string | null {
  const deep = valueDepth(input, MAX_JSON_DEPTH);
  if (!deep) return null;
  if (deep.reason === 'large') return `(file): more than ${MAX_FILE_BYTES} values`;
  return `${formatPath(deep.path)}…: nested deeper than ${MAX_JSON_DEPTH}`;
}

const tooMany = (path: Path, n: number, max: number): Issue =>
  ({ path, message: `must have at most ${max} entries (it has ${n})` });

const entries = (x: unknown): number => (Array.isArray(x) ? x.length : isObject(x) ? Object.keys(x).length : 0);

/** Counts of a creature file over their limits. */
export function creatureCountIssues(c: unknown): Issue[] {
  const out: Issue[] = [];
  if (!isObject(c)) return out;
  if (Array.isArray(c.links)) {
    if (c.links.length > MAX_LINKS) out.push(tooMany(['links'], c.links.length, MAX_LINKS));
    else c.links.forEach((l, i) => {
      if (isObject(l) && Array.isArray(l.contacts) && l.contacts.length > MAX_CONTACTS_PER_LINK)
        out.push(tooMany(['links', i, 'contacts'], l.contacts.length, MAX_CONTACTS_PER_LINK));
    });
  }
  if (Array.isArray(c.joints) && c.joints.length > MAX_LINKS) out.push(tooMany(['joints'], c.joints.length, MAX_LINKS));
  if (isObject(c.initial) && entries(c.initial.jointDeg) > MAX_LINKS) out.push(tooMany(['initial', 'jointDeg'], entries(c.initial.jointDeg), MAX_LINKS));
  return out;
}

/** Counts of a gait file over their limits (its embedded creature is the creature loader's). */
export function gaitCountIssues(g: unknown): Issue[] {
  const out: Issue[] = [];
  if (!isObject(g)) return out;
  for (const field of ['poses', 'durations', 'events'] as const) {
    const x = g[field];
    if (Array.isArray(x) && x.length > MAX_POSES) out.push(tooMany([field], x.length, MAX_POSES));
  }
  if (out.length === 0 && Array.isArray(g.poses))
    g.poses.forEach((p, k) => { if (entries(p) > MAX_LINKS) out.push(tooMany(['poses', k], entries(p), MAX_LINKS)); });
  return out;
}

/** Free-form JSON (provenance, settings): every string at most MAX_STRING_LENGTH characters, every
 *  number finite (so the part round-trips) and every key at most MAX_NAME_LENGTH. Iterative; call after depthIssues has passed. */
export function freeFormIssues(value: unknown, at: Path): Issue[] {
  const out: Issue[] = [];
  const stack: { v: unknown; path: Path }[] = [{ v: value, path: at }];
  while (stack.length > 0) {
    const { v, path } = stack.pop()!;
    if (typeof v === 'string') {
      if (v.length > MAX_STRING_LENGTH) out.push({ path, message: `must be at most ${MAX_STRING_LENGTH} characters (it has ${v.length})` });
    } else if (typeof v === 'number') {
      // JSON has no Infinity: 1e400 parses to it and would be written back as null.
      if (!Number.isFinite(v)) out.push({ path, message: 'must be a finite number' });
    } else if (Array.isArray(v)) {
      for (let i = v.length - 1; i >= 0; i--) stack.push({ v: v[i], path: [...path, i] });
    } else if (isObject(v)) {
      const keys = Object.keys(v);
      for (let i = keys.length - 1; i >= 0; i--) {
        const k = keys[i];
        if (k.length > MAX_NAME_LENGTH) out.push({ path, message: `has a key of ${k.length} characters (at most ${MAX_NAME_LENGTH})` });
        else stack.push({ v: v[k], path: [...path, k] });
      }
    }
  }
  return out;
}
