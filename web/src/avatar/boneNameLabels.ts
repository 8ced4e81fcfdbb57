/**
 * Humanoid labels read from joint names, for rigs that come with names: motion clips (CMU and
 * Mixamo BVH, Mixamo GLB/FBX), VRM files and our own samples. Names are only a hint: conventions
 * disagree (a BVH "LeftShoulder" is a collar bone in CMU files and an upper arm in others), so the
 * result is used only when consistentLabels() accepts it; otherwise the geometry decides
 * (detectHumanoid.ts).
 *
 * Recognised, in order: VRM names ("leftUpperArm"), Mixamo names with or without prefix
 * ("mixamorig:LeftForeArm", "LeftUpLeg", which CMU files use too), then generic words with a side
 * ("upper_arm_L", "ShoulderL", "L_Thigh", "Left Knee").
 */
import type { Skeleton } from '../base/types.ts';
import {
  HUMAN_BONES, humanBoneParent, VRM_REQUIRED, type HumanBoneName, type JointLabels,
} from './humanoidLabels.ts';
import { boneFromMixamoBase, boneFromMixamoName } from './mixamoNames.ts';

const VRM_LOWER = new Map(HUMAN_BONES.map((b) => [b.toLowerCase(), b] as const));

/** Words (after removing the side) -> limb part, for names in no known convention. */
const CENTRE_WORDS: [RegExp, HumanBoneName][] = [
  [/^(hips?|pelvis|root_?hips?)$/, 'hips'],
  [/^(spine|spine0|spine_?01|abdomen|ab|lowerback|waist)$/, 'spine'],
  [/^(chest|spine1|spine_?02|torso|upperbody)$/, 'chest'],
  [/^(upperchest|spine2|spine_?03)$/, 'upperChest'],
  [/^(neck|neck0|neck_?01)$/, 'neck'],
  [/^(head)$/, 'head'],
  [/^(jaw)$/, 'jaw'],
];
const SIDE_WORDS: [RegExp, string][] = [
  [/^(shoulder|clavicle|collar|collarbone)$/, 'Shoulder'],
  [/^(upperarm|uparm|arm|humerus)$/, 'UpperArm'],
  [/^(forearm|lowerarm|elbow)$/, 'LowerArm'],
  [/^(hand|wrist|palm)$/, 'Hand'],
  [/^(upperleg|upleg|thigh|femur)$/, 'UpperLeg'],
  [/^(lowerleg|leg|shin|calf|knee|downleg)$/, 'LowerLeg'],
  [/^(foot|ankle)$/, 'Foot'],
  [/^(toe|toes|toebase|ball)$/, 'Toes'],
  [/^(eye)$/, 'Eye'],
];

/** The humanoid bone a joint name stands for in a known convention (VRM, Mixamo / CMU), or null. */
function conventionalBone(name: string): HumanBoneName | null {
  const trimmed = name.trim();
  return VRM_LOWER.get(trimmed.toLowerCase()) ?? boneFromMixamoName(trimmed) ?? boneFromMixamoBase(trimmed);
}

/** The humanoid bone a single joint name stands for, or null. */
export function boneFromName(name: string): HumanBoneName | null {
  return conventionalBone(name) ?? genericBone(name.trim());
}

function genericBone(name: string): HumanBoneName | null {
  // Split camelCase and separators; a side token ("L", "Right") may stand at either end.
  const tokens = name
    .replace(/([a-z])([A-Z])/g, '$1 $2')
    .split(/[\s_.:\-|]+/)
    .filter(Boolean);
  if (tokens.length === 0) return null;
  let side: 'left' | 'right' | null = null;
  const sideOf = (t: string) => (/^(l|left)$/i.test(t) ? 'left' : /^(r|right)$/i.test(t) ? 'right' : null);
  const first = sideOf(tokens[0]!);
  const last = sideOf(tokens[tokens.length - 1]!);
  if (first && tokens.length > 1) {
    side = first;
    tokens.shift();
  } else if (last && tokens.length > 1) {
    side = last;
    tokens.pop();
  }
  const word = tokens.join('').toLowerCase();
  if (!side) {
    for (const [re, bone] of CENTRE_WORDS) if (re.test(word)) return bone;
    return null;
  }
  for (const [re, part] of SIDE_WORDS) if (re.test(word)) return `${side}${part}` as HumanBoneName;
  return null;
}

/** Labels from names alone: conventional names first, then generic words for the bones still free. */
export function labelsFromNames(names: readonly string[]): JointLabels {
  const seen = new Set<HumanBoneName>();
  const labels: JointLabels = names.map(() => null);
  for (const read of [conventionalBone, genericBone]) {
    names.forEach((n, j) => {
      const bone = labels[j] ? null : read(n);
      if (!bone || seen.has(bone)) return;
      seen.add(bone);
      labels[j] = bone;
    });
  }
  return labels;
}

/**
 * True when labels describe a humanoid on this skeleton: every VRM-required bone present once, and
 * every labelled joint hanging (through unlabelled joints, if any) from a bone that VRM's table puts
 * above it. Names that happen to match but sit in the wrong place fail here.
 */
export function consistentLabels(skeleton: Skeleton, labels: JointLabels): boolean {
  const count = new Map<HumanBoneName, number>();
  for (const b of labels) if (b) count.set(b, (count.get(b) ?? 0) + 1);
  if ([...count.values()].some((c) => c > 1)) return false;
  if (VRM_REQUIRED.some((b) => !count.has(b))) return false;
  for (let j = 0; j < labels.length; j++) {
    const bone = labels[j];
    if (!bone || bone === 'hips') continue;
    let above: HumanBoneName | null = null;
    for (let a = skeleton.parents[j]!; a >= 0 && !above; a = skeleton.parents[a]!) above = labels[a] ?? null;
    if (!above) return false;
    let allowed = false;
    for (let p = humanBoneParent(bone); p && !allowed; p = humanBoneParent(p)) allowed = p === above;
    if (!allowed) return false;
  }
  return true;
}
