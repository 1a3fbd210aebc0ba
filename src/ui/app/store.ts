// The app's document (creature file + gait) behind one door: every edit goes through `edit`, so
// undo and redo see all of them. Documents are immutable values (each edit makes a new one);
// consecutive edits with the same `merge` key (a slider being dragged) fold into one undo step.
// The history is bounded in steps and in bytes (MAX_UNDO_STEPS, MAX_UNDO_BYTES), the oldest going
// first. Copies share their strings (a string is immutable), so a huge description costs its
// memory once, not once per step; the size counted is still each snapshot's whole JSON length.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { MAX_UNDO_BYTES, MAX_UNDO_STEPS } from '../../limits.ts';

export interface Doc {
  readonly creature: CreatureFile;
  readonly gait: GaitFile;
}

/** Why listeners are called: an edit, an undo/redo, or a whole new document (load, import). */
export type Change = 'edit' | 'undo' | 'redo' | 'load';
export type Listener = (doc: Doc, change: Change, label: string) => void;

interface Step { doc: Doc; label: string; bytes: number }

const MERGE_MS = 1500; // edits with one merge key closer than this are one undo step

export class Store {
  private past: Step[] = [];
  private future: Step[] = [];
  private currentBytes: number;
  /** Bytes the history holds (past and future snapshots, as JSON length). */
  historyBytes = 0;
  private listeners: Listener[] = [];
  private lastMerge: { key: string; at: number } | null = null;

  constructor(private current: Doc, private readonly limits = { steps: MAX_UNDO_STEPS, bytes: MAX_UNDO_BYTES }) {
    this.currentBytes = jsonBytes(current);
  }

  get doc(): Doc {
    return this.current;
  }

  subscribe(fn: Listener): () => void {
    this.listeners.push(fn);
    return () => (this.listeners = this.listeners.filter((l) => l !== fn));
  }

  /** Applies `fn` to a deep copy of the document; undoable. */
  edit(label: string, fn: (draft: { creature: CreatureFile; gait: GaitFile }) => void, merge?: string): void {
    const draft = cloneJson(this.current) as { creature: CreatureFile; gait: GaitFile };
    fn(draft);
    const now = performance.now();
    const merging = merge !== undefined && this.lastMerge?.key === merge && now - this.lastMerge.at < MERGE_MS;
    this.clearFuture();
    if (!merging) this.pushPast(label);
    this.lastMerge = merge !== undefined ? { key: merge, at: now } : null;
    this.setCurrent(draft);
    this.emit('edit', label);
  }

  /** Replaces the document (a loaded file, a picked gait); undoable unless `history` is false. */
  replace(doc: Doc, label: string, history = true): void {
    this.clearFuture();
    if (history) this.pushPast(label);
    else {
      this.past = [];
      this.historyBytes = 0;
    }
    this.lastMerge = null;
    this.setCurrent(cloneJson(doc) as Doc);
    this.emit(history ? 'edit' : 'load', label);
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  undo(): void {
    const prev = this.past.pop();
    if (!prev) return;
    this.historyBytes -= prev.bytes;
    this.future.push({ doc: this.current, label: prev.label, bytes: this.currentBytes });
    this.historyBytes += this.currentBytes;
    this.current = prev.doc;
    this.currentBytes = prev.bytes;
    this.lastMerge = null;
    this.trim();
    this.emit('undo', prev.label);
  }

  redo(): void {
    const next = this.future.pop();
    if (!next) return;
    this.historyBytes -= next.bytes;
    this.past.push({ doc: this.current, label: next.label, bytes: this.currentBytes });
    this.historyBytes += this.currentBytes;
    this.current = next.doc;
    this.currentBytes = next.bytes;
    this.lastMerge = null;
    this.trim();
    this.emit('redo', next.label);
  }

  /** Undo steps kept (for tests and the status line). */
  get historySteps(): number {
    return this.past.length + this.future.length;
  }

  private setCurrent(doc: Doc): void {
    this.current = doc;
    this.currentBytes = jsonBytes(doc);
  }

  private clearFuture(): void {
    for (const s of this.future) this.historyBytes -= s.bytes;
    this.future = [];
  }

  private pushPast(label: string): void {
    this.past.push({ doc: this.current, label, bytes: this.currentBytes });
    this.historyBytes += this.currentBytes;
    this.trim();
  }

  /** Drops the oldest undo steps, then the farthest redo steps, until both limits hold. */
  private trim(): void {
    const over = () => this.past.length + this.future.length > this.limits.steps || this.historyBytes > this.limits.bytes;
    while (over() && this.past.length > 0) this.historyBytes -= this.past.shift()!.bytes;
    while (over() && this.future.length > 0) this.historyBytes -= this.future.shift()!.bytes;
  }

  private emit(change: Change, label: string): void {
    for (const l of this.listeners) l(this.current, change, label);
  }
}

/**
 * A deep copy of JSON data that shares its strings (immutable, so sharing is safe) and walks with
 * an explicit stack, so that deep nesting cannot overflow the call stack as structuredClone does.
 */
export function cloneJson<T>(value: T): T {
  const copy = (v: unknown): unknown => (Array.isArray(v) ? new Array(v.length) : v !== null && typeof v === 'object' ? {} : v);
  const root = copy(value);
  const stack: [unknown, unknown][] = [[value, root]];
  while (stack.length > 0) {
    const [from, to] = stack.pop()!;
    if (Array.isArray(from)) {
      const out = to as unknown[];
      for (let i = 0; i < from.length; i++) {
        const c = copy(from[i]);
        out[i] = c;
        if (c !== from[i]) stack.push([from[i], c]);
      }
    } else if (from !== null && typeof from === 'object') {
      const out = to as Record<string, unknown>;
      for (const k of Object.keys(from)) {
        const f = (from as Record<string, unknown>)[k];
        if (f === undefined) continue;
        const c = copy(f);
        // defineProperty: a key named __proto__ is data, not the prototype.
        Object.defineProperty(out, k, { value: c, enumerable: true, writable: true, configurable: true });
        if (c !== f) stack.push([f, c]);
      }
    }
  }
  return root as T;
}

/** The length of `JSON.stringify(value)`, near enough, without building the string (iterative). */
export function jsonBytes(value: unknown): number {
  let n = 0;
  const stack: unknown[] = [value];
  while (stack.length > 0) {
    const v = stack.pop();
    if (typeof v === 'string') n += v.length + 2;
    else if (typeof v === 'number') n += 8;
    else if (typeof v === 'boolean' || v === null) n += 5;
    else if (Array.isArray(v)) {
      n += 2 + v.length;
      for (const x of v) stack.push(x);
    } else if (typeof v === 'object') {
      const keys = Object.keys(v);
      n += 2;
      for (const k of keys) {
        n += k.length + 4;
        stack.push((v as Record<string, unknown>)[k]);
      }
    }
  }
  return n;
}
