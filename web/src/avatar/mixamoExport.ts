/**
 * exportMixamoGlb: an avatar object -> a GLB whose joints carry Mixamo's names ("mixamorig:Hips",
 * "mixamorig:LeftArm", ...), so tools and clips made for Mixamo characters find their bones.
 * Joints outside the humanoid set keep their names under the same prefix; a head tip becomes
 * Mixamo's "HeadTop_End". three cannot name its own objects with a colon (it strips reserved
 * characters from node names), so the names are written into the file's JSON after export; an
 * animation baked in refers to nodes by index and is unaffected.
 */
import type { AnimationClip } from 'three';
import { RigError } from '../base/rigError.ts';
import type { RiggedObject } from '../base/riggedObject.ts';
import { exportGlb } from '../export/exportGlb.ts';
import type { InfluenceSlots } from '../export/skinAttributes.ts';
import type { AvatarRig } from './avatarRig.ts';
import { nodeIndex, readGlbJson, writeGlbJson } from './glbJson.ts';
import { HUMAN_BONES, missingBones } from './humanoidLabels.ts';
import { MIXAMO_PREFIX, mixamoName } from './mixamoNames.ts';

/** The tips Mixamo names, by the bone they end: the head's, the toes' and each finger's 4 ("LeftHandIndex4" after its 3). */
const MIXAMO_ENDS: Record<string, string> = {
  head: `${MIXAMO_PREFIX}HeadTop_End`, leftToes: `${MIXAMO_PREFIX}LeftToe_End`, rightToes: `${MIXAMO_PREFIX}RightToe_End`,
  ...Object.fromEntries(HUMAN_BONES.filter((b) => b.endsWith('Distal')).map((b) => [b, mixamoName(b)!.replace(/3$/, '4')])),
};

/** Per joint of the avatar: its Mixamo node name. */
export function mixamoJointNames(avatar: AvatarRig): string[] {
  const s = avatar.result.skeleton;
  const used = new Set<string>();
  return avatar.labels.map((bone, j) => {
    const parent = s.parents[j]!;
    let name = bone ? mixamoName(bone) : null;
    if (!name && avatar.ends[j] && parent >= 0) name = MIXAMO_ENDS[avatar.labels[parent] ?? ''] ?? null;
    name ??= MIXAMO_PREFIX + s.names[j]!;
    for (let n = 1, base = name; used.has(name); n++) name = `${base}_${n}`;
    used.add(name);
    return name;
  });
}

export async function exportMixamoGlb(
  rigged: RiggedObject, avatar: AvatarRig,
  options: { influences?: InfluenceSlots; animation?: AnimationClip; warnings?: string[] } = {},
): Promise<ArrayBuffer> {
  const missing = missingBones(avatar.labels);
  if (missing.length) {
    throw new RigError('export', 'NOT_HUMANOID', `Mixamo names need a humanoid; this rig has no ${missing.join(', ')}. Label them first.`);
  }
  const glb = await exportGlb(rigged.group, { influences: options.influences ?? 4, animation: options.animation, warnings: options.warnings });
  const json = readGlbJson(glb);
  const names = mixamoJointNames(avatar);
  rigged.bones.forEach((bone, j) => {
    const index = nodeIndex(json, bone.name);
    if (index >= 0) json.nodes![index]!.name = names[j]!;
  });
  return writeGlbJson(glb, json);
}
