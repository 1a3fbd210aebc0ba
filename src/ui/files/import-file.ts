// Reading a creature or gait file the user picked. A gait is checked against the current creature
// (or the creature it embeds); a creature brings its gait along if the joints still fit, else a
// neutral one. Never replaces anything itself: it returns the new document or the errors.
import { parseCreature, parseGait } from '../../formats/index.ts';
import { parseJsonText } from '../../formats/issues.ts';
import type { CreatureFile, GaitFile, Result } from '../../formats/types.ts';
import { MAX_FILE_BYTES } from '../../limits.ts';
import { fitGait } from './fit-gait.ts';
import type { Doc } from '../app/store.ts';

const MB = (n: number) => `${(n / (1024 * 1024)).toFixed(1)} MB`;

/** Refuses a file over MAX_FILE_BYTES from its size alone, before anything reads it. */
export function fileTooLarge(size: number): string | null {
  return size > MAX_FILE_BYTES ? `the file is ${MB(size)}, over the ${MB(MAX_FILE_BYTES)} limit of creature and gait files` : null;
}

/** The same limit for text pasted into the JSON editor (characters: each is at least one byte). */
export function textTooLarge(text: string): string | null {
  return text.length > MAX_FILE_BYTES ? `the text is ${MB(text.length)} characters, over the ${MB(MAX_FILE_BYTES)} limit of creature files` : null;
}

const isObject = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);

export function docFromText(text: string, current: Doc): Result<Doc> {
  const big = textTooLarge(text);
  if (big) return { ok: false, errors: [big] };
  const json = parseJsonText(text);
  if (!json.ok) return json;
  const v = json.value;
  // Any windup-gait/… tag is read as a gait, so that another version gets the gait loader's
  // message naming the gait format (not the creature loader's).
  if (isObject(v) && typeof v.format === 'string' && v.format.startsWith('windup-gait/')) {
    const embedded = 'creatureFile' in v;
    const g = embedded ? parseGait(v) : parseGait(v, current.creature);
    if (!g.ok) return g;
    const creature = embedded ? (g.value.creatureFile as CreatureFile) : current.creature;
    const { creatureFile: _c, ...gait } = g.value;
    return { ok: true, value: { creature, gait: gait as GaitFile } };
  }
  // Anything else is read as a creature, so a file without a format gets the creature loader's
  // message about `format`.
  const c = parseCreature(v);
  if (!c.ok) return c;
  const sameJoints = c.value.name === current.creature.name;
  return { ok: true, value: { creature: c.value, gait: fitGait(c.value, sameJoints ? current.gait : null) } };
}
