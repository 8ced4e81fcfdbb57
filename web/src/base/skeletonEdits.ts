/**
 * The corrections a user makes to a skeleton, as pure functions: each takes a Skeleton and returns
 * a new one (the input is never changed), so the undo stack can keep plain snapshots. Positions
 * are in the skeleton's own frame (the mesh's world units). An edit that would break the tree
 * (a loop, a second root, no joints left) throws a SkeletonEditError whose message is for users.
 */
import type { Skeleton } from './types.ts';

export class SkeletonEditError extends Error {
  override readonly name = 'SkeletonEditError';
}

export type Point = readonly [number, number, number];

export function cloneSkeleton(s: Skeleton): Skeleton {
  return { joints: s.joints.slice(), parents: s.parents.slice(), names: [...s.names], root: s.root };
}

export function jointCount(s: Skeleton): number {
  return s.parents.length;
}

export function jointPosition(s: Skeleton, j: number): [number, number, number] {
  return [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
}

/** Joints whose parent is j, in index order. */
export function childrenOf(s: Skeleton, j: number): number[] {
  const children: number[] = [];
  s.parents.forEach((p, c) => p === j && children.push(c));
  return children;
}

/** True when `a` lies below `b` in the tree (or is b). */
export function isInSubtree(s: Skeleton, a: number, b: number): boolean {
  for (let k = a, steps = 0; k >= 0 && steps <= s.parents.length; k = s.parents[k]!, steps++) if (k === b) return true;
  return false;
}

/** A name not yet used: base, base_1, base_2, ... */
export function freeJointName(names: readonly string[], base: string): string {
  const used = new Set(names);
  let name = base;
  for (let n = 1; used.has(name); n++) name = `${base}_${n}`;
  return name;
}

export function moveJoint(s: Skeleton, j: number, to: Point): Skeleton {
  checkJoint(s, j);
  const out = cloneSkeleton(s);
  out.joints.set(to, 3 * j);
  return out;
}

/** Adds a joint at `at` below `parent`; the new joint is the last one. */
export function addJoint(s: Skeleton, at: Point, parent: number, name = 'joint'): { skeleton: Skeleton; joint: number } {
  checkJoint(s, parent);
  const n = jointCount(s);
  const joints = new Float32Array(3 * (n + 1));
  joints.set(s.joints);
  joints.set(at, 3 * n);
  const parents = new Int32Array(n + 1);
  parents.set(s.parents);
  parents[n] = parent;
  const names = [...s.names, freeJointName(s.names, name)];
  return { skeleton: { joints, parents, names, root: s.root }, joint: n };
}

/** Puts a new joint halfway along the bone from j's parent to j, between the two. */
export function splitBone(s: Skeleton, j: number): { skeleton: Skeleton; joint: number } {
  checkJoint(s, j);
  const p = s.parents[j]!;
  if (p < 0) throw new SkeletonEditError('The root has no bone above it to split: select another joint.');
  const [a, b] = [jointPosition(s, p), jointPosition(s, j)];
  const mid: Point = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
  const added = addJoint(s, mid, p, `${s.names[j]}_mid`);
  added.skeleton.parents[j] = added.joint;
  return added;
}

/**
 * Removes joint j. Its children move up to j's parent; when j is the root its first child becomes
 * the root and takes the other children. Joints after j shift down by one index.
 */
export function deleteJoint(s: Skeleton, j: number): Skeleton {
  checkJoint(s, j);
  const n = jointCount(s);
  if (n <= 1) throw new SkeletonEditError('A skeleton needs at least one joint: this is the last one.');
  const parents = s.parents.slice();
  const children = childrenOf(s, j);
  let root = s.root;
  if (j === s.root) {
    root = children[0]!;
    parents[root] = -1;
    for (const c of children.slice(1)) parents[c] = root;
  } else {
    for (const c of children) parents[c] = s.parents[j]!;
  }
  const renumber = (k: number) => (k > j ? k - 1 : k);
  const joints = new Float32Array(3 * (n - 1));
  const newParents = new Int32Array(n - 1);
  const names: string[] = [];
  for (let k = 0; k < n; k++) {
    if (k === j) continue;
    const at = renumber(k);
    joints.set(s.joints.subarray(3 * k, 3 * k + 3), 3 * at);
    newParents[at] = parents[k]! < 0 ? -1 : renumber(parents[k]!);
    names.push(s.names[k]!);
  }
  return { joints, parents: newParents, names, root: renumber(root) };
}

/** Folds joint b into joint a, which moves to `at`: b's children hang from a, b is removed (later indices shift down). */
export function mergeSkeletonJoints(s: Skeleton, a: number, b: number, at: Point): Skeleton {
  checkJoint(s, b);
  if (a === b) throw new SkeletonEditError('A joint cannot be merged with itself.');
  if (b !== s.root && isInSubtree(s, a, b)) throw new SkeletonEditError(`${s.names[a]} hangs below ${s.names[b]}: merge it the other way round.`);
  let out = moveJoint(s, a, at);
  if (out.root === b) out = setRoot(out, a);
  for (const c of childrenOf(out, b)) out = setParent(out, c, a);
  return deleteJoint(out, b);
}

/** Hangs `child` (and everything below it) from `parent`. */
export function setParent(s: Skeleton, child: number, parent: number): Skeleton {
  checkJoint(s, child);
  checkJoint(s, parent);
  if (child === parent) throw new SkeletonEditError('A joint cannot be its own parent.');
  if (child === s.root) throw new SkeletonEditError(`${s.names[child]} is the root: make another joint the root first.`);
  if (isInSubtree(s, parent, child)) {
    throw new SkeletonEditError(`${s.names[parent]} hangs below ${s.names[child]}: making it the parent would close a loop.`);
  }
  const out = cloneSkeleton(s);
  out.parents[child] = parent;
  return out;
}

/** Makes j the root: the bones on the path from the old root to j turn around. */
export function setRoot(s: Skeleton, j: number): Skeleton {
  checkJoint(s, j);
  const out = cloneSkeleton(s);
  let previous = -1;
  for (let k = j; k >= 0; ) {
    const next = s.parents[k]!;
    out.parents[k] = previous;
    previous = k;
    k = next;
  }
  out.root = j;
  return out;
}

/** Same joints (exactly), parents, names and root. */
export function sameSkeleton(a: Skeleton, b: Skeleton): boolean {
  if (a === b) return true;
  if (a.root !== b.root || a.parents.length !== b.parents.length) return false;
  for (let i = 0; i < a.parents.length; i++) if (a.parents[i] !== b.parents[i] || a.names[i] !== b.names[i]) return false;
  for (let i = 0; i < a.joints.length; i++) if (a.joints[i] !== b.joints[i]) return false;
  return true;
}

/** The joint closest to a point. */
export function nearestJoint(s: Skeleton, at: { x: number; y: number; z: number }): number {
  let best = s.root;
  let bestDistance = Infinity;
  for (let j = 0; j < s.parents.length; j++) {
    const [x, y, z] = jointPosition(s, j);
    const d = (x - at.x) ** 2 + (y - at.y) ** 2 + (z - at.z) ** 2;
    if (d < bestDistance) [best, bestDistance] = [j, d];
  }
  return best;
}

function checkJoint(s: Skeleton, j: number): void {
  if (!Number.isInteger(j) || j < 0 || j >= jointCount(s)) throw new SkeletonEditError(`There is no joint ${j}.`);
}
