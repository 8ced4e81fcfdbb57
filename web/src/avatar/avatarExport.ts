/**
 * The export profiles beside the plain GLB, end to end: a model and its rig -> the file avatar
 * tools read, checked before it is handed over.
 *   avatar  GLB in the avatar frame (metres, Y up, facing +Z, one root at the hips), joints named
 *           by their humanoid labels or descriptively (tail_1, leg_front_L_2, ...)
 *   mixamo  the same, joints named "mixamorig:Hips", "mixamorig:LeftArm", ... (humanoids only)
 *   vrm     VRM 1.0 (VRMC_vrm humanoid + meta), in a T-pose unless asked to keep the pose
 * A clip (built in, or any SourceMotion retargeted onto the character) can be baked in. Every file
 * passes the Khronos validator with no errors, or the export fails.
 */
import type { AnimationClip, Object3D } from 'three';
import { RigError } from '../base/rigError.ts';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult } from '../base/types.ts';
import { exportGlb } from '../export/exportGlb.ts';
import type { InfluenceSlots } from '../export/skinAttributes.ts';
import type { ExtractedMesh } from '../load/extractMesh.ts';
import { buildAvatarObject } from './avatarObject.ts';
import { prepareAvatar, type AvatarOptions, type AvatarRig } from './avatarRig.ts';
import { exportMixamoGlb } from './mixamoExport.ts';
import { builtInClip, type BuiltInClip } from './proceduralClips.ts';
import { retargetClip, type RetargetTarget } from './retargetClip.ts';
import type { SourceMotion } from './sourceMotion.ts';
import { exportVrm, type VrmMeta } from './vrmExport.ts';

export type AvatarProfile = 'avatar' | 'mixamo' | 'vrm';

export const AVATAR_PROFILES: readonly AvatarProfile[] = ['avatar', 'mixamo', 'vrm'];

export interface AvatarExportRequest {
  profile: AvatarProfile;
  /** Straighten the arms to a T-pose; default: yes for VRM, no otherwise. */
  tPose?: boolean;
  /** Height in metres (humanoids default to 1.7). */
  height?: number;
  /** A clip to bake in: built in, or a motion to retarget. */
  clip?: BuiltInClip | SourceMotion;
  /** Required for VRM. */
  meta?: VrmMeta;
  /** The caller says the character is a biped (fittedAvatar.ts fits the humanoid body when its
   * skeleton is not read as one; the caller hands exportAvatar that avatar). */
  biped?: boolean;
  influences?: InfluenceSlots;
}

export interface AvatarExport {
  bytes: ArrayBuffer;
  avatar: AvatarRig;
  rigged: RiggedObject;
  /** What was changed and what was dropped, for the user. */
  notes: string[];
  validation: { errors: number; warnings: number };
}

/** The retargeting target of a built avatar object. */
export function avatarTarget(avatar: AvatarRig, rigged: RiggedObject): RetargetTarget {
  return { skeleton: avatar.result.skeleton, labels: avatar.labels, boneNames: rigged.bones.map((b) => b.name) };
}

/** The clip for an avatar: built in, or retargeted; humanoid clips on a non-humanoid are refused. */
export function avatarClip(clip: BuiltInClip | SourceMotion, avatar: AvatarRig, rigged: RiggedObject): AnimationClip {
  const target = avatarTarget(avatar, rigged);
  if (clip !== 'swing' && !avatar.humanoid) {
    throw new RigError('export', 'NOT_HUMANOID', `The ${typeof clip === 'string' ? clip : clip.name} clip needs a humanoid; this character is not one. Use the chain swing.`);
  }
  return typeof clip === 'string' ? builtInClip(clip, target) : retargetClip(clip, target);
}

/** Writes one profile for an avatar already built (the app keeps its avatar; the CLI makes one). */
export async function writeAvatarProfile(
  profile: AvatarProfile, avatar: AvatarRig, rigged: RiggedObject,
  options: { meta?: VrmMeta; animation?: AnimationClip; influences?: InfluenceSlots; warnings?: string[] } = {},
): Promise<{ bytes: ArrayBuffer; validation: { errors: number; warnings: number } }> {
  const warnings = options.warnings ?? [];
  const common = { influences: options.influences ?? 4, animation: options.animation, warnings };
  let bytes: ArrayBuffer;
  if (profile === 'vrm') {
    if (!options.meta) throw new RigError('export', 'VRM_META', 'A VRM needs a model name and an author.');
    bytes = await exportVrm(rigged, avatar, options.meta, common);
  } else if (profile === 'mixamo') bytes = await exportMixamoGlb(rigged, avatar, common);
  else bytes = await exportGlb(rigged.group, common);
  const { formatIssues, validateGlb } = await import('../export/validateGlb.ts');
  const verdict = await validateGlb(bytes);
  if (verdict.errors > 0) {
    const first = formatIssues(verdict.messages.filter((m) => m.severity === 'error')).split('\n')[0];
    throw new RigError('validate', 'INVALID_GLB', `the exported ${profile} file fails the glTF validator: ${first}`);
  }
  return { bytes, validation: { errors: verdict.errors, warnings: verdict.warnings } };
}

/** The avatar preparation a request asks for. */
export function avatarOptions(request: AvatarExportRequest): AvatarOptions {
  return { tPose: request.tPose ?? request.profile === 'vrm', height: request.height };
}

/**
 * prepareAvatar + buildAvatarObject + clip + profile, for a model and the rig computed on it.
 * `prepared`: the avatar already made from `input` (fittedAvatar's, with its `notes`), else
 * prepareAvatar makes it.
 */
export async function exportAvatar(source: Object3D, input: RigResult, extracted: ExtractedMesh, request: AvatarExportRequest,
  prepared?: AvatarRig, preparedNotes: string[] = []): Promise<AvatarExport> {
  const avatar = prepared ?? prepareAvatar(input, avatarOptions(request));
  if (request.profile !== 'avatar' && !avatar.humanoid) {
    const why = avatar.notes.find((n) => n.startsWith('not read as a humanoid')) ?? 'not read as a humanoid';
    throw new RigError('export', 'NOT_HUMANOID', `The ${request.profile} profile needs a humanoid (a biped with arms); this character is ${why}. If it is a biped, --biped fits the humanoid body to the mesh; else use --profile avatar.`);
  }
  const rigged = buildAvatarObject(source, input, avatar, { extracted });
  const notes = [...preparedNotes, ...avatar.notes, ...rigged.warnings];
  const animation = request.clip ? avatarClip(request.clip, avatar, rigged) : undefined;
  const { bytes, validation } = await writeAvatarProfile(request.profile, avatar, rigged, { meta: request.meta, animation, influences: request.influences, warnings: notes });
  return { bytes, avatar, rigged, notes, validation };
}
