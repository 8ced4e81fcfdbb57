// The skin network's input with leaf tails (web/src/rig/predictSkin.ts skinInputs, the core's
// rn_leaf_tails): on an arm in a closed tube (shoulder 0 -> elbow 1 -> wrist 2, a leaf short of
// the tube's end) the wrist's bone becomes the segment towards the end, so the hand's vertices
// find it nearer; without the network's tail setting the inputs are the plain ones.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore';
import type { RignetCore } from '../../../web/src/core/rignetCore';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession';
import { skinInputs } from '../../../web/src/rig/predictSkin';
import { tube } from '../../fixtures/tube';

const joints = Float32Array.of(0, 0, 0, 0, 0.3, 0, 0, 0.6, 0);
const parents = Int32Array.of(-1, 0, 1);
const armArrays = tube(0.1, -0.1, 1.0, 16, 12);
const arm = { positions: Float32Array.from(armArrays.positions), faces: Int32Array.from(armArrays.faces) };
const k = DEFAULT_FEATURES.skin_k;
const rowSize = 3 + 8 * k;

describe('skinInputs', () => {
  let core: RignetCore;
  beforeAll(async () => { core = await loadCore(); });

  it('without tail settings, a leaf bone is its point and every candidate is a real joint', () => {
    const plain = skinInputs(core, DEFAULT_FEATURES, arm.positions, arm.faces, joints, parents);
    expect(Array.from(plain.owner)).toEqual([0, 1, 2]);
    const d = core.volumetricGeodesic(arm.positions, arm.faces, joints, parents);
    const direct = core.skinFeatures(arm.positions, joints, parents, d, k);
    expect(plain.features).toEqual(direct.features);
    expect(plain.bones).toEqual(direct.bones);
  });

  it('with them, the wrist bone ends at its tail, stays marked a leaf, and hand vertices see it nearer', () => {
    const features = { ...DEFAULT_FEATURES, leaf_tail_surface: 0.8, leaf_tail_length: 1 };
    const plain = skinInputs(core, DEFAULT_FEATURES, arm.positions, arm.faces, joints, parents);
    const tailed = skinInputs(core, features, arm.positions, arm.faces, joints, parents);
    // One virtual joint, owned by the wrist; min(0.8 x 0.4 to the cap, 1 x the forearm 0.3) = 0.3.
    expect(Array.from(tailed.owner)).toEqual([0, 1, 2, 2]);
    const tip = 3 * (arm.positions.length / 3 - 1);  // the cap's centre, y = 1.0
    const slot = (x: { bones: Int32Array }, v: number, j: number) => Array.from(x.bones.subarray(v * k, v * k + k)).indexOf(j);
    const s = slot(tailed, tip / 3, 2);
    expect(s).toBeGreaterThanOrEqual(0);
    const f = tailed.features.subarray((tip / 3) * rowSize + 3 + 8 * s);
    expect(f[4]).toBeCloseTo(0.9, 5);      // end y: the tail
    expect(f[7]).toBe(1);                   // still a leaf: only its end moved
    const p = plain.features.subarray((tip / 3) * rowSize + 3 + 8 * slot(plain, tip / 3, 2));
    expect(p[4]).toBeCloseTo(0.6, 5);       // a point at the wrist
    expect(f[6]).toBeGreaterThan(p[6]! * 2);  // 1 / distance: 0.1 away instead of 0.4
    // The virtual joint is never a candidate ahead of a real bone (three real ones, k = 5).
    for (let v = 0; v < arm.positions.length / 3; v++) {
      expect(Array.from(tailed.bones.subarray(v * k, v * k + 3)).every((b) => b < 3)).toBe(true);
    }
  });
});
