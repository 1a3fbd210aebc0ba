// The header's Gait menu: it loads a shipped gait of the current creature, and it shows which one
// the editor holds — its name while the gait equals that file, "name (modified)" after edits to
// it, "custom" for one that came from elsewhere (a search, a file, a link) or was never shipped.
import type { GaitFile } from '../../formats/types.ts';
import { entryLabel, loadShippedGait, type Entry } from '../files/shipped.ts';
import type { Doc } from './store.ts';

/** The gait's control content (poses, timing, …) as a canonical string: provenance and notes aside. */
export function gaitContent(g: GaitFile): string {
  const { provenance: _p, description: _d, creatureFile: _c, ...rest } = g;
  const sort = (v: unknown): unknown => Array.isArray(v) ? v.map(sort)
    : v && typeof v === 'object' ? Object.fromEntries(Object.keys(v).sort().map((k) => [k, sort((v as Record<string, unknown>)[k])])) : v;
  return JSON.stringify(sort(rest));
}

export class GaitMenu {
  private files: string[] = [];
  private known = new Map<string, string>(); // file → content
  private base: string | null = null; // the shipped gait the editor's gait was last equal to
  private readonly info = new Option('', '');
  private creature = '';

  constructor(private readonly select: HTMLSelectElement, private readonly entries: Entry[]) {
    this.info.disabled = true;
  }

  /** A new creature: its shipped gaits, fetched to recognise them. */
  async setCreature(doc: Doc): Promise<void> {
    const name = doc.creature.name;
    this.creature = name;
    const entry = this.entries.find((e) => entryLabel(e) === name.toLowerCase());
    this.files = entry?.gaits ?? (entry?.gait ? [entry.gait] : []);
    this.known.clear();
    this.base = null;
    this.select.replaceChildren(this.info, ...this.files.map((f) => new Option(f.replace(/\.json$/, ''), f)));
    this.select.disabled = this.files.length === 0;
    this.show(doc);
    const loaded = await Promise.all(this.files.map((f) => loadShippedGait(f, doc.creature).then((g) => [f, gaitContent(g)] as const, () => null)));
    if (this.creature !== name) return; // another creature meanwhile
    for (const l of loaded) if (l) this.known.set(l[0], l[1]);
    this.show(doc);
  }

  /** Shows the editor's gait in the menu; `whole` when it arrived whole (a search, a file), not by edits. */
  show(doc: Doc, whole = false): void {
    if (whole) this.base = null;
    const mine = gaitContent(doc.gait);
    const match = this.files.find((f) => this.known.get(f) === mine);
    const fetched = this.known.size > 0;
    if (match) {
      this.base = match;
      this.info.textContent = 'shipped gaits…';
      this.select.value = match;
      this.select.title = `The editor holds the shipped gait ${match}`;
      return;
    }
    const name = (f: string) => f.replace(/\.json$/, '');
    this.info.textContent = this.base ? `${name(this.base)} (modified)` : this.files.length === 0 || fetched ? 'custom' : 'shipped gaits…';
    this.select.value = '';
    this.select.title = this.base ? `The editor's gait is ${name(this.base)} with changes; pick a shipped gait to load it`
      : fetched || this.files.length === 0 ? 'The editor holds a custom gait (not one of the shipped files); pick a shipped gait to load it' : 'Load a shipped gait';
  }
}
