import { describe, expect, it } from 'vitest';
import { allFailedError } from '../../src/cli/failure-count.ts';
import { UserError } from '../../src/cli/errors.ts';
import { NoWorkingGaitError } from '../../src/search/no-working-gait.ts';

describe('a search with nothing to start from', () => {
  it('is a user error even when other runs had working trials (one run of an experiment)', () => {
    const e = allFailedError('experiment fig6', { trials: 40, failed: 20, firstReason: 'fell' },
      new NoWorkingGaitError('run 2: all 20 random starting gaits failed; nothing to improve (try another --seed)'));
    expect(e).toBeInstanceOf(UserError);
    expect((e as Error).message).toBe('experiment fig6: run 2: all 20 random starting gaits failed; nothing to improve (try another --seed)');
  });
  it('any other error with a working trial is passed on as it is (a bug, not the input)', () => {
    const bug = new TypeError('x is undefined');
    expect(allFailedError('synth', { trials: 40, failed: 20, firstReason: null }, bug)).toBe(bug);
  });
});
