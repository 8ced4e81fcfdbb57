/**
 * buildAvatarObject: the original model + its avatar -> the rigged three.js object in the avatar
 * frame, ready to preview, animate and export (exportGlb, exportVrm, exportMixamoGlb).
 *
 * buildSkinnedObject does the binding at the model's full resolution in the model's own frame
 * (with the avatar's joints moved back there), then rebindRigged carries every vertex, normal and
 * bone into the avatar's bind pose by the avatar's per-joint transforms: the result has bones at
 * the avatar's joints with identity rotations, meshes with identity transforms, one root.
 */
import type { Object3D } from 'three';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult } from '../base/types.ts';
import { buildSkinnedObject } from '../export/buildSkinnedObject.ts';
import type { ExtractedMesh } from '../load/extractMesh.ts';
import { inputFrameRig, type AvatarRig } from './avatarRig.ts';
import { rebindRigged } from './bindPose.ts';

export interface AvatarObjectOptions {
  /** The merge the input rig was computed on (as for buildSkinnedObject). */
  extracted: ExtractedMesh;
}

/** `input` is the rig prepareAvatar was given (its mesh is the one the weights belong to). */
export function buildAvatarObject(source: Object3D, input: RigResult, avatar: AvatarRig, options: AvatarObjectOptions): RiggedObject {
  const built = buildSkinnedObject(source, inputFrameRig(avatar, input), options);
  rebindRigged(built, avatar.bindTransforms, avatar.result.skeleton);
  return built;
}
