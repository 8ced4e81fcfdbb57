// The evaluation's own building blocks: the inverse-distance skinning floor on a 2-bone
// cylinder, the deforming-joint subset of a game rig, and dense weights through vertex and joint maps.
import { describe, expect, it } from 'vitest';
import type { Skeleton } from '../../../web/src/base/types';
import { deformingJoints } from '../../../web/src/eval/deformingJoints';
import { denseWeights } from '../../../web/src/eval/denseWeights';
import { inverseDistanceSkinning } from '../../../web/src/eval/inverseDistanceSkinning';

/** Rings of `segments` vertices of radius r around the y axis at the given heights. */
function cylinderVertices(heights: number[], r = 0.1, segments = 8): Float32Array {
  const out: number[] = [];
  for (const y of heights) for (let s = 0; s < segments; s++) out.push(r * Math.cos((2 * Math.PI * s) / segments), y, r * Math.sin((2 * Math.PI * s) / segments));
  return new Float32Array(out);
}

describe('inverseDistanceSkinning', () => {
  // Joint 0 at y = 0 -> joint 1 at y = 1 -> joint 2 (leaf) at y = 2: bones 0 (0..1) and 1 (1..2).
  const joints = new Float32Array([0, 0, 0, 0, 1, 0, 0, 2, 0]);
  const parents = new Int32Array([-1, 0, 1]);

  it('weights vertices near a bone mostly to that bone, rows summing to 1', () => {
    const heights = [0.3, 0.5, 1.5, 1.7];
    const V = cylinderVertices(heights);
    const W = inverseDistanceSkinning(V, joints, parents);
    const nV = V.length / 3;
    for (let v = 0; v < nV; v++) {
      const row = W.subarray(3 * v, 3 * v + 3);
      expect(row.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 6);
      const y = V[3 * v + 1];
      const expected = y < 1 ? 0 : 1;
      // Worst case y = 1.7: the leaf's zero-length bone at y = 2 is 0.32 away, the bone 0.1: w > 0.85.
      expect(row[expected]).toBeGreaterThan(0.85);
    }
    // On the first bone at y = 0.3 the distance to bone 0 is r = 0.1 and to bone 1 sqrt(0.1^2 + 0.7^2):
    // w0 / w1 = (0.01 + 0.49) / 0.01 = 50; the leaf at distance sqrt(0.01 + 2.89) adds a little.
    const w = W.subarray(0, 3);
    expect(w[0] / w[1]).toBeCloseTo(50, 3);
    expect(w[0] / w[2]).toBeCloseTo(290, 2);
  });

  it('keeps at most maxInfluences bones per vertex', () => {
    const chain = new Float32Array(Array.from({ length: 8 }, (_, j) => [0, j * 0.25, 0]).flat());
    const W = inverseDistanceSkinning(cylinderVertices([0.1, 0.9, 1.6]), chain, Int32Array.from({ length: 8 }, (_, j) => j - 1), 4);
    for (let v = 0; v < W.length / 8; v++) expect(W.subarray(8 * v, 8 * v + 8).filter((x) => x > 0).length).toBe(4);
  });
});

describe('deformingJoints', () => {
  // 0 scene root -> 1 hips -> 2 spine, 1 -> 3 leg; 0 -> 4 IK target; 2 -> 5 end site.
  const skeleton: Skeleton = {
    joints: new Float32Array(18).map((_, i) => i),
    parents: new Int32Array([-1, 0, 1, 1, 0, 2]),
    names: ['root', 'hips', 'spine', 'leg', 'ik', 'end'],
    root: 0,
  };
  it('keeps the weighted joints and the ancestors connecting them; their common ancestor becomes the root', () => {
    const influences = { k: 1, joints: new Uint16Array([2, 3, 3]), weights: new Float32Array([1, 1, 1]) };
    const { skeleton: s, kept } = deformingJoints(skeleton, influences);
    expect([...kept]).toEqual([1, 2, 3]);
    expect(s.names).toEqual(['hips', 'spine', 'leg']);
    expect([...s.parents]).toEqual([-1, 0, 0]);
    expect(s.root).toBe(0);
    expect([...s.joints.subarray(0, 3)]).toEqual([3, 4, 5]);
  });
  it('keeps an unweighted joint on the path between weighted ones', () => {
    const influences = { k: 2, joints: new Uint16Array([5, 3]), weights: new Float32Array([0.5, 0.5]) };
    const { kept, skeleton: s } = deformingJoints(skeleton, influences);
    expect([...kept]).toEqual([1, 2, 3, 5]);
    expect([...s.parents]).toEqual([-1, 0, 0, 1]);
  });
});

describe('denseWeights', () => {
  it('maps rows through the vertex map and columns through the joint map', () => {
    const influences = { k: 2, joints: new Uint16Array([0, 2, 1, 0]), weights: new Float32Array([0.75, 0.25, 1, 0]) };
    // Output vertex 0 <- row 1, vertex 1 <- row 0, vertex 2 dropped; joint 2 -> column 0, joint 0 -> column 1, joint 1 dropped.
    const W = denseWeights(influences, 3, 2, { vertexMap: new Int32Array([1, 0, -1]), jointMap: new Int32Array([1, -1, 0]) });
    expect([...W]).toEqual([0, 0, 0.25, 0.75, 0, 0]);
  });
});
