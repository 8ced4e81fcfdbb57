/**
 * What the structural checks measure once per rig, with the core doing the geometry: each
 * joint's offset from the centre of the mesh's cross-section and the local half-width there
 * (rn_medial_offset), the fraction of each bone outside the
 * surface and how far outside it gets (rn_inside, rn_closest_points), and how mirror-symmetric about x the mesh is
 * (rn_mirror_symmetry_errors). Everything is in the networks' frame (longest side 1, feet at
 * y = 0, centred on x and z), so the thresholds hold for any input scale.
 */
import { median } from '../base/median.ts';
import { childLists, position, type Point3 } from '../base/skeletonTopology.ts';
import type { Skeleton, TriangleMesh } from '../base/types.ts';
import type { RignetCore } from '../core/rignetCore.ts';
import { lerp, length, sub } from './segmentGeometry.ts';

/** Rays per joint for the cross-sections (8 antipodal pairs). */
const MEDIAL_RAYS = 16;
/** Joints closer than this x the smaller radius are one place (structureInputs.site). */
const COINCIDENT = 0.2;
/** Points per bone tested for being outside the surface, evenly spaced, ends excluded. */
const OUTSIDE_SAMPLES = 10;
/** Points per segment for the outside fraction of other segments (rn_segment_outside_fraction). */
const SEGMENT_SAMPLES = 10;

export interface StructureInputs {
  mesh: TriangleMesh;
  skeleton: Skeleton;
  children: number[][];
  /** Joint j's position. */
  at: (j: number) => Point3;
  /** #J: the cross-section's half-width at each joint; where it is unknown (a joint outside the
   * mesh, no ray pair hit) the median of the known ones. */
  radius: Float32Array;
  /** #J: offset from the cross-section's centre / half-width (0 centred, ~1 on the surface,
   * Infinity outside the mesh, NaN unknown). */
  jointOffset: Float32Array;
  /** #J, indexed by a bone's child joint: the fraction of the bone outside the surface (0 for the root). */
  boneOutside: Float32Array;
  /** #J, indexed by a bone's child joint: how far the bone gets from the surface outside it, over
   * its radius (the mean of its ends'); 0 when it stays inside. A bone through the small gap
   * between two pieces of a model stays near 0; one across the space between two legs does not. */
  boneOutsideDepth: Float32Array;
  /** #J: for a joint outside the surface, its distance from it over the typical radius; else 0. */
  jointOutsideDepth: Float32Array;
  /** #J: one joint's index per place: joints closer than COINCIDENT x their radius share it (an
   * artist's rig often stacks two joints at one point: a hip and its helper, an end and a twist). */
  site: Int32Array;
  /** Mean distance of the x-mirrored surface from itself / bounding-box diagonal (0: symmetric). */
  mirrorError: number;
  /** #S: the fraction outside the surface of each segment a[i] -> b[i] (the core's test). */
  outsideFraction: (a: Point3[], b: Point3[]) => Float32Array;
}

function flat(points: Point3[]): Float32Array {
  const out = new Float32Array(points.length * 3);
  points.forEach((p, i) => out.set(p, 3 * i));
  return out;
}

/** mesh and skeleton in the networks' frame. */
export function measureStructure(core: RignetCore, mesh: TriangleMesh, skeleton: Skeleton): StructureInputs {
  const { positions, faces } = mesh;
  const nJ = skeleton.parents.length;
  const at = (j: number) => position(skeleton, j);
  const outsideFraction = (a: Point3[], b: Point3[]) =>
    a.length ? core.segmentOutsideFraction(positions, faces, flat(a), flat(b), SEGMENT_SAMPLES) : new Float32Array(0);
  const surfaceDistance = (points: Float32Array) => core.closestPoints(positions, faces, points).dist;

  const joints = core.medialOffset(positions, faces, skeleton.joints, skeleton.parents, MEDIAL_RAYS);
  const known = Array.from(joints.radius).filter((r) => Number.isFinite(r) && r > 0);
  const fallback = known.length ? median(known) : 0.05;
  const radius = joints.radius.map((r) => (Number.isFinite(r) && r > 0 ? r : fallback));

  const bones: number[] = [];
  for (let j = 0; j < nJ; j++) if (skeleton.parents[j]! >= 0) bones.push(j);
  const boneOutside = new Float32Array(nJ), boneOutsideDepth = new Float32Array(nJ);
  if (bones.length) {
    const points: Point3[] = bones.flatMap((j) => Array.from({ length: OUTSIDE_SAMPLES },
      (_, k) => lerp(at(skeleton.parents[j]!), at(j), (k + 0.5) / OUTSIDE_SAMPLES)));
    const flatPoints = flat(points);
    const inside = core.inside(positions, faces, flatPoints);
    const depth = surfaceDistance(flatPoints);
    bones.forEach((j, i) => {
      const r = (radius[j]! + radius[skeleton.parents[j]!]!) / 2;
      let out = 0, deepest = 0;
      for (let k = i * OUTSIDE_SAMPLES; k < (i + 1) * OUTSIDE_SAMPLES; k++) {
        if (inside[k]) continue;
        out++;
        deepest = Math.max(deepest, depth[k]! / r);
      }
      boneOutside[j] = out / OUTSIDE_SAMPLES;
      boneOutsideDepth[j] = deepest;
    });
  }
  const jointOutsideDepth = new Float32Array(nJ);
  const outsideJoints = [...joints.offset.keys()].filter((j) => joints.offset[j] === Infinity);
  if (outsideJoints.length) {
    const d = surfaceDistance(flat(outsideJoints.map(at)));
    outsideJoints.forEach((j, i) => { jointOutsideDepth[j] = d[i]! / fallback; });
  }
  return {
    site: sitesOf(skeleton, radius), mesh, skeleton, children: childLists(skeleton.parents), at, radius, jointOffset: joints.offset,
    boneOutside, boneOutsideDepth, jointOutsideDepth, mirrorError: core.mirrorSymmetryErrors(positions, faces)[0]!, outsideFraction,
  };
}

/** Union of the joints closer to each other than COINCIDENT x the smaller radius, each labelled
 * by the smallest index in its group. */
function sitesOf(skeleton: Skeleton, radius: Float32Array): Int32Array {
  const nJ = skeleton.parents.length;
  const site = Int32Array.from({ length: nJ }, (_, j) => j);
  const find = (j: number): number => (site[j] === j ? j : (site[j] = find(site[j]!)));
  for (let i = 0; i < nJ; i++) {
    for (let j = i + 1; j < nJ; j++) {
      const d = length(sub(position(skeleton, i), position(skeleton, j)));
      if (d >= COINCIDENT * Math.min(radius[i]!, radius[j]!)) continue;
      const a = find(i), b = find(j);
      if (a !== b) site[Math.max(a, b)] = Math.min(a, b);
    }
  }
  for (let j = 0; j < nJ; j++) site[j] = find(j);
  return site;
}
