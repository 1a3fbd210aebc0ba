import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeShare, encodeShare } from '../../src/formats/share-link.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { memoryStorage, readEntry, saveSession, sessionKey } from '../../src/ui/sessions/autosave.ts';
import { durationLimits, eventFromKey, eventKey, eventOptions, parseAngle, parseDurationMs, parseField, roundTo, scaleDurations, setEvent, showAngle, showMs, userAngle, userSeconds } from '../../src/ui/editor/editor-input.ts';
import { EDITOR_MAX_DURATION, EDITOR_MIN_DURATION_STEPS, MAX_DT, MAX_DURATION, MIN_DT, MIN_DURATION } from '../../src/limits.ts';
import { parseGait } from '../../src/formats/gait-file.ts';
import { scoreGait } from '../../src/ui/score/trial-score.ts';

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

  it('stores a typed angle rounded to 0.01°, and a field shows exactly the stored number', () => {
    expect(parseAngle('-100.123456', -150, -60)).toEqual({ ok: true, value: -100.12, clamped: false });
    expect(parseAngle('-500', -150, -60)).toEqual({ ok: true, value: -150, clamped: true });
    expect(parseAngle('', -150, -60)).toEqual({ ok: false });
    expect(parseAngle('12.345', 0, 12.34)).toEqual({ ok: true, value: 12.34, clamped: true });
    // Every rounded angle reads back from its text as the same double, over a whole range.
    for (let i = -15000; i <= 15000; i += 7) {
      const v = userAngle(i / 100 + 0.0049);
      const shown = showAngle(v);
      expect(shown.exact).toBe(true);
      expect(Number(shown.text)).toBe(v);
      expect(parseAngle(shown.text, -150, 150)).toEqual({ ok: true, value: v, clamped: false });
    }
    // A search's angle keeps its digits: shown rounded, marked as not exact, never changed by showing it.
    const full = 110.59966845437884;
    expect(showAngle(full)).toEqual({ text: '110.6', exact: false });
    expect(showAngle(-68.53712)).toEqual({ text: '-68.54', exact: false });
    expect(showAngle(-60)).toEqual({ text: '-60', exact: true });
  });

  it('stores a typed duration rounded to 0.01 ms and shows it exactly; a full-precision one is marked', () => {
    const limits = durationLimits(LUXO);
    expect(parseDurationMs('123.456', limits)).toEqual({ ok: true, value: 0.12346, clamped: false });
    expect(parseDurationMs('0', limits)).toEqual({ ok: true, value: 1e-3, clamped: true });
    expect(parseDurationMs('100000', limits)).toEqual({ ok: true, value: EDITOR_MAX_DURATION, clamped: true });
    expect(parseDurationMs(' ', limits)).toEqual({ ok: false });
    for (let i = 100; i <= 1_000_000; i += 997) {
      const v = userSeconds(i / 100);
      const shown = showMs(v);
      expect(shown.exact).toBe(true);
      expect(parseDurationMs(shown.text, limits)).toEqual({ ok: true, value: v, clamped: false });
    }
    expect(showMs(0.12)).toEqual({ text: '120', exact: true });
    expect(showMs(0.3518218947612)).toEqual({ text: '351.82', exact: false });
    expect(roundTo(-68.535, 1)).toBe(-68.5);
  });

  it('the editor floor is a few steps, never below a file\'s MIN_DURATION or one step; the ceiling is within MAX_DURATION', () => {
    for (const dt of [MIN_DT, 1e-5, 5e-5, 1e-4, 3.3e-4, 1e-3, MAX_DT]) {
      const [lo, hi] = durationLimits({ ...LUXO, simulation: { dt } });
      expect(lo).toBeGreaterThanOrEqual(MIN_DURATION);
      expect(lo).toBeGreaterThanOrEqual(EDITOR_MIN_DURATION_STEPS * dt * (1 - 1e-12));
      expect(lo).toBeLessThan(EDITOR_MIN_DURATION_STEPS * dt + 1e-3 + 1e-5);
      expect(showMs(lo).exact).toBe(true);
      expect(hi).toBeLessThanOrEqual(MAX_DURATION);
      expect(hi).toBeGreaterThan(lo);
    }
    // T = 1 ms on three states: every state at the floor, none shorter than dt, and the gait is valid.
    const r = scaleDurations(HOP.durations, 0.001, durationLimits(LUXO));
    expect(r).toEqual({ durations: [1e-3, 1e-3, 1e-3], clamped: true });
    expect(Math.min(...r.durations)).toBeGreaterThanOrEqual(LUXO.simulation.dt);
    const g = { ...HOP, durations: r.durations };
    expect(parseGait(g, LUXO).ok).toBe(true);
  });

  it('a period scaled to T adds up to T as typed (to 0.01 ms), each state keeping its share', () => {
    const r = scaleDurations([0.12, 0.12, 0.12], 0.17, [1e-3, 10]);
    expect(r).toEqual({ durations: [0.05667, 0.05667, 0.05666], clamped: false });
    expect(Math.abs(r.durations.reduce((a, b) => a + b, 0) - 0.17)).toBeLessThan(1e-15);
    for (const T of [0.1, 0.2345, 0.5, 0.77777, 1.3]) {
      const d = scaleDurations([0.1, 0.27, 0.0531, 0.2], T, [1e-3, 10]).durations;
      expect(showMs(d.reduce((a, b) => a + b, 0)).text).toBe(String(roundTo(T * 1000, 2)));
      for (const x of d) expect(showMs(x).exact).toBe(true);
    }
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
