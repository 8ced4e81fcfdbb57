/**
 * findWeightProblems: the vertices whose skinning weights look wrong, for the "problems" view.
 *
 * A weight on joint j moves a vertex with j's frame, which turns about j and carries the bones
 * from j to its children; so a vertex belongs near those bones ("j's bones": the segments j ->
 * child, or the point j at a leaf). Three kinds of trouble are flagged:
 * - unweighted: the weights sum to (almost) nothing, the vertex will not follow any bone;
 * - spread: more than 4 joints carry a real share (>= 5%) and they lie far apart (more than 30%
 *   of the model's radius): the vertex is smeared across the body, and glTF keeps only 4 anyway;
 * - far: the dominant joint's bones are far from the vertex (over 20% of the radius) and much
 *   farther (3x) than the nearest bone: e.g. a hand vertex that follows the hips.
 * Positions and joints are in the same frame (world units); thresholds scale with the model.
 */
import type { Skeleton, SkinInfluences } from '../base/types.ts';

export const PROBLEM_UNWEIGHTED = 1;
export const PROBLEM_SPREAD = 2;
export const PROBLEM_FAR = 4;

export interface WeightProblems {
  /** #V bit sets of PROBLEM_* (0: fine). */
  flags: Uint8Array;
  unweighted: number;
  spread: number;
  far: number;
  /** Vertices with at least one problem. */
  total: number;
}

const SIGNIFICANT_WEIGHT = 0.05;
const MAX_SIGNIFICANT_JOINTS = 4;
const SPREAD_DISTANCE = 0.3;
const FAR_DISTANCE = 0.2;
const FAR_RATIO = 3;

/** positions #V x 3; influences #V x k; the skeleton the weights refer to. */
export function findWeightProblems(positions: Float32Array, influences: SkinInfluences, skeleton: Skeleton): WeightProblems {
  const vertexCount = positions.length / 3;
  const { k } = influences;
  const radius = boundingRadius(positions);
  const segments = jointSegments(skeleton);
  const jointTotal = skeleton.parents.length;
  const boneDistance = new Float64Array(jointTotal);
  const flags = new Uint8Array(vertexCount);
  const counts = { unweighted: 0, spread: 0, far: 0, total: 0 };
  // One list for every vertex (emptied each time): 100K vertices make no 100K small arrays.
  const significant: number[] = [];

  for (let v = 0; v < vertexCount; v++) {
    const x = positions[3 * v]!, y = positions[3 * v + 1]!, z = positions[3 * v + 2]!;
    let sum = 0;
    let dominant = -1;
    let dominantWeight = 0;
    significant.length = 0;
    for (let s = 0; s < k; s++) {
      const w = influences.weights[v * k + s]!;
      const j = influences.joints[v * k + s]!;
      if (!(w > 0)) continue;
      sum += w;
      if (w > dominantWeight) [dominant, dominantWeight] = [j, w];
      if (w >= SIGNIFICANT_WEIGHT && !significant.includes(j)) significant.push(j);
    }
    let flag = 0;
    if (sum < 1e-4 || dominant < 0) flag |= PROBLEM_UNWEIGHTED;
    else {
      if (significant.length > MAX_SIGNIFICANT_JOINTS && spanOf(skeleton.joints, significant) > SPREAD_DISTANCE * radius) flag |= PROBLEM_SPREAD;
      let nearest = Infinity;
      for (let j = 0; j < jointTotal; j++) {
        boneDistance[j] = distanceToSegments(segments[j]!, skeleton.joints, j, x, y, z);
        nearest = Math.min(nearest, boneDistance[j]!);
      }
      const own = boneDistance[dominant]!;
      if (own > FAR_DISTANCE * radius && own > FAR_RATIO * nearest) flag |= PROBLEM_FAR;
    }
    flags[v] = flag;
    if (flag & PROBLEM_UNWEIGHTED) counts.unweighted++;
    if (flag & PROBLEM_SPREAD) counts.spread++;
    if (flag & PROBLEM_FAR) counts.far++;
    if (flag) counts.total++;
  }
  return { flags, ...counts };
}

/** For each joint, the joints its bones end at (its children); empty at a leaf. */
function jointSegments(skeleton: Skeleton): number[][] {
  const ends: number[][] = Array.from(skeleton.parents, () => []);
  skeleton.parents.forEach((p, c) => p >= 0 && ends[p]!.push(c));
  return ends;
}

/** Distance from (x, y, z) to joint j's bones (segments j -> each end), or to j at a leaf. */
function distanceToSegments(ends: number[], joints: Float32Array, j: number, x: number, y: number, z: number): number {
  const ax = joints[3 * j]!, ay = joints[3 * j + 1]!, az = joints[3 * j + 2]!;
  if (ends.length === 0) return Math.hypot(x - ax, y - ay, z - az);
  let best = Infinity;
  for (const e of ends) {
    const bx = joints[3 * e]! - ax, by = joints[3 * e + 1]! - ay, bz = joints[3 * e + 2]! - az;
    const px = x - ax, py = y - ay, pz = z - az;
    const length2 = bx * bx + by * by + bz * bz;
    const t = length2 > 0 ? Math.min(1, Math.max(0, (px * bx + py * by + pz * bz) / length2)) : 0;
    best = Math.min(best, Math.hypot(px - t * bx, py - t * by, pz - t * bz));
  }
  return best;
}

/** Largest distance between two of the given joints. */
function spanOf(joints: Float32Array, list: number[]): number {
  let span = 0;
  for (let a = 0; a < list.length; a++) {
    for (let b = a + 1; b < list.length; b++) {
      const i = 3 * list[a]!, j = 3 * list[b]!;
      span = Math.max(span, Math.hypot(joints[i]! - joints[j]!, joints[i + 1]! - joints[j + 1]!, joints[i + 2]! - joints[j + 2]!));
    }
  }
  return span;
}

/** Half the diagonal of the axis-aligned bounding box (1 for an empty or flat-zero input). */
export function boundingRadius(positions: Float32Array): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let c = 0; c < 3; c++) {
      min[c] = Math.min(min[c]!, positions[i + c]!);
      max[c] = Math.max(max[c]!, positions[i + c]!);
    }
  }
  const r = Math.hypot(max[0]! - min[0]!, max[1]! - min[1]!, max[2]! - min[2]!) / 2;
  return r > 0 && Number.isFinite(r) ? r : 1;
}
