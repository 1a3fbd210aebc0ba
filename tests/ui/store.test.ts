import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { fitGait } from '../../src/ui/files/fit-gait.ts';
import { MAX_UNDO_BYTES, MAX_UNDO_STEPS } from '../../src/limits.ts';
import { cloneJson, jsonBytes, Store } from '../../src/ui/app/store.ts';

const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8')) as CreatureFile;
const gait = JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8')) as GaitFile;

describe('Store', () => {
  it('edit makes a new document and undo / redo walk the history', () => {
    const store = new Store({ creature, gait });
    const first = store.doc;
    store.edit('a', (d) => (d.gait.poses[0].A1 = 120));
    expect(store.doc.gait.poses[0].A1).toBe(120);
    expect(first.gait.poses[0].A1).toBe(110); // the old document is untouched
    store.undo();
    expect(store.doc).toBe(first);
    store.redo();
    expect(store.doc.gait.poses[0].A1).toBe(120);
    expect(store.canRedo).toBe(false);
  });

  it('edits with one merge key fold into a single undo step; a new edit clears redo', () => {
    const store = new Store({ creature, gait });
    for (const v of [111, 112, 113]) store.edit('drag', (d) => (d.gait.poses[0].A1 = v), 'A1');
    store.undo();
    expect(store.doc.gait.poses[0].A1).toBe(110);
    store.redo();
    store.undo();
    store.edit('other', (d) => (d.gait.poses[1].A1 = 115));
    expect(store.canRedo).toBe(false);
  });

  it('listeners hear every change with its kind', () => {
    const store = new Store({ creature, gait });
    const seen: string[] = [];
    store.subscribe((_d, change, label) => seen.push(`${change}:${label}`));
    store.edit('x', (d) => (d.gait.interpolation = 'linear'));
    store.undo();
    store.redo();
    store.replace({ creature, gait }, 'load', false);
    expect(seen).toEqual(['edit:x', 'undo:x', 'redo:x', 'load:load']);
    expect(store.canUndo).toBe(false);
  });
});

describe('Store history limits', () => {
  it('keeps at most MAX_UNDO_STEPS steps, dropping the oldest', () => {
    const store = new Store({ creature, gait });
    for (let i = 0; i < MAX_UNDO_STEPS + 30; i++) store.edit(`e${i}`, (d) => (d.gait.poses[0].A1 = 100 + (i % 30)));
    expect(store.historySteps).toBe(MAX_UNDO_STEPS);
    let undone = 0;
    while (store.canUndo) { store.undo(); undone++; }
    expect(undone).toBe(MAX_UNDO_STEPS);
    expect(store.doc.gait.poses[0].A1).toBe(100 + (29 % 30)); // 230 edits, 200 kept: the oldest state left is the one after edit 29
  });

  it('keeps the history under its byte limit, counting each snapshot at its JSON length', () => {
    const one = JSON.stringify({ creature, gait }).length;
    const store = new Store({ creature, gait }, { steps: 1000, bytes: 10 * one });
    for (let i = 0; i < 50; i++) store.edit(`e${i}`, (d) => (d.gait.poses[0].A1 = 100 + (i % 20)));
    expect(store.historyBytes).toBeLessThanOrEqual(10 * one);
    expect(store.historySteps).toBeGreaterThanOrEqual(8);
    expect(store.historySteps).toBeLessThanOrEqual(11);
    // Undo and redo move snapshots between the two stacks; the bound holds throughout.
    for (let i = 0; i < 5; i++) store.undo();
    for (let i = 0; i < 2; i++) store.redo();
    expect(store.historyBytes).toBeLessThanOrEqual(10 * one);
    expect(store.historyBytes).toBe(recount(store));
  });

  it('a creature with a 50 MB description: 100 edits, the history stays under MAX_UNDO_BYTES and memory bounded', () => {
    const big: CreatureFile = { ...creature, description: 'd'.repeat(50 * 1024 * 1024) };
    const heap0 = process.memoryUsage().heapUsed;
    const store = new Store({ creature: big, gait });
    for (let i = 0; i < 100; i++) store.edit(`edit ${i}`, (d) => (d.gait.poses[0].A1 = 100 + (i % 20)));
    expect(store.historyBytes).toBeLessThanOrEqual(MAX_UNDO_BYTES);
    expect(store.doc.creature.description!.length).toBe(50 * 1024 * 1024);
    const grown = process.memoryUsage().heapUsed - heap0;
    console.log(`100 edits of a creature with a 50 MB description: history ${store.historyBytes} B in ${store.historySteps} steps, heap grew ${(grown / 1e6).toFixed(1)} MB`);
    // 100 full copies would be 5 GB; the copies share the string, so the heap holds it about once.
    expect(grown).toBeLessThan(200 * 1024 * 1024);
    // An ordinary edit afterwards still undoes.
    const small = new Store({ creature, gait });
    small.edit('x', (d) => (d.gait.poses[0].A1 = 121));
    small.undo();
    expect(small.doc.gait.poses[0].A1).toBe(110);
  });
});

describe('cloneJson and jsonBytes', () => {
  it('copies deeply (the copy can be edited apart), keeps __proto__ as a key, and survives deep nesting', () => {
    const doc = { creature, gait };
    const c = cloneJson(doc);
    expect(c).toEqual(doc);
    c.gait.poses[0].A1 = 1;
    expect(gait.poses[0].A1).toBe(110);
    const odd = JSON.parse('{"__proto__": {"x": 1}, "a": [1, "s", null, true]}');
    const oc = cloneJson(odd);
    expect(Object.keys(oc)).toEqual(['__proto__', 'a']);
    expect(Object.getPrototypeOf(oc)).toBe(Object.prototype);
    expect(JSON.stringify(oc)).toBe(JSON.stringify(odd));
    let deep: unknown = 0;
    for (let i = 0; i < 100_000; i++) deep = { p: [deep] };
    expect(() => cloneJson(deep)).not.toThrow();
    expect(jsonBytes(deep)).toBeGreaterThan(100_000);
  });

  it('estimates the JSON length within 25 % for the shipped documents', () => {
    const exact = JSON.stringify({ creature, gait }).length;
    const est = jsonBytes({ creature, gait });
    console.log(`luxo + hop: JSON ${exact} characters, estimate ${est}`);
    expect(Math.abs(est - exact) / exact).toBeLessThan(0.25);
  });
});

function recount(store: Store): number {
  const s = store as unknown as { past: { bytes: number }[]; future: { bytes: number }[] };
  return [...s.past, ...s.future].reduce((n, x) => n + x.bytes, 0);
}

describe('fitGait', () => {
  it('clamps poses into the joint ranges, fills missing joints mid-range and drops unknown ones', () => {
    const g = fitGait(creature, { ...gait, poses: [{ A1: 500, Z: 3 } as Record<string, number>] , durations: [0.1] });
    expect(g.poses).toEqual([{ A1: 130, A2: -105 }]);
    expect(fitGait(creature, null).poses).toHaveLength(3);
  });
});
