// skeletonEdits: every correction on a hand-built 5-joint tree, with the exact tree expected.
import { describe, expect, it } from 'vitest';
import {
  addJoint, childrenOf, deleteJoint, freeJointName, isInSubtree, moveJoint, setParent, setRoot, SkeletonEditError, splitBone,
} from '../../../web/src/base/skeletonEdits.ts';
import type { Skeleton } from '../../../web/src/base/types.ts';

/**     0 root (0,0,0)
 *      |
 *      1 (0,1,0)
 *     / \
 *    2   3  (-1,1,0) (1,1,0)
 *        |
 *        4  (2,1,0)
 */
function tree(): Skeleton {
  return {
    joints: new Float32Array([0, 0, 0, 0, 1, 0, -1, 1, 0, 1, 1, 0, 2, 1, 0]),
    parents: new Int32Array([-1, 0, 1, 1, 3]),
    names: ['hips', 'chest', 'arm_R', 'arm_L', 'hand_L'],
    root: 0,
  };
}

describe('skeletonEdits', () => {
  it('moves a joint without touching the input', () => {
    const s = tree();
    const moved = moveJoint(s, 4, [3, 2, 1]);
    expect(Array.from(moved.joints.subarray(12))).toEqual([3, 2, 1]);
    expect(Array.from(s.joints.subarray(12))).toEqual([2, 1, 0]);
  });

  it('adds a joint below a parent with a free name', () => {
    const { skeleton, joint } = addJoint(tree(), [5, 5, 5], 4, 'hand_L');
    expect(joint).toBe(5);
    expect(Array.from(skeleton.parents)).toEqual([-1, 0, 1, 1, 3, 4]);
    expect(skeleton.names[5]).toBe('hand_L_1');
    expect(Array.from(skeleton.joints.subarray(15))).toEqual([5, 5, 5]);
  });

  it('splits a bone at its midpoint', () => {
    const { skeleton, joint } = splitBone(tree(), 4);
    expect(joint).toBe(5);
    expect(Array.from(skeleton.joints.subarray(15))).toEqual([1.5, 1, 0]);
    expect(skeleton.parents[5]).toBe(3);
    expect(skeleton.parents[4]).toBe(5);
    expect(skeleton.names[5]).toBe('hand_L_mid');
    expect(() => splitBone(tree(), 0)).toThrow(SkeletonEditError);
  });

  it('deletes a joint: its children move up, later indices shift down', () => {
    const s = deleteJoint(tree(), 3);
    expect(s.names).toEqual(['hips', 'chest', 'arm_R', 'hand_L']);
    expect(Array.from(s.parents)).toEqual([-1, 0, 1, 1]);
    expect(Array.from(s.joints.subarray(9))).toEqual([2, 1, 0]);
    expect(s.root).toBe(0);
  });

  it('deletes the root: its first child becomes the root', () => {
    const base = tree();
    base.parents = new Int32Array([-1, 0, 0, 0, 3]); // three children under the root
    const s = deleteJoint(base, 0);
    expect(s.root).toBe(0); // chest, renumbered
    expect(Array.from(s.parents)).toEqual([-1, 0, 0, 2]);
    expect(() => deleteJoint({ joints: new Float32Array(3), parents: new Int32Array([-1]), names: ['a'], root: 0 }, 0)).toThrow(/at least one joint/);
  });

  it('sets a parent, refusing loops and the root', () => {
    const s = setParent(tree(), 4, 2);
    expect(Array.from(s.parents)).toEqual([-1, 0, 1, 1, 2]);
    expect(() => setParent(tree(), 3, 4)).toThrow(/close a loop/);
    expect(() => setParent(tree(), 0, 1)).toThrow(/is the root/);
    expect(() => setParent(tree(), 2, 2)).toThrow(/its own parent/);
  });

  it('makes a joint the root by turning the path to it around', () => {
    const s = setRoot(tree(), 4);
    expect(s.root).toBe(4);
    expect(Array.from(s.parents)).toEqual([1, 3, 1, 4, -1]);
    expect(childrenOf(s, 4)).toEqual([3]);
    expect(isInSubtree(s, 0, 4)).toBe(true);
  });

  it('finds free names', () => {
    expect(freeJointName(['joint', 'joint_1'], 'joint')).toBe('joint_2');
    expect(freeJointName(['a'], 'b')).toBe('b');
  });
});
