// Named parameters of a creature or a gait, for sweeps and bifurcation diagrams: the same path
// in the app and the CLI. A path is dotted, with names where a file has named entries:
//   joints.<joint>.actuator.kp | .kd | .maxTorque | .minDeg | .maxDeg
//   joints.<joint>.passive.kp | .kd | .restDeg        (<joint> may be * for every joint that has it)
//   links.<link>.mass | .length | .inertia | .height   (<link> may be *)
//   ground.stiffness | .damping | .friction | .tangentialStiffness | .tangentialDamping
//   gravity   simulation.dt
//   durations[k]      one state's duration (s)
//   period            all durations scaled together so that they sum to the value (s)
//   poses[k].<joint>  one pose angle (deg)
// Setting a value returns new files; they are validated like any file, so an impossible value
// (a negative damper, a pose outside its range) is an error that names the field.
import { parseCreature, parseGait } from '../formats/index.ts';
import type { CreatureFile, GaitFile, Result } from '../formats/types.ts';

export interface Files { creature: CreatureFile; gait: GaitFile }

type Target = { obj: Record<string, unknown>; key: string };

function targets(files: Files, path: string): Target[] | string {
  const parts = path.split('.');
  const { creature, gait } = files;
  const dur = /^durations\[(\d+)\]$/.exec(path);
  if (dur) {
    const k = Number(dur[1]);
    if (k >= gait.durations.length) return `${path}: the gait has ${gait.durations.length} durations`;
    return [{ obj: gait.durations as unknown as Record<string, unknown>, key: String(k) }];
  }
  const pose = /^poses\[(\d+)\]\.(.+)$/.exec(path);
  if (pose) {
    const k = Number(pose[1]);
    if (k >= gait.poses.length) return `${path}: the gait has ${gait.poses.length} poses`;
    if (!Object.hasOwn(gait.poses[k], pose[2])) return `${path}: no actuated joint named "${pose[2]}"`;
    return [{ obj: gait.poses[k], key: pose[2] }];
  }
  if (path === 'gravity') return [{ obj: creature as unknown as Record<string, unknown>, key: 'gravity' }];
  if (parts[0] === 'simulation' && parts[1] === 'dt' && parts.length === 2) return [{ obj: creature.simulation as unknown as Record<string, unknown>, key: 'dt' }];
  if (parts[0] === 'ground' && parts.length === 2) {
    const ok = ['stiffness', 'damping', 'friction', 'tangentialStiffness', 'tangentialDamping'];
    if (!ok.includes(parts[1])) return `${path}: expected ground.${ok.join('|')}`;
    return [{ obj: creature.ground as unknown as Record<string, unknown>, key: parts[1] }];
  }
  if (parts[0] === 'links' && parts.length === 3) {
    const ok = ['mass', 'length', 'inertia', 'height'];
    if (!ok.includes(parts[2])) return `${path}: expected links.<link>.${ok.join('|')}`;
    const links = creature.links.filter((l) => parts[1] === '*' || l.name === parts[1]);
    if (links.length === 0) return `${path}: no link named "${parts[1]}"`;
    return links.map((l) => ({ obj: l as unknown as Record<string, unknown>, key: parts[2] }));
  }
  if (parts[0] === 'joints' && parts.length === 4 && (parts[2] === 'actuator' || parts[2] === 'passive')) {
    // Only the numeric fields: `obj["__proto__"] = v` would silently set nothing.
    const ok = parts[2] === 'actuator' ? ['kp', 'kd', 'maxTorque', 'minDeg', 'maxDeg'] : ['kp', 'kd', 'restDeg'];
    if (!ok.includes(parts[3])) return `${path}: expected joints.<joint>.${parts[2]}.${ok.join('|')}`;
    const joints = creature.joints.filter((j) => (parts[1] === '*' || j.name === parts[1]) && j[parts[2] as 'actuator' | 'passive']);
    if (joints.length === 0) return `${path}: no joint${parts[1] === '*' ? '' : ` named "${parts[1]}"`} with ${parts[2] === 'actuator' ? 'an actuator' : 'a passive spring'}`;
    return joints.map((j) => ({ obj: j[parts[2] as 'actuator' | 'passive'] as unknown as Record<string, unknown>, key: parts[3] }));
  }
  return `${path}: unknown parameter (see src/analysis/parameter-path.ts for the paths)`;
}

/** The parameter's current value (the first match for a * path). */
export function getParam(files: Files, path: string): Result<number> {
  if (path === 'period') return { ok: true, value: files.gait.durations.reduce((a, b) => a + b, 0) };
  const t = targets(files, path);
  if (typeof t === 'string') return { ok: false, errors: [t] };
  const v = t[0].obj[t[0].key];
  if (typeof v !== 'number') return { ok: false, errors: [`${path}: not set in this file`] };
  return { ok: true, value: v };
}

/** New files with the parameter set to `value` (all matches for a * path), validated. */
export function setParam(files: Files, path: string, value: number): Result<Files> {
  const copy: Files = structuredClone(files);
  if (path === 'period') {
    const sum = copy.gait.durations.reduce((a, b) => a + b, 0);
    copy.gait.durations = copy.gait.durations.map((d) => (d * value) / sum);
  } else {
    const t = targets(copy, path);
    if (typeof t === 'string') return { ok: false, errors: [t] };
    for (const { obj, key } of t) obj[key] = value;
  }
  const c = parseCreature(copy.creature);
  if (!c.ok) return { ok: false, errors: c.errors.map((e) => `${path} = ${value}: ${e}`) };
  const g = parseGait(copy.gait, c.value);
  if (!g.ok) return { ok: false, errors: g.errors.map((e) => `${path} = ${value}: ${e}`) };
  return { ok: true, value: { creature: c.value, gait: g.value } };
}

/** n evenly spaced values from a to b inclusive. */
export function linspace(a: number, b: number, n: number): number[] {
  if (n === 1) return [a];
  return Array.from({ length: n }, (_, i) => a + ((b - a) * i) / (n - 1));
}
