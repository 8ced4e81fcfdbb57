// The avatar path on skeletons the networks predict: twin spine chains merged onto the symmetry
// plane, side joints near the elbow not taken for the wrist, quadrupeds never read as bipeds reared
// up, and the built-in sample's own predicted rig labelled as a humanoid (needs the committed networks).
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { prepareAvatar } from '../../../web/src/avatar/avatarRig.ts';
import { humanoidFrameOrReason } from '../../../web/src/avatar/detectHumanoid.ts';
import { VRM_REQUIRED, type HumanBoneName } from '../../../web/src/avatar/humanoidLabels.ts';
import { cleanRig } from '../../../web/src/avatar/rigCleanup.ts';
import { mergeJoints, reattachJoint } from '../../../web/src/avatar/rigEdits.ts';
import type { RigResult, Skeleton } from '../../../web/src/base/types.ts';
import { nodeEnvironment } from '../../../web/src/pipeline/nodeEnvironment.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { rig as rigMesh } from '../../../web/src/rig/rig.ts';
import { bytes, HUMANOID } from './avatarFixtures.ts';

type P = [number, number, number];

/** A rig of bare joints: one vertex at each joint, weighted fully to it (every joint weighted). */
function jointRig(joints: P[], parents: number[]): RigResult {
  const n = joints.length;
  const skeleton: Skeleton = { joints: new Float32Array(joints.flat()), parents: new Int32Array(parents), names: joints.map((_, i) => `j${i}`), root: parents.indexOf(-1) };
  return {
    mesh: { positions: new Float32Array(joints.flat()), faces: new Int32Array(0) }, vertexMap: Int32Array.from({ length: n }, (_, i) => i),
    skeleton, influences: { k: 1, joints: Uint16Array.from({ length: n }, (_, i) => i), weights: new Float32Array(n).fill(1) },
    seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 }, warnings: [], findings: [],
  };
}

/**
 * A biped whose spine is two mirrored chains 0.1 apart (as RigNet's symmetric clustering makes of
 * a wide torso): pelvis -> twin belly joints (legs hang from the left one) -> twin chest joints (the
 * neck and head on the left one, an arm on each).
 */
function twinSpineBiped(): { joints: P[]; parents: number[] } {
  const joints: P[] = [[0, 0.95, 0]];
  const parents = [-1];
  const add = (p: P, parent: number) => (joints.push(p), parents.push(parent), joints.length - 1);
  const belly = [add([0.05, 1.1, 0], 0), add([-0.05, 1.1, 0], 0)];
  const chest = [add([0.05, 1.3, 0], belly[0]!), add([-0.05, 1.3, 0], belly[1]!)];
  const neck = add([0, 1.5, 0], chest[0]!);
  add([0, 1.7, 0], neck);
  [1, -1].forEach((s, i) => {
    const upper = add([0.2 * s, 1.42, 0], chest[i]!);
    const lower = add([0.45 * s, 1.42, 0], upper);
    add([0.7 * s, 1.42, 0], lower);
    const thigh = add([0.1 * s, 0.9, 0], belly[0]!);
    const knee = add([0.1 * s, 0.5, 0], thigh);
    const ankle = add([0.1 * s, 0.08, 0], knee);
    add([0.1 * s, 0.02, 0.12], ankle);
  });
  return { joints, parents };
}

function labelled(avatar: ReturnType<typeof prepareAvatar>, bone: HumanBoneName): P {
  const j = avatar.labels.indexOf(bone);
  expect(j, bone).toBeGreaterThanOrEqual(0);
  const s = avatar.result.skeleton;
  return [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
}

describe('twin spine chains', () => {
  it('are not a biped as they are, and become one once merged onto the plane, weights carried along', () => {
    const { joints, parents } = twinSpineBiped();
    const rig = jointRig(joints, parents);
    expect(humanoidFrameOrReason(rig.skeleton)).toBe('the arms do not join the trunk between the hips and the head');
    const notes: string[] = [];
    const merged = cleanRig(rig, notes, { twinTrunk: true });
    expect(merged.skeleton.parents.length).toBe(joints.length - 2);
    expect(notes.join('; ')).toMatch(/merged 2 pairs of twin spine joints/);
    // Every vertex still fully weighted, the twins' vertices to the merged joints on the plane.
    const s = merged.skeleton;
    for (const v of [1, 2, 3, 4]) {
      const j = merged.influences.joints[v]!;
      expect(merged.influences.weights[v]).toBeCloseTo(1, 6);
      expect(s.joints[3 * j]).toBeCloseTo(0, 6);
      expect(s.joints[3 * j + 1]).toBeCloseTo(joints[v]![1], 6);
    }
    const avatar = prepareAvatar(rig);
    expect(avatar.humanoid).toBe(true);
    expect(labelled(avatar, 'leftHand')[0]).toBeGreaterThan(0);
    expect(labelled(avatar, 'rightFoot')[0]).toBeLessThan(0);
    expect(labelled(avatar, 'hips')[0]).toBeCloseTo(0, 6);
    expect(labelled(avatar, 'chest')[0]).toBeCloseTo(0, 6);
  });

  it('leaves upper legs (going down) and clavicles (going out) apart', () => {
    const joints: P[] = [[0, 1, 0], [0.06, 0.95, 0], [-0.06, 0.95, 0], [0.06, 0.5, 0], [-0.06, 0.5, 0],
      [0, 1.4, 0], [0.06, 1.42, 0], [-0.06, 1.42, 0], [0.3, 1.45, 0], [-0.3, 1.45, 0]];
    const parents = [-1, 0, 0, 1, 2, 0, 5, 5, 6, 7];
    const notes: string[] = [];
    const out = cleanRig(jointRig(joints, parents), notes, { twinTrunk: true });
    expect(out.skeleton.parents.length).toBe(joints.length);
    expect(notes).toEqual([]);
  });

  it('reattachJoint moves the old bone\'s weights to the new parent, and only those', () => {
    // chest 0 -> shoulder 1 -> (hand 2, neck 3); vertices: one by the arm bone, one by the neck bone.
    const rig = jointRig([[0, 1, 0], [0.2, 1.1, 0], [0.6, 1.1, 0], [0.05, 1.3, 0]], [-1, 0, 1, 1]);
    const withVertices: RigResult = {
      ...rig,
      mesh: { positions: new Float32Array([0.4, 1.12, 0, 0.12, 1.22, 0]), faces: new Int32Array(0) },
      influences: { k: 1, joints: new Uint16Array([1, 1]), weights: new Float32Array([1, 1]) },
    };
    const out = reattachJoint(withVertices, 3, 0);
    expect(out.skeleton.parents[3]).toBe(0);
    expect(Array.from(out.influences.joints)).toEqual([1, 0]);
  });

  it('mergeJoints hands children and weights to the joint kept', () => {
    const rig = jointRig([[0, 0, 0], [1, 1, 0], [-1, 1, 0], [-1, 2, 0]], [-1, 0, 0, 2]);
    const out = mergeJoints(rig, 1, 2, [0, 1, 0]);
    expect(Array.from(out.skeleton.parents)).toEqual([-1, 0, 1]);
    expect(Array.from(out.skeleton.joints.subarray(3, 6))).toEqual([0, 1, 0]);
    expect(Array.from(out.influences.joints)).toEqual([0, 1, 1, 2]);
    expect(rig.skeleton.parents.length).toBe(4); // the input is not changed
  });
});

describe('quadrupeds read with another axis up', () => {
  it('front legs pointing ahead are not arms, feet one behind the other are not a biped\'s', () => {
    // A biped-shaped tree whose "arms" point forward (+z): the front legs of an animal reared up.
    const { joints, parents } = twinSpineBiped();
    const forward = joints.map(([x, y, z], j): P => (j >= 7 && [7, 8, 9, 14, 15, 16].includes(j) ? [Math.sign(x) * 0.2, 1.42, Math.abs(x) + z] : [x, y, z]));
    const merged = cleanRig(jointRig(forward, parents), [], { twinTrunk: true }).skeleton;
    expect(humanoidFrameOrReason(merged)).toMatch(/arms point forward/);
    const avatar = prepareAvatar(jointRig(forward, parents));
    expect(avatar.humanoid).toBe(false);
    expect(avatar.notes.join('; ')).toMatch(/not read as a humanoid: the arms point forward/);
    // Feet 0.6 of the height apart front to back.
    const strided = joints.map(([x, y, z], j): P => [x, y, j === 13 ? z + 1.1 : z]);
    const merged2 = cleanRig(jointRig(strided, parents), [], { twinTrunk: true }).skeleton;
    expect(humanoidFrameOrReason(merged2)).toMatch(/one behind the other/);
  });
});

const haveModels = existsSync(new URL('../../../models/onnx/joint.onnx', import.meta.url));

describe.skipIf(!haveModels)('the built-in sample rigged by the networks (needs models/onnx)', () => {
  it('reads as a humanoid: every VRM-required bone, left at +x, legs below the hips, head on top', async () => {
    const model = await parseModel([{ name: 'humanoid.glb', data: bytes(HUMANOID) }]);
    const e = extractMesh(model.object);
    const predicted = await rigMesh(await nodeEnvironment(), e);
    const avatar = prepareAvatar(predicted);
    expect(avatar.humanoid, avatar.notes.join('; ')).toBe(true);
    for (const bone of VRM_REQUIRED) labelled(avatar, bone);
    for (const side of ['left', 'right'] as const) {
      const sign = side === 'left' ? 1 : -1;
      for (const part of ['UpperArm', 'LowerArm', 'Hand', 'UpperLeg', 'LowerLeg', 'Foot'] as const) {
        expect(sign * labelled(avatar, `${side}${part}`)[0], `${side}${part}`).toBeGreaterThan(0);
      }
      // Down the leg and out along the arm, in order.
      const leg = (['UpperLeg', 'LowerLeg', 'Foot'] as const).map((p) => labelled(avatar, `${side}${p}`)[1]);
      expect(leg[0]).toBeGreaterThan(leg[1]!);
      expect(leg[1]).toBeGreaterThan(leg[2]!);
      const arm = (['UpperArm', 'LowerArm', 'Hand'] as const).map((p) => sign * labelled(avatar, `${side}${p}`)[0]);
      expect(arm[0]).toBeLessThan(arm[1]!);
      expect(arm[1]).toBeLessThan(arm[2]!);
    }
    // Mirrored bones at mirrored places (a label one joint off on one side breaks every clip).
    for (const part of ['UpperArm', 'LowerArm', 'Hand', 'UpperLeg', 'LowerLeg', 'Foot'] as const) {
      const [l, r] = [labelled(avatar, `left${part}`), labelled(avatar, `right${part}`)];
      expect(Math.abs(l[0] + r[0]), part).toBeLessThan(0.02);
      expect(Math.abs(l[1] - r[1]), part).toBeLessThan(0.02);
    }
    // The head hangs from the trunk, not from an arm; the sample faces +z already.
    const s = avatar.result.skeleton;
    for (let j = avatar.labels.indexOf('head'); j >= 0; j = s.parents[j]!) {
      expect(avatar.labels[j] ?? '', s.names[j]).not.toMatch(/Arm|Shoulder|Hand/);
    }
    expect(avatar.notes.join('; ')).not.toMatch(/faced/);
    const hips = labelled(avatar, 'hips')[1];
    // The predicted root sits at the hip joints' height (1.1 cm below them when measured,
    // avatar 1.70 m tall), not above them: the upper legs may start level with it, but a
    // "leg" starting well above the hips is a mislabelled limb (the knees and feet are checked above).
    expect(labelled(avatar, 'leftUpperLeg')[1]).toBeLessThan(hips + 0.05);
    expect(labelled(avatar, 'chest')[1]).toBeGreaterThan(hips);
    expect(labelled(avatar, 'head')[1]).toBeGreaterThan(labelled(avatar, 'neck')[1]);
  }, 60_000);
});
