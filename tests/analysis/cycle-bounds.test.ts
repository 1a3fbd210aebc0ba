// Loops that run "until the next control cycle" end, whatever gait they are given (issue 9).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { cycleStepBound } from '../../src/analysis/cycle-bound.ts';
import { largestLyapunov } from '../../src/analysis/lyapunov.ts';
import { poincareSection } from '../../src/analysis/poincare.ts';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { compile, compileGait, makeController } from '../../src/sim/index.ts';

function ok<T>(r: { ok: true; value: T } | { ok: false; errors: string[] }): T {
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.value;
}
const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');
const luxo = ok(parseCreatureText(read('creatures/luxo.json')));
const m = compile(luxo);
const hop = compileGait(m, ok(parseGaitText(read('gaits/luxo-hop.json'), luxo)));
const withDurations = (d: number[]) => makeController(m, hop.poses, Float64Array.from(d), false);

describe('cycle bounds', () => {
  it('is the sum of the states\' steps, plus slack, for a valid gait; reached by no cycle of it', () => {
    expect(cycleStepBound(hop, 1e-4)).toBe(3 * (1200 + 2));
    const sec = poincareSection(m, hop, 5);
    expect(sec.failed).toBe(false);
    expect(sec.states).toHaveLength(6);
  });

  it('refuses at once a gait whose cycle cannot end or a step that cannot advance', () => {
    for (const d of [Infinity, 0, NaN, -1]) {
      const sec = poincareSection(m, withDurations([0.12, d, 0.12]), 3);
      expect(sec.failed).toBe(true);
      expect(sec.reason).toBe(`cannot run: state 1 has duration ${d} s`);
      expect(largestLyapunov(m, withDurations([0.12, d, 0.12]), 3, 1).cycles).toBe(0);
    }
    expect(poincareSection(m, hop, 3, [], { dt: 0 }).reason).toBe('cannot run: time step 0 s (the smallest is 1e-6 s)');
    expect(cycleStepBound(withDurations([3000, 3000, 3000]), 1e-4)).toMatch(/^a control cycle would take 90000006 steps/);
  });

  it('states far shorter than a step end the section instead of counting a cycle every step', () => {
    const sec = poincareSection(m, withDurations([1e-300, 1e-300, 1e-300]), 1000);
    expect(sec.failed).toBe(true);
    expect(sec.reason).toMatch(/^controller: states far shorter than the time step/);
    expect(largestLyapunov(m, withDurations([1e-300, 1e-300, 1e-300]), 10, 2).cycles).toBe(0);
  });
});
