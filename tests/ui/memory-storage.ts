// An in-memory Storage for the autosave tests; `quota` (characters, over all values) makes setItem
// throw as a browser does when storage is full.
import type { StorageLike } from '../../src/ui/sessions/autosave.ts';

export class MemoryStorage implements StorageLike {
  readonly map = new Map<string, string>();
  constructor(private readonly quota = Infinity) {}
  get length(): number { return this.map.size; }
  key(i: number): string | null { return [...this.map.keys()][i] ?? null; }
  getItem(key: string): string | null { return this.map.get(key) ?? null; }
  setItem(key: string, value: string): void {
    const used = [...this.map].reduce((n, [k, v]) => n + (k === key ? 0 : v.length), 0);
    if (used + value.length > this.quota) {
      const err = new Error("Failed to execute 'setItem' on 'Storage': Setting the value exceeded the quota.");
      err.name = 'QuotaExceededError';
      throw err;
    }
    this.map.set(key, value);
  }
  removeItem(key: string): void { this.map.delete(key); }
  /** A copy of every entry, to show that nothing else changed. */
  snapshot(): Record<string, string> { return Object.fromEntries(this.map); }
}
