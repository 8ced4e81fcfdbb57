/**
 * The rigged three.js object: what export/buildSkinnedObject.ts makes from a loaded model and its
 * rig, and what the viewer poses and the exporters write.
 */
import type { Bone, Group, Skeleton as ThreeSkeleton, SkinnedMesh } from 'three';

export interface RiggedObject {
  /** The one root: bones and skinned meshes, identity transform. */
  group: Group;
  skeleton: ThreeSkeleton;
  /** bones[j] is the bone of rig joint j (skeleton.bones is in another order: root first). */
  bones: Bone[];
  meshes: SkinnedMesh[];
  /** Things dropped on the way (morph targets), for the user. */
  warnings: string[];
}
