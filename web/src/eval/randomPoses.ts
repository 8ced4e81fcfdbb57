/**
 * The random poses of the deformation metric (docs/EVALUATION.md, avg / max dist): every joint
 * rotated about its own position by a random axis and an angle uniform in [-30, 30] degrees.
 *
 * The paper's poses are not published; ours are fixed by a seed (mulberry32, base/seededRandom.ts) so
 * every method and every run is measured under the same poses.
 */
import type { JointRotations } from '../base/forwardKinematics';
import { mulberry32 } from '../base/seededRandom';

/** Poses per model and the seed used by the skinning metrics unless told otherwise. */
export const DEFAULT_POSE_COUNT = 10;
export const DEFAULT_POSE_SEED = 2020;
export const MAX_POSE_ANGLE_DEGREES = 30;


/**
 * poseCount poses of jointCount joints, drawn from one mulberry32 stream seeded with seed; the same
 * arguments always give the same poses. Axes are uniform on the sphere (z uniform in [-1, 1], azimuth
 * uniform: Archimedes' hat-box theorem), angles uniform in [-maxAngleDegrees, maxAngleDegrees].
 */
export function randomPoses(
  jointCount: number,
  poseCount: number = DEFAULT_POSE_COUNT,
  seed: number = DEFAULT_POSE_SEED,
  maxAngleDegrees: number = MAX_POSE_ANGLE_DEGREES,
): JointRotations[] {
  const random = mulberry32(seed);
  const poses: JointRotations[] = [];
  for (let pose = 0; pose < poseCount; pose++) {
    const axes = new Float64Array(3 * jointCount);
    const anglesDegrees = new Float64Array(jointCount);
    for (let j = 0; j < jointCount; j++) {
      const z = 2 * random() - 1;
      const azimuth = 2 * Math.PI * random();
      const r = Math.sqrt(Math.max(0, 1 - z * z));
      axes[3 * j] = r * Math.cos(azimuth);
      axes[3 * j + 1] = r * Math.sin(azimuth);
      axes[3 * j + 2] = z;
      anglesDegrees[j] = (2 * random() - 1) * maxAngleDegrees;
    }
    poses.push({ axes, anglesDegrees });
  }
  return poses;
}
