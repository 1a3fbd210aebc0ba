// The trust verdict: analytic and known cases, the rules on their thresholds, determinism, and
// bounded cost. Small ensembles and short trials keep it quick; no recorded score is hard-coded.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { CreatureFile, GaitFile } from '../../src/formats/types.ts';
import { ensembleStats, spreadOf } from '../../src/analysis/ensemble-stats.ts';
import {
  assessTrust, combineTrust, DT_DIVISORS, failedTrustPart, MAX_SECTION_SECONDS, TRUST_SCORE_FLOOR, TRUST_TOLERANCE, trustRunner, trustSettings, trustTaskCount,
  type TrustReport,
} from '../../src/analysis/trust.ts';
import { agrees, trustVerdict } from '../../src/analysis/trust-verdict.ts';

const read = (p: string) => JSON.parse(readFileSync(p, 'utf8'));
const luxo: CreatureFile = read('public/creatures/luxo.json');
const hop: GaitFile = read('public/gaits/luxo-hop.json');
const initial = luxo.initial!.jointDeg as Record<string, number>;
/** Luxo holding its initial pose: it settles onto the ground and stays there. */
const still = (n: number): GaitFile => ({ format: 'windup-gait/1', creature: 'Luxo', interpolation: 'hold',
  poses: Array.from({ length: n }, () => ({ A1: initial.A1, A2: initial.A2 })), durations: Array(n).fill(0.3 / n) });
const QUICK = { members: 4, duration: 1 };

describe('trust verdict', () => {
  it('a creature that stands still is robust, period 1, with a score of about 0', () => {
    const r = assessTrust(luxo, still(1), QUICK);
    expect(r.verdict).toBe('robust');
    expect(r.period).toBe(1);
    expect(r.lyapunov.perSecond).toBeLessThan(0);
    for (const p of r.steps) {
      expect(Math.abs(p.single.score!)).toBeLessThan(TRUST_SCORE_FLOOR);
      expect(Math.abs(p.ensemble.mean!)).toBeLessThan(TRUST_SCORE_FLOOR);
    }
    // One state, or the same pose split into two half states: the same motion, the same report.
    const two = assessTrust(luxo, still(2), QUICK);
    expect(two.steps).toEqual(r.steps);
    expect(two.period).toBe(r.period);
    expect(two.lyapunov).toEqual(r.lyapunov);
  });

  it('the shipped Luxo hop is robust: period 1, λ < 0, and its scores agree at dt, dt/2 and dt/4', () => {
    const r = assessTrust(luxo, hop, { members: 4, duration: 2 });
    expect(r.verdict).toBe('robust');
    expect(r.period).toBe(1);
    expect(r.lyapunov.perSecond).toBeLessThan(0);
    expect(agrees(r.agreement.single) && agrees(r.agreement.ensemble)).toBe(true);
    expect(r.steps[0].single.score).toBeGreaterThan(0.05); // it does hop
  });

  it('the hop at T = 150 ms (in the chaotic band of its bifurcation diagram) is chaotic', () => {
    const fast = { ...hop, durations: hop.durations.map(() => 0.15 / 3) };
    const r = assessTrust(luxo, fast, { members: 4, duration: 2 });
    expect(r.verdict).toBe('chaotic');
    expect(r.period).toBeNull();
    expect(r.lyapunov.perSecond).toBeGreaterThan(0);
    expect(r.reasons[0]).toMatch(/No period found/);
  });

  it('a cheetah that flips over is "fell", although no guard ended its trials', () => {
    // The chaotic cheetah gait that stood behind Figs. 11/12 before the re-ship (kept as a fixture)
    // flips the cheetah over at kd = 0.05.
    const cheetah: CreatureFile = read('public/creatures/cheetah.json');
    for (const j of cheetah.joints) if (j.passive) j.passive.kd = 0.05;
    const r = assessTrust(cheetah, read('tests/fixtures/cheetah-flips-stiff-back.gait.json'), { members: 2, cycles: 24 });
    expect(r.verdict).toBe('fell');
    expect(r.steps[0].single).toMatchObject({ failed: false, fell: true });
    expect(r.steps[0].single.score).not.toBeNull(); // the score is still what simulate reports
    expect(r.reasons[0]).toMatch(/^The nominal trial falls \(flipped/);
  });

  it('is deterministic, and the tasks combine to the same report in any order', () => {
    const a = assessTrust(luxo, still(2), QUICK);
    expect(assessTrust(luxo, still(2), QUICK)).toEqual(a);
    const run = trustRunner(luxo, still(2), QUICK);
    const parts = Array.from({ length: trustTaskCount(trustSettings(luxo, still(2), QUICK)) }, (_, k) => run(k));
    expect(combineTrust(luxo, still(2), QUICK, parts.reverse())).toEqual(a);
    expect(() => combineTrust(luxo, still(2), QUICK, parts.slice(1))).toThrow(/missing/);
  });

  it('costs what its settings say, and a slow gait gets fewer cycles', () => {
    const r = assessTrust(luxo, still(2), QUICK);
    const s = r.settings, T = 0.3;
    const trials = DT_DIVISORS.reduce((a, d) => a + (1 + s.members) * Math.round((s.duration * d) / s.dt), 0);
    const section = Math.round((s.cycles * T) / s.dt), lyap = Math.round(((s.transient + 2 * s.lyapunovCycles) * T) / s.dt);
    expect(r.cost.steps).toBe(trials + section + lyap);
    expect(r.cost.tasks).toBe(2 + 3 * (1 + s.members));
    // 3 × 4 s per cycle: the section budget allows floor(60 / 12) = 5 cycles, too few to check a period.
    const slow = { ...still(3), durations: [4, 4, 4] };
    const rs = assessTrust(luxo, slow, { members: 2, duration: 0.2 });
    expect(rs.settings.cycles).toBe(Math.floor(MAX_SECTION_SECONDS / 12));
    expect(rs.section.kept).toBe(0);
    expect(rs.verdict).toBe('chaotic');
    expect(rs.cost.steps).toBe(DT_DIVISORS.reduce((a, d) => a + 3 * Math.round((0.2 * d) / 1e-4), 0));
  });

  it('rejects settings out of range, naming them', () => {
    expect(() => trustSettings(luxo, hop, { members: 0 })).toThrow(/members/);
    expect(() => trustSettings(luxo, hop, { cycles: 1 })).toThrow(/cycles/);
    expect(() => trustSettings(luxo, hop, { dt: 0 })).toThrow(/dt/);
  });
});

describe('the rules', () => {
  // A robust report built from the still creature's, then edited to test each rule alone.
  const base = assessTrust(luxo, still(2), QUICK);
  const edit = (f: (r: TrustReport) => void) => {
    const r: TrustReport = structuredClone(base);
    f(r);
    return trustVerdict(r);
  };
  const singles = (r: TrustReport, xs: (number | null)[]) => {
    xs.forEach((x, i) => (r.steps[i].single.score = x));
    r.agreement.single = spreadOf(xs);
  };

  it('a nominal fall or a majority of falling starts at dt is "fell"; a minority, or falls at a smaller step only, a knife-edge', () => {
    expect(base.verdict).toBe('robust');
    expect(edit((r) => { r.steps[0].single.fell = true; r.steps[0].single.reason = 'fell: test'; }).verdict).toBe('fell');
    expect(edit((r) => { r.steps[0].down = 3; r.steps[0].farOff = 3; }).verdict).toBe('fell'); // 3 of 4 at dt
    expect(edit((r) => { r.steps[0].down = 2; r.steps[0].farOff = 2; }).verdict).toBe('knife-edge'); // 2 of 4
    expect(edit((r) => { r.steps[2].down = 4; }).verdict).toBe('knife-edge'); // all, but at dt/4 only
    expect(edit((r) => { r.steps[1].single.fell = true; }).verdict).toBe('knife-edge'); // the nominal start falls at dt/2 only
  });

  it('no period or λ ≥ 0 is chaotic, even when the scores agree', () => {
    expect(edit((r) => { r.period = null; }).verdict).toBe('chaotic');
    expect(edit((r) => { r.lyapunov.perSecond = 0; }).verdict).toBe('chaotic');
    expect(edit((r) => { r.lyapunov.perSecond = null; }).verdict).toBe('chaotic');
  });

  it('scores agree within 5 %, or within the 1 cm floor for a creature that barely moves', () => {
    expect(TRUST_TOLERANCE).toBe(0.05);
    expect(edit((r) => singles(r, [1, 0.96, 0.98])).verdict).toBe('robust');
    expect(edit((r) => singles(r, [1, 0.94, 0.98])).verdict).toBe('knife-edge');
    expect(edit((r) => singles(r, [0.001, 0.009, 0.005])).verdict).toBe('robust'); // 8 mm apart
    expect(edit((r) => singles(r, [0.001, 0.012, 0.005])).verdict).toBe('knife-edge'); // 11 mm
    expect(edit((r) => singles(r, [1, null, 1])).verdict).toBe('knife-edge'); // fails at dt/2
    expect(edit((r) => { r.agreement.ensemble = spreadOf([1, 0.9, 1]); }).verdict).toBe('knife-edge');
    expect(edit((r) => { r.steps[1].farOff = 1; }).verdict).toBe('knife-edge');
  });

  it('lists the deciding reasons first', () => {
    const v = edit((r) => { r.period = null; singles(r, [1, 0.5, 1]); });
    expect(v.verdict).toBe('chaotic');
    expect(v.reasons[0]).toMatch(/No period/);
    expect(v.reasons.some((x) => /differ by 50 %/.test(x))).toBe(true);
  });

  it('a task that could not be computed counts as a failure', () => {
    const s = trustSettings(luxo, hop, QUICK);
    const p = failedTrustPart(luxo, hop, QUICK, trustTaskCount(s) - 1, 'worker died');
    expect(p).toMatchObject({ kind: 'trial', divisor: 4, member: s.members - 1, outcome: { failed: true, score: null } });
  });
});

describe('ensemble statistics', () => {
  it('mean, sample sd, standard error, median; failed members are counted apart', () => {
    const e = ensembleStats([1, 2, 3, 4, -Infinity]);
    expect(e).toMatchObject({ members: 5, counted: 4, mean: 2.5, min: 1, max: 4, median: 2.5 });
    expect(e.sd).toBeCloseTo(Math.sqrt(5 / 3), 14);
    expect(e.se).toBeCloseTo(Math.sqrt(5 / 3) / 2, 14);
    expect(ensembleStats([-Infinity]).mean).toBeNull();
    expect(spreadOf([1, null]).spread).toBeNull();
  });
});
