/**
 * Leaf bones as segments. A joint's weights are those of the bone starting at it, and a leaf's bone
 * has no end in a glTF (a Blender bone's tail is not stored), so it is a point. withLeafTails adds a
 * virtual end joint after every leaf (a joint with no child, not the root) at
 * leaf + factor x (leaf - parent), along its parent's direction; a leaf at its parent's place gets
 * none. owner[i]: the joint whose weights joint i's are (itself for the skeleton's own joints).
 * only: when given, just the leaves it marks get a tail.
 */
export interface TailedSkeleton {
  joints: Float32Array;
  parents: Int32Array;
  owner: Int32Array;
}

export function withLeafTails(joints: Float32Array, parents: Int32Array, factor: number, only?: ArrayLike<number>): TailedSkeleton {
  const n = parents.length;
  const hasChild = new Uint8Array(n);
  for (let j = 0; j < n; j++) if (parents[j]! >= 0) hasChild[parents[j]!] = 1;
  const tails: number[] = [], tailParents: number[] = [];
  for (let j = 0; j < n; j++) {
    const p = parents[j]!;
    if (hasChild[j] || p < 0 || (only && !only[j])) continue;
    const d = [0, 1, 2].map((c) => joints[3 * j + c]! - joints[3 * p + c]!);
    if (Math.hypot(d[0]!, d[1]!, d[2]!) === 0) continue;
    tails.push(...d.map((x, c) => joints[3 * j + c]! + factor * x));
    tailParents.push(j);
  }
  const owner = new Int32Array(n + tailParents.length);
  for (let j = 0; j < n; j++) owner[j] = j;
  tailParents.forEach((j, i) => { owner[n + i] = j; });
  return {
    joints: Float32Array.from([...joints, ...tails]),
    parents: Int32Array.from([...parents, ...tailParents]),
    owner,
  };
}
