/**
 * Skeleton edits that keep the skinning consistent, on a whole RigResult (skeleton, weights and
 * the mesh they belong to). The convention throughout: a vertex weighted to joint j follows j's
 * transform, which turns about j and carries j's subtree; so j's weights cover the bones that start
 * at j. An edit that changes which joint starts a bone moves those weights with it:
 *  - insertJoint splits the bone p -> c at a point q: of p's weight on a vertex, the part beyond q
 *    (by the vertex's position along the bone, blended over a short band) goes to q;
 *  - removeJoint hands its weights to its parent (to its first child when it is the root);
 *  - mergeJoints folds one joint into another: its children and its weights go to the other;
 *  - reattachJoint hangs a joint from another parent, the weights of its old bone going along;
 *  - reroot turns the bones on the path to the new root around: the weights on each such bone move
 *    to the joint that now starts it.
 * The input is never changed. New joints are appended, so existing joint indices stay valid
 * (except after removeJoint, which shifts later joints down by one).
 */
import { addJoint, deleteJoint, mergeSkeletonJoints, setParent, setRoot } from '../base/skeletonEdits.ts';
import { childLists, type Point3 } from '../base/skeletonTopology.ts';
import type { RigResult, SkinInfluences } from '../base/types.ts';

/** Most influences a vertex keeps after an edit (two glTF sets). */
const MAX_K = 8;
/** Half-width of the blend across an inserted joint, as a fraction of the split bone. */
const SPLIT_BAND = 0.15;

type Influence = [joint: number, weight: number];

/** Rewrites each vertex's influences through `edit`; merges repeats, sorts, caps, renormalises. */
export function editInfluences(inf: SkinInfluences, edit: (v: number, list: Influence[]) => Influence[]): SkinInfluences {
  const vertexCount = inf.weights.length / inf.k;
  const lists: Influence[][] = new Array(vertexCount);
  let k = 1;
  for (let v = 0; v < vertexCount; v++) {
    const list: Influence[] = [];
    for (let s = 0; s < inf.k; s++) {
      const w = inf.weights[v * inf.k + s]!;
      if (w > 0) list.push([inf.joints[v * inf.k + s]!, w]);
    }
    const merged = new Map<number, number>();
    for (const [j, w] of edit(v, list)) if (w > 0) merged.set(j, (merged.get(j) ?? 0) + w);
    const out = [...merged].sort((a, b) => b[1] - a[1] || a[0] - b[0]).slice(0, MAX_K);
    lists[v] = out;
    k = Math.max(k, out.length);
  }
  const joints = new Uint16Array(vertexCount * k);
  const weights = new Float32Array(vertexCount * k);
  lists.forEach((list, v) => {
    const sum = list.reduce((s, [, w]) => s + w, 0);
    list.forEach(([j, w], s) => {
      joints[v * k + s] = j;
      weights[v * k + s] = w / sum;
    });
  });
  return { k, joints, weights };
}

/** Parameter of x's projection on the segment a -> b (0 at a, 1 at b), unclamped. */
function along(x: ArrayLike<number>, xo: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  let dot = 0;
  let len2 = 0;
  for (let c = 0; c < 3; c++) {
    const d = b[bo + c]! - a[ao + c]!;
    dot += (x[xo + c]! - a[ao + c]!) * d;
    len2 += d * d;
  }
  return len2 > 0 ? dot / len2 : 0;
}

function segmentDistance2(x: ArrayLike<number>, xo: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  const t = Math.min(1, Math.max(0, along(x, xo, a, ao, b, bo)));
  let d2 = 0;
  for (let c = 0; c < 3; c++) d2 += (x[xo + c]! - (a[ao + c]! + t * (b[bo + c]! - a[ao + c]!))) ** 2;
  return d2;
}

/** Whether vertex v lies nearer the bone owner -> end than every bone owner -> c of `others`. */
function onBone(rig: RigResult, v: number, owner: number, end: number, others: number[]): boolean {
  const P = rig.mesh.positions, J = rig.skeleton.joints;
  const own = segmentDistance2(P, 3 * v, J, 3 * owner, J, 3 * end);
  return !others.some((c) => segmentDistance2(P, 3 * v, J, 3 * owner, J, 3 * c) < own);
}

function smoothstep(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

/** Puts a new joint at `at` on the bone from `child`'s parent to `child`, taking the weights beyond it. */
export function insertJoint(rig: RigResult, child: number, at: Point3, name: string): { rig: RigResult; joint: number } {
  const s = rig.skeleton;
  const parent = s.parents[child]!;
  if (parent < 0) throw new Error(`insertJoint: ${s.names[child]} is the root; there is no bone above it`);
  const { skeleton, joint: n } = addJoint(s, at, parent, name);
  skeleton.parents[child] = n;

  const t = along(at, 0, s.joints, 3 * parent, s.joints, 3 * child);
  const positions = rig.mesh.positions;
  const influences = editInfluences(rig.influences, (v, list) =>
    list.flatMap(([j, w]): Influence[] => {
      if (j !== parent) return [[j, w]];
      const u = along(positions, 3 * v, s.joints, 3 * parent, s.joints, 3 * child);
      const moved = w * smoothstep(t - SPLIT_BAND, t + SPLIT_BAND, u);
      return [[parent, w - moved], [n, moved]];
    }),
  );
  return { rig: { ...rig, skeleton, influences }, joint: n };
}

/** Removes joint j: its children hang from its parent, its weights go to its parent (the root's to its first child). */
export function removeJoint(rig: RigResult, j: number): RigResult {
  return removeJoints(rig, [j]);
}

/**
 * Removes joints one after another (each index as the removals before it left the skeleton),
 * weights handed on as removeJoint does, in one pass over the vertices.
 */
export function removeJoints(rig: RigResult, sequence: number[]): RigResult {
  let skeleton = rig.skeleton;
  // where[k]: the current index of original joint k's weights.
  const where = Int32Array.from(skeleton.parents.keys());
  for (const j of sequence) {
    const heir = skeleton.parents[j]! >= 0 ? skeleton.parents[j]! : childLists(skeleton.parents)[j]![0];
    if (heir === undefined) throw new Error('removeJoint: cannot remove the only joint');
    const renumber = (k: number) => (k === j ? heir - (heir > j ? 1 : 0) : k - (k > j ? 1 : 0));
    for (let k = 0; k < where.length; k++) where[k] = renumber(where[k]!);
    skeleton = deleteJoint(skeleton, j);
  }
  const influences = editInfluences(rig.influences, (_, list) => list.map(([k, w]) => [where[k]!, w]));
  return { ...rig, skeleton, influences };
}

/**
 * Folds joint `b` into joint `a`, which moves to `at`: b's children hang from a, b's weights go to a,
 * b is removed (so indices above b shift down by one). For twin joints that are one joint (mirrored
 * halves of a spine): their bones already leave from nearly the same place.
 */
export function mergeJoints(rig: RigResult, a: number, b: number, at: Point3): RigResult {
  const skeleton = mergeSkeletonJoints(rig.skeleton, a, b, at);
  const heir = a - (a > b ? 1 : 0);
  const renumber = (k: number) => (k === b ? heir : k - (k > b ? 1 : 0));
  const influences = editInfluences(rig.influences, (_, list) => list.map(([k, w]) => [renumber(k), w]));
  return { ...rig, skeleton, influences };
}

/**
 * Hangs `child` from `parent` and moves the bone with it: of the old parent's weight, the part on
 * vertices nearer the old bone (old parent -> child) than to its other bones goes to `parent`, the
 * joint that now starts the bone to `child` (a head chain taken off a shoulder and hung from the chest).
 */
export function reattachJoint(rig: RigResult, child: number, parent: number): RigResult {
  const s = rig.skeleton;
  const old = s.parents[child]!;
  const skeleton = setParent(s, child, parent);
  if (old < 0) return { ...rig, skeleton };
  const others = childLists(s.parents)[old]!.filter((c) => c !== child);
  const influences = editInfluences(rig.influences, (v, list) =>
    list.map(([k, w]): Influence => (k === old && onBone(rig, v, old, child, others) ? [parent, w] : [k, w])),
  );
  return { ...rig, skeleton, influences };
}

/** Hangs `child` from `parent` (a bone tip re-attached); weights stay where they are. */
export function reparentJoint(rig: RigResult, child: number, parent: number): RigResult {
  return { ...rig, skeleton: setParent(rig.skeleton, child, parent) };
}

/** Makes j the root, moving the weights of each turned-around bone to the joint that now starts it. */
export function reroot(rig: RigResult, j: number): RigResult {
  const s = rig.skeleton;
  if (s.root === j) return rig;
  const children = childLists(s.parents);
  // path[i + 1] was the parent of path[i]; afterwards path[i] is the parent of path[i + 1].
  const path: number[] = [];
  for (let k = j; k >= 0; k = s.parents[k]!) path.push(k);
  const heirOf = new Map<number, number>(); // old owner of a turned bone -> its new owner
  for (let i = 0; i + 1 < path.length; i++) heirOf.set(path[i + 1]!, path[i]!);
  const influences = editInfluences(rig.influences, (v, list) =>
    list.map(([k, w]): Influence => {
      const heir = heirOf.get(k);
      // k's weight on this vertex belongs to the turned bone k -> heir unless another of k's bones is nearer.
      return heir !== undefined && onBone(rig, v, k, heir, children[k]!.filter((c) => c !== heir)) ? [heir, w] : [k, w];
    }),
  );
  return { ...rig, skeleton: setRoot(s, j), influences };
}
