// Every shipped gait's trust verdict (issue 8 item 5): robust, except the one gait shipped as an
// example of chaos, which must stay chaotic. Scaled down to keep the suite quick — 4 perturbed
// starts and 60 control cycles (docs/analysis.md: the same verdicts as the full 16 and 120 on the
// shipped gaits); the full verdict is `npm run windup -- trust --creature … --gait …`, whose
// numbers docs/analysis.md tabulates.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { assessTrust } from '../../src/analysis/trust.ts';

interface Entry { file: string; gait?: string; gaits?: string[] }
const manifest = (JSON.parse(readFileSync('public/creatures/index.json', 'utf8')) as { creatures: Entry[] }).creatures;
const CHAOS_EXAMPLE = 'bounder-chaotic.json';
const ELSEWHERE = new Set<string>(); // gaits whose verdict another test checks (none today)
const shipped = manifest.flatMap((e) => (e.gaits ?? []).map((g) => ({ creature: e.file, gait: g })));

function load(creatureFile: string, gaitFile: string) {
  const c = parseCreatureText(readFileSync(`public/creatures/${creatureFile}`, 'utf8'));
  if (!c.ok) throw new Error(c.errors.join('\n'));
  const g = parseGaitText(readFileSync(`public/gaits/${gaitFile}`, 'utf8'), c.value);
  if (!g.ok) throw new Error(`${gaitFile}: ${g.errors.join('\n')}`);
  return { creature: c.value, gait: g.value };
}

describe('shipped gaits: trust verdicts', () => {
  it('every creature opens with one of its own gaits, and the chaos example is shipped and labelled', () => {
    for (const e of manifest) expect(e.gaits, e.file).toContain(e.gait);
    expect(shipped.map((s) => s.gait)).toContain(CHAOS_EXAMPLE);
    expect(manifest.map((e) => e.gait)).not.toContain(CHAOS_EXAMPLE);
    const { gait } = load('bounder.json', CHAOS_EXAMPLE);
    expect(gait.description).toMatch(/chaotic/i);
  });

  const cases = shipped.filter((s) => !ELSEWHERE.has(s.gait)).map((s) => [s.gait, s.gait === CHAOS_EXAMPLE ? 'chaotic' : 'robust', s.creature] as const);
  it.each(cases)('%s is %s', (file, want, creature) => {
    const { creature: c, gait } = load(creature, file);
    const r = assessTrust(c, gait, { members: 4, cycles: 60 });
    expect(r.verdict, r.reasons.join(' ')).toBe(want);
    if (want === 'robust') {
      expect(r.period).not.toBeNull();
      expect(r.lyapunov.perSecond!).toBeLessThan(0);
      const means = r.steps.map((p) => p.ensemble.mean!);
      expect(Math.max(...means) - Math.min(...means)).toBeLessThanOrEqual(0.05 * Math.max(...means.map(Math.abs)));
    }
  });
});
