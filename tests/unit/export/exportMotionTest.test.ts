// The motion-test clip: one track per non-root joint, swinging chain after chain.
import { AnimationMixer, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Skeleton } from '../../../web/src/base/types.ts';
import { buildSkinnedObject } from '../../../web/src/export/buildSkinnedObject.ts';
import { jointChains, motionTestClip } from '../../../web/src/export/motionTest.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { chainRig, cylinderModel } from './exportFixtures.ts';

// hips -> spine -> chest -> {neck -> head, arm_L -> hand_L, arm_R -> hand_R}; hips -> leg
const TREE: Skeleton = {
  names: ['hips', 'spine', 'chest', 'neck', 'head', 'arm L', 'hand.L', 'arm_R', 'hand_R', 'leg'],
  parents: new Int32Array([-1, 0, 1, 2, 3, 2, 5, 2, 7, 0]),
  joints: new Float32Array([0, 1, 0, 0, 1.2, 0, 0, 1.4, 0, 0, 1.6, 0, 0, 1.8, 0, 0.2, 1.4, 0, 0.5, 1.4, 0, -0.2, 1.4, 0, -0.5, 1.4, 0, 0.1, 0.5, 0]),
  root: 0,
};

describe('motionTestClip', () => {
  it('cuts the skeleton into chains, each joint in one', () => {
    expect(jointChains(TREE.parents, TREE.root)).toEqual([[1, 2], [3, 4], [5, 6], [7, 8], [9]]);
  });

  it('has one finite quaternion track per non-root joint, named after the bones', () => {
    const clip = motionTestClip(TREE);
    expect(clip.duration).toBeCloseTo(5 * 0.8, 9);
    expect(clip.tracks.map((t) => t.name).sort()).toEqual(
      ['spine', 'chest', 'neck', 'head', 'arm_L', 'handL', 'arm_R', 'hand_R', 'leg'].map((n) => `${n}.quaternion`).sort(),
    );
    for (const track of clip.tracks) {
      expect(track.values.every(Number.isFinite)).toBe(true);
      expect(track.times[0]).toBe(0);
      expect(track.times[track.times.length - 1]).toBeCloseTo(clip.duration, 9);
      for (let i = 1; i < track.times.length; i++) expect(track.times[i]!).toBeGreaterThan(track.times[i - 1]!);
    }
    expect(clip.validate()).toBe(true);
  });

  it('swings each joint a few tens of degrees about an axis perpendicular to its bone, reproducibly', () => {
    const clip = motionTestClip(TREE, { seed: 7 });
    const names = ['spine', 'chest', 'neck', 'head', 'arm_L', 'handL', 'arm_R', 'hand_R', 'leg'];
    const bones = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    for (const [i, track] of clip.tracks.entries()) {
      const j = bones[names.indexOf(track.name.replace('.quaternion', ''))]!;
      let largest = 0;
      const q = new Quaternion();
      for (let f = 0; f < track.times.length; f++) {
        q.fromArray(track.values, 4 * f);
        const angle = 2 * Math.acos(Math.min(1, Math.abs(q.w)));
        largest = Math.max(largest, angle);
        if (angle > 1e-3) {
          const axis = new Vector3(q.x, q.y, q.z).normalize();
          const child = TREE.parents.indexOf(j);
          const from = child >= 0 ? j : TREE.parents[j]!;
          const to = child >= 0 ? child : j;
          const bone = new Vector3().fromArray(TREE.joints, 3 * to).sub(new Vector3().fromArray(TREE.joints, 3 * from)).normalize();
          if (j !== 2) expect(Math.abs(axis.dot(bone))).toBeLessThan(1e-6); // chest: mean of three children
        }
      }
      expect(largest * (180 / Math.PI), `track ${i}`).toBeGreaterThan(0.6 * 35 - 1);
      expect(largest * (180 / Math.PI)).toBeLessThan(35 + 1e-6);
    }
    expect(motionTestClip(TREE, { seed: 7 }).tracks[0]!.values).toEqual(clip.tracks[0]!.values);
    expect(motionTestClip(TREE, { seed: 8 }).tracks[0]!.values).not.toEqual(clip.tracks[0]!.values);
  });

  it('plays on a rigged object, moving one chain at a time', () => {
    const source = cylinderModel();
    const rig = chainRig(source, { joints: 4, k: 3, root: 1 });
    const { group, bones } = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });
    const clip = motionTestClip(rig.skeleton);
    expect(jointChains(rig.skeleton.parents, 1)).toEqual([[0], [2, 3]]);
    const mixer = new AnimationMixer(group);
    mixer.clipAction(clip).play();
    mixer.setTime(0.2); // first chain's turn: j0 swings, j2 and j3 rest
    expect(bones[0]!.quaternion.w).toBeLessThan(0.999);
    expect(bones[2]!.quaternion.w).toBeCloseTo(1, 9);
    mixer.setTime(1.0);
    expect(bones[0]!.quaternion.w).toBeCloseTo(1, 9);
    expect(bones[2]!.quaternion.w).toBeLessThan(0.999);
    expect(bones[1]!.quaternion.w).toBe(1); // the root never moves
  });
});
