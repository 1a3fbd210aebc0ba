import { readFileSync } from 'node:fs';
import { deflateRawSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import {
  decodeShare, encodeShare, packShareText, SHARE_MAX_BYTES, SHARE_VERSION, shareUrl, type SharedState,
} from '../../src/formats/share-link.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';

const read = (path: string) => JSON.parse(readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8'));
const LUXO: CreatureFile = read('creatures/luxo.json');
const HOP: GaitFile = read('gaits/luxo-hop.json');
const SETTINGS = { seed: 42, metric: 'distance', optimiser: { strategy: 'fixed-delta', trials: 200, delta: [5, 0.02] }, note: 'ünïcødé ✓' };
const STATE: SharedState = { creature: LUXO, gait: HOP, settings: SETTINGS };

/** The errors of a link that must be refused; fails the test if it is accepted. */
async function errorsOf(fragment: string): Promise<string[]> {
  const r = await decodeShare(fragment);
  if (r.ok) throw new Error(`expected the link to be refused: ${fragment.slice(0, 40)}…`);
  return r.errors;
}

/** A link whose payload is `json` (any shape), packed the way encodeShare packs. */
const linkOf = (json: unknown) => packShareText(JSON.stringify(json));

describe('share links round-trip', () => {
  it('decodes to exactly what was encoded, with and without settings and a leading #', async () => {
    const f = await encodeShare(STATE);
    expect(f.startsWith(`w${SHARE_VERSION}.`)).toBe(true);
    expect(f).toMatch(/^w1\.[A-Za-z0-9_-]+$/);
    expect(await decodeShare(f)).toEqual({ ok: true, value: STATE });
    expect(await decodeShare(`#${f}`)).toEqual({ ok: true, value: STATE });

    const bare = await decodeShare(await encodeShare({ creature: LUXO, gait: HOP }));
    expect(bare).toEqual({ ok: true, value: { creature: LUXO, gait: HOP } });
    if (bare.ok) expect('settings' in bare.value).toBe(false);
  });

  it('round-trips every shipped creature with its gait', async () => {
    const manifest = read('creatures/index.json') as { creatures: { file: string; gait: string }[] };
    for (const { file, gait } of manifest.creatures) {
      const state: SharedState = { creature: read(`creatures/${file}`), gait: read(`gaits/${gait}`), settings: { seed: 1 } };
      const f = await encodeShare(state);
      console.log(`share link for ${file} + ${gait}: ${f.length} characters`);
      expect(await decodeShare(f)).toEqual({ ok: true, value: state });
    }
  });

  it('makes a reasonably short link for Luxo', async () => {
    const f = await encodeShare(STATE);
    const url = await shareUrl('https://example.org/windup/', STATE);
    console.log(`Luxo share link: fragment ${f.length} characters, URL ${url.length}`);
    expect(url.length).toBeLessThan(2000);
  });

  it('shareUrl replaces an existing fragment, and decodeShare reads the whole URL too', async () => {
    const f = await encodeShare(STATE);
    expect(await shareUrl('https://example.org/app?x=1', STATE)).toBe(`https://example.org/app?x=1#${f}`);
    expect(await shareUrl('https://example.org/app#w1.old', STATE)).toBe(`https://example.org/app#${f}`);
    expect(await decodeShare(`https://example.org/app#${f}`)).toEqual({ ok: true, value: STATE });
    expect(await decodeShare(`  #${f}\n`)).toEqual({ ok: true, value: STATE });
  });

  it('refuses to encode a state that could not be opened', async () => {
    const bad = structuredClone(LUXO);
    bad.joints[0].actuator!.kp = -1;
    await expect(encodeShare({ creature: bad, gait: HOP })).rejects.toThrow('share link: creature.joints[0].actuator.kp: must be ≥ 0');
  });
});

describe('damaged and hostile links give errors, never exceptions', () => {
  it('refuses a wrong or missing prefix', async () => {
    const f = await encodeShare(STATE);
    for (const wrong of ['', '#', 'hello', `x1.${f.slice(3)}`, f.slice(3), `W1.${f.slice(3)}`])
      expect(await errorsOf(wrong)).toEqual([expect.stringMatching(/^share link: not a Windup link \(expected "w1\." /)]);
  });

  it('refuses every single-character change in the body', async () => {
    const f = await encodeShare(STATE);
    const seen = new Set<string>();
    for (let i = 3; i < f.length; i++) {
      for (const c of [f[i] === 'A' ? 'B' : 'A', f[i] === '_' ? '-' : '_']) {
        const errors = await errorsOf(f.slice(0, i) + c + f.slice(i + 1));
        expect(errors).toHaveLength(1);
        expect(errors[0]).toMatch(/^share link: damaged \(/);
        seen.add(errors[0]);
      }
    }
    // Raw deflate has no checksum: many changes decompress fine, and only the CRC catches them.
    expect(seen).toContain('share link: damaged (checksum does not match)');
    expect(seen).toContain('share link: damaged (cannot decompress)');
  });

  it('refuses characters outside base64url', async () => {
    const f = await encodeShare(STATE);
    const mid = Math.floor(f.length / 2);
    expect(await errorsOf(f.slice(0, mid) + '+' + f.slice(mid + 1))).toEqual([`share link: damaged (unexpected character "+" at position ${mid})`]);
    expect(await errorsOf(f.slice(0, mid) + '%20' + f.slice(mid))).toEqual([expect.stringMatching(/^share link: damaged \(unexpected character "%"/)]);
  });

  it('refuses a link cut short, at any length', async () => {
    const f = await encodeShare(STATE);
    for (let n = 3; n < f.length; n++) {
      const errors = await errorsOf(f.slice(0, n));
      expect(errors).toHaveLength(1);
      expect(errors[0]).toMatch(/^share link: damaged \(/);
    }
    expect(await errorsOf(f.slice(0, f.length - 40))).toEqual([expect.stringMatching(/^share link: damaged \((cannot decompress|checksum does not match|truncated)/)]);
  });

  it('refuses valid compression of something that is not JSON', async () => {
    expect(await errorsOf(await packShareText('this is not JSON {'))).toEqual(['share link: damaged (not JSON)']);
    expect(await errorsOf(await packShareText(''))).toEqual(['share link: damaged (not JSON)']);
  });

  it('refuses JSON of the wrong shape', async () => {
    expect(await errorsOf(await linkOf([1, 2]))).toEqual(['share link: expected an object {v, creature, gait, settings?}, got an array']);
    expect(await errorsOf(await linkOf({ v: 1 }))).toEqual(['share link: creature: required', 'share link: gait: required']);
    expect(await errorsOf(await linkOf({ creature: LUXO, gait: HOP }))).toEqual(['share link: v: required']);
    expect(await errorsOf(await linkOf({ v: 1, creature: LUXO, gait: HOP, extra: true }))).toEqual(['share link: extra: unknown field']);
    expect(await errorsOf(await linkOf({ v: 1, creature: LUXO, gait: HOP, settings: [1] }))).toEqual(['share link: settings: expected an object, got an array']);
    expect(await errorsOf(await linkOf({ v: 1, creature: 'Luxo', gait: HOP }))).toEqual([expect.stringMatching(/^share link: creature: /)]);
  });

  it('names the field of a bad creature', async () => {
    const bad = structuredClone(LUXO);
    bad.joints[0].actuator!.kp = -0.05;
    expect(await errorsOf(await linkOf({ v: 1, creature: bad, gait: HOP }))).toEqual(['share link: creature.joints[0].actuator.kp: must be ≥ 0']);

    const missing = structuredClone(LUXO);
    missing.joints[1].parent = 'nowhere';
    expect(await errorsOf(await linkOf({ v: 1, creature: missing, gait: HOP }))).toContain('share link: creature.joints[1].parent: no link named "nowhere"');
  });

  it('checks the gait against the creature', async () => {
    const far = structuredClone(HOP);
    far.poses[1].A1 = 200;
    expect(await errorsOf(await linkOf({ v: 1, creature: LUXO, gait: far }))).toEqual(['share link: gait.poses[1].A1: 200 is outside the joint\'s range [110, 130]']);

    const other = structuredClone(HOP);
    other.creature = 'Cheetah';
    expect(await errorsOf(await linkOf({ v: 1, creature: LUXO, gait: other }))).toEqual(['share link: gait.creature: gait is for "Cheetah", not "Luxo"']);

    // With a broken creature the gait's own errors still show.
    const bad = structuredClone(LUXO);
    bad.gravity = 'down' as unknown as number;
    const short = structuredClone(HOP);
    short.durations = [0.1];
    const errors = await errorsOf(await linkOf({ v: 1, creature: bad, gait: short }));
    expect(errors).toHaveLength(2);
    expect(errors[0]).toMatch(/^share link: creature\.gravity: /);
    expect(errors[1]).toBe('share link: gait.durations: expected 3 entries (one per pose), got 1');
  });

  it('refuses a link from a newer version of the app', async () => {
    expect(await errorsOf(await linkOf({ v: 7, creature: LUXO, gait: HOP }))).toEqual(['share link: version 7 is newer than this app reads (1)']);
    const f = await encodeShare(STATE);
    expect(await errorsOf(`w7.${f.slice(3)}`)).toEqual(['share link: version 7 is newer than this app reads (1)']);
    expect(await errorsOf(await linkOf({ v: 0, creature: LUXO, gait: HOP }))).toEqual(['share link: v: expected 1, got 0']);
  });

  it('refuses a payload that decompresses to over 2 MB', async () => {
    expect(SHARE_MAX_BYTES).toBe(2 * 1024 * 1024);
    const big = 'x'.repeat(3_000_000);
    // encodeShare would not make such a link; pack one by hand, the way an attacker would.
    const body = Buffer.concat([deflateRawSync(Buffer.from(big)), Buffer.alloc(4)]);
    const link = `w1.${body.toString('base64url')}`;
    console.log(`3 MB bomb: ${link.length} characters`);
    expect(await errorsOf(link)).toEqual(['share link: too large (the decompressed payload is over 2 MB; refused)']);
    await expect(packShareText(big)).rejects.toThrow(/over the share link limit/);
  });

  it('stops reading a large decompression bomb early', async () => {
    const body = Buffer.concat([deflateRawSync(Buffer.alloc(256 * 1024 * 1024, 0x20)), Buffer.alloc(4)]);
    const link = `w1.${body.toString('base64url')}`;
    const t0 = performance.now();
    expect(await errorsOf(link)).toEqual(['share link: too large (the decompressed payload is over 2 MB; refused)']);
    expect(performance.now() - t0).toBeLessThan(2000); // inflating all 256 MB would take longer and hold it in memory
  });

  it('accepts a payload just under the limit', async () => {
    // Strings in settings are held to MAX_STRING_LENGTH (100,000 characters); 15 of them make 1.5 MB.
    const settings = { padding: Array.from({ length: 15 }, () => 'y'.repeat(100_000)) };
    const state: SharedState = { creature: LUXO, gait: HOP, settings };
    expect(await decodeShare(await encodeShare(state))).toEqual({ ok: true, value: state });
  });

  it('never throws, whatever it is given', async () => {
    for (const junk of [undefined, null, 42, {}, 'w1.', 'w1.A', 'w1.AAAA', 'w1.AAAAAAAA', 'w1.' + 'A'.repeat(5000)])
      expect((await decodeShare(junk as unknown as string)).ok).toBe(false);
  });
});
