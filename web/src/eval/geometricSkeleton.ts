/**
 * Skeleton baseline (c), no networks: what the pipeline's clustering and tree building give when
 * the joint network is replaced by plain geometry.
 *
 * 1. Repair and normalise the mesh as the pipeline does (longest side 1), simplified to the
 *    networks' vertex budget when larger (rn_simplify).
 * 2. Push every vertex inward along its outward normal's opposite by half its thickness
 *    (rn_vertex_thickness, the joint network's surface input): a point near the medial axis (the
 *    local shape diameter's midpoint). Vertices whose ray hits nothing (open surfaces) are left out.
 * 3. Cluster those points with the core's mean-shift (unit weights, RigNet's step and iteration
 *    count, symmetric about x = 0 like the pipeline).
 * 4. Root: the joint nearest the mesh centroid; bones: the minimum spanning tree of the joints on
 *    Euclidean distance (rn_minimum_spanning_tree, no symmetry).
 */
import type { Skeleton, TriangleMesh } from '../base/types';
import type { RignetCore } from '../core/rignetCore';

export interface GeometricSkeletonOptions {
  /** Mean-shift bandwidth in the normalised frame. */
  bandwidth?: number;
  /** Density share below which a mode is dropped (see mean_shift.cpp). */
  threshold?: number;
  /** Simplify larger meshes to this many vertices first (the networks' budget). */
  vertexBudget?: number;
}

/** Bandwidth and threshold chosen on 40 training models (train.txt, never val): near the reference
 * joint count there (predicted / reference 1.2), the best IoU of the few settings tried. */
export const GEOMETRIC_SKELETON_DEFAULTS: Required<GeometricSkeletonOptions> = {
  bandwidth: 0.05,
  threshold: 1e-4,
  vertexBudget: 3000,
};

/** Thickness cap above any distance inside the normalised mesh (longest side 1): no ray is cut short. */
const NO_CAP = 2;

/** mesh in input units -> a skeleton in input units. Throws (RigError) when no point is found. */
export function geometricSkeleton(core: RignetCore, mesh: TriangleMesh, options: GeometricSkeletonOptions = {}): Skeleton {
  const o = { ...GEOMETRIC_SKELETON_DEFAULTS, ...options };
  const repaired = core.repairMesh(mesh.positions, mesh.faces, 1e-6);
  const transform = core.normalization(repaired.positions);
  let positions = core.applyNormalization(repaired.positions, transform);
  let faces = repaired.faces;
  if (positions.length / 3 > o.vertexBudget) ({ positions, faces } = core.simplify(positions, faces, o.vertexBudget));

  const { normals, thickness } = core.vertexThickness(positions, faces, NO_CAP);
  const medial: number[] = [];
  for (let v = 0; v < thickness.length; v++) {
    if (!(thickness[v] > 0)) continue;
    for (let c = 0; c < 3; c++) medial.push(positions[3 * v + c] - (thickness[v] / 2) * normals[3 * v + c]);
  }
  if (medial.length === 0) throw new Error('geometricSkeleton: no inward ray hit the surface (open mesh)');

  const points = new Float32Array(medial);
  const { joints } = core.meanShift(points, new Float32Array(points.length / 3).fill(1), {
    bandwidth: o.bandwidth, densityThreshold: o.threshold, symmetric: true,
  });
  const nJ = joints.length / 3;
  if (nJ === 0) throw new Error('geometricSkeleton: mean-shift found no mode');

  const root = nearestTo(joints, centroid(positions));
  const cost = new Float32Array(nJ * nJ);
  for (let i = 0; i < nJ; i++) {
    for (let j = 0; j < nJ; j++) {
      cost[i * nJ + j] = Math.hypot(joints[3 * i] - joints[3 * j], joints[3 * i + 1] - joints[3 * j + 1], joints[3 * i + 2] - joints[3 * j + 2]);
    }
  }
  const parents = nJ === 1 ? Int32Array.of(-1) : core.minimumSpanningTree(cost, nJ, root);
  return {
    joints: core.applyDenormalization(joints, transform),
    parents,
    root,
    names: Array.from({ length: nJ }, (_, j) => `joint_${j}`),
  };
}

function centroid(positions: Float32Array): [number, number, number] {
  const s = [0, 0, 0];
  for (let i = 0; i < positions.length; i++) s[i % 3] += positions[i];
  const n = positions.length / 3;
  return [s[0] / n, s[1] / n, s[2] / n];
}

function nearestTo(points: Float32Array, p: [number, number, number]): number {
  let best = 0, bestDistance = Infinity;
  for (let i = 0; i < points.length / 3; i++) {
    const d = Math.hypot(points[3 * i] - p[0], points[3 * i + 1] - p[1], points[3 * i + 2] - p[2]);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  }
  return best;
}
