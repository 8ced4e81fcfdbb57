// The joint network's "surface" input as preprocess builds it (models/rignet/features.py
// surface() builds the same rows for training): [normal xyz, thickness] per vertex, and when the
// features ask for the cone (a net trained with cone=true) its offset and length after them.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession.ts';
import { preprocess } from '../../../web/src/rig/preprocess.ts';
import { sampleMesh } from '../../fixtures/badInputs.ts';

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

describe('surface input', () => {
  it('has 4 columns by default and 8 with the cone, the first 4 the same', async () => {
    const mesh = await sampleMesh('quadruped');
    const plain = preprocess(core, mesh, DEFAULT_FEATURES).net;
    const coned = preprocess(core, mesh, { ...DEFAULT_FEATURES, surface_cone_rays: 9 }).net;
    const nV = plain.positions.length / 3;
    expect(plain.surface.length).toBe(4 * nV);
    expect(coned.surface.length).toBe(8 * nV);
    const normals = new Float32Array(3 * nV);
    for (let v = 0; v < nV; v++) {
      normals.set(plain.surface.subarray(4 * v, 4 * v + 3), 3 * v);
      expect(Array.from(coned.surface.subarray(8 * v, 8 * v + 4))).toEqual(Array.from(plain.surface.subarray(4 * v, 4 * v + 4)));
    }
    const cone = core.coneThickness(plain.positions, plain.faces, normals, 1, 9, DEFAULT_FEATURES.surface_cone_angle);
    for (let v = 0; v < nV; v++) expect(Array.from(coned.surface.subarray(8 * v + 4, 8 * v + 8))).toEqual(Array.from(cone.subarray(4 * v, 4 * v + 4)));
    // Most vertices of a closed character see the far side.
    let hit = 0;
    for (let v = 0; v < nV; v++) if (coned.surface[8 * v + 7]! > 0) hit++;
    expect(hit / nV).toBeGreaterThan(0.9);
  });
});
