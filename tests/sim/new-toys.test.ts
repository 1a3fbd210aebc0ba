// The toys of issue 10 item 2 (docs/creatures.md): each is listed in public/creatures/index.json,
// stands still with its first pose held, and opens with a synthesised gait whose recorded score
// `simulate`'s trial reproduces exactly and whose recorded trust verdict (16 starts, 120 cycles)
// is robust. The verdict itself is re-run, scaled down, for every entry of index.json by
// tests/search/shipped-verdicts.test.ts, so it is not run twice here.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { compile, compileGait, createState, runTrial, step, updateKinematics } from '../../src/sim/index.ts';

const TOYS = ['inchworm', 'pogo', 'biped', 'trotter', 'snake'];
const STAND_SECONDS = 2;
const STAND_ROOT_MOVE = 1e-3; // m: the root's origin moves less than a millimetre while it stands

interface Entry { file: string; gait: string; gaits: string[] }
const manifest = (JSON.parse(readFileSync('public/creatures/index.json', 'utf8')) as { creatures: Entry[] }).creatures;

function load(name: string) {
  const entry = manifest.find((e) => e.file === `${name}.json`);
  if (!entry) throw new Error(`${name}.json is not in public/creatures/index.json`);
  const c = parseCreatureText(readFileSync(`public/creatures/${entry.file}`, 'utf8'));
  if (!c.ok) throw new Error(c.errors.join('\n'));
  const g = parseGaitText(readFileSync(`public/gaits/${entry.gait}`, 'utf8'), c.value);
  if (!g.ok) throw new Error(g.errors.join('\n'));
  return { entry, creature: c.value, gait: g.value, model: compile(c.value) };
}

describe.each(TOYS)('new toy %s', (name) => {
  const { entry, creature, gait, model } = load(name);

  it('is listed with its gaits, which all exist and validate', () => {
    expect(entry.gaits).toContain(entry.gait);
    for (const file of entry.gaits) expect(parseGaitText(readFileSync(`public/gaits/${file}`, 'utf8'), creature).ok, file).toBe(true);
  });

  it('stands still with its first pose held: the root moves < 1 mm in 2 s, no fragile link touches', () => {
    const s = createState(model); // without a controller the actuators hold the initial pose
    const x0 = s.q[0], y0 = s.q[1];
    let moved = 0;
    let fragileTouches = 0;
    for (let k = 0; k < Math.round(STAND_SECONDS / model.dt); k++) {
      step(model, s, null);
      moved = Math.max(moved, Math.hypot(s.q[0] - x0, s.q[1] - y0));
      for (let i = 0; i < model.nContact; i++) if (model.fragile[model.contactBody[i]] && s.contactOn[i]) fragileTouches++;
    }
    updateKinematics(model, s);
    expect(moved).toBeLessThan(STAND_ROOT_MOVE);
    expect(fragileTouches).toBe(0);
    let feet = 0; // and it stands on something: at least two contacts carry it
    for (let i = 0; i < model.nContact; i++) feet += s.contactOn[i];
    expect(feet).toBeGreaterThanOrEqual(2);
  });

  it('its shipped gait reproduces its recorded score exactly and was robust when synthesised', () => {
    const p = gait.provenance!;
    expect(p).toMatchObject({ metric: 'distance', createdBy: 'windup synth' });
    const settings = p.settings as { trial: { duration: number; dt?: number; fallGuard?: boolean; maxRootTurnDeg?: number } };
    const m = compile(creature);
    const r = runTrial(m, compileGait(m, gait), { duration: settings.trial.duration, dt: settings.trial.dt });
    expect(r.failed).toBe(false);
    expect(r.distance).toBe(p.score);
    expect(r.distance).toBeGreaterThan(0.1); // m in 4 s: it visibly moves forward
    const trust = p.trust as { verdict: string; settings: { members: number; cycles: number } };
    expect(trust.verdict).toBe('robust');
    expect(trust.settings.members).toBe(16);
  });
});
