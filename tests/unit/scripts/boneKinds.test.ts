// The pure part of scripts/skin-breakdown.ts: bone kinds from names and tree, places in the tree,
// rigid shells, skeleton-size bins, the relation of two bones, and the per-bone tallies.
import { describe, expect, it } from 'vitest';
import {
  boneKinds, nameTokens, relation, rigidShellBones, sizeBin, treePlaces, withLeafTails,
} from '../../../scripts/skin-breakdown/boneKinds.ts';
import { missingMassByRelation, rankedRecall, tallies } from '../../../scripts/skin-breakdown/boneStats.ts';

describe('nameTokens', () => {
  it('splits camelCase, digits, capitals and separators', () => {
    expect(nameTokens('LeftHandIndex1')).toEqual(['left', 'hand', 'index', '1']);
    expect(nameTokens('LUpperLeg001')).toEqual(['l', 'upper', 'leg', '001']);
    expect(nameTokens('HeadTop_End')).toEqual(['head', 'top', 'end']);
    expect(nameTokens('mixamorig:RightToeBase')).toEqual(['mixamorig', 'right', 'toe', 'base']);
    expect(nameTokens('Thumb2R')).toEqual(['thumb', '2', 'r']);
  });
});

describe('boneKinds', () => {
  it('reads a humanoid rig by its names', () => {
    const names = ['Hips', 'Spine', 'Neck', 'Head', 'LeftArm', 'LeftHand', 'LeftHandIndex1', 'Tail1', 'Sword', 'BackLegR', 'Back'];
    const parents = [-1, 0, 1, 2, 1, 4, 5, 0, 5, 0, 0];
    expect(boneKinds(names, parents)).toEqual(['root', 'spine', 'spine', 'spine', 'limb', 'limb', 'finger', 'extra', 'rigid', 'limb', 'spine']);
  });

  it('matches words, not substrings', () => {
    // "Earring" is not a ring finger, "Spring" neither; "Mid" of MidFrontLeg is not "middle".
    expect(boneKinds(['Root', 'Earring', 'Spring', 'MidFrontLegL'], [-1, 0, 0, 0])).toEqual(['root', 'unnamed', 'unnamed', 'limb']);
  });

  it('takes the unnamed descendants of a hand or palm as fingers, not the hand itself', () => {
    const names = ['Root', 'PalmL', 'Bone001', 'Bone002', 'Bone003'];
    const parents = [-1, 0, 1, 2, 0];
    expect(boneKinds(names, parents)).toEqual(['root', 'limb', 'finger', 'finger', 'unnamed']);
  });

  it('falls back to the tree: the root is root, any other unnamed bone unnamed', () => {
    expect(boneKinds(['Bone', 'Bone001', 'Bone002'], [-1, 0, 1])).toEqual(['root', 'unnamed', 'unnamed']);
  });

  it('lets the geometry mark a bone rigid whatever its name', () => {
    expect(boneKinds(['Hips', 'Head', 'Mouth'], [-1, 0, 0], [0, 1, 1])).toEqual(['root', 'rigid', 'rigid']);
  });
});

describe('treePlaces', () => {
  it('tells root, chain, branch and leaf apart, and a bone without weight is a connector', () => {
    //   0 -> 1 -> 2 (leaf), 0 -> 3 -> {4, 5}
    const parents = [-1, 0, 1, 0, 3, 3];
    expect(treePlaces(parents, [1, 1, 1, 1, 1, 1])).toEqual(['root', 'chain', 'leaf', 'branch', 'leaf', 'leaf']);
    expect(treePlaces(parents, [0, 1, 1, 0, 1, 1])).toEqual(['connector', 'chain', 'leaf', 'connector', 'leaf', 'leaf']);
  });
});

describe('rigidShellBones', () => {
  // 6 vertices, 2 bones: shell 0 = vertices 0..3 (blended), shell 1 = vertices 4, 5 (all bone 1).
  const component = [0, 0, 0, 0, 1, 1];
  it('finds a bone that holds a whole separate shell', () => {
    const w = [1, 0, 1, 0, 0.5, 0.5, 1, 0, 0, 1, 0, 1];
    expect(Array.from(rigidShellBones(w, 2, component, 2))).toEqual([0, 1]);
  });

  it('leaves a bone whose influence is mostly on the blended shell', () => {
    const w = [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0, 1, 0, 1];
    expect(Array.from(rigidShellBones(w, 2, component, 2))).toEqual([0, 0]);
  });

  it('finds nothing on a one-shell mesh', () => {
    expect(Array.from(rigidShellBones([1, 0, 0, 1], 2, [0, 0], 1))).toEqual([0, 0]);
  });
});

describe('sizeBin and relation', () => {
  it('bins skeleton sizes', () => {
    expect([5, 9, 10, 19, 20, 39, 40, 70].map(sizeBin)).toEqual(['<10', '<10', '10-19', '10-19', '20-39', '20-39', '40+', '40+']);
  });

  it('names the relation of the bone that took the weight to the one that lost it', () => {
    const parents = [-1, 0, 1, 0, 3];
    expect(relation(parents, 1, 0)).toBe('parent');
    expect(relation(parents, 1, 2)).toBe('child');
    expect(relation(parents, 1, 3)).toBe('sibling');
    expect(relation(parents, 2, 0)).toBe('ancestor');
    expect(relation(parents, 0, 2)).toBe('descendant');
    expect(relation(parents, 2, 4)).toBe('other');
  });
});

describe('tallies', () => {
  // 2 vertices x 3 bones.
  const ref = [0.5, 0.5, 0, 0, 1, 0];
  const pred = [1, 0, 0, 0, 0.4, 0.6];
  it('counts influences and L1 per bone, adding up to the whole-matrix figures', () => {
    const { bones, vertices } = tallies(ref, pred, 3, [0, 1]);
    expect(Array.from(bones.tp)).toEqual([1, 1, 0]);
    expect(Array.from(bones.fn)).toEqual([0, 1, 0]);
    expect(Array.from(bones.fp)).toEqual([0, 0, 1]);
    expect(Array.from(bones.l1).map((x) => +x.toFixed(6))).toEqual([0.5, 1.1, 0.6]);
    expect(Array.from(vertices.l1).map((x) => +x.toFixed(6))).toEqual([1, 1.2]);
    expect(Array.from(vertices.ref)).toEqual([2, 1]);
  });

  it('sends the missing weight to the bones we over-weight, by relation', () => {
    const parents = [-1, 0, 1];
    const flows = missingMassByRelation(ref, pred, 3, [0, 1], parents);
    // Vertex 0: bone 1 lost 0.5 to its parent 0; vertex 1: bone 1 lost 0.6 to its child 2.
    expect(+flows[1 * 6 + 0]!.toFixed(6)).toBe(0.5);
    expect(+flows[1 * 6 + 1]!.toFixed(6)).toBe(0.6);
    expect(flows.reduce((a, b) => a + b, 0)).toBeCloseTo(1.1);
  });

  it('scores the ranking with as many bones as the reference has influences', () => {
    // Vertex 0 wants {0, 1}: our top 2 are {0, 2}; vertex 1 wants {1}: our top 1 is 2.
    const field = [0.6, 0.1, 0.3, 0, 0.4, 0.6];
    expect(rankedRecall(ref, field, 3, [0, 1])).toEqual({ hit: 1, total: 3 });
  });
});

describe('withLeafTails', () => {
  it('adds an end joint after each leaf along its parent direction, owned by the leaf', () => {
    // 0 (root) -> 1 -> 2 (leaf), 0 -> 3 (leaf), 4 coincides with its parent 1 (skipped).
    const joints = Float32Array.from([0, 0, 0, 0, 1, 0, 0, 2, 0, 1, 0, 0, 0, 1, 0]);
    const parents = Int32Array.from([-1, 0, 1, 0, 1]);
    const t = withLeafTails(joints, parents, 0.5);
    expect(Array.from(t.parents)).toEqual([-1, 0, 1, 0, 1, 2, 3]);
    expect(Array.from(t.owner)).toEqual([0, 1, 2, 3, 4, 2, 3]);
    expect(Array.from(t.joints.slice(15))).toEqual([0, 2.5, 0, 1.5, 0, 0]);
  });

  it('extends only the marked leaves when asked', () => {
    const joints = Float32Array.from([0, 0, 0, 0, 1, 0, 1, 0, 0]);
    const t = withLeafTails(joints, Int32Array.from([-1, 0, 0]), 1, [0, 0, 1]);
    expect(Array.from(t.owner)).toEqual([0, 1, 2, 2]);
    expect(Array.from(t.joints.slice(9))).toEqual([2, 0, 0]);
  });

  it('leaves a one-joint skeleton alone', () => {
    const t = withLeafTails(Float32Array.from([1, 2, 3]), Int32Array.from([-1]), 1);
    expect(Array.from(t.parents)).toEqual([-1]);
  });
});
