// The file loader's choice of format (a gait of another version gets the gait format's message),
// and how the Gait menu recognises a shipped gait (control content only, key order aside).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { gaitContent } from '../../src/ui/app/gait-menu.ts';
import { docFromText, fileTooLarge, textTooLarge } from '../../src/ui/files/import-file.ts';
import { MAX_FILE_BYTES } from '../../src/limits.ts';

const creature = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8')) as CreatureFile;
const gait = JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8')) as GaitFile;

describe('docFromText', () => {
  it('reads any windup-gait/… tag as a gait, so another version is named as a gait format', () => {
    const r = docFromText(JSON.stringify({ ...gait, format: 'windup-gait/9' }), { creature, gait });
    expect(r.ok).toBe(false);
    const text = r.ok ? '' : r.errors.join('\n');
    expect(text).toContain('windup-gait/9');
    expect(text).toContain('windup-gait/1');
    expect(text).not.toContain('windup-creature');
  });

  it('still loads a current gait file and still reads an untagged file as a creature', () => {
    const r = docFromText(JSON.stringify(gait), { creature, gait });
    expect(r.ok && r.value.gait.poses).toEqual(gait.poses);
    const c = docFromText('{"name": "x"}', { creature, gait });
    expect(c.ok ? '' : c.errors.join('\n')).toMatch(/format/);
  });
});

describe('gaitContent', () => {
  it('ignores provenance, description and key order, and sees a changed angle', () => {
    const shuffled = JSON.parse(JSON.stringify({ durations: gait.durations, poses: gait.poses.map((p) => Object.fromEntries(Object.entries(p).reverse())),
      interpolation: gait.interpolation, creature: gait.creature, format: gait.format, description: 'notes', provenance: { metric: 'distance', score: 1 } })) as GaitFile;
    expect(gaitContent(shuffled)).toBe(gaitContent(gait));
    const edited = structuredClone(gait);
    edited.poses[0].A2 += 1;
    expect(gaitContent(edited)).not.toBe(gaitContent(gait));
  });
});

describe('import limits', () => {
  it('refuses a file over MAX_FILE_BYTES from its size, and text over it before parsing', () => {
    expect(fileTooLarge(MAX_FILE_BYTES)).toBeNull();
    expect(fileTooLarge(MAX_FILE_BYTES + 1)).toBe('the file is 8.0 MB, over the 8.0 MB limit of creature and gait files');
    expect(fileTooLarge(50 * 1024 * 1024)).toMatch(/^the file is 50\.0 MB, over the 8\.0 MB limit/);
    const big = ' '.repeat(MAX_FILE_BYTES + 1);
    expect(textTooLarge(big)).toMatch(/over the 8\.0 MB limit of creature files$/);
    const luxo = JSON.parse(readFileSync('public/creatures/luxo.json', 'utf8'));
    const hop = JSON.parse(readFileSync('public/gaits/luxo-hop.json', 'utf8'));
    expect(docFromText(big, { creature: luxo, gait: hop })).toEqual({ ok: false, errors: [textTooLarge(big)] });
  });
});
