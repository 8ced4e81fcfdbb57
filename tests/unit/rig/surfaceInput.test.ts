// The networks' "surface" input as preprocess builds it (models/rignet/features.py surface() builds
// the same rows for training): [normal xyz, thickness] per vertex of the network-resolution mesh.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession.ts';
import { preprocess } from '../../../web/src/rig/preprocess.ts';
import { sampleMesh } from '../../fixtures/badInputs.ts';

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

describe('surface input', () => {
  it('has 4 columns per vertex: the core\'s outward normal and inward thickness', async () => {
    const net = preprocess(core, await sampleMesh('quadruped'), DEFAULT_FEATURES).net;
    const nV = net.positions.length / 3;
    expect(net.surface.length).toBe(4 * nV);
    const { normals, thickness } = core.vertexThickness(net.positions, net.faces, DEFAULT_FEATURES.surface_max_thickness);
    for (let v = 0; v < nV; v++) {
      expect(Array.from(net.surface.subarray(4 * v, 4 * v + 3))).toEqual(Array.from(normals.subarray(3 * v, 3 * v + 3)));
      expect(net.surface[4 * v + 3]).toBe(thickness[v]);
    }
    // Most vertices of a closed character see the far side.
    let hit = 0;
    for (let v = 0; v < nV; v++) if (net.surface[4 * v + 3]! > 0) hit++;
    expect(hit / nV).toBeGreaterThan(0.9);
  });
});
