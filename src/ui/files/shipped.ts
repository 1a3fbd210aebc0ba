// The creatures and gaits shipped in public/: the manifest and loading one entry as a document.
import { parseCreatureText, parseGaitText } from '../../formats/index.ts';
import { fitGait } from './fit-gait.ts';
import type { Doc } from '../app/store.ts';

/** A shipped creature: its file, the gait it opens with, and every gait shipped for it. */
export interface Entry { file: string; gait?: string; gaits?: string[] }

const base = import.meta.env.BASE_URL;

export async function fetchText(path: string): Promise<string> {
  const response = await fetch(`${base}${path}`);
  if (!response.ok) throw new Error(`${path}: HTTP ${response.status}`);
  return response.text();
}

export async function loadManifest(): Promise<Entry[]> {
  return (JSON.parse(await fetchText('creatures/index.json')) as { creatures: Entry[] }).creatures;
}

export async function loadEntry(entry: Entry): Promise<Doc> {
  const parsed = parseCreatureText(await fetchText(`creatures/${entry.file}`));
  if (!parsed.ok) throw new Error(`creatures/${entry.file}:\n${parsed.errors.join('\n')}`);
  if (!entry.gait) return { creature: parsed.value, gait: fitGait(parsed.value, null) };
  const g = parseGaitText(await fetchText(`gaits/${entry.gait}`), parsed.value);
  if (!g.ok) throw new Error(`gaits/${entry.gait}:\n${g.errors.join('\n')}`);
  return { creature: parsed.value, gait: g.value };
}

export const entryLabel = (e: Entry) => e.file.replace(/\.json$/, '');

/** One of the shipped gaits of the current creature, validated against it. */
export async function loadShippedGait(file: string, creature: Doc['creature']): Promise<Doc['gait']> {
  const g = parseGaitText(await fetchText(`gaits/${file}`), creature);
  if (!g.ok) throw new Error(`gaits/${file}:\n${g.errors.join('\n')}`);
  return g.value;
}
