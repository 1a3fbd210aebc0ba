import { describe, expect, it } from 'vitest';
import { poincareSection } from '../../src/analysis/poincare.ts';
import { compileGait } from '../../src/sim/index.ts';
import { loadShipped } from '../shipped.ts';

describe('poincareSection', () => {
  const luxo = loadShipped().find((s) => s.name === 'luxo')!;

  it('samples once per trip round the ring, also for a one-state gait', () => {
    const one = { ...luxo.gait, poses: [luxo.gait.poses[0]], durations: [0.2] };
    const sec = poincareSection(luxo.model, compileGait(luxo.model, one), 5);
    expect(sec.states.length).toBe(6); // the start and 5 cycles
    for (let k = 1; k < sec.times.length; k++) expect(sec.times[k] - sec.times[k - 1]).toBeCloseTo(0.2, 9);
  });

  it('samples a three-state gait at multiples of its period', () => {
    const ctrl = compileGait(luxo.model, luxo.gait);
    const period = luxo.gait.durations.reduce((a, b) => a + b, 0);
    const sec = poincareSection(luxo.model, ctrl, 4);
    expect(sec.times.map((t) => +(t / period).toFixed(9))).toEqual([0, 1, 2, 3, 4]);
  });
});
