import { describe, expect, it } from 'vitest';
import { skeletonMetrics, type SkeletonInput, type SkeletonMetrics } from '../../../web/src/eval/skeletonMetrics';

// A vertical chain of 4 joints 0.1 apart: bones of exactly 20 samples steps each.
const chain: SkeletonInput = {
  joints: Float32Array.of(0, 0, 0, 0, 0.1, 0, 0, 0.2, 0, 0, 0.3, 0),
  parents: Int32Array.of(-1, 0, 1, 2),
};
const diameters = Float32Array.of(0.05, 0.05, 0.05, 0.05);

function moved(skeleton: SkeletonInput, joint: number, dx: number, dy: number): SkeletonInput {
  const joints = Float32Array.from(skeleton.joints);
  joints[3 * joint] += dx;
  joints[3 * joint + 1] += dy;
  return { joints, parents: skeleton.parents };
}

function valid(result: ReturnType<typeof skeletonMetrics>): SkeletonMetrics {
  if (!result.valid) throw new Error(`expected a valid model, got: ${result.reason}`);
  return result;
}

describe('skeletonMetrics', () => {
  it('gives 0 Chamfer and 100% IoU / precision / recall for identical rigs', () => {
    const m = valid(skeletonMetrics(chain, chain, diameters));
    expect([m.cdJ2J, m.cdJ2B, m.cdB2B]).toEqual([0, 0, 0]);
    expect([m.iou, m.precision, m.recall]).toEqual([1, 1, 1]);
  });

  it('moving one of N joints by d along its bone gives the hand-computed Chamfer figures', () => {
    // Leaf 3 moved from y = 0.3 to 0.31 (d = 0.01, N = 4).
    const m = valid(skeletonMetrics(moved(chain, 3, 0, 0.01), chain, diameters));
    // J2J: each direction has one joint at distance d, the others at 0: (d/N + d/N) / 2.
    expect(m.cdJ2J).toBeCloseTo(0.01 / 4, 6);
    // J2B: the moved joint is d from the reference bone end; every reference joint lies on a predicted
    // bone sample (0.3 = 0.2 + 20 x 0.11/22): (d/N + 0) / 2.
    expect(m.cdJ2B).toBeCloseTo(0.01 / 8, 6);
    // B2B: 63 predicted samples (1 + 20 + 20 + 22), two beyond y = 0.3 at 0.005 and 0.01; every
    // reference sample is also a predicted one: ((0.005 + 0.01) / 63 + 0) / 2.
    expect(m.cdB2B).toBeCloseTo(0.015 / 63 / 2, 6);
    expect(m.iou).toBe(1); // 0.01 < diameter 0.05
  });

  it('moving one joint sideways by d gives CD-J2J = d / N', () => {
    const m = valid(skeletonMetrics(moved(chain, 1, 0.02, 0), chain, diameters));
    expect(m.cdJ2J).toBeCloseTo(0.02 / 4, 6);
  });

  it('counts a matched pair only when closer than the reference diameter', () => {
    const m = valid(skeletonMetrics(moved(chain, 2, 0.06, 0), chain, diameters));
    expect(m.matchedJoints).toBe(3);
    expect(m.iou).toBeCloseTo(6 / 8, 12);
    expect(m.precision).toBeCloseTo(3 / 4, 12);
    expect(m.recall).toBeCloseTo(3 / 4, 12);
  });

  it('an extra predicted joint lowers precision and IoU, not recall', () => {
    const extra: SkeletonInput = {
      joints: Float32Array.of(...chain.joints, 0.5, 0.3, 0),
      parents: Int32Array.of(...chain.parents, 3),
    };
    const m = valid(skeletonMetrics(extra, chain, diameters));
    expect([m.predictedJoints, m.referenceJoints, m.matchedJoints]).toEqual([5, 4, 4]);
    expect(m.iou).toBeCloseTo(8 / 9, 12);
    expect(m.precision).toBeCloseTo(4 / 5, 12);
    expect(m.recall).toBe(1);
  });

  it('does not depend on joint order', () => {
    const prediction = moved(moved(chain, 3, 0.01, 0.004), 1, -0.03, 0);
    const base = valid(skeletonMetrics(prediction, chain, Float32Array.of(0.05, 0.02, 0.05, 0.05)));
    // Store joint k at slot order[k] in both skeletons, remapping parents (and the diameters).
    const order = [2, 0, 3, 1];
    const permute = (s: SkeletonInput): SkeletonInput => {
      const joints = new Float32Array(12);
      const parents = new Int32Array(4);
      for (let k = 0; k < 4; k++) {
        joints.set(s.joints.subarray(3 * k, 3 * k + 3), 3 * order[k]);
        parents[order[k]] = s.parents[k] < 0 ? -1 : order[s.parents[k]];
      }
      return { joints, parents };
    };
    const permutedDiameters = new Float32Array(4);
    [0.05, 0.02, 0.05, 0.05].forEach((d, k) => (permutedDiameters[order[k]] = d));
    const permuted = valid(skeletonMetrics(permute(prediction), permute(chain), permutedDiameters));
    for (const key of ['iou', 'precision', 'recall', 'cdJ2J', 'cdJ2B', 'cdB2B'] as const) {
      expect(permuted[key]).toBeCloseTo(base[key], 12);
    }
    expect(base.matchedJoints).toBe(3); // joint 1 is 0.03 off with diameter 0.02
  });

  it('a NaN diameter takes the median of the others', () => {
    // Joint 1 is 0.03 off; its NaN diameter becomes median(0.05, 0.05, 0.02) = 0.05, so it counts.
    const m = valid(
      skeletonMetrics(moved(chain, 1, 0.03, 0), chain, Float32Array.of(0.05, Number.NaN, 0.05, 0.02)),
    );
    expect(m.matchedJoints).toBe(4);
  });

  it('an empty prediction makes the model invalid, never NaN figures', () => {
    const result = skeletonMetrics(
      { joints: new Float32Array(0), parents: new Int32Array(0) },
      chain,
      diameters,
    );
    expect(result).toEqual({ valid: false, reason: 'no predicted joint' });
  });

  it('rejects a reference whose sizes disagree', () => {
    expect(() => skeletonMetrics(chain, chain, Float32Array.of(0.05))).toThrow(/diameters/);
  });

  it('calls a skeleton a gross failure when its joints are far off or their count is off by 1.5x', () => {
    const line = (n: number, dx = 0): { joints: Float32Array; parents: Int32Array } => ({
      joints: Float32Array.from({ length: 3 * n }, (_, i) => (i % 3 === 1 ? i / (3 * n) : i % 3 === 0 ? dx : 0)),
      parents: Int32Array.from({ length: n }, (_, j) => j - 1),
    });
    const d = new Float32Array(10).fill(0.05);
    const score = (p: ReturnType<typeof line>) => {
      const m = skeletonMetrics(p, line(10), d);
      if (!m.valid) throw new Error(m.reason);
      return m.grossFailure;
    };
    expect(score(line(10))).toBe(0);
    expect(score(line(15))).toBe(0);           // 1.5x: the limit itself is not a failure
    expect(score(line(16))).toBe(1);
    expect(score(line(6))).toBe(1);
    expect(score(line(10, 0.07))).toBe(0);      // CD-J2J 0.07
    expect(score(line(10, 0.09))).toBe(1);      // CD-J2J 0.09 > 0.08
  });
});
