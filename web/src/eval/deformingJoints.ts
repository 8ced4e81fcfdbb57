/**
 * The deforming joints of a production game rig (docs/EVALUATION.md, game rigs):
 * the joints that carry skin weight, plus the ancestors needed to keep them one connected tree.
 * Game rigs carry IK targets, a root at the origin and end sites that no vertex follows; scoring a
 * predicted skeleton against those would measure the rigger's conventions, not the shape.
 *
 * The kept set is the smallest subtree holding every weighted joint: each weighted joint and its
 * ancestors up to (and including) the lowest common ancestor of all of them, which becomes the root.
 */
import type { Skeleton, SkinInfluences } from '../base/types';

export interface JointSubset {
  skeleton: Skeleton;
  /** #kept: the original index of each kept joint (kept joints stay in their original order). */
  kept: Int32Array;
}

/** Joints whose largest weight on any vertex exceeds minWeight (#J booleans). */
export function weightedJoints(influences: SkinInfluences, jointCount: number, minWeight = 0): Uint8Array {
  const weighted = new Uint8Array(jointCount);
  for (let i = 0; i < influences.weights.length; i++) {
    if (influences.weights[i] > minWeight) weighted[influences.joints[i]] = 1;
  }
  return weighted;
}

/** The deforming subset of skeleton under influences; the whole skeleton when every joint is kept. */
export function deformingJoints(skeleton: Skeleton, influences: SkinInfluences): JointSubset {
  const n = skeleton.parents.length;
  const weighted = weightedJoints(influences, n);
  const seeds = [...weighted.keys()].filter((j) => weighted[j]);
  if (seeds.length === 0) throw new Error('deformingJoints: no joint carries weight');

  const ancestors = (j: number): number[] => {
    const path: number[] = [];
    for (let a = j; a >= 0; a = skeleton.parents[a]) {
      if (path.length > n) throw new Error('deformingJoints: the parents contain a cycle');
      path.push(a);
    }
    return path; // j first, the tree's root last
  };
  // The lowest common ancestor: the deepest joint on every seed's root path.
  let common = new Set(ancestors(seeds[0]));
  for (const s of seeds.slice(1)) {
    const path = new Set(ancestors(s));
    common = new Set([...common].filter((a) => path.has(a)));
  }
  const firstPath = ancestors(seeds[0]);
  const lca = firstPath.find((a) => common.has(a));
  if (lca === undefined) throw new Error('deformingJoints: the weighted joints lie in separate trees');

  const keep = new Uint8Array(n);
  for (const s of seeds) {
    for (let a = s; ; a = skeleton.parents[a]) {
      keep[a] = 1;
      if (a === lca) break;
    }
  }
  return subsetSkeleton(skeleton, keep, lca);
}

/** Keeps the marked joints (a connected subtree rooted at root), parents re-indexed. */
function subsetSkeleton(skeleton: Skeleton, keep: Uint8Array, root: number): JointSubset {
  const kept = Int32Array.from([...keep.keys()].filter((j) => keep[j]));
  const newIndex = new Int32Array(keep.length).fill(-1);
  kept.forEach((j, i) => { newIndex[j] = i; });
  const joints = new Float32Array(3 * kept.length);
  const parents = new Int32Array(kept.length);
  kept.forEach((j, i) => {
    joints.set(skeleton.joints.subarray(3 * j, 3 * j + 3), 3 * i);
    parents[i] = j === root ? -1 : newIndex[skeleton.parents[j]];
  });
  return {
    skeleton: { joints, parents, names: [...kept].map((j) => skeleton.names[j]), root: newIndex[root] },
    kept,
  };
}
