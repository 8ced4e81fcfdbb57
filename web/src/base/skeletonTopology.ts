/**
 * Tree queries on a Skeleton: children, the undirected tree (a
 * predicted root may sit anywhere, so limbs are found between extremities, not below the root),
 * paths, the meeting point of three joints, and which joints are "ends" (bone tips).
 */
import type { Skeleton, SkinInfluences } from './types.ts';

export type Point3 = [number, number, number];

export function position(s: Skeleton, j: number): Point3 {
  return [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
}

export function distance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
}

/** children[j]: the joints whose parent is j, in index order. */
export function childLists(parents: Int32Array): number[][] {
  const children: number[][] = Array.from({ length: parents.length }, () => []);
  parents.forEach((p, j) => p >= 0 && children[p]!.push(j));
  return children;
}

/** Neighbours of each joint in the undirected tree (parent and children). */
export function neighbourLists(parents: Int32Array): number[][] {
  const out = childLists(parents);
  parents.forEach((p, j) => p >= 0 && out[j]!.push(p));
  return out;
}

/** The joints from a to b along the tree, both included. */
export function treePath(parents: Int32Array, a: number, b: number): number[] {
  const up = (j: number) => {
    const path: number[] = [];
    for (let k = j; k >= 0; k = parents[k]!) path.push(k);
    return path;
  };
  const fromA = up(a);
  const fromB = up(b);
  const onB = new Set(fromB);
  const meet = fromA.find((k) => onB.has(k));
  if (meet === undefined) throw new Error(`skeletonTopology: joints ${a} and ${b} are in separate trees`);
  return [...fromA.slice(0, fromA.indexOf(meet) + 1), ...fromB.slice(0, fromB.indexOf(meet)).reverse()];
}

/** The one joint on all three paths between a, b and c (where their branches meet). */
export function meetingJoint(parents: Int32Array, a: number, b: number, c: number): number {
  const ab = new Set(treePath(parents, a, b));
  const ac = new Set(treePath(parents, a, c));
  const bc = treePath(parents, b, c);
  return bc.find((k) => ab.has(k) && ac.has(k))!;
}

/** Joints with one neighbour: the extremities of the undirected tree (a root with one child too). */
export function treeLeaves(parents: Int32Array): number[] {
  const n = neighbourLists(parents);
  return [...n.keys()].filter((j) => n[j]!.length <= 1);
}

/** #J flags: 1 where some vertex follows the joint with weight > minWeight. */
export function weightedFlags(influences: SkinInfluences, jointCount: number, minWeight = 1e-4): Uint8Array {
  const out = new Uint8Array(jointCount);
  for (let i = 0; i < influences.weights.length; i++) if (influences.weights[i]! > minWeight) out[influences.joints[i]!] = 1;
  return out;
}

/**
 * #J flags: 1 for an end, a leaf (of the directed tree) that no vertex follows: the tip of the bone
 * above it, with no body part of its own (RigNet's leaves, glTF "_end" nodes, BVH end sites).
 */
export function endFlags(parents: Int32Array, weighted: Uint8Array | null): Uint8Array {
  const children = childLists(parents);
  const out = new Uint8Array(parents.length);
  for (let j = 0; j < parents.length; j++) if (children[j]!.length === 0 && parents[j]! >= 0 && weighted && !weighted[j]) out[j] = 1;
  return out;
}

/** Joints of the subtree below j (j first, depth first). */
export function subtree(children: number[][], j: number): number[] {
  const out: number[] = [];
  const stack = [j];
  while (stack.length) {
    const k = stack.pop()!;
    out.push(k);
    for (let c = children[k]!.length - 1; c >= 0; c--) stack.push(children[k]![c]!);
  }
  return out;
}

/** Bounding box of the joints: [min, max]. */
export function jointBounds(s: Skeleton): [Point3, Point3] {
  const min: Point3 = [Infinity, Infinity, Infinity];
  const max: Point3 = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < s.joints.length; i++) {
    min[i % 3] = Math.min(min[i % 3]!, s.joints[i]!);
    max[i % 3] = Math.max(max[i % 3]!, s.joints[i]!);
  }
  return [min, max];
}
