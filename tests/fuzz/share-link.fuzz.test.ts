// Property: any fragment — random text, random base64url, a real link with characters flipped,
// cut or appended, a well-formed link carrying a mutated creature and gait, a decompression bomb —
// gives ok or a short list of one-line errors from decodeShare, never an exception; an opened link
// is within every limit and its short trial gives finite numbers or failed: true.
import { crc32, deflateRawSync } from 'node:zlib';
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeShare, encodeShare } from '../../src/formats/share-link.ts';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { checkFileLimits, checkResult, checkTrial, Figures, type Violation } from './checks.ts';
import { shippedPairs } from './corpus.ts';
import { judge, SEED } from './known.ts';
import { fileCaseArb, mutatePair, textOpArb, applyTextOp } from './mutate.ts';

const PAIRS = shippedPairs();
const RUNS = { random: 60, mutatedLink: 80, payload: 100 };
const LABEL = 'share link: ';
const fig = new Figures('share links');
afterAll(() => fig.print());

const B64URL = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
let links: string[] = [];
let bombs: string[] = [];
beforeAll(async () => {
  links = await Promise.all(PAIRS.map((p) => encodeShare({ creature: p.creature as unknown as CreatureFile, gait: p.gait as unknown as GaitFile })));
  // Valid deflate of 3 MB and 64 MB of spaces, with the right checksum: only the size guard stops them.
  bombs = [3, 64].map((mb) => pack(Buffer.alloc(mb * 1024 * 1024, 0x20)));
});

/** A well-formed fragment for any bytes, as a hostile page would build it: no size limit (the
 *  app's own packShareText refuses over 2 MB, a crafted link need not). */
function pack(raw: Buffer): string {
  const body = deflateRawSync(raw, { level: 9 });
  const out = Buffer.alloc(body.length + 4);
  body.copy(out);
  out.writeUInt32BE(crc32(raw), body.length);
  return `w1.${out.toString('base64url')}`;
}

async function linkCase(fragment: string): Promise<Violation[]> {
  fig.tried++;
  let r;
  try {
    r = await decodeShare(fragment);
  } catch (err) {
    return [{ kind: 'throw', detail: String(err).slice(0, 200) }];
  }
  const v = checkResult(r, LABEL);
  if (!r.ok) { fig.rejected++; return v; }
  fig.valid++;
  const { creature, gait } = r.value;
  v.push(...checkFileLimits('creature', creature, null), ...checkFileLimits('gait', gait, null, creature.simulation.dt));
  v.push(...checkTrial(creature, gait, fig));
  return v;
}

const run = (arb: fc.Arbitrary<string>, numRuns: number) =>
  fc.assert(fc.asyncProperty(arb, async (f) => { const t0 = performance.now(); judge(fig, await linkCase(f), t0); }), { seed: SEED, numRuns });

describe('fuzz: share-link fragments', () => {
  it(`${RUNS.random} random fragments`, async () => {
    const body = fc.array(fc.constantFrom(...B64URL), { maxLength: 300 }).map((cs) => cs.join(''));
    await run(fc.oneof(fc.string({ maxLength: 200 }), body.map((b) => `w1.${b}`), body.map((b) => `#w1.${b}`), fc.constantFrom(...bombs)), RUNS.random);
  });

  it(`${RUNS.mutatedLink} real links flipped, cut short or appended to`, async () => {
    const op = fc.oneof(
      textOpArb,
      fc.record({ kind: fc.constant('flip' as const), at: fc.nat({ max: 9999 }), ch: fc.constantFrom(...B64URL) }),
    );
    const arb = fc.record({ link: fc.nat({ max: PAIRS.length - 1 }), ops: fc.array(op, { minLength: 1, maxLength: 3 }) })
      .map(({ link, ops }) => ops.reduce((f, o) => applyTextOp(f, o), links[link]));
    await run(arb, RUNS.mutatedLink);
    expect(fig.rejected).toBeGreaterThan(0);
  });

  it(`${RUNS.payload} well-formed links carrying mutated creatures and gaits`, async () => {
    const before = fig.valid;
    const arb = fileCaseArb(PAIRS.length).map((c) => {
      const m = mutatePair(PAIRS[c.pair], c);
      return pack(Buffer.from(`{"v":1,"creature":${m.creatureText},"gait":${m.gaitText}}`));
    });
    await run(arb, RUNS.payload);
    expect(fig.valid - before).toBeGreaterThan(RUNS.payload / 10);
  });

  it('the unmutated shipped links open', async () => {
    for (const f of links) expect(await linkCase(f)).toEqual([]);
  });
});
