// Humanoid labelling and descriptive names: the built-in samples, hand-built skeletons, a game
// character from Quaternius (skipped without /work/shared), name conventions and relabelling.
import { Matrix4 } from 'three';
import { describe, expect, it } from 'vitest';
import { prepareAvatar, relabel, type AvatarRig } from '../../../web/src/avatar/avatarRig.ts';
import { consistentLabels, labelsFromNames } from '../../../web/src/avatar/boneNameLabels.ts';
import { assignChain, detectHumanoid } from '../../../web/src/avatar/detectHumanoid.ts';
import { AVATAR_REQUIRED, HUMAN_BONES, humanBoneParent, mirrorBone, VRM_REQUIRED, type HumanBoneName } from '../../../web/src/avatar/humanoidLabels.ts';
import { boneFromMixamoName, mixamoName } from '../../../web/src/avatar/mixamoNames.ts';
import { endFlags } from '../../../web/src/base/skeletonTopology.ts';
import type { Skeleton } from '../../../web/src/base/types.ts';
import { haveShared, HUMANOID, loadRig, NEEDS_SHARED, QUADRUPED, QUATERNIUS, transformedRig } from './avatarFixtures.ts';

/** joint name in the input -> its label. */
function labelsByInputName(avatar: AvatarRig): Record<string, HumanBoneName | null> {
  return Object.fromEntries(avatar.inputNames.map((n, j) => [n || `+${avatar.labels[j]}`, avatar.labels[j]!]));
}

function x(avatar: AvatarRig, bone: HumanBoneName): number {
  return avatar.result.skeleton.joints[3 * avatar.labels.indexOf(bone)]!;
}

const SAMPLE_LABELS: Record<string, HumanBoneName | null> = {
  hips: 'hips', spine: 'spine', chest: 'chest', neck: 'neck', head: 'head', head_end: null,
  shoulder_L: 'leftShoulder', upper_arm_L: 'leftUpperArm', forearm_L: 'leftLowerArm', hand_L: 'leftHand', hand_end_L: null,
  upper_leg_L: 'leftUpperLeg', lower_leg_L: 'leftLowerLeg', foot_L: 'leftFoot', toe_L: null,
  shoulder_R: 'rightShoulder', upper_arm_R: 'rightUpperArm', forearm_R: 'rightLowerArm', hand_R: 'rightHand', hand_end_R: null,
  upper_leg_R: 'rightUpperLeg', lower_leg_R: 'rightLowerLeg', foot_R: 'rightFoot', toe_R: null,
};

describe('humanoid labels on the built-in humanoid sample', () => {
  it('labels every joint as its name says, every required VRM bone present, left at +x, nothing inserted', async () => {
    const { rig } = await loadRig(HUMANOID);
    const avatar = prepareAvatar(rig);
    expect(avatar.humanoid).toBe(true);
    expect(labelsByInputName(avatar)).toEqual(SAMPLE_LABELS);
    for (const bone of AVATAR_REQUIRED) expect(avatar.labels).toContain(bone);
    expect(avatar.result.skeleton.parents.length).toBe(rig.skeleton.parents.length);
    for (const [l, r] of [['leftUpperArm', 'rightUpperArm'], ['leftHand', 'rightHand'], ['leftFoot', 'rightFoot']] as const) {
      expect(x(avatar, l)).toBeGreaterThan(0.05);
      expect(x(avatar, r)).toBeLessThan(-0.05);
    }
    // Labelled joints are named by their label, tips after the bone they end.
    const names = avatar.result.skeleton.names;
    expect(names[avatar.labels.indexOf('leftUpperArm')]).toBe('leftUpperArm');
    expect(names[avatar.inputNames.indexOf('hand_end_L')]).toBe('leftHand_end');
  });

  it('finds the same labels when the file is Z up, faces -X, is in centimetres and off the origin', async () => {
    const { rig } = await loadRig(HUMANOID);
    const m = new Matrix4().makeTranslation(3, -2, 5)
      .multiply(new Matrix4().makeScale(100, 100, 100))
      .multiply(new Matrix4().makeRotationZ(Math.PI / 2)) // faces -x after the next turn
      .multiply(new Matrix4().makeRotationX(Math.PI / 2)); // y up -> z up
    const avatar = prepareAvatar(transformedRig(rig, m));
    expect(labelsByInputName(avatar)).toEqual(SAMPLE_LABELS);
    expect(avatar.notes.join('; ')).toMatch(/turned it Y up/);
    // Back in the avatar frame: 1.7 m, feet on the floor, hips over the origin, left at +x, toes forward.
    const s = avatar.result.skeleton;
    const at = (b: HumanBoneName) => [...s.joints.subarray(3 * avatar.labels.indexOf(b), 3 * avatar.labels.indexOf(b) + 3)];
    let [lo, hi] = [Infinity, -Infinity];
    for (let v = 1; v < avatar.result.mesh.positions.length; v += 3) [lo, hi] = [Math.min(lo, avatar.result.mesh.positions[v]!), Math.max(hi, avatar.result.mesh.positions[v]!)];
    expect(lo).toBeCloseTo(0, 5);
    expect(hi).toBeCloseTo(1.7, 5);
    expect(at('hips')[0]).toBeCloseTo(0, 5);
    expect(at('hips')[2]).toBeCloseTo(0, 5);
    expect(at('leftUpperArm')[0]).toBeGreaterThan(0.1);
    const toe = s.joints[3 * avatar.inputNames.indexOf('toe_L') + 2]!;
    expect(toe - at('leftFoot')[2]!).toBeGreaterThan(0.05);
  });

  it('makes the hips the root when the input is rooted elsewhere, keeping every vertex on its bone', async () => {
    const { rig } = await loadRig(HUMANOID);
    const { setRoot } = await import('../../../web/src/base/skeletonEdits.ts');
    const chest = rig.skeleton.names.indexOf('chest');
    const avatar = prepareAvatar({ ...rig, skeleton: setRoot(rig.skeleton, chest) });
    const hips = avatar.labels.indexOf('hips');
    expect(avatar.result.skeleton.root).toBe(hips);
    expect(labelsByInputName(avatar)).toEqual(SAMPLE_LABELS);
    expect(avatar.notes.join('; ')).toMatch(/made the hips .* the root/);
  });
});

describe('missing bones are inserted', () => {
  it('adds a neck between the chest and a head hanging straight from it, taking the upper part of its weights', async () => {
    const { rig } = await loadRig(HUMANOID);
    const { deleteJoint } = await import('../../../web/src/base/skeletonEdits.ts');
    const neck = rig.skeleton.names.indexOf('neck');
    const chest = rig.skeleton.names.indexOf('chest');
    // Drop the neck; its weights go to the chest, as a rig without a neck would have them.
    const renumber = (j: number) => (j === neck ? chest : j > neck ? j - 1 : j);
    const joints = Uint16Array.from(rig.influences.joints, renumber);
    const noNeck = { ...rig, skeleton: deleteJoint(rig.skeleton, neck), influences: { ...rig.influences, joints } };
    const avatar = prepareAvatar(noNeck);
    expect(avatar.humanoid).toBe(true);
    const added = avatar.labels.indexOf('neck');
    expect(added).toBe(avatar.result.skeleton.parents.length - 1);
    expect(avatar.inputNames[added]).toBe('');
    const s = avatar.result.skeleton;
    const [c, h, n] = [avatar.labels.indexOf('chest'), avatar.labels.indexOf('head'), added];
    expect(s.parents[n]).toBe(c);
    expect(s.parents[h]).toBe(n);
    const y = (j: number) => s.joints[3 * j + 1]!;
    expect(y(n)).toBeGreaterThan(y(c));
    expect(y(n)).toBeLessThan(y(h));
    // Vertices now on the neck lie above it (up to the blend band); below the chest none.
    const { k, joints: J, weights: W } = avatar.result.influences;
    let onNeck = 0;
    for (let v = 0; v < W.length / k; v++) {
      for (let i = 0; i < k; i++) {
        if (J[v * k + i] !== n || !(W[v * k + i]! > 0.5)) continue;
        onNeck++;
        expect(avatar.result.mesh.positions[3 * v + 1]!).toBeGreaterThan(y(c));
      }
    }
    expect(onNeck).toBeGreaterThan(10);
    // Weights still sum to 1.
    for (let v = 0; v < W.length / k; v++) expect(W.slice(v * k, v * k + k).reduce((a, b) => a + b, 0)).toBeCloseTo(1, 5);
  });

  it('adds an elbow to an arm that goes straight from shoulder to wrist', () => {
    // hips, spine, chest, neck, head, head tip; arms: upper arm -> hand -> tip; legs: thigh -> knee -> ankle -> toe tip.
    const j: number[][] = [[0, 1, 0], [0, 1.15, 0], [0, 1.35, 0], [0, 1.5, 0], [0, 1.6, 0], [0, 1.75, 0]];
    const parents = [-1, 0, 1, 2, 3, 4];
    const add = (p: [number, number, number], parent: number) => (j.push(p), parents.push(parent), j.length - 1);
    for (const s of [1, -1]) {
      const up = add([0.18 * s, 1.4, 0], 2);
      const hand = add([0.75 * s, 1.4, 0], up);
      add([0.85 * s, 1.4, 0], hand);
      const thigh = add([0.1 * s, 0.95, 0], 0);
      const knee = add([0.1 * s, 0.5, 0], thigh);
      const ankle = add([0.1 * s, 0.08, 0], knee);
      add([0.1 * s, 0.02, 0.12], ankle);
    }
    const skeleton: Skeleton = { joints: new Float32Array(j.flat()), parents: new Int32Array(parents), names: j.map((_, i) => `j${i}`), root: 0 };
    const tips = new Uint8Array(j.length);
    [5, 8, 12, 15, 19].forEach((t) => (tips[t] = 1));
    const found = detectHumanoid(skeleton, tips)!;
    expect(found).not.toBeNull();
    expect(found.insertions.map((i) => i.bone).sort()).toEqual(['leftLowerArm', 'rightLowerArm']);
    const left = found.insertions.find((i) => i.bone === 'leftLowerArm')!;
    expect([found.labels[left.from], found.labels[left.to]]).toEqual(['leftUpperArm', 'leftHand']);
    expect(left.t).toBeGreaterThan(0.3);
    expect(left.t).toBeLessThan(0.7);
    expect(found.labels[6]).toBe('leftUpperArm');
    expect(found.labels[13]).toBe('rightUpperArm');
  });
});

describe('non-humanoid characters get descriptive names', () => {
  it('the quadruped is not humanoid: tail, spine, neck, head and four legs named by place and side', async () => {
    const { rig } = await loadRig(QUADRUPED);
    const avatar = prepareAvatar(rig);
    expect(avatar.humanoid).toBe(false);
    expect(avatar.labels.every((l) => l === null)).toBe(true);
    const byInput = Object.fromEntries(avatar.inputNames.map((n, j) => [n, avatar.result.skeleton.names[j]]));
    expect(byInput).toMatchObject({
      hips: 'spine_1', spine: 'spine_2', chest: 'spine_3', neck: 'neck_1', head: 'head', nose: 'head_end',
      tail_base: 'tail_1', tail_mid: 'tail_2', tail_tip: 'tail_3',
      front_shoulder_L: 'leg_front_L_1', front_elbow_L: 'leg_front_L_2', front_toe_L: 'leg_front_L_5',
      hind_hip_L: 'leg_back_L_1', hind_knee_R: 'leg_back_R_2', front_wrist_R: 'leg_front_R_3',
    });
    expect(new Set(avatar.result.skeleton.names).size).toBe(avatar.result.skeleton.names.length);
  });

  it('a bird-like creature: wings out to the sides, legs to the ground', () => {
    // body axis along z (tail -z, head +z), wings far out in x, two short legs.
    const j: number[][] = [[0, 1, 0], [0, 1, 0.3], [0, 1.1, 0.5], [0, 1.1, 0.6], [0, 1, -0.3], [0, 1, -0.5]];
    const parents = [-1, 0, 1, 2, 0, 4];
    for (const s of [1, -1]) {
      j.push([0.2 * s, 1.05, 0.2], [0.8 * s, 1.05, 0.2], [1.4 * s, 1.05, 0.2]);
      parents.push(1, j.length - 3, j.length - 2);
      j.push([0.1 * s, 0.6, 0], [0.1 * s, 0.05, 0]);
      parents.push(0, j.length - 2);
    }
    const s: Skeleton = { joints: new Float32Array(j.flat()), parents: new Int32Array(parents), names: j.map((_, i) => `j${i}`), root: 0 };
    const influences = { k: 1, joints: new Uint16Array(1), weights: new Float32Array([1]) };
    const avatar = prepareAvatar({
      mesh: { positions: new Float32Array(s.joints), faces: new Int32Array(0) }, vertexMap: new Int32Array(0),
      skeleton: s, influences: { ...influences, joints: Uint16Array.from({ length: j.length }, (_, i) => i), weights: new Float32Array(j.length).fill(1) },
      seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 }, warnings: [], findings: [],
    });
    expect(avatar.humanoid).toBe(false);
    const names = avatar.result.skeleton.names;
    expect(names.filter((n) => n.startsWith('wing_L_'))).toEqual(['wing_L_1', 'wing_L_2', 'wing_L_3']);
    expect(names.filter((n) => n.startsWith('leg_R_'))).toEqual(['leg_R_1', 'leg_R_2']);
    expect(names).toContain('tail_2');
    expect(names).toContain('head');
  });
});

describe.skipIf(!haveShared)(`a Quaternius game character (${NEEDS_SHARED})`, () => {
  it('Male_Casual: IK feet re-attached, helper bones dropped, labelled by its geometry', async () => {
    const { rig } = await loadRig(`${QUATERNIUS}/Male_Casual.glb`);
    const avatar = prepareAvatar(rig);
    expect(avatar.humanoid).toBe(true);
    const got = labelsByInputName(avatar);
    expect(got).toMatchObject({
      Body: 'hips', Abdomen: 'spine', Torso: 'chest', Neck: 'neck', Head: 'head',
      ShoulderL: 'leftShoulder', UpperArmL: 'leftUpperArm', LowerArmL: 'leftLowerArm', PalmL: 'leftHand',
      ShoulderR: 'rightShoulder', UpperArmR: 'rightUpperArm', LowerArmR: 'rightLowerArm', PalmR: 'rightHand',
      UpperLegL: 'leftUpperLeg', LowerLegL: 'leftLowerLeg', FootL: 'leftFoot',
      UpperLegR: 'rightUpperLeg', LowerLegR: 'rightLowerLeg', FootR: 'rightFoot',
      Thumb1L: 'leftThumbMetacarpal', Hips: null,
    });
    expect(avatar.inputNames).not.toContain('PoleTargetL');
    expect(avatar.inputNames).not.toContain('Bone');
    const s = avatar.result.skeleton;
    const [foot, knee] = [avatar.labels.indexOf('leftFoot'), avatar.labels.indexOf('leftLowerLeg')];
    expect(s.parents[foot]).toBe(knee);
    expect(x(avatar, 'leftHand')).toBeGreaterThan(0.3);
    const height = Math.max(...Array.from({ length: s.parents.length }, (_, j) => s.joints[3 * j + 1]!));
    expect(height).toBeGreaterThan(1.4);
    expect(height).toBeLessThan(1.7);
  });

  it('Animated_Human (a Mixamo rig facing -z): its geometry labels agree with its Mixamo names', async () => {
    const { rig } = await loadRig(`${QUATERNIUS}/Animated_Human.glb`);
    const avatar = prepareAvatar(rig);
    const byName = labelsFromNames(avatar.inputNames);
    for (const bone of VRM_REQUIRED) {
      const j = avatar.labels.indexOf(bone);
      expect(byName[j], bone).toBe(bone);
    }
    expect(x(avatar, 'leftUpperArm')).toBeGreaterThan(0.1);
  });
});

describe('names, conventions and user fixes', () => {
  it('maps every VRM bone Mixamo names to its Mixamo name and back', () => {
    expect(mixamoName('hips')).toBe('mixamorig:Hips');
    expect(mixamoName('leftUpperArm')).toBe('mixamorig:LeftArm');
    expect(mixamoName('leftLowerLeg')).toBe('mixamorig:LeftLeg');
    expect(mixamoName('rightLittleProximal')).toBe('mixamorig:RightHandPinky1');
    expect(mixamoName('leftThumbProximal')).toBe('mixamorig:LeftHandThumb2');
    expect(mixamoName('jaw')).toBeNull();
    for (const bone of HUMAN_BONES) {
      const name = mixamoName(bone);
      if (!name) continue;
      expect(boneFromMixamoName(name)).toBe(bone);
      expect(boneFromMixamoName(name.replace(':', ''))).toBe(bone); // as three's GLTFLoader leaves it
    }
    expect(boneFromMixamoName('mixamorig1:Spine2')).toBe('upperChest');
  });

  it('knows the VRM table: parents, mirroring', () => {
    expect(humanBoneParent('leftHand')).toBe('leftLowerArm');
    expect(humanBoneParent('leftIndexDistal')).toBe('leftIndexIntermediate');
    expect(humanBoneParent('rightThumbMetacarpal')).toBe('rightHand');
    expect(humanBoneParent('leftShoulder')).toBe('upperChest');
    expect(mirrorBone('leftToes')).toBe('rightToes');
    expect(mirrorBone('spine')).toBe('spine');
  });

  it('reads CMU and generic names, and refuses names in the wrong places', () => {
    // A minimal CMU-style chain, named, with the hierarchy CMU files have.
    const names = ['Hips', 'LeftUpLeg', 'LeftLeg', 'LeftFoot', 'RightUpLeg', 'RightLeg', 'RightFoot', 'Spine', 'Spine1', 'Neck', 'Head',
      'LeftShoulder', 'LeftArm', 'LeftForeArm', 'LeftHand', 'RightShoulder', 'RightArm', 'RightForeArm', 'RightHand'];
    const parents = new Int32Array([-1, 0, 1, 2, 0, 4, 5, 0, 7, 8, 9, 8, 11, 12, 13, 8, 15, 16, 17]);
    const skeleton: Skeleton = { joints: new Float32Array(3 * names.length), parents, names, root: 0 };
    const labels = labelsFromNames(names);
    expect(labels.slice(0, 4)).toEqual(['hips', 'leftUpperLeg', 'leftLowerLeg', 'leftFoot']);
    expect(labels[12]).toBe('leftUpperArm');
    expect(consistentLabels(skeleton, labels)).toBe(true);
    expect(labelsFromNames(['upper_arm_L', 'ShoulderR', 'L_Thigh', 'Left Knee', 'pelvis'])).toEqual(['leftUpperArm', 'rightShoulder', 'leftUpperLeg', 'leftLowerLeg', 'hips']);
    // Arms hung from the legs: the names match, the places do not.
    const wrong = new Int32Array(parents);
    wrong[11] = 2;
    expect(consistentLabels({ ...skeleton, parents: wrong }, labels)).toBe(false);
  });

  it('relabel moves a label to another joint and renames both', async () => {
    const { rig } = await loadRig(HUMANOID);
    const avatar = prepareAvatar(rig);
    const end = avatar.inputNames.indexOf('head_end');
    const head = avatar.labels.indexOf('head');
    const fixed = relabel(avatar, end, 'head');
    expect(fixed.labels[end]).toBe('head');
    expect(fixed.labels[head]).toBeNull();
    expect(fixed.result.skeleton.names[end]).toBe('head');
    expect(fixed.result.skeleton.names[head]).toBe('neck_1');
    expect(fixed.humanoid).toBe(true);
    const unlabelled = relabel(avatar, avatar.labels.indexOf('leftHand'), null);
    expect(unlabelled.humanoid).toBe(false);
    expect(avatar.labels.indexOf('leftHand')).toBeGreaterThan(0); // the original is unchanged
  });

  it('assigns labels along a chain by position, skipping an optional one and reporting a missing one', () => {
    expect(assignChain([0.1, 0.3, 0.66], [0.12, 0.3, 0.65], [true, false, false])).toEqual([0, 1, 2]);
    expect(assignChain([0.3, 0.66], [0.12, 0.3, 0.65], [true, false, false])).toEqual([-1, 0, 1]);
    expect(assignChain([0.3], [0.12, 0.3, 0.65], [true, false, false])).toEqual([-1, 0, -1]);
    expect(assignChain([0.05, 0.3, 0.4, 0.66], [0.12, 0.3, 0.65], [true, false, false])).toEqual([0, 1, 3]);
  });

  it('flags unweighted leaves as tips', () => {
    expect([...endFlags(new Int32Array([-1, 0, 1, 0]), new Uint8Array([1, 1, 0, 1]))]).toEqual([0, 0, 1, 0]);
  });
});
