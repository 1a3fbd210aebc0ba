// The bundled CLI (npm run build:cli, src/cli/bundle.ts) prints and writes exactly what the tsx CLI
// does, its workers included, and runs from a folder outside the project with node alone.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BUNDLE_ENTRIES, buildCliBundle } from '../../src/cli/bundle.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const TSX = join(ROOT, 'node_modules/.bin/tsx'), CLI = join(ROOT, 'src/cli/windup.ts');
const tmp = mkdtempSync(join(tmpdir(), 'windup-bundle-'));
const BUNDLE = join(tmp, 'dist');
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
beforeAll(() => buildCliBundle(BUNDLE), 60_000);

const LUXO = join(ROOT, 'public/creatures/luxo.json'), HOP = join(ROOT, 'public/gaits/luxo-hop.json');
/** Summary fields that record wall time (and so differ from run to run). */
const WALL = /"(seconds|trialsPerSecond)":( ?)[0-9.e+-]+/g;
const masked = (text: string) => text.replace(WALL, '"$1":$20');

/** Every file under dir, by path relative to it, with its bytes. */
function tree(dir: string): Record<string, string> {
  const files: Record<string, string> = {};
  const walk = (d: string) => {
    for (const name of readdirSync(d)) {
      const p = join(d, name);
      if (statSync(p).isDirectory()) walk(p);
      else files[relative(dir, p)] = masked(readFileSync(p, 'latin1'));
    }
  };
  walk(dir);
  return files;
}

/** One command under tsx and under the bundle, each in a fresh folder outside the project with an
 *  environment that resolves no packages; returns both stdouts and written files (wall time masked). */
function both(name: string, args: string[]) {
  const env = { PATH: process.env.PATH, HOME: tmp };
  const run = (kind: string, cmd: string, argv: string[]) => {
    const cwd = join(tmp, `${name}-${kind}`);
    mkdirSync(cwd);
    const r = spawnSync(cmd, [...argv, ...args], { cwd, env, encoding: 'utf8' });
    expect(r.status, `${kind} ${name}: ${r.stderr}`).toBe(0);
    return { stdout: masked(r.stdout), files: tree(cwd) };
  };
  return { tsx: run('tsx', TSX, [CLI]), bundle: run('bundle', process.execPath, [join(BUNDLE, 'windup.mjs')]) };
}

describe('the bundled CLI', () => {
  it('has the worker entries the pools look for beside windup.mjs, and nothing there resolves tsx or the packages', () => {
    for (const file of Object.values(BUNDLE_ENTRIES)) expect(statSync(join(BUNDLE, file)).size).toBeGreaterThan(0);
    const req = createRequire(join(BUNDLE, 'windup.mjs'));
    for (const pkg of ['tsx', 'd3', 'seedrandom', 'zod', 'fflate']) expect(() => req.resolve(pkg)).toThrow();
    for (const file of Object.values(BUNDLE_ENTRIES)) expect(readFileSync(join(BUNDLE, file), 'utf8')).not.toMatch(/from ["'](tsx|d3|seedrandom|zod|fflate)/);
  });

  it('simulate prints the same line', () => {
    const r = both('simulate', ['simulate', '--creature', LUXO, '--gait', HOP, '--duration', '1']);
    expect(JSON.parse(r.bundle.stdout).steps).toBeGreaterThan(0);
    expect(r.bundle).toEqual(r.tsx);
  }, 60_000);

  it('a sweep with 2 analysis workers prints and writes the same', () => {
    const r = both('sweep', ['sweep', '--creature', LUXO, '--gait', HOP, '--param', 'joints.A2.actuator.kp', '--from', '0.02', '--to', '0.2',
      '--steps', '6', '--duration', '1', '--workers', '2', '--out', 'o']);
    expect(Object.keys(r.bundle.files).sort()).toEqual(['o/sweep.csv', 'o/sweep.svg']);
    expect(r.bundle).toEqual(r.tsx);
  }, 90_000);

  it('synth with 2 search workers prints and writes the same gait', () => {
    const r = both('synth', ['synth', '--creature', LUXO, '--seed', '5', '--random', '8', '--trials', '12', '--trial-duration', '1',
      '--workers', '2', '--out', 'g.json']);
    expect(Object.keys(r.bundle.files)).toEqual(['g.json']);
    expect(r.bundle.stdout).toContain('"workers":2');
    expect(r.bundle).toEqual(r.tsx);
  }, 120_000);

  it('experiment finds the shipped creatures next to the bundle', () => {
    const r = both('experiment', ['experiment', 'fig6', '--runs', '1', '--trials', '2', '--extras', 'off', '--dt', '0.0004', '--workers', '1', '--out', 'e']);
    expect(Object.keys(r.bundle.files).length).toBeGreaterThan(0);
    expect(r.bundle).toEqual(r.tsx);
  }, 120_000);
});
