/**
 * Built-in clips made by our own code, so a rigged character can be previewed and exported moving
 * without any motion file: idle breathing and a walk cycle for humanoids (from their labels), the
 * motion test's chain swing for anything (export/motionTest.ts).
 *
 * Humanoid clips are written as world rotations of labelled bones on top of their rest (our bones
 * rest unrotated, so world axes are the body's: x left, y up, z forward) and turned into local
 * rotations down the tree; unlabelled joints follow their parent. Arms first hang down from
 * whatever rest they have (T- or A-pose), so the same clip suits both. Both loop seamlessly.
 */
import { AnimationClip, Quaternion, QuaternionKeyframeTrack, Vector3, VectorKeyframeTrack } from 'three';
import { childLists } from '../base/skeletonTopology.ts';
import type { Skeleton } from '../base/types.ts';
import { motionTestClip } from '../export/motionTest.ts';
import { jointsByBone, type HumanBoneName } from './humanoidLabels.ts';
import type { RetargetTarget } from './retargetClip.ts';

export type BuiltInClip = 'idle' | 'walk' | 'swing';

export const BUILT_IN_CLIPS: Record<BuiltInClip, string> = {
  idle: 'Idle (breathing)',
  walk: 'Walk cycle',
  swing: 'Chain swing (any creature)',
};

const X = new Vector3(1, 0, 0);
const Y = new Vector3(0, 1, 0);
const Z = new Vector3(0, 0, 1);
const DEG = Math.PI / 180;

function about(axis: Vector3, degrees: number): Quaternion {
  return new Quaternion().setFromAxisAngle(axis, degrees * DEG);
}

/** One built-in clip for the target; 'swing' works on any skeleton, the others need a humanoid. */
export function builtInClip(kind: BuiltInClip, target: RetargetTarget): AnimationClip {
  if (kind === 'swing') return Object.assign(motionTestClip({ ...target.skeleton, names: target.boneNames }), { name: 'chain_swing' });
  return kind === 'idle' ? idleClip(target) : walkClip(target);
}

/** The clips that suit a rig: all three for a humanoid, the swing for anything else. */
export function clipsFor(humanoid: boolean): BuiltInClip[] {
  return humanoid ? ['idle', 'walk', 'swing'] : ['swing'];
}

type Pose = (phase: number) => { world: Partial<Record<HumanBoneName, Quaternion>>; hipsLift: number };

/** Turns a pose function (phase 0..1) into a looping clip of local rotations and hips height. */
function poseClip(name: string, target: RetargetTarget, seconds: number, pose: Pose, fps = 30): AnimationClip {
  const s = target.skeleton;
  const by = jointsByBone(target.labels);
  const children = childLists(s.parents);
  const order = [s.root];
  for (let i = 0; i < order.length; i++) order.push(...children[order[i]!]!);
  const frames = Math.round(seconds * fps) + 1;
  const times = Float32Array.from({ length: frames }, (_, f) => (f / (frames - 1)) * seconds);
  const rotations = Array.from(s.parents, () => new Float32Array(4 * frames));
  const hips = by.hips!;
  const hipsRest = new Vector3().fromArray(s.joints, 3 * hips);
  if (s.parents[hips]! >= 0) hipsRest.sub(new Vector3().fromArray(s.joints, 3 * s.parents[hips]!));
  const hipsPositions = new Float32Array(3 * frames);
  const world = Array.from(s.parents, () => new Quaternion());
  for (let f = 0; f < frames; f++) {
    const { world: labelled, hipsLift } = pose((f / (frames - 1)) % 1);
    for (const j of order) {
      const parent = s.parents[j]!;
      const bone = target.labels[j];
      const w = bone ? labelled[bone] : undefined;
      world[j]!.copy(w ?? (parent >= 0 ? world[parent]! : new Quaternion()));
      const local = parent >= 0 ? world[parent]!.clone().invert().multiply(world[j]!) : world[j]!.clone();
      rotations[j]!.set([local.x, local.y, local.z, local.w], 4 * f);
    }
    hipsPositions.set([hipsRest.x, hipsRest.y + hipsLift, hipsRest.z], 3 * f);
  }
  const tracks: (QuaternionKeyframeTrack | VectorKeyframeTrack)[] = [];
  rotations.forEach((r, j) => {
    if (r.some((v, i) => i % 4 !== 3 && Math.abs(v) > 1e-9)) tracks.push(new QuaternionKeyframeTrack(`${target.boneNames[j]}.quaternion`, times, r));
  });
  tracks.push(new VectorKeyframeTrack(`${target.boneNames[hips]}.position`, times, hipsPositions));
  return new AnimationClip(name, seconds, tracks);
}

/** World rotation that turns the upper arm from its rest direction to hanging at the side. */
function armsDown(s: Skeleton, target: RetargetTarget, side: 'left' | 'right', outwards: number): Quaternion {
  const by = jointsByBone(target.labels);
  const upper = by[`${side}UpperArm`];
  const lower = by[`${side}LowerArm`];
  if (upper === undefined || lower === undefined) return new Quaternion();
  const rest = new Vector3().fromArray(s.joints, 3 * lower).sub(new Vector3().fromArray(s.joints, 3 * upper)).normalize();
  const down = new Vector3(side === 'left' ? outwards : -outwards, -1, 0.05).normalize();
  return new Quaternion().setFromUnitVectors(rest, down);
}

function legLength(s: Skeleton, target: RetargetTarget): number {
  const by = jointsByBone(target.labels);
  const at = (b: HumanBoneName) => new Vector3().fromArray(s.joints, 3 * by[b]!);
  return at('leftUpperLeg').distanceTo(at('leftLowerLeg')) + at('leftLowerLeg').distanceTo(at('leftFoot'));
}

/** Idle: slow breathing in the chest, shoulders rising with it, arms relaxed, a slight sway. */
export function idleClip(target: RetargetTarget, seconds = 4): AnimationClip {
  const s = target.skeleton;
  const down = { left: armsDown(s, target, 'left', 0.25), right: armsDown(s, target, 'right', 0.25) };
  const lift = 0.004 * legLength(s, target);
  return poseClip('idle', target, seconds, (u) => {
    const breath = Math.sin(2 * Math.PI * u); // one breath per loop
    const sway = Math.sin(2 * Math.PI * u + 0.6);
    const hips = about(Z, 0.8 * sway);
    const spine = hips.clone().multiply(about(X, -0.8 * breath));
    const chest = spine.clone().multiply(about(X, -1.5 * breath));
    const upperChest = chest.clone().multiply(about(X, -0.8 * breath));
    const world: Partial<Record<HumanBoneName, Quaternion>> = {
      hips, spine, chest, upperChest,
      neck: upperChest.clone().multiply(about(X, 1.2 * breath)),
      head: upperChest.clone().multiply(about(X, 2 * breath)).multiply(about(Y, 2 * sway)),
    };
    for (const side of ['left', 'right'] as const) {
      const sign = side === 'left' ? 1 : -1;
      world[`${side}Shoulder`] = upperChest.clone().multiply(about(Z, sign * 1.5 * breath));
      world[`${side}UpperArm`] = about(Z, sign * 2 * breath).multiply(about(X, -3 * sway)).multiply(down[side]);
      // An elbow bends about world x: the forearm turns forward from where the upper arm points.
      world[`${side}LowerArm`] = about(X, -12).multiply(world[`${side}UpperArm`]!);
      world[`${side}UpperLeg`] = hips.clone();
    }
    return { world, hipsLift: lift * breath };
  });
}

/** Walk in place: thighs swing and knees bend in turn, arms swing against the legs, hips bob and turn. */
export function walkClip(target: RetargetTarget, seconds = 1.1): AnimationClip {
  const s = target.skeleton;
  const down = { left: armsDown(s, target, 'left', 0.15), right: armsDown(s, target, 'right', 0.15) };
  const leg = legLength(s, target);
  return poseClip('walk', target, seconds, (u) => {
    const phi = 2 * Math.PI * u;
    const hips = about(Y, 5 * Math.sin(phi));
    const chest = about(Y, -4 * Math.sin(phi));
    const world: Partial<Record<HumanBoneName, Quaternion>> = {
      hips,
      spine: about(Y, 0.5 * Math.sin(phi)).multiply(about(X, 3)),
      chest: chest.clone().multiply(about(X, 3)),
      upperChest: chest.clone().multiply(about(X, 3)),
      neck: about(X, -2),
      head: about(X, -3),
    };
    for (const side of ['left', 'right'] as const) {
      // The left leg leads at phase 0; a forward swing turns about -x (the foot moves to +z).
      const p = side === 'left' ? phi : phi + Math.PI;
      const thigh = hips.clone().multiply(about(X, -25 * Math.sin(p)));
      const knee = 5 + 55 * Math.max(0, Math.cos(p)) ** 2; // most bent mid-swing
      world[`${side}UpperLeg`] = thigh;
      world[`${side}LowerLeg`] = thigh.clone().multiply(about(X, knee));
      world[`${side}Foot`] = about(Y, 5 * Math.sin(phi)).multiply(about(X, -10 * Math.max(0, Math.cos(p)) + 8 * Math.max(0, -Math.sin(p))));
      // Arms swing against their own side's leg.
      const arm = about(X, 20 * Math.sin(p)).multiply(down[side]);
      world[`${side}UpperArm`] = arm;
      world[`${side}LowerArm`] = about(X, -15 - 10 * Math.max(0, -Math.sin(p))).multiply(arm);
    }
    return { world, hipsLift: -0.03 * leg * (1 - Math.cos(2 * phi)) / 2 };
  });
}
