// Text bound for a terminal: a file can name a joint "\x1b[2J" (clear the screen) or put a CR in a
// name to overwrite what was printed before it. Every character a terminal may act on is shown as
// visible `\x1b`-style text instead: C0 controls (newline too, unless the caller means one), DEL,
// the C1 controls (0x9b is a one-byte CSI), the line and paragraph separators, and the bidi
// overrides and isolates that reorder what follows them.
const UNSAFE = /[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;
const UNSAFE_BUT_NEWLINE = /[\x00-\x09\x0b-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;

const NAMED: Record<string, string> = { '\n': '\\n', '\r': '\\r', '\t': '\\t' };

function visible(c: string): string {
  const named = NAMED[c];
  if (named) return named;
  const code = c.charCodeAt(0);
  return code <= 0xff ? `\\x${code.toString(16).padStart(2, '0')}` : `\\u${code.toString(16).padStart(4, '0')}`;
}

/** One line of text with every control character escaped (a newline too: `\n`). */
export function terminalSafe(text: string): string {
  return text.replace(UNSAFE, visible);
}

/** Several lines we mean as lines (usage texts): newlines kept, every other control escaped. */
export function terminalSafeLines(text: string): string {
  return text.replace(UNSAFE_BUT_NEWLINE, visible);
}

/** JSON.stringify output made terminal-safe and still the same JSON: it already escapes C0
 *  controls inside strings, not DEL, C1, U+2028/9 or bidi controls, which can only occur inside
 *  strings, where `\uXXXX` denotes the same character. */
export function terminalSafeJson(json: string): string {
  return json.replace(UNSAFE_BUT_NEWLINE, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
}
