// A fixture: Luxo and its hop with every name replaced by one that Object.prototype also has.
import { readFileSync } from 'node:fs';
import { serialiseCreature, serialiseGait } from '../../src/formats/index.ts';

const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');

/** Canonical texts (what serialise writes); `__proto__` is a real own key (JSON.parse makes it one). */
export function hostileNames(): { creatureText: string; gaitText: string } {
  const rename = (t: string) => t
    .replaceAll('"A1"', '"__proto__"').replaceAll('"A2"', '"constructor"')
    .replaceAll('"base"', '"toString"').replaceAll('"lower"', '"hasOwnProperty"').replaceAll('"upper"', '"__proto__"');
  return {
    creatureText: serialiseCreature(JSON.parse(rename(read('creatures/luxo.json')))),
    gaitText: serialiseGait(JSON.parse(rename(read('gaits/luxo-hop.json')))),
  };
}
