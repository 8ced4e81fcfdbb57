/**
 * The joints of the fitted humanoid: Mixamo's body (22 joints and the ends HeadTop_End and
 * Left/RightToe_End) and five four-joint chains per hand, each with its VRM bone (null for an end)
 * and its parent; and reading a skeleton named with them back as a fitted body.
 */
import { extraChainKind } from './extraChainNames.ts';
import { FINGERS, type FingerName } from './fitHand.ts';
import type { HumanBoneName } from './humanoidLabels.ts';
import { MIXAMO_PREFIX } from './mixamoNames.ts';

export type FitJoint = { name: string; bone: HumanBoneName | null; parent: number };

export const BODY_JOINTS: readonly FitJoint[] = [
  { name: 'Hips', bone: 'hips', parent: -1 },
  { name: 'Spine', bone: 'spine', parent: 0 },
  { name: 'Spine1', bone: 'chest', parent: 1 },
  { name: 'Spine2', bone: 'upperChest', parent: 2 },
  { name: 'Neck', bone: 'neck', parent: 3 },
  { name: 'Head', bone: 'head', parent: 4 },
  { name: 'HeadTop_End', bone: null, parent: 5 },
  { name: 'LeftShoulder', bone: 'leftShoulder', parent: 3 },
  { name: 'LeftArm', bone: 'leftUpperArm', parent: 7 },
  { name: 'LeftForeArm', bone: 'leftLowerArm', parent: 8 },
  { name: 'LeftHand', bone: 'leftHand', parent: 9 },
  { name: 'RightShoulder', bone: 'rightShoulder', parent: 3 },
  { name: 'RightArm', bone: 'rightUpperArm', parent: 11 },
  { name: 'RightForeArm', bone: 'rightLowerArm', parent: 12 },
  { name: 'RightHand', bone: 'rightHand', parent: 13 },
  { name: 'LeftUpLeg', bone: 'leftUpperLeg', parent: 0 },
  { name: 'LeftLeg', bone: 'leftLowerLeg', parent: 15 },
  { name: 'LeftFoot', bone: 'leftFoot', parent: 16 },
  { name: 'LeftToeBase', bone: 'leftToes', parent: 17 },
  { name: 'LeftToe_End', bone: null, parent: 18 },
  { name: 'RightUpLeg', bone: 'rightUpperLeg', parent: 0 },
  { name: 'RightLeg', bone: 'rightLowerLeg', parent: 20 },
  { name: 'RightFoot', bone: 'rightFoot', parent: 21 },
  { name: 'RightToeBase', bone: 'rightToes', parent: 22 },
  { name: 'RightToe_End', bone: null, parent: 23 },
];

export const bodyIndex = (name: string) => BODY_JOINTS.findIndex((j) => j.name === name);

/** VRM's name of a finger (Mixamo's Pinky is its Little) and of each of Mixamo's 1 to 3 (4 is the tip, no bone). */
const VRM_FINGER: Record<FingerName, string> = { Thumb: 'Thumb', Index: 'Index', Middle: 'Middle', Ring: 'Ring', Pinky: 'Little' };
const VRM_PARTS = { thumb: ['Metacarpal', 'Proximal', 'Distal'], finger: ['Proximal', 'Intermediate', 'Distal'] } as const;

/** Per hand five chains of four joints ("LeftHandIndex1" .. "LeftHandIndex4"), the first hanging from the hand. */
function fingerJoints(side: 'Left' | 'Right', first: number): FitJoint[] {
  const hand = bodyIndex(`${side}Hand`);
  return FINGERS.flatMap((finger, f) => [1, 2, 3, 4].map((n) => ({
    name: `${side}Hand${finger}${n}`,
    bone: n === 4 ? null : (`${side.toLowerCase()}${VRM_FINGER[finger]}${VRM_PARTS[finger === 'Thumb' ? 'thumb' : 'finger'][n - 1]}` as HumanBoneName),
    parent: n === 1 ? hand : first + 4 * f + n - 2,
  })));
}

/** The fitted joints: Mixamo base name, its VRM bone (null for an end), its parent's index. The
 * body first (in this order), then the left hand's fingers, then the right's. */
export const FIT_JOINTS: readonly FitJoint[] = [
  ...BODY_JOINTS,
  ...fingerJoints('Left', BODY_JOINTS.length),
  ...fingerJoints('Right', BODY_JOINTS.length + 20),
];

const FIT_BONES = new Map(FIT_JOINTS.map((j) => [MIXAMO_PREFIX + j.name, j.bone]));

/** A skeleton whose every joint is named as a fitted one ("mixamorig:LeftArm", ...: a fitted body,
 * perhaps edited, perhaps with extra chains, extraChains.ts) -> each joint's bone by its name; else null (its bones are to be detected). */
export function fittedBodyBones(names: readonly string[]): ((name: string) => HumanBoneName | null) | null {
  if (names.length === 0 || !names.every((n) => FIT_BONES.has(n) || extraChainKind(n)) || !names.includes(MIXAMO_PREFIX + 'Hips')) return null;
  return (name) => FIT_BONES.get(name) ?? null;
}

/** The 22 body joints (the ends left out), Mixamo base names. */
export const FIT_BODY_NAMES: readonly string[] = BODY_JOINTS.filter((j) => j.bone).map((j) => j.name);

/** The 40 finger joints, the tips (Mixamo's 4) included, Mixamo base names. */
export const FIT_FINGER_NAMES: readonly string[] = FIT_JOINTS.slice(BODY_JOINTS.length).map((j) => j.name);
