/**
 * prepareAvatar: a rig (the pipeline's, or a file's own) -> the same character as an avatar:
 * in the avatar frame (restPose.ts), one tree of deforming joints rooted at the hips
 * (rigCleanup.ts), labelled with VRM humanoid bones when it is a biped with arms (detectHumanoid.ts)
 * with the missing required bones inserted, every joint named (labels, or creatureNames.ts), and,
 * on request, its arms straightened to a T-pose (tPose.ts).
 *
 * The avatar keeps, per joint, the transform from the input's bind pose to its own (bindTransforms):
 * building the exportable object from the original model (buildAvatarObject) applies them to the
 * model's full-resolution meshes. relabel() is the user's correction of one joint's label.
 */
import { Matrix4, Vector3 } from 'three';
import { endFlags, weightedFlags, type Point3 } from '../base/skeletonTopology.ts';
import type { RigResult } from '../base/types.ts';
import { movedJoints, rebindRig } from './bindPose.ts';
import { creatureNames, humanoidNames } from './creatureNames.ts';
import { detectHumanoid, humanoidFrameOrReason, type HumanoidDetection, type Insertion } from './detectHumanoid.ts';
import { AVATAR_REQUIRED, missingBones, VRM_REQUIRED, type HumanBoneName, type JointLabels } from './humanoidLabels.ts';
import { restPoseTransform, type RestPoseOptions } from './restPose.ts';
import { cleanRig, planCleanup } from './rigCleanup.ts';
import { insertJoint, reattachJoint, reroot } from './rigEdits.ts';
import { tPoseTransforms } from './tPose.ts';
import { fittedBodyBones } from './fitJoints.ts';

export interface AvatarOptions extends RestPoseOptions {
  /** Straighten the arms of a humanoid to a T-pose (default false). */
  tPose?: boolean;
}

export interface AvatarRig {
  /** The rig in the avatar frame; its skeleton's names are the joints' names (labels where labelled). */
  result: RigResult;
  /** Per joint of result.skeleton: its VRM humanoid bone or null. */
  labels: JointLabels;
  /** True when every VRM-required bone is labelled. */
  humanoid: boolean;
  /** Per joint: input bind pose -> avatar bind pose (world). */
  bindTransforms: Matrix4[];
  /** Per joint: its name in the input ('' for an inserted joint), to show beside the label. */
  inputNames: string[];
  /** Per joint: 1 for a bone tip. */
  ends: Uint8Array;
  /** What was changed, for the user. */
  notes: string[];
}

export function prepareAvatar(input: RigResult, options: AvatarOptions = {}): AvatarRig {
  const fix = restPoseTransform(input, options);
  const notes = [...fix.notes];
  const all = (n: number) => Array.from({ length: n }, () => fix.transform.clone());
  // A fitted body (fitHumanoid.ts) names its joints: it is one clean tree already, and its joints'
  // bones are known, not read from its shape (unweighted toes, say, stay).
  const known = fittedBodyBones(input.skeleton.names);
  // The input's names ride along as the skeleton's names until the avatar names replace them.
  const rebound = rebindRig(input, all(input.skeleton.parents.length));
  let rig = known ? rebound : cleanRig(rebound, notes, { twinTrunk: fix.twinTrunk });
  let ends = endFlags(rig.skeleton.parents, weightedFlags(rig.influences, rig.skeleton.parents.length));
  let labels: JointLabels = new Array(rig.skeleton.parents.length).fill(null);

  const detection: HumanoidDetection | null = !fix.humanoid ? null
    : known ? { labels: rig.skeleton.names.map((n) => known(n)), reattachments: [], insertions: [] }
    : detectHumanoid(rig.skeleton, ends);
  if (!fix.humanoid) {
    // Say why, so the user knows what to fix (or to label the joints by hand); read with twin
    // trunk joints merged, the furthest the detection went.
    const why = humanoidFrameOrReason(planCleanup(rig.skeleton, weightedFlags(rig.influences, rig.skeleton.parents.length), { twinTrunk: true }).skeleton);
    if (typeof why === 'string') notes.push(`not read as a humanoid: ${why}`);
  }
  if (detection) {
    labels = [...detection.labels];
    const hips = labels.indexOf('hips');
    if (rig.skeleton.root !== hips) {
      notes.push(`made the hips (${rig.skeleton.names[hips]}) the root`);
      rig = reroot(rig, hips);
    }
    for (const { child, parent } of detection.reattachments) {
      notes.push(`hung ${rig.skeleton.names[child]} (${labels[child] ?? 'the head chain'}) from ${rig.skeleton.names[parent]} (${labels[parent]}), not from an arm`);
      rig = reattachJoint(rig, child, parent);
    }
    for (const insertion of detection.insertions) {
      const added = insertAlong(rig, insertion);
      rig = added.rig;
      labels.push(insertion.bone);
      notes.push(`added a ${insertion.bone} joint`);
    }
    ends = endFlags(rig.skeleton.parents, weightedFlags(rig.influences, rig.skeleton.parents.length));
    const missing = missingBones(labels, AVATAR_REQUIRED);
    if (missing.length) notes.push(`no joint for ${missing.join(', ')}`);
  }

  let bindTransforms = all(rig.skeleton.parents.length);
  if (detection && options.tPose) {
    const straightening = tPoseTransforms(rig.skeleton, labels);
    if (straightening) {
      rig = rebindRig(rig, straightening.transforms);
      bindTransforms = straightening.transforms.map((t) => t.clone().multiply(fix.transform));
      if (Math.max(...straightening.degrees) >= 1) notes.push(`raised the arms to a T-pose (left ${straightening.degrees[0].toFixed(0)}°, right ${straightening.degrees[1].toFixed(0)}°)`);
    }
  }
  const inputNames = rig.skeleton.names.map((n, j) => (j < inputCount(rig, detection?.insertions.length ?? 0) ? n : ''));
  const names = detection ? humanoidNames(rig.skeleton, labels, ends) : creatureNames(rig.skeleton, ends);
  rig = { ...rig, skeleton: { ...rig.skeleton, names } };
  return { result: rig, labels, humanoid: missingBones(labels, VRM_REQUIRED).length === 0, bindTransforms, inputNames, ends, notes };
}

/** Joints that came from the input: all but the inserted ones, which are appended last. */
function inputCount(rig: RigResult, inserted: number): number {
  return rig.skeleton.parents.length - inserted;
}

/** The user's fix: joint gets `bone` (null: no label); a joint that had it loses it. Names follow. */
export function relabel(avatar: AvatarRig, joint: number, bone: HumanBoneName | null): AvatarRig {
  if (joint < 0 || joint >= avatar.labels.length) throw new Error(`relabel: there is no joint ${joint}`);
  const labels = avatar.labels.map((l, j) => (j === joint ? bone : l === bone ? null : l));
  const s = avatar.result.skeleton;
  const anyLabel = labels.some(Boolean);
  const names = anyLabel
    ? humanoidNames(s, labels, avatar.ends)
    : creatureNames(s, avatar.ends);
  return {
    ...avatar,
    labels,
    humanoid: missingBones(labels, VRM_REQUIRED).length === 0,
    result: { ...avatar.result, skeleton: { ...s, names } },
  };
}

/** The avatar's rig in the input's frame (joints moved back), as buildSkinnedObject takes it with the original model. */
export function inputFrameRig(avatar: AvatarRig, input: RigResult): RigResult {
  const inverse = avatar.bindTransforms.map((t) => t.clone().invert());
  return {
    ...avatar.result,
    mesh: input.mesh,
    skeleton: { ...avatar.result.skeleton, joints: movedJoints(avatar.result.skeleton, inverse) },
  };
}

/** Inserts the joint on the current segment of the path from..to that holds the insertion point. */
function insertAlong(rig: RigResult, insertion: Insertion): { rig: RigResult; joint: number } {
  const s = rig.skeleton;
  const p = (j: number) => new Vector3().fromArray(s.joints, 3 * j);
  const at = p(insertion.from).lerp(p(insertion.to), insertion.t);
  // Walk up from `to` until the segment (parent, child) whose span along from->to holds the point.
  const axis = p(insertion.to).sub(p(insertion.from));
  const u = (j: number) => p(j).sub(p(insertion.from)).dot(axis) / axis.lengthSq();
  let child = insertion.to;
  while (s.parents[child]! >= 0 && s.parents[child] !== insertion.from && u(s.parents[child]!) > insertion.t) child = s.parents[child]!;
  const point: Point3 = [at.x, at.y, at.z];
  return insertJoint(rig, child, point, insertion.bone);
}
