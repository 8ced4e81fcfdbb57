/**
 * Leaf bones as segments. A joint's weights are those of the bone starting at it, and a leaf's bone
 * has no end in a glTF (a Blender bone's tail is not stored), so it is a point. A tailed skeleton
 * adds a virtual end joint after a leaf, so that the leaf's bone is the segment to it.
 * owner[i]: the joint whose weights joint i's are (itself for the skeleton's own joints).
 */
export interface TailedSkeleton {
  joints: Float32Array;
  parents: Int32Array;
  owner: Int32Array;
}

/** tails: #J x 3, a joint's tail where it has one, else its own position (the core's
 * rn_leaf_tails): each joint whose tail differs gets a virtual child there. */
export function withTails(joints: Float32Array, parents: Int32Array, tails: ArrayLike<number>): TailedSkeleton {
  const n = parents.length;
  const added: number[] = [];
  for (let j = 0; j < n; j++) {
    if ([0, 1, 2].some((c) => tails[3 * j + c] !== joints[3 * j + c])) added.push(j);
  }
  const out = new Float32Array(3 * (n + added.length));
  out.set(joints.subarray(0, 3 * n));
  const owner = new Int32Array(n + added.length);
  for (let j = 0; j < n; j++) owner[j] = j;
  added.forEach((j, i) => {
    for (let c = 0; c < 3; c++) out[3 * (n + i) + c] = tails[3 * j + c]!;
    owner[n + i] = j;
  });
  return { joints: out, parents: Int32Array.from([...parents, ...added]), owner };
}

/** A tail after every leaf (a joint with no child, not the root) at leaf + factor x (leaf - parent),
 * along its parent's direction, by the rig alone; a leaf at its parent's place gets none.
 * only: when given, just the leaves it marks get a tail. */
export function withLeafTails(joints: Float32Array, parents: Int32Array, factor: number, only?: ArrayLike<number>): TailedSkeleton {
  const n = parents.length;
  const hasChild = new Uint8Array(n);
  for (let j = 0; j < n; j++) if (parents[j]! >= 0) hasChild[parents[j]!] = 1;
  const tails = Float32Array.from(joints.subarray(0, 3 * n));
  for (let j = 0; j < n; j++) {
    const p = parents[j]!;
    if (hasChild[j] || p < 0 || (only && !only[j])) continue;
    for (let c = 0; c < 3; c++) tails[3 * j + c] = joints[3 * j + c]! + factor * (joints[3 * j + c]! - joints[3 * p + c]!);
  }
  return withTails(joints, parents, tails);
}
