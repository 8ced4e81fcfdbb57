/**
 * Points sampled along every bone of a skeleton (every parent->child segment, spacing 0.005 in the
 * metric frame, ends included: docs/EVALUATION.md), the point sets of CD-J2B and CD-B2B.
 *
 * A bone of length L is cut into n = ceil(L / spacing) equal steps (at least 1), so consecutive
 * samples are at most `spacing` apart (up to float32 rounding) and both ends land exactly on the
 * joints. Every joint appears exactly once: each bone contributes its samples after the parent end
 * (k = 1..n, the child joint last), and each root contributes itself. Shared joints are therefore not
 * counted twice in the B2B means, and a one-joint skeleton still has one sample (its joint).
 */

/** Sample spacing in normalised units (the reference mesh's longest bounding-box side is 1). */
export const BONE_SAMPLE_SPACING = 0.005;

/**
 * joints: #J x 3 positions; parents: #J, -1 for a root.
 * Returns #S x 3 sample positions, roots first in joint order, then each bone's samples in joint
 * order of its child.
 */
export function boneSamples(
  joints: Float32Array,
  parents: Int32Array,
  spacing: number = BONE_SAMPLE_SPACING,
): Float32Array {
  const jointCount = parents.length;
  if (joints.length !== 3 * jointCount) {
    throw new Error(`boneSamples: ${joints.length} joint floats for ${jointCount} parents`);
  }
  if (!(spacing > 0)) throw new Error(`boneSamples: spacing must be positive, got ${spacing}`);

  const steps = new Int32Array(jointCount); // per child joint: steps of its bone, 0 for a root
  let total = 0;
  for (let j = 0; j < jointCount; j++) {
    const p = parents[j];
    if (p < 0) {
      total += 1;
      continue;
    }
    if (p >= jointCount) throw new Error(`boneSamples: joint ${j} has parent ${p} out of range`);
    const length = Math.hypot(
      joints[3 * j] - joints[3 * p],
      joints[3 * j + 1] - joints[3 * p + 1],
      joints[3 * j + 2] - joints[3 * p + 2],
    );
    // The relative slack keeps a bone of k spacings at k steps although float32 joints make its
    // ratio a hair above k (0.1f / 0.005 = 20.0000003); a step may exceed spacing by 1e-6 of itself.
    steps[j] = Math.max(1, Math.ceil((length / spacing) * (1 - 1e-6)));
    total += steps[j];
  }

  const samples = new Float32Array(3 * total);
  let s = 0;
  for (let j = 0; j < jointCount; j++) {
    if (parents[j] >= 0) continue;
    samples[s++] = joints[3 * j];
    samples[s++] = joints[3 * j + 1];
    samples[s++] = joints[3 * j + 2];
  }
  for (let j = 0; j < jointCount; j++) {
    const p = parents[j];
    if (p < 0) continue;
    const n = steps[j];
    for (let k = 1; k < n; k++) {
      const t = k / n;
      for (let c = 0; c < 3; c++) {
        const start = joints[3 * p + c];
        samples[s++] = start + (joints[3 * j + c] - start) * t;
      }
    }
    // The child end is copied, not interpolated, so it is the joint bit for bit.
    samples[s++] = joints[3 * j];
    samples[s++] = joints[3 * j + 1];
    samples[s++] = joints[3 * j + 2];
  }
  return samples;
}
