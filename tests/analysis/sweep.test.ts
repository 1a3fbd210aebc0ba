import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { bifurcation } from '../../src/analysis/bifurcation.ts';
import { sweep } from '../../src/analysis/sweep.ts';
import { phaseTrace } from '../../src/analysis/phase.ts';
import type { Files } from '../../src/analysis/parameter-path.ts';

const load = (c: string, g: string): Files => ({
  creature: JSON.parse(readFileSync(`public/creatures/${c}.json`, 'utf8')),
  gait: JSON.parse(readFileSync(`public/gaits/${g}.json`, 'utf8')),
});

describe('parameter sweeps', () => {
  it('keep one row per value, normalise to the nominal design and flag invalid values', () => {
    const r = sweep(load('cheetah', 'cheetah-bound'), 'joints.*.passive.kd', [-0.01, 0.004, 0.003], { duration: 1 });
    expect(r.nominalValue).toBe(0.004);
    expect(r.shareOf).toEqual(['B1', 'B2']);
    expect(r.rows.map((x) => x.status)).toEqual(['invalid', 'ok', 'ok']);
    expect(r.rows[0].reason).toMatch(/must be ≥ 0/);
    expect(r.nominal.speedN).toBe(1);
    expect(r.nominal.effortN).toBe(1);
    expect(r.rows[1].speedN).toBe(1); // the nominal value again: bit-identical
    expect(r.nominal.share).toBeGreaterThan(0.1);
    expect(r.nominal.share).toBeLessThan(0.6);
    const total = Object.values(r.nominal.work).reduce((a, b) => a + b, 0);
    expect(r.nominal.work.B1 + r.nominal.work.B2).toBeCloseTo(r.nominal.share * total, 12);
  });
});

describe('parameter sweeps with an ensemble per value', () => {
  it('keep the nominal trial bit-identical, band the members and normalise to the nominal ensemble mean', () => {
    const files = load('luxo', 'luxo-hop');
    const single = sweep(files, 'joints.A2.actuator.kp', [0.06, 0.08], { duration: 1 });
    const r = sweep(files, 'joints.A2.actuator.kp', [0.06, 0.08], { duration: 1, members: 4 });
    expect(r.rows.map((x) => x.distance)).toEqual(single.rows.map((x) => x.distance)); // the nominal start is unchanged
    for (const row of [r.nominal, ...r.rows]) {
      const e = row.ensemble!;
      expect(e.members).toBe(4);
      expect(e.up + e.fell + e.failed).toBe(4);
      expect(e.up).toBe(4); // the shipped hop stands from every perturbed start
      for (const b of [e.speed, e.effort, e.share]) {
        expect(b.min).toBeLessThanOrEqual(b.mean);
        expect(b.mean).toBeLessThanOrEqual(b.max);
        expect(b.se).toBeGreaterThanOrEqual(0);
      }
      expect(e.effort.max).toBeGreaterThan(e.effort.min); // the starts do differ
    }
    expect(r.nominal.ensemble!.speedN.mean).toBe(1);
    expect(r.rows[1].ensemble!.speed).toEqual(r.nominal.ensemble!.speed); // nominal value again: the same starts, bit-identical
    // a member's start is perturbed: its effort is not the nominal start's
    expect(r.nominal.ensemble!.effort.min === r.nominal.effort && r.nominal.ensemble!.effort.max === r.nominal.effort).toBe(false);
  });

  it('reject an ensemble size outside its bounds', () => {
    expect(() => sweep(load('luxo', 'luxo-hop'), 'joints.A2.actuator.kp', [0.08], { duration: 0.1, members: 65 })).toThrow(/members/);
  });
});

describe('bifurcation pipeline', () => {
  it('gives one column per value with the kept samples and a detected period', () => {
    const cols = bifurcation(load('luxo', 'luxo-hop'), 'period', [0.36, 0.5], { cycles: 30, transient: 20, variable: 'base.y' });
    expect(cols).toHaveLength(2);
    for (const c of cols) {
      expect(c.status).toBe('ok');
      expect(c.samples).toHaveLength(11); // cycles 20…30 inclusive of the end
      expect(c.period).toBe(1); // the shipped hop settles into its own period
    }
  });
});

describe('phase diagrams', () => {
  it('sample the two variables over the run and mark the transient', () => {
    const p = phaseTrace(load('luxo', 'luxo-hop'), 'base.angle', 'base.y', { duration: 2, transient: 1, every: 100 });
    expect(p.t).toHaveLength(201); // every 100 steps of 1e-4 s, both ends included
    expect(p.transientEnd).toBe(100);
    expect(Math.max(...p.y)).toBeGreaterThan(0.006); // it hops
  });
});
