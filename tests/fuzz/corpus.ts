// The shipped files as the fuzzers' seeds: every creature of public/creatures/index.json with
// every one of its gaits, as raw text and as parsed JSON (the mutators work on copies).
import { readFileSync } from 'node:fs';

const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');

export interface SeedPair {
  creatureName: string; // file name without .json
  gaitName: string;
  creatureText: string;
  gaitText: string;
  creature: Record<string, unknown>;
  gait: Record<string, unknown>;
}

export function shippedPairs(): SeedPair[] {
  const manifest = JSON.parse(read('creatures/index.json')) as { creatures: { file: string; gaits: string[] }[] };
  const out: SeedPair[] = [];
  for (const { file, gaits } of manifest.creatures) {
    const creatureText = read(`creatures/${file}`);
    for (const g of gaits) {
      const gaitText = read(`gaits/${g}`);
      out.push({
        creatureName: file.replace(/\.json$/, ''), gaitName: g.replace(/\.json$/, ''),
        creatureText, gaitText, creature: JSON.parse(creatureText), gait: JSON.parse(gaitText),
      });
    }
  }
  return out;
}
