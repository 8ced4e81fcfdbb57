/**
 * A motion to retarget: a clip, the hierarchy it drives, and that hierarchy's rest pose and
 * humanoid labels. BVH files (bvhClip.ts), GLB / FBX / VRMA clips (modelClip.ts) all become one.
 *
 * Labels come from the file when it says (VRMA maps humanoid bones to nodes), else from the joint
 * names when they form a consistent humanoid (Mixamo, CMU, VRM names), else from the geometry of
 * the rest pose: the skeleton is turned until it stands Y up facing +Z (six up axes, arms along x
 * or z, then the feet) and detectHumanoid labels it there. Sources face any way; retargeting
 * aligns them by their labelled hips, legs and head.
 */
import { Matrix4, Quaternion, Vector3, type AnimationClip, type Object3D } from 'three';
import { RigError } from '../base/rigError.ts';
import type { Skeleton } from '../base/types.ts';
import { consistentLabels, labelsFromNames } from './boneNameLabels.ts';
import { detectHumanoid, findHumanoidFrame } from './detectHumanoid.ts';
import type { JointLabels } from './humanoidLabels.ts';
import { facingTurn, upRotation, type UpAxis } from './restPose.ts';

export interface SourceMotion {
  name: string;
  clip: AnimationClip;
  /** The AnimationMixer root: the clip's track names resolve below it. */
  root: Object3D;
  /** bones[j]: the node of joint j. */
  bones: Object3D[];
  /** Rest pose: joint world positions (source units), parents, names. */
  skeleton: Skeleton;
  /** Rest world rotation of each joint. */
  restRotations: Quaternion[];
  labels: JointLabels;
  labelledBy: 'file' | 'names' | 'geometry';
}

/**
 * The motion of `bones` (all below `root`, at rest now) under `clip`. ends[j] flags bone tips
 * (end sites); fileLabels, when given, are the file's own humanoid mapping.
 */
export function sourceMotion(name: string, root: Object3D, bones: Object3D[], clip: AnimationClip, ends: Uint8Array, fileLabels?: JointLabels): SourceMotion {
  root.updateMatrixWorld(true);
  const index = new Map(bones.map((b, j) => [b, j]));
  const parents = new Int32Array(bones.length).fill(-1);
  bones.forEach((bone, j) => {
    for (let a = bone.parent; a; a = a.parent) {
      const p = index.get(a);
      if (p !== undefined) {
        parents[j] = p;
        break;
      }
    }
  });
  const roots = [...parents.keys()].filter((j) => parents[j] === -1);
  if (roots.length !== 1) throw new RigError('load', 'CLIP_SKELETON', `${name}: the clip's skeleton has ${roots.length} roots; expected one.`);
  const joints = new Float32Array(3 * bones.length);
  const v = new Vector3();
  bones.forEach((b, j) => joints.set(b.getWorldPosition(v).toArray(), 3 * j));
  const skeleton: Skeleton = { joints, parents, names: bones.map((b) => b.name), root: roots[0]! };
  const restRotations = bones.map((b) => b.getWorldQuaternion(new Quaternion()));

  let labels = fileLabels ?? null;
  let labelledBy: SourceMotion['labelledBy'] = 'file';
  if (!labels) {
    const named = labelsFromNames(skeleton.names);
    if (consistentLabels(skeleton, named)) [labels, labelledBy] = [named, 'names'];
  }
  if (!labels) {
    labels = labelsByGeometry(skeleton, ends);
    labelledBy = 'geometry';
  }
  if (!labels) throw new RigError('load', 'CLIP_NOT_HUMANOID', `${name}: the clip's skeleton is not a humanoid this tool can read.`);
  return { name, clip, root, bones, skeleton, restRotations, labels, labelledBy };
}

/** Labels from the rest pose's shape, whichever way the skeleton stands. */
export function labelsByGeometry(s: Skeleton, ends: Uint8Array): JointLabels | null {
  const quarter = new Matrix4().makeRotationY(Math.PI / 2);
  for (const up of ['+y', '+z', '-z', '-y', '+x', '-x'] as UpAxis[]) {
    for (const turn of [new Matrix4(), quarter]) {
      const m = turn.clone().multiply(upRotation(up));
      let turned = transformed(s, m);
      const frame = findHumanoidFrame(turned);
      if (!frame) continue;
      turned = transformed(turned, facingTurn(turned, frame).rotation);
      const found = detectHumanoid(turned, ends);
      // Joints a detection would insert do not exist in a clip: their bones simply do not move.
      if (found) return found.labels;
    }
  }
  return null;
}

function transformed(s: Skeleton, m: Matrix4): Skeleton {
  const joints = new Float32Array(s.joints.length);
  const v = new Vector3();
  for (let j = 0; j < joints.length / 3; j++) joints.set(v.fromArray(s.joints, 3 * j).applyMatrix4(m).toArray(), 3 * j);
  return { ...s, joints };
}
