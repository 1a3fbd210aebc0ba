// One shrunk counterexample of each fuzzing finding of issue 9, as fast-check found it before the
// fixes, kept as regression tests (the random properties hold them too). Every case here is
// bounded: none simulates a tiny dt, and a run that would hang is killed after HANG_MS.
import { execFile } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { simulate } from '../../src/cli/simulate.ts';
import { parseCreatureText, parseGaitText, serialiseGait } from '../../src/formats/index.ts';
import { MAX_PROBLEMS_SHOWN } from '../../src/limits.ts';
import { compile, compileGait, runTrial } from '../../src/sim/index.ts';
import { CONTROL, deepEqual } from './checks.ts';
import { shippedPairs } from './corpus.ts';
import { mutatePair, type FileCase, type Op } from './mutate.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const PAIRS = shippedPairs(); // 0 luxo + luxo-hop, 1 luxo + luxo-synth, 3 cheetah + cheetah-bound
const HANG_MS = 20_000;
const tmp = mkdtempSync(join(tmpdir(), 'windup-fuzz-known-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

const mutated = (pair: number, target: FileCase['target'], ...ops: Op[]) => mutatePair(PAIRS[pair], { pair, target, ops, text: [] });
const creatureOf = (pair: number, target: FileCase['target'], ...ops: Op[]) => parseCreatureText(mutated(pair, target, ...ops).creatureText);
const gaitOf = (pair: number, ...ops: Op[]) => {
  const c = parseCreatureText(PAIRS[pair].creatureText);
  if (!c.ok) throw new Error('shipped creature refused');
  return parseGaitText(mutated(pair, 'gait', ...ops).gaitText, c.value);
};
const joint = (sel: number, name: string, keepInitial: boolean): Op => ({ kind: 'name', what: 'joint', sel, name, keepInitial });

function windup(args: string[], timeout: number) {
  return new Promise<{ code: number | null; stderr: string }>((resolve) => {
    execFile(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args], { cwd: ROOT, timeout, killSignal: 'SIGKILL', encoding: 'utf8' },
      (err, _out, stderr) => resolve({ code: err ? (typeof (err as { code?: unknown }).code === 'number' ? (err as { code: number }).code : null) : 0, stderr }));
  });
}

describe('fuzzing findings of issue 9, each fixed', () => {
  it('timing-limit: simulation.dt 1e-12 is refused', () => {
    expect(creatureOf(0, 'creature', { kind: 'timing', which: 'dt', sel: 0, value: 1e-12 }).ok).toBe(false);
  });

  it('timing-limit: durations of 1e-12 s are refused', () => {
    expect(gaitOf(0, { kind: 'timing', which: 'all', sel: 0, value: 1e-12 }).ok).toBe(false);
  });

  it('size-limit: a link name of 201 characters is refused', () => {
    expect(creatureOf(0, 'creature', { kind: 'name', what: 'link', sel: 0, name: 'n'.repeat(201), keepInitial: true }).ok).toBe(false);
  });

  it('size-limit: a description of 100001 characters is refused', () => {
    const tree = structuredClone(PAIRS[0].creature);
    tree.description = 'x'.repeat(100_001);
    expect(parseCreatureText(JSON.stringify(tree)).ok).toBe(false);
  });

  /** luxo-synth with an array nested `depth` deep under provenance (which keeps any fields). */
  const nestedGait = (depth: number) => {
    const text = PAIRS[1].gaitText.replace('"provenance": {', `"provenance": {"deep": ${'['.repeat(depth)}${']'.repeat(depth)},`);
    expect(text).not.toBe(PAIRS[1].gaitText);
    const c = parseCreatureText(PAIRS[1].creatureText);
    if (!c.ok) throw new Error('shipped creature refused');
    return () => parseGaitText(text, c.value);
  };

  it('depth-limit: a gait nested 1000 deep in its provenance is refused', () => {
    expect(nestedGait(1000)().ok).toBe(false);
  });

  it('stack-overflow: a gait nested 5000 deep in its provenance loads without a throw', () => {
    expect(nestedGait(5000)).not.toThrow();
  });

  it(`too-many-problems: 3000 copies of a link give at most ${MAX_PROBLEMS_SHOWN} + 1 lines`, () => {
    const r = creatureOf(0, 'creature', { kind: 'repeat', sel: 0, times: 3000 }); // sel 0: links[0]
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors.length).toBeLessThanOrEqual(MAX_PROBLEMS_SHOWN + 1);
  });

  it('error-format: an unknown field "x\\r\\ny" gives one-line errors', () => {
    const r = creatureOf(0, 'creature', { kind: 'rename', sel: 0, name: 'x\r\ny' }); // `format` renamed
    expect(r.ok).toBe(false);
    if (!r.ok) for (const e of r.errors) expect(e).not.toMatch(/[\r\n]/);
  });

  it('round-trip: 1e400 in a gait provenance is refused or saved as it loaded (not as null)', () => {
    const m = mutated(1, 'gait');
    const text = m.gaitText.replace('"t0": 0.05', '"t0": 1e400');
    expect(text).not.toBe(m.gaitText);
    const c = parseCreatureText(m.creatureText);
    const g = c.ok ? parseGaitText(text, c.value) : undefined;
    if (!c.ok || !g?.ok) return; // refused: fine
    const back = parseGaitText(serialiseGait(g.value), c.value);
    expect(back.ok && deepEqual(back.value, g.value)).toBe(true);
  });

  it('names-not-data: joint A1 named __proto__ (no initial angle) runs as A1 does', () => {
    const run = (name: string) => {
      const m = mutated(0, 'creature', joint(0, name, false));
      const c = parseCreatureText(m.creatureText), g = c.ok ? parseGaitText(m.gaitText, c.value) : undefined;
      if (!c.ok || !g?.ok) throw new Error(`${name} refused`);
      const model = compile(c.value);
      return runTrial(model, compileGait(model, g.value), { duration: 0.05 });
    };
    expect(run('__proto__')).toEqual(run('A1'));
  });

  it('cli-output: simulate reports the work of a joint named __proto__', () => {
    const m = mutated(3, 'creature', joint(0, '__proto__', false)); // the cheetah's passive B1
    const c = parseCreatureText(m.creatureText), g = c.ok ? parseGaitText(m.gaitText, c.value) : undefined;
    if (!c.ok || !g?.ok) throw new Error('refused');
    expect(Object.hasOwn(simulate(c.value, g.value, { duration: 0.01 }).work, '__proto__')).toBe(true);
  });

  it('control-chars: a missing file named with an escape sequence is reported without raw control characters', async () => {
    const r = await windup(['simulate', '--creature', join(tmp, 'missing\u001b[2J.json'), '--gait', 'public/gaits/luxo-hop.json'], 60_000);
    expect(r.code).toBe(2);
    expect(r.stderr).not.toMatch(CONTROL);
  }, 70_000);

  it(`cli-hang: --dt 1e-12 exits 2 within ${HANG_MS / 1000} s (it ran for ever before issue 9)`, async () => {
    const creature = join(tmp, 'luxo.json');
    writeFileSync(creature, PAIRS[0].creatureText);
    const r = await windup(['simulate', '--creature', creature, '--gait', 'public/gaits/luxo-hop.json', '--dt', '1e-12', '--duration', '0.1'], HANG_MS);
    expect(r.code).toBe(2);
  }, HANG_MS + 10_000);
});
