// "Retry with less detail": half the vertex budget used, only for the failures less detail may
// avoid, never below the fewest the pipeline accepts.
import { describe, expect, it } from 'vitest';
import { lowerVertexBudget } from '../../../web/src/app/lessDetail.ts';
import { RigError } from '../../../web/src/base/rigError.ts';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession.ts';
import { MIN_VERTEX_BUDGET } from '../../../web/src/rig/preprocess.ts';

const failed = (code: string) => new RigError('core', code, '');

describe('lowerVertexBudget', () => {
  it('halves the networks\' budget, then the one used, for a worker out of memory, crashed or out of time', () => {
    for (const code of ['OUT_OF_MEMORY', 'WORKER_CRASHED', 'TIMEOUT']) {
      expect(lowerVertexBudget(failed(code), undefined, 100_000)).toBe(DEFAULT_FEATURES.vertex_budget / 2);
    }
    expect(lowerVertexBudget(failed('OUT_OF_MEMORY'), 1500, 100_000)).toBe(750);
  });

  it('halves the model\'s own vertex count when it is under the budget', () => {
    expect(lowerVertexBudget(failed('OUT_OF_MEMORY'), undefined, 2001)).toBe(1000);
  });

  it('offers nothing for other failures, or below the fewest vertices accepted', () => {
    expect(lowerVertexBudget(failed('NO_JOINTS'), undefined, 100_000)).toBeNull();
    expect(lowerVertexBudget(failed('CANCELLED'), undefined, 100_000)).toBeNull();
    expect(lowerVertexBudget(failed('OUT_OF_MEMORY'), 2 * MIN_VERTEX_BUDGET - 2, 100_000)).toBeNull();
    expect(lowerVertexBudget(failed('OUT_OF_MEMORY'), 2 * MIN_VERTEX_BUDGET, 100_000)).toBe(MIN_VERTEX_BUDGET);
  });
});
