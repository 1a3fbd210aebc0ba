// Errors as (path, message) pairs until the end, so that an embedded file's errors can be
// re-rooted (`creatureFile.links[0].mass`) before they are turned into strings. A file may have
// any number of problems (a 5 MB file can have 125,000): they are gathered with loops, never
// `push(...all)` (which overflows the stack), and at most MAX_PROBLEMS_SHOWN are printed, root
// causes before the problems that follow from them.
import type { z } from 'zod';
import { escapeControls } from './escape.ts';
import { MAX_FILE_BYTES, MAX_JSON_DEPTH, MAX_NAME_LENGTH, MAX_PROBLEMS_SHOWN } from '../limits.ts';
import { closest } from './suggest.ts';
import { jsonTextDepth } from './depth.ts';
import type { Result } from './types.ts';

export type Path = readonly (string | number)[];
export interface Issue {
  path: Path;
  message: string;
  /** Follows from another problem of the file (a required key beside a misspelt one): listed
   *  after every problem that does not. */
  followOn?: boolean;
  /** `did you mean "A1"?`: worked out only for the problems shown (it compares names). */
  hint?: () => string | undefined;
}

/** `"name"`, cut short when it is longer than any valid name (such a name is an error itself). */
export const quote = (s: string): string => `"${s.length > MAX_NAME_LENGTH ? `${s.slice(0, MAX_NAME_LENGTH)}…` : s}"`;

/** `links[2].contacts[0][1]`, `initial.jointDeg.A1`; the whole file is `(file)`. */
export function formatPath(path: Path): string {
  let s = '';
  for (const k of path) {
    const key = typeof k === 'string' && k.length > MAX_NAME_LENGTH ? `${k.slice(0, MAX_NAME_LENGTH)}…` : k;
    s += typeof key === 'number' ? `[${key}]` : (s ? '.' : '') + key;
  }
  return s || '(file)';
}

/** Appends `from` to `to` one by one: `to.push(...from)` overflows the stack at ~125,000. */
export function append<T>(to: T[], from: readonly T[]): T[] {
  for (let i = 0; i < from.length; i++) to.push(from[i]);
  return to;
}

/** zod's issues, one per unknown key. An unknown key near a missing one ("lenght" beside a
 *  missing "length") is its misspelling: the unknown key is the root cause, with a hint, and the
 *  `required` a follow-on. `knownKeys`: every field name of the schema, for hints otherwise. */
export function fromZod(error: z.ZodError, knownKeys: readonly string[] = []): Issue[] {
  const out: Issue[] = [];
  const required = new Map<string, Map<string, Issue>>(); // parent path → missing key → its issue
  const unknown: { parent: string; keys: string[]; issues: Issue[] }[] = [];
  for (const iss of error.issues) {
    const path = iss.path.map((k) => (typeof k === 'number' ? k : String(k)));
    if (iss.code === 'unrecognized_keys') {
      const group = { parent: formatPath(path), keys: iss.keys, issues: [] as Issue[] };
      for (const key of iss.keys) {
        const issue: Issue = { path: [...path, key], message: 'unknown field' };
        out.push(issue);
        group.issues.push(issue);
      }
      unknown.push(group);
      continue;
    }
    const issue: Issue = { path, message: iss.message };
    out.push(issue);
    const last = path[path.length - 1];
    if (iss.message === 'required' && typeof last === 'string') {
      const parent = formatPath(path.slice(0, -1));
      if (!required.has(parent)) required.set(parent, new Map());
      required.get(parent)!.set(last, issue);
    }
  }
  // Eager matching for the first unknown keys only (a hostile file may have 100,000 of them).
  let eager = 0;
  for (const { parent, keys, issues } of unknown) {
    const missing = required.get(parent);
    keys.forEach((key, n) => {
      const match = missing && eager++ < EAGER_MATCHES ? closest(key, missing.keys()) : undefined;
      if (match !== undefined) {
        missing!.get(match)!.followOn = true;
        issues[n].hint = () => `did you mean ${quote(match)}?`;
      } else issues[n].hint = () => didYouMean(key, knownKeys);
    });
  }
  return out;
}

/** How many unknown names are matched against the missing ones before the problems are sorted;
 *  beyond that they only get a hint, if shown. */
export const EAGER_MATCHES = 100;

/** ` (did you mean "x"?)` for the candidate closest to `name`, or undefined. */
export function didYouMean(name: string, candidates: Iterable<string>): string | undefined {
  const best = closest(name, candidates);
  return best === undefined ? undefined : `did you mean ${quote(best)}?`;
}

export const prefixed = (prefix: Path, issues: readonly Issue[]): Issue[] => {
  const out: Issue[] = [];
  for (const i of issues) out.push({ ...i, path: [...prefix, ...i.path] });
  return out;
};

/** Deduplicated; root causes first, then follow-ons, each in path order (numbers compare as
 *  numbers: joints[2] before joints[10]); at most MAX_PROBLEMS_SHOWN lines, then `… and K more
 *  problems`. `label` starts every line (`share link: creature.gravity: …`). */
export function toResult<T>(issues: readonly Issue[], value: () => T, label?: string): Result<T> {
  if (issues.length === 0) return { ok: true, value: value() };
  const byLine = new Map<string, Issue>();
  for (const i of issues) {
    const line = `${formatPath(i.path)}: ${i.message}`;
    const seen = byLine.get(line);
    // A problem reported twice is a root cause if either report says so.
    if (!seen || (seen.followOn && !i.followOn)) byLine.set(line, i);
  }
  // The first MAX_PROBLEMS_SHOWN in order, kept in a small sorted buffer: one pass, no full sort
  // of what may be 125,000 lines.
  const top: { key: string; line: string; issue: Issue }[] = [];
  for (const [line, issue] of byLine) {
    const key = sortKey(line, issue.followOn === true);
    if (top.length === MAX_PROBLEMS_SHOWN && key >= top[top.length - 1].key) continue;
    let at = top.length;
    while (at > 0 && top[at - 1].key > key) at--;
    top.splice(at, 0, { key, line, issue });
    if (top.length > MAX_PROBLEMS_SHOWN) top.pop();
  }
  const shown = top.map(({ line, issue }) => {
    const hint = issue.hint?.();
    return hint ? `${line} (${hint})` : line;
  });
  const more = byLine.size - shown.length;
  if (more > 0) shown.push(`… and ${more} more problem${more === 1 ? '' : 's'}`);
  const lines = shown.map(oneLine);
  return { ok: false, errors: label === undefined ? lines : lines.map((l) => `${label}: ${l}`) };
}

/** A problem is one line whatever the file's names hold: line breaks and other control characters
 *  in a key or a quoted name are shown escaped (`\r`, `\n`, `\x1b`), never as themselves. */
export const oneLine = (line: string): string => escapeControls(line);

/** Root causes before follow-ons, then natural order: numbers zero-padded, so that joints[2]
 *  sorts before joints[10] in a plain (locale-free) string comparison. */
function sortKey(line: string, followOn: boolean): string {
  return (followOn ? '1' : '0') + line.replace(/\d+/g, (d) => d.padStart(16, '0'));
}

/** A JSON text's errors: a syntax error is one line, `JSON: <parser message>`; a text nested
 *  deeper than MAX_JSON_DEPTH is refused before it is parsed (`provenance.settings…: nested
 *  deeper than 64`), so no later walk over the value can overflow the stack. */
export function parseJsonText(text: string): { ok: true; value: unknown } | { ok: false; errors: string[] } {
  // A pasted text (the JSON editor) is held to the file limit too; a file within it in bytes is
  // within it in characters.
  if (text.length > MAX_FILE_BYTES) return { ok: false, errors: [`(file): too large: more than ${MAX_FILE_BYTES} characters; refused`] };
  const body = text.replace(/^\uFEFF/, ''); // editors may add a BOM
  const deep = jsonTextDepth(body, MAX_JSON_DEPTH);
  if (deep) return { ok: false, errors: [`${formatPath(deep)}…: nested deeper than ${MAX_JSON_DEPTH}`] }; // as bounds.ts depthError
  try {
    return { ok: true, value: JSON.parse(body) };
  } catch (err) {
    return { ok: false, errors: [oneLine(`JSON: ${(err as Error).message}`)] }; // V8 quotes the text, line breaks and all
  }
}

export const isObject = (x: unknown): x is Record<string, unknown> =>
  typeof x === 'object' && x !== null && !Array.isArray(x);

/** `format` is checked first: a file of another version or kind is not worth reading further. */
export function formatIssue(input: unknown, expected: string, kind: string, other: Record<string, string>): Issue[] {
  if (!isObject(input) || typeof input.format !== 'string' || input.format === expected) return [];
  const f = input.format;
  const message = Object.hasOwn(other, f) ? `"${f}" is a ${other[f]} file, not a ${kind} file` : `unknown format version ${quote(f)} (this version of Windup reads "${expected}")`;
  return [{ path: ['format'], message }];
}
