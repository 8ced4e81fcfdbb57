/**
 * Mixamo's bone names for the VRM humanoid bones. Mixamo files (and the tools built around them)
 * name joints "mixamorig:Hips", "mixamorig:LeftArm", ...; three's GLTFLoader drops the colon on load
 * ("mixamorigLeftArm"), and re-exports sometimes number the prefix ("mixamorig1:"). Mixamo's spine
 * is Spine (VRM spine), Spine1 (chest), Spine2 (upperChest); its "Arm" is the upper arm and its
 * "Leg" the lower leg; fingers count 1 to 3 from the hand (4 is the tip, no VRM bone).
 */
import { HUMAN_BONES, type HumanBoneName } from './humanoidLabels.ts';

export const MIXAMO_PREFIX = 'mixamorig:';

const FINGER_NAME: Record<string, string> = { Thumb: 'Thumb', Index: 'Index', Middle: 'Middle', Ring: 'Ring', Little: 'Pinky' };
const PART_NUMBER: Record<string, number> = { Metacarpal: 1, Proximal: 1, Intermediate: 2, Distal: 3 };

function mixamoBase(bone: HumanBoneName): string | null {
  if (bone === 'jaw') return null;
  const fixed: Partial<Record<HumanBoneName, string>> = {
    hips: 'Hips', spine: 'Spine', chest: 'Spine1', upperChest: 'Spine2', neck: 'Neck', head: 'Head', leftEye: 'LeftEye', rightEye: 'RightEye',
  };
  if (fixed[bone]) return fixed[bone];
  const side = bone.startsWith('left') ? 'Left' : 'Right';
  const part = bone.slice(side.length);
  const limb: Record<string, string> = {
    UpperLeg: 'UpLeg', LowerLeg: 'Leg', Foot: 'Foot', Toes: 'ToeBase',
    Shoulder: 'Shoulder', UpperArm: 'Arm', LowerArm: 'ForeArm', Hand: 'Hand',
  };
  if (limb[part]) return `${side}${limb[part]}`;
  const finger = Object.keys(FINGER_NAME).find((f) => part.startsWith(f))!;
  const step = part.slice(finger.length);
  // The thumb's metacarpal is Mixamo's Thumb1, its proximal Thumb2, its distal Thumb3.
  const n = finger === 'Thumb' ? { Metacarpal: 1, Proximal: 2, Distal: 3 }[step]! : PART_NUMBER[step]!;
  return `${side}Hand${FINGER_NAME[finger]}${n}`;
}

/** "mixamorig:LeftArm" for leftUpperArm; null for a bone Mixamo has no name for (jaw). */
export function mixamoName(bone: HumanBoneName): string | null {
  const base = mixamoBase(bone);
  return base ? MIXAMO_PREFIX + base : null;
}

const BY_MIXAMO = new Map<string, HumanBoneName>();
for (const bone of HUMAN_BONES) {
  const base = mixamoBase(bone);
  if (base) BY_MIXAMO.set(base.toLowerCase(), bone);
}

/** The humanoid bone a Mixamo name stands for, with or without (numbered) prefix and colon; else null. */
export function boneFromMixamoName(name: string): HumanBoneName | null {
  const m = /^mixamorig\d*:?(.+)$/i.exec(name.trim());
  return m ? (BY_MIXAMO.get(m[1]!.toLowerCase()) ?? null) : null;
}

/** Bare Mixamo-style base names ("LeftUpLeg"), as CMU and many BVH files use them. */
export function boneFromMixamoBase(name: string): HumanBoneName | null {
  return BY_MIXAMO.get(name.trim().toLowerCase()) ?? null;
}
