/**
 * A-pose to T-pose: VRM and most retargeting tools expect arms held out horizontally in the rest
 * pose. Each arm chain turns about its upper-arm joint (the shoulder joint) in the vertical plane
 * of the upper arm, until the upper arm is horizontal; the forearm and hand turn with it. The result
 * is per-joint bind-pose transforms (bindPose.ts) that re-skin the mesh by linear blend skinning,
 * so vertices that follow both the chest and the upper arm blend the two, as a pose would.
 */
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { Skeleton } from '../base/types.ts';
import { kinematicTransforms } from './bindPose.ts';
import { jointsByBone, type JointLabels } from './humanoidLabels.ts';

export interface ArmStraightening {
  /** Per joint, its bind-pose transform (identity outside the arms). */
  transforms: Matrix4[];
  /** How far each upper arm turned, degrees: [left, right]. */
  degrees: [number, number];
}

/** Transforms that raise (or lower) both upper arms to horizontal; null when an arm is unlabelled. */
export function tPoseTransforms(skeleton: Skeleton, labels: JointLabels): ArmStraightening | null {
  const bones = jointsByBone(labels);
  const turns = new Map<number, Matrix4>();
  const degrees: [number, number] = [0, 0];
  for (const [i, side] of (['left', 'right'] as const).entries()) {
    const upper = bones[`${side}UpperArm`];
    const lower = bones[`${side}LowerArm`];
    if (upper === undefined || lower === undefined) return null;
    const d = new Vector3().fromArray(skeleton.joints, 3 * lower).sub(new Vector3().fromArray(skeleton.joints, 3 * upper));
    const flat = new Vector3(d.x, 0, d.z);
    if (flat.lengthSq() < 1e-12 * d.lengthSq() || d.lengthSq() === 0) return null;
    const q = new Quaternion().setFromUnitVectors(d.clone().normalize(), flat.normalize());
    degrees[i] = (2 * Math.acos(Math.min(1, Math.abs(q.w))) * 180) / Math.PI;
    turns.set(upper, new Matrix4().makeRotationFromQuaternion(q));
  }
  return { transforms: kinematicTransforms(skeleton, (j) => turns.get(j) ?? null), degrees };
}
