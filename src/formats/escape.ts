// Control characters shown as visible text: a file can name a joint "\x1b[2J" (clear the screen)
// or put a CR or a line break in a name to overwrite or fake what is printed around it. Every
// character a terminal or a one-line message may act on becomes `\x1b`-style text: C0 controls,
// DEL, the C1 controls (0x9b is a one-byte CSI), the line and paragraph separators, and the bidi
// overrides and isolates that reorder what follows them. Used by the loaders' messages and by the
// CLI's terminal output, so a name reads the same in both.
export const UNSAFE = /[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;
export const UNSAFE_BUT_NEWLINE = /[\x00-\x09\x0b-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;

const NAMED: Record<string, string> = { '\n': '\\n', '\r': '\\r', '\t': '\\t' };

export function visible(c: string): string {
  const named = NAMED[c];
  if (named) return named;
  const code = c.charCodeAt(0);
  return code <= 0xff ? `\\x${code.toString(16).padStart(2, '0')}` : `\\u${code.toString(16).padStart(4, '0')}`;
}

/** One line of text with every control character escaped (a newline too: `\n`). */
export function escapeControls(text: string): string {
  return text.replace(UNSAFE, visible);
}
