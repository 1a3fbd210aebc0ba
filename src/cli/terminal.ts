// Text bound for a terminal, every control character shown as visible text (src/formats/escape.ts
// says which and why); usage texts keep the newlines they mean, JSON stays the same JSON.
import { escapeControls, UNSAFE_BUT_NEWLINE, visible } from '../formats/escape.ts';

/** One line of text with every control character escaped (a newline too: `\n`). */
export function terminalSafe(text: string): string {
  return escapeControls(text);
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
