import { describe, expect, it } from 'vitest';
import { parentsFirstOrder, poseTransforms, type JointRotations } from '../../../web/src/base/forwardKinematics';
import { linearBlendSkinning } from '../../../web/src/base/linearBlendSkinning';

const zAxis = (jointCount: number) => {
  const axes = new Float64Array(3 * jointCount);
  for (let j = 0; j < jointCount; j++) axes[3 * j + 2] = 1;
  return axes;
};

function expectPoint(actual: ArrayLike<number>, offset: number, expected: number[]): void {
  for (let c = 0; c < 3; c++) expect(actual[offset + c]).toBeCloseTo(expected[c], 6);
}

describe('linearBlendSkinning with forward kinematics', () => {
  it('rotates a vertex about a single joint by the given angle', () => {
    // Joint at (1, 0, 0), 90 degrees about z: the vertex (2, 0, 0) goes to (1, 1, 0).
    const pose: JointRotations = { axes: zAxis(1), anglesDegrees: Float64Array.of(90) };
    const transforms = poseTransforms(Float32Array.of(1, 0, 0), Int32Array.of(-1), pose);
    const out = linearBlendSkinning(Float32Array.of(2, 0, 0, 1, 0, 0), Float32Array.of(1, 1), transforms);
    expectPoint(out, 0, [1, 1, 0]);
    expectPoint(out, 3, [1, 0, 0]); // the joint itself stays put
  });

  it('composes a child rotation under its parent', () => {
    // Root at the origin and child at (1, 0, 0), both 90 degrees about z. The vertex (2, 0, 0),
    // bound to the child, turns about the child to (1, 1, 0), then about the root to (-1, 1, 0).
    const joints = Float32Array.of(0, 0, 0, 1, 0, 0);
    const pose: JointRotations = { axes: zAxis(2), anglesDegrees: Float64Array.of(90, 90) };
    const transforms = poseTransforms(joints, Int32Array.of(-1, 0), pose);
    const vertices = Float32Array.of(2, 0, 0, 2, 0, 0);
    const weights = Float32Array.of(0, 1, 0.5, 0.5);
    const out = linearBlendSkinning(vertices, weights, transforms, new Float64Array(6));
    expectPoint(out, 0, [-1, 1, 0]);
    // Half root ((0, 2, 0)), half child ((-1, 1, 0)): LBS blends the positions linearly.
    expectPoint(out, 3, [-0.5, 1.5, 0]);
  });

  it('poses children listed before their parents correctly', () => {
    // Same chain stored child first: joint 0 is the child of joint 1.
    const pose: JointRotations = { axes: zAxis(2), anglesDegrees: Float64Array.of(90, 90) };
    const transforms = poseTransforms(Float32Array.of(1, 0, 0, 0, 0, 0), Int32Array.of(1, -1), pose);
    const out = linearBlendSkinning(Float32Array.of(2, 0, 0), Float32Array.of(1, 0), transforms);
    expectPoint(out, 0, [-1, 1, 0]);
  });

  it('rejects parent cycles', () => {
    expect(() => parentsFirstOrder(Int32Array.of(-1, 2, 1))).toThrow(/cycle/);
  });
});
