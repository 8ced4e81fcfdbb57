/**
 * The humanoid bones of VRM 1.0 (VRMC_vrm humanoid.md): their names, which are required, which
 * bone each hangs from, and left/right mirroring. Every avatar module speaks in these names; the
 * Mixamo names are a translation of them (mixamoNames.ts).
 *
 * A JointLabels array gives, per joint of a Skeleton, its humanoid bone or null (a joint outside
 * the humanoid set: a bone tip, a twist bone, a tail). Frames: left is +x, up +y, forward +z.
 */

const FINGERS = ['Thumb', 'Index', 'Middle', 'Ring', 'Little'] as const;
const THUMB_PARTS = ['Metacarpal', 'Proximal', 'Distal'] as const;
const FINGER_PARTS = ['Proximal', 'Intermediate', 'Distal'] as const;

type Side = 'left' | 'right';
type FingerBone<S extends Side> =
  | `${S}Thumb${(typeof THUMB_PARTS)[number]}`
  | `${S}${Exclude<(typeof FINGERS)[number], 'Thumb'>}${(typeof FINGER_PARTS)[number]}`;

function fingerBones<S extends Side>(side: S): FingerBone<S>[] {
  return FINGERS.flatMap((f) => (f === 'Thumb' ? THUMB_PARTS : FINGER_PARTS).map((p) => `${side}${f}${p}` as FingerBone<S>));
}

const BODY_BONES = [
  'hips', 'spine', 'chest', 'upperChest', 'neck', 'head', 'leftEye', 'rightEye', 'jaw',
  'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'leftToes', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot', 'rightToes',
  'leftShoulder', 'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightShoulder', 'rightUpperArm', 'rightLowerArm', 'rightHand',
] as const;

export type HumanBoneName = (typeof BODY_BONES)[number] | FingerBone<'left'> | FingerBone<'right'>;

/** Every VRM 1.0 humanoid bone, in VRM's table order. */
export const HUMAN_BONES: readonly HumanBoneName[] = [...BODY_BONES, ...fingerBones('left'), ...fingerBones('right')];

/** Per joint: its humanoid bone, or null. */
export type JointLabels = (HumanBoneName | null)[];

/** The bones a VRM 1.0 file must have (three-vrm refuses a file without them). */
export const VRM_REQUIRED: readonly HumanBoneName[] = [
  'hips', 'spine', 'head',
  'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot',
  'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightUpperArm', 'rightLowerArm', 'rightHand',
];

/** What every avatar we make has: VRM's set plus chest and neck (VRM 0.x required them, and
 * Mixamo-style retargeters expect a chest between the spine and the arms), inserted when missing. */
export const AVATAR_REQUIRED: readonly HumanBoneName[] = [...VRM_REQUIRED, 'chest', 'neck'];

const isHumanBone = new Set<string>(HUMAN_BONES);

export function isHumanBoneName(name: string): name is HumanBoneName {
  return isHumanBone.has(name);
}

/** The bone each humanoid bone hangs from in VRM's table (the nearest present one counts when it is missing). */
export function humanBoneParent(bone: HumanBoneName): HumanBoneName | null {
  switch (bone) {
    case 'hips': return null;
    case 'spine': return 'hips';
    case 'chest': return 'spine';
    case 'upperChest': return 'chest';
    case 'neck': return 'upperChest';
    case 'head': return 'neck';
    case 'leftEye': case 'rightEye': case 'jaw': return 'head';
    case 'leftUpperLeg': case 'rightUpperLeg': return 'hips';
    case 'leftShoulder': case 'rightShoulder': return 'upperChest';
  }
  const side = bone.startsWith('left') ? 'left' : 'right';
  const part = bone.slice(side.length);
  const chain: Record<string, string> = {
    LowerLeg: 'UpperLeg', Foot: 'LowerLeg', Toes: 'Foot', UpperArm: 'Shoulder', LowerArm: 'UpperArm', Hand: 'LowerArm',
    ThumbMetacarpal: 'Hand', ThumbProximal: 'ThumbMetacarpal', ThumbDistal: 'ThumbProximal',
  };
  if (chain[part]) return `${side}${chain[part]}` as HumanBoneName;
  const finger = FINGERS.find((f) => part.startsWith(f))!;
  const step = part.slice(finger.length);
  return `${side}${step === 'Proximal' ? 'Hand' : step === 'Intermediate' ? `${finger}Proximal` : `${finger}Intermediate`}` as HumanBoneName;
}

/** The nearest ancestor in VRM's table that `present` has (null for hips, or when none is). */
export function presentHumanParent(bone: HumanBoneName, present: (b: HumanBoneName) => boolean): HumanBoneName | null {
  for (let p = humanBoneParent(bone); p; p = humanBoneParent(p)) if (present(p)) return p;
  return null;
}

/** left <-> right; centre bones map to themselves. */
export function mirrorBone(bone: HumanBoneName): HumanBoneName {
  if (bone.startsWith('left')) return `right${bone.slice(4)}` as HumanBoneName;
  if (bone.startsWith('right')) return `left${bone.slice(5)}` as HumanBoneName;
  return bone;
}

/** bone -> joint for the labelled joints (the first joint wins if a label repeats). */
export function jointsByBone(labels: JointLabels): Partial<Record<HumanBoneName, number>> {
  const out: Partial<Record<HumanBoneName, number>> = {};
  labels.forEach((bone, j) => {
    if (bone && out[bone] === undefined) out[bone] = j;
  });
  return out;
}

/** The required bones `labels` lacks, in VRM's order. */
export function missingBones(labels: JointLabels, required: readonly HumanBoneName[] = VRM_REQUIRED): HumanBoneName[] {
  const have = new Set(labels);
  return required.filter((b) => !have.has(b));
}
