// Names are data in sweeps and parameter paths (issue 9): a joint called `__proto__` keeps its
// work in a sweep row, and a path naming a prototype property is refused, never silently ignored.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { getParam, setParam, type Files } from '../../src/analysis/parameter-path.ts';
import { sweep } from '../../src/analysis/sweep.ts';
import { parseCreatureText, parseGaitText } from '../../src/formats/index.ts';
import { hostileNames } from '../formats/hostile-names.ts';

function ok<T>(r: { ok: true; value: T } | { ok: false; errors: string[] }): T {
  if (!r.ok) throw new Error(r.errors.join('\n'));
  return r.value;
}
const { creatureText, gaitText } = hostileNames();
const creature = ok(parseCreatureText(creatureText));
const hostile: Files = { creature, gait: ok(parseGaitText(gaitText, creature)) };
const read = (path: string) => readFileSync(new URL(`../../public/${path}`, import.meta.url), 'utf8');
const luxo = ok(parseCreatureText(read('creatures/luxo.json')));
const plain: Files = { creature: luxo, gait: ok(parseGaitText(read('gaits/luxo-hop.json'), luxo)) };

describe('names that Object.prototype has', () => {
  it('keep their work in a sweep row, equal to the same joint under an ordinary name', () => {
    const a = sweep(hostile, 'joints.__proto__.actuator.kp', [0.06], { duration: 0.5 });
    const b = sweep(plain, 'joints.A1.actuator.kp', [0.06], { duration: 0.5 });
    const row = a.rows[0];
    expect(Object.keys(row.work)).toEqual(['__proto__', 'constructor']);
    expect(row.work['__proto__']).toBe(b.rows[0].work.A1);
    expect(row.work['constructor']).toBe(b.rows[0].work.A2);
    expect(row.work['__proto__']).toBeGreaterThan(0);
  });

  it('are parameters like any other; prototype properties are not', () => {
    expect(ok(getParam(hostile, 'poses[0].__proto__'))).toBe(110);
    const set = ok(setParam(hostile, 'poses[0].__proto__', 115));
    expect(Object.hasOwn(set.gait.poses[0], '__proto__') && set.gait.poses[0]['__proto__']).toBe(115);
    expect(getParam(plain, 'poses[0].constructor')).toEqual({ ok: false, errors: ['poses[0].constructor: no actuated joint named "constructor"'] });
    expect(getParam(plain, 'poses[0].__proto__').ok).toBe(false);
    expect(setParam(plain, 'joints.A1.actuator.__proto__', 1)).toEqual({
      ok: false, errors: ['joints.A1.actuator.__proto__: expected joints.<joint>.actuator.kp|kd|maxTorque|minDeg|maxDeg'],
    });
  });
});
