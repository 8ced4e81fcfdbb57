import { describe, expect, it } from 'vitest';
import { poseTransforms } from '../../../web/src/base/forwardKinematics';
import { linearBlendSkinning } from '../../../web/src/base/linearBlendSkinning';
import { randomPoses } from '../../../web/src/eval/randomPoses';
import { influencePrecisionRecall, skinningMetrics, type SkinningInput } from '../../../web/src/eval/skinningMetrics';

// Three joints in a chain along x; six vertices around it, each bound to one joint or blended.
const joints = Float32Array.of(0, 0, 0, 0.3, 0, 0, 0.6, 0, 0);
const parents = Int32Array.of(-1, 0, 1);
const vertices = Float32Array.of(
  ...[0.1, 0.05, 0, 0.2, -0.05, 0, 0.35, 0.05, 0],
  ...[0.45, 0, 0.05, 0.65, 0, 0, 0.7, 0.05, 0],
);
// #V x #J: vertices 0-1 on joint 0, 2-3 on joint 1, 4 on joint 2, 5 blended between joints 1 and 2.
const reference = Float32Array.of(1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5);

const input = (predictedWeights: Float32Array): SkinningInput => ({
  vertices,
  joints,
  parents,
  referenceWeights: reference,
  predictedWeights,
});

describe('skinningMetrics', () => {
  it('identical weights give 100% precision / recall, L1 0 and no deformation difference', () => {
    const m = skinningMetrics(input(Float32Array.from(reference)));
    expect(m).toEqual({ valid: true, precision: 1, recall: 1, avgL1: 0, avgDistance: 0, maxDistance: 0 });
  });

  it('swapping the weights of joints 0 and 1 costs L1 2 per affected vertex', () => {
    const swapped = Float32Array.from(reference);
    for (let v = 0; v < 6; v++) {
      swapped[3 * v] = reference[3 * v + 1];
      swapped[3 * v + 1] = reference[3 * v];
    }
    const m = skinningMetrics(input(swapped));
    // Vertices 0-3 are one-hot on joint 0 or 1: |1 - 0| + |0 - 1| = 2 each. Vertex 5 loses its joint 1
    // half to joint 0: 0.5 + 0.5 = 1. Vertex 4 is untouched. Mean: (4 x 2 + 1) / 6.
    expect(m.avgL1).toBeCloseTo(9 / 6, 12);
    // Influences: reference 7, predicted 7, shared 2 (vertex 4 on joint 2, vertex 5 on joint 2).
    expect(m.precision).toBeCloseTo(2 / 7, 12);
    expect(m.recall).toBeCloseTo(2 / 7, 12);
    expect(m.avgDistance).toBeGreaterThan(0);
    expect(m.maxDistance).toBeGreaterThanOrEqual(m.avgDistance);
  });

  it('deformation figures equal the distance between the two separately skinned meshes', () => {
    const predicted = Float32Array.from(reference);
    predicted.set([0.2, 0.8, 0], 6); // vertex 2 leaks onto joint 0
    predicted.set([0, 0.9, 0.1], 15); // vertex 5 shifts toward joint 1
    const m = skinningMetrics({ ...input(predicted), poseCount: 4, poseSeed: 9 });
    let sum = 0;
    let max = 0;
    for (const pose of randomPoses(3, 4, 9)) {
      const transforms = poseTransforms(joints, parents, pose);
      const a = linearBlendSkinning(vertices, reference, transforms, new Float64Array(18));
      const b = linearBlendSkinning(vertices, predicted, transforms, new Float64Array(18));
      for (let v = 0; v < 6; v++) {
        const d = Math.hypot(a[3 * v] - b[3 * v], a[3 * v + 1] - b[3 * v + 1], a[3 * v + 2] - b[3 * v + 2]);
        sum += d;
        max = Math.max(max, d);
      }
    }
    expect(m.avgDistance).toBeCloseTo(sum / 24, 9);
    expect(m.maxDistance).toBeCloseTo(max, 9);
    expect(m.maxDistance).toBeGreaterThan(0);
  });

  it('thresholds influences at 1e-4', () => {
    const { precision, recall } = influencePrecisionRecall(
      Float32Array.of(1, 0, 0.5, 0.5),
      Float32Array.of(1, 5e-5, 0.5, 2e-4),
    );
    expect(precision).toBe(1);
    expect(recall).toBe(1);
    expect(influencePrecisionRecall(Float32Array.of(1, 0), Float32Array.of(0, 0)).precision).toBe(0);
  });

  it('rejects weights of the wrong size', () => {
    expect(() => skinningMetrics(input(new Float32Array(5)))).toThrow(/weights/);
  });
});
