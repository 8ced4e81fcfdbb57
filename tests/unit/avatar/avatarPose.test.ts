// Rest-pose fixes: A-pose to T-pose (the re-posed mesh must be the linear blend skinning of the
// old one, at the rig's resolution and at the model's), bind-pose transforms against the
// evaluation code's forward kinematics, and the weight-keeping skeleton edits.
import { Matrix4, Quaternion, Vector3, type Bone } from 'three';
import { describe, expect, it } from 'vitest';
import { buildAvatarObject } from '../../../web/src/avatar/avatarObject.ts';
import { prepareAvatar } from '../../../web/src/avatar/avatarRig.ts';
import { blendPositions, kinematicTransforms, movedJoints, rebindRigged } from '../../../web/src/avatar/bindPose.ts';
import { insertJoint, removeJoint, reroot } from '../../../web/src/avatar/rigEdits.ts';
import { poseTransforms } from '../../../web/src/base/forwardKinematics.ts';
import { linearBlendSkinning } from '../../../web/src/base/linearBlendSkinning.ts';
import type { RigResult } from '../../../web/src/base/types.ts';
import { denseWeights } from '../../../web/src/eval/denseWeights.ts';
import { buildSkinnedObject } from '../../../web/src/export/buildSkinnedObject.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { HUMANOID, loadRig, maxAbsDifference, QUADRUPED, rigOf } from './avatarFixtures.ts';
import { chainRig, cylinderModel } from '../export/exportFixtures.ts';

/** The humanoid sample with its arms lowered by `degrees` and that made its bind pose: an A-pose model. */
async function aPoseSample(degrees: number) {
  const { object, rig } = await loadRig(HUMANOID);
  const rigged = buildSkinnedObject(object, rig, { extracted: extractMesh(object) });
  const s = rig.skeleton;
  const turns = new Map<number, Matrix4>([
    [s.names.indexOf('upper_arm_L'), new Matrix4().makeRotationZ((-degrees * Math.PI) / 180)],
    [s.names.indexOf('upper_arm_R'), new Matrix4().makeRotationZ((degrees * Math.PI) / 180)],
  ]);
  const transforms = kinematicTransforms(s, (j) => turns.get(j) ?? null);
  rebindRigged(rigged, transforms, { ...s, joints: movedJoints(s, transforms) });
  return rigOf(rigged.group);
}

function armRotation(rig: RigResult, labels: (string | null)[], side: 'left' | 'right'): Quaternion {
  const s = rig.skeleton;
  const at = (b: string) => new Vector3().fromArray(s.joints, 3 * labels.indexOf(b));
  const d = at(`${side}LowerArm`).sub(at(`${side}UpperArm`)).normalize();
  return new Quaternion().setFromUnitVectors(d, new Vector3(d.x, 0, d.z).normalize());
}

describe('A-pose to T-pose', () => {
  it('raises both upper arms to horizontal and says by how much', async () => {
    const { rig } = await aPoseSample(40);
    const t = prepareAvatar(rig, { tPose: true });
    expect(t.notes.join('; ')).toMatch(/raised the arms to a T-pose \(left 4\d°, right 4\d°\)/);
    const s = t.result.skeleton;
    for (const side of ['left', 'right']) {
      const [u, l, h] = ['UpperArm', 'LowerArm', 'Hand'].map((p) => t.labels.indexOf(`${side}${p}` as never));
      expect(s.joints[3 * l! + 1]).toBeCloseTo(s.joints[3 * u! + 1]!, 5);
      expect(s.joints[3 * h! + 1]).toBeCloseTo(s.joints[3 * u! + 1]!, 2); // the forearm turned with it
    }
    // The legs and the trunk did not move.
    const a = prepareAvatar(rig, { tPose: false });
    const hips = a.labels.indexOf('leftFoot');
    expect(maxAbsDifference(t.result.skeleton.joints.subarray(3 * hips, 3 * hips + 3), a.result.skeleton.joints.subarray(3 * hips, 3 * hips + 3))).toBeLessThan(1e-6);
  });

  it('the re-posed rig mesh is the linear blend skinning of the old one (checked with the evaluation code)', async () => {
    const { rig } = await aPoseSample(35);
    const a = prepareAvatar(rig, { tPose: false });
    const t = prepareAvatar(rig, { tPose: true });
    const s = a.result.skeleton;
    const n = s.parents.length;
    const axes = new Float64Array(3 * n).fill(0);
    const angles = new Float64Array(n);
    for (const side of ['left', 'right'] as const) {
      const q = armRotation(a.result, a.labels, side);
      const j = a.labels.indexOf(`${side}UpperArm`);
      const angle = 2 * Math.acos(Math.min(1, q.w));
      const axis = new Vector3(q.x, q.y, q.z).normalize();
      axes.set(axis.toArray(), 3 * j);
      angles[j] = (angle * 180) / Math.PI;
    }
    for (let j = 0; j < n; j++) if (!angles[j]) axes[3 * j] = 1;
    const transforms = poseTransforms(s.joints, s.parents, { axes, anglesDegrees: angles });
    const vertexCount = a.result.mesh.positions.length / 3;
    const expected = linearBlendSkinning(a.result.mesh.positions, denseWeights(a.result.influences, vertexCount, n), transforms);
    expect(maxAbsDifference(t.result.mesh.positions, expected)).toBeLessThan(1e-5);
    expect(maxAbsDifference(t.result.mesh.positions, a.result.mesh.positions)).toBeGreaterThan(0.1); // it did move
  });

  it('the model-resolution meshes of the T-pose object equal the A-pose object posed by the same rotations', async () => {
    const { object, rig, extracted } = await aPoseSample(40);
    const a = prepareAvatar(rig, { tPose: false });
    const t = prepareAvatar(rig, { tPose: true });
    const objectA = buildAvatarObject(object, rig, a, { extracted });
    const objectT = buildAvatarObject(object, rig, t, { extracted });
    for (const side of ['left', 'right'] as const) objectA.bones[a.labels.indexOf(`${side}UpperArm`)]!.quaternion.copy(armRotation(a.result, a.labels, side));
    objectA.group.updateMatrixWorld(true);
    objectT.group.updateMatrixWorld(true);
    const p = new Vector3();
    objectA.meshes.forEach((mesh, m) => {
      const rest = objectT.meshes[m]!.geometry.getAttribute('position');
      let worst = 0;
      for (let v = 0; v < rest.count; v++) {
        mesh.getVertexPosition(v, p);
        worst = Math.max(worst, Math.abs(p.x - rest.getX(v)), Math.abs(p.y - rest.getY(v)), Math.abs(p.z - rest.getZ(v)));
      }
      expect(worst).toBeLessThan(1e-4);
    });
    objectT.bones.forEach((bone: Bone, j) => {
      expect(bone.quaternion.w).toBe(1); // the new rest is unrotated
      expect(maxAbsDifference(bone.getWorldPosition(new Vector3()).toArray(), objectA.bones[j]!.getWorldPosition(new Vector3()).toArray())).toBeLessThan(1e-5);
    });
  });
});

describe('rest pose of a creature', () => {
  it('keeps the quadruped\'s size and up, stands it on y = 0 and centres it', async () => {
    const { rig } = await loadRig(QUADRUPED);
    const avatar = prepareAvatar(rig);
    const pos = avatar.result.mesh.positions;
    let [minY, minX, maxX] = [Infinity, Infinity, -Infinity];
    for (let v = 0; v < pos.length / 3; v++) [minY, minX, maxX] = [Math.min(minY, pos[3 * v + 1]!), Math.min(minX, pos[3 * v]!), Math.max(maxX, pos[3 * v]!)];
    expect(minY).toBeCloseTo(0, 6);
    expect(minX + maxX).toBeCloseTo(0, 6);
    expect(maxAbsDifference(avatar.result.skeleton.joints.subarray(0, 3), rig.skeleton.joints.subarray(0, 3))).toBeLessThan(0.02);
  });

  it('scales a creature to a height the user gives', async () => {
    const { rig } = await loadRig(QUADRUPED);
    const avatar = prepareAvatar(rig, { height: 0.5 });
    let maxY = 0;
    for (let v = 1; v < avatar.result.mesh.positions.length; v += 3) maxY = Math.max(maxY, avatar.result.mesh.positions[v]!);
    expect(maxY).toBeCloseTo(0.5, 5);
  });
});

describe('bind-pose transforms', () => {
  it('compose like the evaluation code\'s forward kinematics', async () => {
    const { rig } = await loadRig(HUMANOID);
    const s = rig.skeleton;
    const n = s.parents.length;
    const axes = new Float64Array(3 * n);
    const angles = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const a = new Vector3(Math.sin(j), Math.cos(2 * j), 0.5).normalize();
      axes.set(a.toArray(), 3 * j);
      angles[j] = 20 * Math.sin(3 * j);
    }
    const expected = poseTransforms(s.joints, s.parents, { axes, anglesDegrees: angles });
    const ours = kinematicTransforms(s, (j) => new Matrix4().makeRotationAxis(new Vector3().fromArray(axes, 3 * j), (angles[j]! * Math.PI) / 180));
    const positions = rig.mesh.positions.subarray(0, 300);
    const influences = { k: rig.influences.k, joints: rig.influences.joints.subarray(0, 100 * rig.influences.k), weights: rig.influences.weights.subarray(0, 100 * rig.influences.k) };
    const viaEval = linearBlendSkinning(positions, denseWeights(influences, 100, n), expected);
    expect(maxAbsDifference(blendPositions(positions, influences, ours), viaEval)).toBeLessThan(1e-5);
  });
});

describe('skeleton edits keep the weights on their bones', () => {
  // A cylinder along y, 4 joints j0 (bottom) .. j3 (top), rooted at the bottom; vertices follow
  // the joint below them (its bone), blended near the joints.
  function chain(): RigResult {
    return chainRig(cylinderModel(), { joints: 4, k: 2, root: 0, spread: 0.4 });
  }
  const height = (rig: RigResult, v: number) => rig.mesh.positions[3 * v + 1]!;
  const main = (rig: RigResult, v: number) => rig.influences.joints[v * rig.influences.k]!;

  it('insertJoint: the new joint takes the part of its bone beyond it', () => {
    const rig = chain();
    const [y1, y2] = [rig.skeleton.joints[4]!, rig.skeleton.joints[7]!];
    const mid = (y1 + y2) / 2;
    const { rig: out, joint } = insertJoint(rig, 2, [rig.skeleton.joints[3]!, mid, rig.skeleton.joints[5]!], 'split');
    expect(out.skeleton.parents[joint]).toBe(1);
    expect(out.skeleton.parents[2]).toBe(joint);
    for (let v = 0; v < out.mesh.positions.length / 3; v++) {
      const was = main(rig, v);
      if (was !== 1) continue;
      const y = height(out, v);
      if (y > mid + 0.3 * (y2 - y1)) expect(main(out, v)).toBe(joint);
      if (y < mid - 0.3 * (y2 - y1)) expect(main(out, v)).toBe(1);
    }
  });

  it('removeJoint: its weights go to its parent', () => {
    const rig = chain();
    const out = removeJoint(rig, 2);
    expect(out.skeleton.parents.length).toBe(3);
    for (let v = 0; v < rig.mesh.positions.length / 3; v++) {
      if (main(rig, v) === 2 && rig.influences.weights[v * rig.influences.k]! > 0.9) expect(main(out, v)).toBe(1);
    }
  });

  it('reroot: after turning the chain around, rotating a joint moves only what lies beyond it', () => {
    const rig = chain();
    const out = reroot(rig, 3); // now j3 -> j2 -> j1 -> j0
    expect(out.skeleton.root).toBe(3);
    expect([...out.skeleton.parents]).toEqual([1, 2, 3, -1]);
    // Rotate j2 in the new tree: vertices above j2 (towards the new root) must stay.
    const s = out.skeleton;
    const transforms = kinematicTransforms(s, (j) => (j === 2 ? new Matrix4().makeRotationZ(0.6) : null));
    const moved = blendPositions(out.mesh.positions, out.influences, transforms);
    const y2 = s.joints[7]!;
    const y3 = s.joints[10]!;
    const spacing = y3 - y2;
    for (let v = 0; v < moved.length / 3; v++) {
      const y = height(out, v);
      const shift = Math.hypot(moved[3 * v]! - out.mesh.positions[3 * v]!, moved[3 * v + 1]! - y);
      if (y > y2 + 0.5 * spacing) expect(shift).toBeLessThan(1e-3 * spacing);
      if (y < y2 - 0.5 * spacing) expect(shift).toBeGreaterThan(0.1 * spacing);
    }
  });
});
