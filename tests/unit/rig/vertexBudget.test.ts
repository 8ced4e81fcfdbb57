// RigOptions.vertexBudget (PrepareOptions): the networks' mesh is simplified to at most that many
// vertices, the weights still map every vertex of the input, and a budget too small to rig is refused.
import { beforeAll, describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession.ts';
import { MIN_VERTEX_BUDGET, preprocess } from '../../../web/src/rig/preprocess.ts';
import { sampleMesh } from '../../fixtures/badInputs.ts';

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

describe('vertex budget', () => {
  it('simplifies the networks\' mesh to the budget given, and maps every input vertex onto it', async () => {
    const mesh = await sampleMesh('quadruped');
    const full = preprocess(core, mesh, DEFAULT_FEATURES);
    const nV = full.normalized.length / 3;
    const budget = Math.min(1500, Math.floor(nV / 2));
    const less = preprocess(core, mesh, DEFAULT_FEATURES, { vertexBudget: budget });
    expect(less.net.positions.length / 3).toBeLessThanOrEqual(budget);
    expect(less.net.positions.length / 3).toBeLessThan(full.net.positions.length / 3);
    expect(less.net.fullVertices).toBe(nV);
    expect(less.transfer!.face.length).toBe(nV);
  });

  it.each([MIN_VERTEX_BUDGET - 1, 1000.5, Number.NaN])('refuses a budget of %s', async (vertexBudget) => {
    const mesh = await sampleMesh('quadruped');
    const error = (() => {
      try {
        preprocess(core, mesh, DEFAULT_FEATURES, { vertexBudget });
      } catch (e) {
        return e;
      }
      return undefined;
    })();
    expect(error).toBeInstanceOf(RigError);
    expect((error as RigError).code).toBe('BAD_VERTEX_BUDGET');
  });
});
