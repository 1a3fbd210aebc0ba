import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeShare, encodeShare } from '../../src/formats/share-link.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { memoryStorage, readEntry, saveSession, sessionKey } from '../../src/ui/autosave.ts';
import { durationLimits, eventFromKey, eventKey, eventOptions, parseField, scaleDurations, setEvent } from '../../src/ui/editor-input.ts';
import { scoreGait } from '../../src/ui/trial-score.ts';

const read = (path: string) => JSON.parse(readFileSync(`public/${path}`, 'utf8'));
const LUXO: CreatureFile = read('creatures/luxo.json');
const HOP: GaitFile = read('gaits/luxo-hop.json');

describe('editor number fields', () => {
  it('clamps out-of-range numbers and says so; refuses empty and non-numeric input instead of reading 0', () => {
    expect(parseField('-500', -150, -60)).toEqual({ ok: true, value: -150, clamped: true });
    expect(parseField('-100', -150, -60)).toEqual({ ok: true, value: -100, clamped: false });
    expect(parseField('', -150, -60)).toEqual({ ok: false });
    expect(parseField('   ', 110, 130)).toEqual({ ok: false });
    expect(parseField('abc', 110, 130)).toEqual({ ok: false });
  });

  it('bounds durations by max(1 ms, 10 steps) and 10 s, also when the period scales them', () => {
    expect(durationLimits(LUXO)).toEqual([1e-3, 10]);
    expect(durationLimits({ ...LUXO, simulation: { dt: 5e-4 } })).toEqual([5e-3, 10]);
    const r = scaleDurations([0.12, 0.12, 0.12], 0.003, [1e-3, 10]);
    expect(r).toEqual({ durations: [0.001, 0.001, 0.001], clamped: false });
    const skew = scaleDurations([0.998, 0.001, 0.001], 0.5, [1e-3, 10]);
    expect(skew.clamped).toBe(true);
    expect(Math.min(...skew.durations)).toBe(1e-3);
    expect(scaleDurations([1, 2], 300, [1e-3, 10])).toEqual({ durations: [10, 10], clamped: true });
  });
});

describe('event transitions in the editor', () => {
  it('offers touchdown and lift-off of each link with contacts, any contact or each one', () => {
    const opts = eventOptions(LUXO);
    expect(opts.map((o) => o.group)).toEqual(LUXO.links.filter((l) => l.contacts?.length).map((l) => l.name));
    for (const { events } of opts) for (const ev of events) expect(eventFromKey(eventKey(ev))).toEqual(ev);
    expect(eventFromKey('')).toBeNull();
  });

  it('keeps the version tag honest: /2 while a state has an event, /1 without the field when none has', () => {
    const g = structuredClone(HOP);
    setEvent(g, 1, { on: 'touchdown', link: 'base', contact: 0 });
    expect(g.format).toBe('windup-gait/2');
    expect(g.events).toEqual([null, { on: 'touchdown', link: 'base', contact: 0 }, null]);
    setEvent(g, 1, null);
    expect(g).toEqual(HOP);
  });

  it('a share link and the autosave carry an event gait exactly, and it scores the same after the trip', async () => {
    const g = structuredClone(HOP);
    setEvent(g, 1, { on: 'touchdown', link: 'base' });
    g.durations[1] = 0.3;
    const back = await decodeShare(await encodeShare({ creature: LUXO, gait: g }));
    if (!back.ok) throw new Error(back.errors.join('\n'));
    expect(back.value.gait).toEqual(g);
    expect(JSON.stringify(back.value.gait)).toBe(JSON.stringify(g));
    expect(scoreGait(LUXO, back.value.gait).distance).toBe(scoreGait(LUXO, g).distance);
    expect(scoreGait(LUXO, g).distance).not.toBe(scoreGait(LUXO, { ...HOP, durations: g.durations }).distance);
    const storage = memoryStorage();
    expect(saveSession(storage, 'a1', 'Luxo · events', { creature: LUXO, gait: g }, {}, new Date(0)).ok).toBe(true);
    const loaded = readEntry(storage, sessionKey('a1'));
    expect(loaded.ok && loaded.session.state.gait).toEqual(g);
  });
});
