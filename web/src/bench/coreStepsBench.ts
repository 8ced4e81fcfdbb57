/**
 * Each core step timed on its own (median of `runs` wall times), through the same TypeScript
 * wrapper the pipeline uses, so a wasm figure includes copying in and out of wasm memory. Steps,
 * step names and inputs are those of the native benchmark (wasm/tools/rignet_core_bench.cpp) so
 * the two sets of rows line up; a few steps the native binary does not time (simplify, mean-shift,
 * spanning tree, skin features and post-processing) come after them.
 */
import { median } from '../base/median';
import type { RignetCore } from '../core/rignetCore';
import type { BenchScene } from './benchScenes';

export interface CoreStepTiming {
  step: string;
  mesh: string;
  n: number;
  joints: number;
  ms: number;
}

export function benchCoreSteps(core: RignetCore, scene: BenchScene, runs = 3): CoreStepTiming[] {
  const { positions: V, faces: F } = scene.mesh;
  const { joints: J, parents } = scene;
  const nV = V.length / 3, nJ = parents.length;
  const out: CoreStepTiming[] = [];
  const time = (step: string, run: () => unknown) => {
    const ms: number[] = [];
    for (let r = 0; r < runs; r++) {
      const t0 = performance.now();
      run();
      ms.push(performance.now() - t0);
    }
    out.push({ step, mesh: scene.name, n: nV, joints: nJ, ms: median(ms) });
  };

  time('repair_mesh', () => core.repairMesh(V, F, 1e-6));
  time('bounding_box', () => core.boundingBox(V));
  time('connected_components', () => core.connectedComponents(F, nV));
  time('normalization+apply', () => core.applyNormalization(V, core.normalization(V)));
  time('mirror_symmetry_errors', () => core.mirrorSymmetryErrors(V, F));
  time('one_ring_k10', () => core.oneRing(F, nV, 10));
  time('geodesic_neighbors_r0.06_k11', () => core.geodesicNeighbors(V, F, 0.06, 11, 1));
  const sources = Int32Array.from({ length: 40 }, (_, i) => Math.floor((i * nV) / 40));
  time('geodesic_distances_40_sources', () => core.geodesicDistances(V, F, sources));
  // One ray per vertex from the centre outwards; the vertices pulled 10% towards the centre.
  const origins = new Float32Array(3 * nV), dirs = new Float32Array(3 * nV), pulled = new Float32Array(3 * nV);
  for (let v = 0; v < nV; v++) {
    origins[3 * v + 1] = 0.5;
    dirs.set([V[3 * v], V[3 * v + 1] - 0.5 + 1e-3, V[3 * v + 2]], 3 * v);
    for (let i = 0; i < 3; i++) {
      const c = i === 1 ? 0.5 : 0;
      pulled[3 * v + i] = c + 0.9 * (V[3 * v + i] - c);
    }
  }
  time('ray_cast_#V_rays', () => core.rayCast(V, F, origins, dirs));
  time('inside_#V_points', () => core.inside(V, F, pulled));
  const a = new Float32Array(3 * nJ * nJ), b = new Float32Array(3 * nJ * nJ);
  for (let i = 0; i < nJ; i++) {
    for (let j = 0; j < nJ; j++) {
      a.set(J.subarray(3 * i, 3 * i + 3), 3 * (i * nJ + j));
      b.set(J.subarray(3 * j, 3 * j + 3), 3 * (i * nJ + j));
    }
  }
  time('segment_outside_fraction_#J^2x10', () => core.segmentOutsideFraction(V, F, a, b, 10));
  let distances: Float32Array = new Float32Array(0);
  time('volumetric_geodesic', () => { distances = core.volumetricGeodesic(V, F, J, parents); });
  time('attention_mask_14_rays', () => core.attentionMask(V, F, J, parents, 14, 0.02));
  time('local_shape_diameter_14_rays', () => core.localShapeDiameter(V, F, J, parents, 14));
  const outward = V.map((x) => x * 1.01);
  let closest = core.closestPoints(V, F, outward);
  time('closest_points_#V', () => { closest = core.closestPoints(V, F, outward); });
  const attributes = new Float32Array(5 * nV).fill(0.2);
  time('interpolate_attributes_C5', () => core.interpolateAttributes(F, attributes, 5, closest.face, closest.bary));

  // Steps the native benchmark does not time.
  time('simplify_to_3000', () => core.simplify(V, F, 3000));
  time('mean_shift_#V_points_h0.04', () => core.meanShift(pulled, new Float32Array(nV).fill(1), { bandwidth: 0.04 }));
  const cost = new Float32Array(nJ * nJ);
  for (let i = 0; i < nJ; i++) for (let j = 0; j < nJ; j++) cost[i * nJ + j] = Math.hypot(J[3 * i] - J[3 * j], J[3 * i + 1] - J[3 * j + 1], J[3 * i + 2] - J[3 * j + 2]);
  time('minimum_spanning_tree', () => core.minimumSpanningTree(cost, nJ, 0));
  time('skin_features_k5', () => core.skinFeatures(V, J, parents, distances, 5));
  const weights = new Float32Array(nV * nJ);
  for (let v = 0; v < nV; v++) {
    let best = 0;
    for (let j = 1; j < nJ; j++) if (distances[v * nJ + j] < distances[v * nJ + best]) best = j;
    weights[v * nJ + best] = 1;
  }
  time('skin_postprocess_1_smooth', () => core.skinPostprocess(F, nV, weights, nJ, 0.35, 1));
  time('top_influences_k4', () => core.topInfluences(weights, nV, nJ, 4));
  return out;
}
