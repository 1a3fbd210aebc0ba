// Property: `windup simulate`, run as a user runs it (a child process), on mutated files and with
// hostile flags, exits 0 (one JSON line: finite numbers or failed: true, work for every joint) or 2
// (nothing on stdout, one line per problem on stderr), never 1, never a stack trace, never raw
// control characters on the terminal, never a hang (each run is killed after CLI_TIMEOUT_MS).
// Few cases (each spawns Node), two at a time. TODO at merge: add `validate` if src/cli has it.
import { execFile } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { MAX_PROBLEMS_SHOWN, MAX_STATES_PER_STEP } from '../../src/limits.ts';
import { CONTROL, Figures, STEP_BUDGET, type Violation } from './checks.ts';
import { shippedPairs } from './corpus.ts';
import { judge, KNOWN, SEED } from './known.ts';
import { fileCaseArb, HOSTILE_NAMES, mutatePair, type FileCase } from './mutate.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const PAIRS = shippedPairs();
const CASES = 4; // random, besides the curated ones below
const CLI_TIMEOUT_MS = 30_000;
const tmp = mkdtempSync(join(tmpdir(), 'windup-fuzz-cli-'));
mkdirSync(join(tmp, 'a-directory'));
const fig = new Figures('cli');
afterAll(() => { fig.print(); rmSync(tmp, { recursive: true, force: true }); });

const FLAGS: string[][] = [
  [], ['--dt', '1e-12'], ['--dt', '5e-324'], ['--dt', 'NaN'], ['--dt', '-0'], ['--dt', '0x10'], ['--dt', '1e400'],
  ['--duration', '1e308'], ['--duration', '-1'], ['--duration', '0'], ['--duration', '0.05\u001b[2J'],
  ['--trace-every', '0'], ['--trace-every', '1e400'], ['--trace-every', '2.5'],
  ['--trace', join(tmp, 'no', 'such', 'dir', 't.csv')], ['--trace', join(tmp, 'a-directory')], ['--trace', join(tmp, 'trace.csv')],
  ['--bogus', '1'], ['--dt'], ['--\u001b[31mred', 'x'], ['--dt', '1e-3', '--dt', '1e-3'],
  ['--creature', '/dev/null'], ['--gait', join(tmp, 'a-directory')], ['--creature', join(tmp, 'missing\u001b[2J.json')],
  ['--creature', '/dev/zero'],
];

/** `flags`: an index into FLAGS; `file`: a mutation of the pair's files (null: as shipped);
 *  `name`: the first joint renamed to a hostile name in the creature only (its initial angle too),
 *  so that the gait is refused with a line naming it. */
interface CliCase { pair: number; flags: number; file: FileCase | null; name: string | null }
const caseArb: fc.Arbitrary<CliCase> = fc.record({
  pair: fc.nat({ max: PAIRS.length - 1 }),
  flags: fc.oneof({ weight: 1, arbitrary: fc.constant(0) }, { weight: 2, arbitrary: fc.nat({ max: FLAGS.length - 1 }) }),
  file: fc.oneof({ weight: 1, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: fileCaseArb(PAIRS.length) }),
  name: fc.oneof({ weight: 3, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: fc.constantFrom(...HOSTILE_NAMES.filter((n) => /[\u0000-\u001f]/.test(n))) }),
});

let counter = 0;
function write(text: string): string {
  const path = join(tmp, `f${counter++}.json`);
  writeFileSync(path, text);
  return path;
}

function argsOf(c: CliCase): { args: string[]; joints: string[] | null; hangs: boolean } {
  const seed = PAIRS[c.pair];
  const m = c.file ? mutatePair(seed, { ...c.file, pair: c.pair }) : { creatureText: seed.creatureText, gaitText: seed.gaitText };
  let creatureText = m.creatureText;
  if (c.name !== null) {
    const tree = JSON.parse(creatureText);
    const j = Array.isArray(tree?.joints) ? tree.joints[0] : undefined;
    if (typeof j === 'object' && j !== null && typeof j.name === 'string') {
      const deg = tree.initial?.jointDeg;
      if (typeof deg === 'object' && deg !== null && Object.hasOwn(deg, j.name)) { deg[c.name] = deg[j.name]; delete deg[j.name]; }
      j.name = c.name; // the creature loads; the gait, naming the old joint, is refused
    }
    creatureText = JSON.stringify(tree);
  }
  const extra = FLAGS[c.flags];
  const flag = (name: string) => { const i = extra.indexOf(`--${name}`); return i >= 0 ? extra[i + 1] : undefined; };
  const args = ['simulate'];
  if (flag('creature') === undefined) args.push('--creature', write(creatureText));
  if (flag('gait') === undefined) args.push('--gait', write(m.gaitText));
  if (flag('duration') === undefined) args.push('--duration', '0.1');
  args.push(...extra);

  // What the run would cost if the files and flags were accepted as they are today: a trial over
  // the budget, or a read without end (/dev/zero), would hang the test run (see known.ts).
  const cr = parseCreatureText(creatureText);
  const gr = cr.ok ? parseGaitText(m.gaitText, cr.value) : undefined;
  const joints = cr.ok ? cr.value.joints.map((j) => j.name) : null;
  let hangs = flag('creature') === '/dev/zero';
  if (cr.ok && gr?.ok) {
    const dtFlag = Number(flag('dt'));
    const dt = dtFlag > 0 ? dtFlag : cr.value.simulation.dt;
    const minDur = Math.min(...gr.value.durations);
    hangs ||= !(dt > 0) || Math.round(0.1 / dt) > STEP_BUDGET || dt / minDur > MAX_STATES_PER_STEP;
  }
  return { args, joints, hangs };
}

function spawnWindup(args: string[]): Promise<{ code: number | null; signal: string | null; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, ['--import', 'tsx', 'src/cli/windup.ts', ...args],
      { cwd: ROOT, timeout: CLI_TIMEOUT_MS, killSignal: 'SIGKILL', maxBuffer: 4 * 1024 * 1024, encoding: 'utf8' },
      (err, stdout, stderr) => {
        const e = err as (NodeJS.ErrnoException & { code?: number | string; signal?: string }) | null;
        resolve({ code: e ? (typeof e.code === 'number' ? e.code : null) : 0, signal: e?.signal ?? null, stdout, stderr });
      });
  });
}

function checkRun(r: Awaited<ReturnType<typeof spawnWindup>>, joints: string[] | null): Violation[] {
  const v: Violation[] = [];
  const show = (s: string) => JSON.stringify(s.slice(0, 200));
  if (r.code !== 0 && r.code !== 2) v.push({ kind: 'cli-exit', detail: `exit ${r.code}${r.signal ? ` (${r.signal}: killed after ${CLI_TIMEOUT_MS / 1000} s)` : ''}: ${show(r.stderr)}` });
  if (/^\s+at /m.test(r.stderr) || /internal error/.test(r.stderr)) v.push({ kind: 'cli-output', detail: `stack trace: ${show(r.stderr)}` });
  if (CONTROL.test(r.stderr)) v.push({ kind: 'control-chars', detail: `stderr ${show(r.stderr)}` });
  if (r.code === 2) {
    const lines = r.stderr.replace(/\n$/, '').split('\n');
    if (r.stdout !== '') v.push({ kind: 'cli-output', detail: `exit 2 with stdout ${show(r.stdout)}` });
    if (lines.length === 0 || lines.length > MAX_PROBLEMS_SHOWN + 1 || lines.some((l) => l.trim() === ''))
      v.push({ kind: 'cli-output', detail: `stderr of ${lines.length} lines: ${show(r.stderr)}` });
  }
  if (r.code === 0) {
    let out: Record<string, unknown>;
    try { out = JSON.parse(r.stdout); } catch { return [...v, { kind: 'cli-output', detail: `stdout not JSON: ${show(r.stdout)}` }]; }
    if (r.stdout.trimEnd().includes('\n')) v.push({ kind: 'cli-output', detail: 'stdout is more than one line' });
    const work = out.work as Record<string, unknown>;
    const numbers = [out.distance, out.effort, ...Object.values(work ?? {})];
    if (out.failed === false && !numbers.every((x) => typeof x === 'number' && Number.isFinite(x)))
      v.push({ kind: 'non-finite-success', detail: `failed: false with ${show(r.stdout)}` });
    if (joints && !joints.every((j) => Object.hasOwn(work ?? {}, j))) v.push({ kind: 'cli-output', detail: `work lacks a joint of ${JSON.stringify(joints)}: ${show(r.stdout)}` });
  }
  return v;
}

async function cliCase(c: CliCase): Promise<Violation[]> {
  const { args, joints, hangs } = argsOf(c);
  if (hangs && KNOWN.has('cli-hang')) {
    fig.overBudget++;
    fig.known['cli-hang'] = (fig.known['cli-hang'] ?? 0) + 1;
    return [];
  }
  fig.tried++;
  const r = await spawnWindup(args);
  if (r.code === 0) fig.valid++;
  else fig.rejected++;
  const shown = JSON.stringify({ pair: c.pair, name: c.name, file: c.file && '(mutated)', args: args.slice(1) });
  return checkRun(r, joints).map((v) => ({ ...v, detail: `${v.detail} [case ${shown}]` }));
}

/** Two runs at a time: each case is a Node process. */
async function inPairs<T, R>(xs: T[], f: (x: T) => Promise<R>): Promise<R[]> {
  const out: R[] = new Array(xs.length);
  let next = 0;
  const worker = async () => { while (next < xs.length) { const i = next++; out[i] = await f(xs[i]); } };
  await Promise.all([worker(), worker()]);
  return out;
}

const flagsIndex = (...f: string[]) => FLAGS.findIndex((x) => JSON.stringify(x) === JSON.stringify(f));
const rename = (name: string, keepInitial: boolean): FileCase => ({ pair: 3, target: 'creature', ops: [{ kind: 'name', what: 'joint', sel: 0, name, keepInitial }], text: [] });
/** The findings of issue 9 that reach the command line, one run each (pair 3: the cheetah). */
const CURATED: CliCase[] = [
  { pair: 0, flags: 0, file: null, name: '\u001b[2J\u001b[H' }, // a name that clears the screen, in the refusal
  { pair: 3, flags: 0, file: rename('__proto__', false), name: null }, // passive joint B1 as __proto__: NaN, work dropped
  { pair: 0, flags: flagsIndex('--\u001b[31mred', 'x'), file: null, name: null }, // an escape in a flag name
  { pair: 0, flags: flagsIndex('--creature', join(tmp, 'missing\u001b[2J.json')), file: null, name: null },
  { pair: 0, flags: flagsIndex('--dt', '1e-12'), file: null, name: null }, // hangs today
  { pair: 0, flags: flagsIndex('--creature', '/dev/zero'), file: null, name: null }, // reads without end today
  { pair: 0, flags: flagsIndex('--trace', join(tmp, 'a-directory')), file: null, name: null },
];

describe('fuzz: windup simulate on mutated files and hostile flags', () => {
  it(`${CURATED.length} curated hostile runs exit 0 or 2 with clean output`, async () => {
    const t0 = performance.now();
    judge(fig, (await inPairs(CURATED, cliCase)).flat(), t0);
  }, 240_000);

  it(`${CASES} runs exit 0 or 2 with clean output`, async () => {
    // Two batches (fast-check runs) of CASES / 2; no shrinking (each try spawns processes): a failure
    // shows the whole batch, each case a few fields.
    await fc.assert(fc.asyncProperty(fc.array(caseArb, { minLength: CASES / 2, maxLength: CASES / 2 }), async (cases) => {
      const t0 = performance.now();
      judge(fig, (await inPairs(cases, cliCase)).flat(), t0);
    }), { seed: SEED, numRuns: 2, endOnFailure: true });
    expect(fig.tried + fig.overBudget).toBe(CASES + CURATED.length);
  }, 240_000);
});
