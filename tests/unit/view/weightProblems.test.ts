// findWeightProblems on a 2-bone chain along x with hand-placed vertices and weights.
import { describe, expect, it } from 'vitest';
import type { Skeleton, SkinInfluences } from '../../../web/src/base/types.ts';
import { PROBLEM_FAR, PROBLEM_SPREAD, PROBLEM_UNWEIGHTED, boundingRadius, findWeightProblems } from '../../../web/src/view/weightProblems.ts';

// Joints 0 (0,0,0) -> 1 (1,0,0) -> 2 (2,0,0); extra leaves 3..5 far apart for the spread case.
const skeleton: Skeleton = {
  joints: new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 2, 0, 2, 2, 0, 0, -2, 0]),
  parents: new Int32Array([-1, 0, 1, 0, 0, 0]),
  names: ['a', 'b', 'c', 'd', 'e', 'f'],
  root: 0,
};

function influences(rows: [number, number][][], k = 5): SkinInfluences {
  const joints = new Uint16Array(rows.length * k);
  const weights = new Float32Array(rows.length * k);
  rows.forEach((row, v) => row.forEach(([j, w], s) => ((joints[v * k + s] = j), (weights[v * k + s] = w))));
  return { k, joints, weights };
}

describe('findWeightProblems', () => {
  it('flags no weight, weight spread over far joints, and a far dominant joint', () => {
    const positions = new Float32Array([
      0.5, 0.05, 0, // 0: on bone a->b, weighted to a: fine
      1.5, 0.05, 0, // 1: on bone b->c, weighted to b: fine
      1.5, 0.05, 0, // 2: no weight at all
      0.5, 0.05, 0, // 3: five joints, far apart
      1.9, 0.05, 0, // 4: at the end of the chain, but follows leaf d at (0, 2, 0)
    ]);
    const w = influences([
      [[0, 1]],
      [[1, 1]],
      [],
      [[0, 0.2], [1, 0.2], [3, 0.2], [4, 0.2], [5, 0.2]],
      [[3, 0.9], [1, 0.1]],
    ]);
    const p = findWeightProblems(positions, w, skeleton);
    expect(Array.from(p.flags)).toEqual([0, 0, PROBLEM_UNWEIGHTED, PROBLEM_SPREAD, PROBLEM_FAR]);
    expect([p.unweighted, p.spread, p.far, p.total]).toEqual([1, 1, 1, 3]);
  });

  it('takes half the bounding-box diagonal as the radius', () => {
    expect(boundingRadius(new Float32Array([0, 0, 0, 3, 4, 0]))).toBe(2.5);
    expect(boundingRadius(new Float32Array(0))).toBe(1);
  });
});
