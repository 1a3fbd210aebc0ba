import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';

const synthesised = readdirSync('public/gaits').filter((f) => f.endsWith('-synth.json'));

describe('shipped synthesised gaits', () => {
  it('exist for Luxo, the bounder and the cheetah', () => {
    expect([...new Set(synthesised.map((f) => f.split('-')[0]))].sort()).toEqual(['bounder', 'cheetah', 'luxo']);
  });

  it.each(synthesised)('%s carries provenance and simulate reproduces its recorded score exactly', (file) => {
    const name = file.split('-')[0];
    const creature = parseCreatureText(readFileSync(`public/creatures/${name}.json`, 'utf8'));
    expect(creature.ok).toBe(true);
    if (!creature.ok) return;
    const gait = parseGaitText(readFileSync(`public/gaits/${file}`, 'utf8'), creature.value);
    expect(gait.ok).toBe(true);
    if (!gait.ok) return;
    const p = gait.value.provenance!;
    expect(p).toMatchObject({ metric: 'distance', createdBy: 'windup synth' });
    for (const key of ['seed', 'appVersion', 'settings', 'randomBestScore']) expect(p).toHaveProperty(key);
    // The re-check: the trust verdict since issue 8 (robustness, its predecessor, in older files).
    expect('trust' in p || 'robustness' in p).toBe(true);
    const m = compile(creature.value);
    const settings = p.settings as { trial: { duration: number; dt?: number } };
    const r = runTrial(m, compileGait(m, gait.value), { duration: settings.trial.duration, dt: settings.trial.dt });
    expect(r.failed).toBe(false);
    expect(r.distance).toBe(p.score);
    // Synthesis beats random search on its own objective — unless a robust gait was required and the
    // best robust finalist is slower than the (chaotic) best random gait.
    if (!p.requireRobust) expect(p.objective as number).toBeGreaterThan(p.randomBestScore as number);
    else expect((p.trust as { verdict: string }).verdict).toBe('robust');
  });
});
