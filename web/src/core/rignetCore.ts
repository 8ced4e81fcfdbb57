/**
 * TypeScript face of the geometry core (wasm/include/rignet_core.h), the same functions the
 * Python training pipeline calls natively. Each method checks array lengths, copies its inputs into
 * wasm memory, calls the C function, copies the outputs out (the heap may have grown meanwhile) and
 * frees; a non-OK status becomes a RigError naming the function and the problem.
 * Shapes: positions are flat #N x 3 Float32Arrays, faces flat #F x 3 Int32Arrays, parents Int32Array
 * with -1 at the root. Everything is in the units of the input (normalised space for RigNet's steps).
 */
import type { RignetCoreModule } from '../../../wasm/dist/rignet_core.mjs';
import { RigError, type RigStage } from '../base/rigError';

export const REPORT_FIELDS = [
  'vertices', 'faces', 'welded', 'degenerateFaces', 'duplicateFaces', 'unreferenced',
  'components', 'nonManifoldEdges', 'boundaryEdges', 'badElement',
] as const;
export type RepairReport = Record<(typeof REPORT_FIELDS)[number], number>;

export interface RepairedMesh {
  positions: Float32Array;
  faces: Int32Array;
  /** #V of the input: input vertex -> output vertex, -1 for a dropped unreferenced vertex. */
  vertexMap: Int32Array;
  report: RepairReport;
}

export interface MeanShiftOptions { bandwidth: number; step?: number; maxIters?: number; symmetric?: boolean }
/** Joints #J x 3 (densest first) and each one's share of the density. */
export interface MeanShiftModes { joints: Float32Array; density: Float32Array }

/** {s, cx, ymin, cz}: normalised p' = ((x - cx) s, (y - ymin) s, (z - cz) s). */
export type Normalization = Float32Array;

type Typed = Float32Array | Int32Array | Uint8Array;
type TypedCtor = Float32ArrayConstructor | Int32ArrayConstructor | Uint8ArrayConstructor;

/** Allocations of one call, freed together. */
class HeapFrame {
  private readonly ptrs: number[] = [];
  constructor(private readonly m: RignetCoreModule) {}
  /** Copy a typed array in; returns its address. */
  input(a: Typed): number {
    const ptr = this.alloc(a.byteLength);
    this.m.HEAPU8.set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength), ptr);
    return ptr;
  }
  alloc(bytes: number): number {
    const ptr = this.m._malloc(Math.max(bytes, 4));
    if (!ptr) throw new RigError('core', 'RN_ERR_OUT_OF_MEMORY', `rignet core: cannot allocate ${bytes} bytes`);
    this.ptrs.push(ptr);
    return ptr;
  }
  /** Copy `count` elements at ptr out into a fresh array (views are re-made: memory may have grown). */
  read<T extends Typed>(Ctor: TypedCtor, ptr: number, count: number): T {
    const bytes = this.m.HEAPU8.buffer.slice(ptr, ptr + count * Ctor.BYTES_PER_ELEMENT) as ArrayBuffer;
    return new Ctor(bytes) as T;
  }
  free(): void {
    for (const p of this.ptrs) this.m._free(p);
    this.ptrs.length = 0;
  }
}

function i32(a: ArrayLike<number>): Int32Array {
  return a instanceof Int32Array ? a : Int32Array.from(a);
}
function f32(a: ArrayLike<number>): Float32Array {
  return a instanceof Float32Array ? a : Float32Array.from(a);
}
function checkTriples(name: string, a: ArrayLike<number>, what: string): number {
  if (a.length % 3 !== 0) throw new RigError('core', 'RN_ERR_INVALID_ARGUMENT', `${name}: ${what} length ${a.length} is not a multiple of 3`);
  return a.length / 3;
}

export class RignetCore {
  constructor(private readonly m: RignetCoreModule, private readonly stage: RigStage = 'core') {}

  /** The same core reporting errors under another pipeline stage. */
  forStage(stage: RigStage): RignetCore {
    return new RignetCore(this.m, stage);
  }

  private statusError(fn: string, status: number, detail = ''): RigError {
    const name = this.m.UTF8ToString(this.m._rn_status_name(status));
    const message = this.m.UTF8ToString(this.m._rn_status_message(status));
    return new RigError(this.stage, name, `${fn}: ${message}${detail}`);
  }

  private run<T>(body: (h: HeapFrame, call: (fn: string, ...args: number[]) => void) => T): T {
    const h = new HeapFrame(this.m);
    const call = (fn: string, ...args: number[]) => {
      const f = this.m[`_${fn}` as `_rn_${string}`];
      if (!f) throw new RigError(this.stage, 'RN_ERR_INTERNAL', `${fn}: not in this build of the core`);
      const status = f(...args);
      if (status !== 0) throw this.statusError(fn, status);
    };
    try {
      return body(h, call);
    } finally {
      h.free();
    }
  }

  // ---- 1. ingest and repair ----------------------------------------------------------------

  repairMesh(positions: ArrayLike<number>, faces: ArrayLike<number>, weldTolerance = 0): RepairedMesh {
    const nV = checkTriples('repairMesh', positions, 'positions');
    const nF = checkTriples('repairMesh', faces, 'faces');
    const h = new HeapFrame(this.m);
    try {
      const pV = h.input(f32(positions)), pF = h.input(i32(faces));
      const pVo = h.alloc(nV * 12), pFo = h.alloc(nF * 12), pMap = h.alloc(nV * 4);
      const pRep = h.alloc(REPORT_FIELDS.length * 4);
      const status = this.m._rn_repair_mesh(pV, nV, pF, nF, weldTolerance, pVo, pFo, pMap, pRep);
      const rep = h.read<Int32Array>(Int32Array, pRep, REPORT_FIELDS.length);
      const report = Object.fromEntries(REPORT_FIELDS.map((k, i) => [k, rep[i]])) as RepairReport;
      if (status !== 0) {
        const what = status === 2 ? 'vertex' : 'face';  // RN_ERR_NON_FINITE names a vertex, others a face
        throw this.statusError('rn_repair_mesh', status, report.badElement >= 0 ? ` (${what} ${report.badElement})` : '');
      }
      return {
        positions: h.read(Float32Array, pVo, report.vertices * 3),
        faces: h.read(Int32Array, pFo, report.faces * 3),
        vertexMap: h.read(Int32Array, pMap, nV),
        report,
      };
    } finally {
      h.free();
    }
  }

  /** [min x, y, z, max x, y, z] */
  boundingBox(positions: ArrayLike<number>): Float32Array {
    const n = checkTriples('boundingBox', positions, 'positions');
    return this.run((h, call) => {
      const out = h.alloc(24);
      call('rn_bounding_box', h.input(f32(positions)), n, out);
      return h.read(Float32Array, out, 6);
    });
  }

  connectedComponents(faces: ArrayLike<number>, nV: number): { component: Int32Array; count: number } {
    const nF = checkTriples('connectedComponents', faces, 'faces');
    return this.run((h, call) => {
      const out = h.alloc(nV * 4), cnt = h.alloc(4);
      call('rn_connected_components', h.input(i32(faces)), nF, nV, out, cnt);
      return { component: h.read(Int32Array, out, nV), count: h.read<Int32Array>(Int32Array, cnt, 1)[0] };
    });
  }

  // ---- 2. normalisation ----------------------------------------------------------------------

  normalization(positions: ArrayLike<number>): Normalization {
    const n = checkTriples('normalization', positions, 'positions');
    return this.run((h, call) => {
      const out = h.alloc(16);
      call('rn_normalization', h.input(f32(positions)), n, out);
      return h.read(Float32Array, out, 4);
    });
  }

  applyNormalization(points: ArrayLike<number>, t: Normalization): Float32Array {
    return this.mapPoints('rn_apply_normalization', points, t);
  }

  applyDenormalization(points: ArrayLike<number>, t: Normalization): Float32Array {
    return this.mapPoints('rn_apply_denormalization', points, t);
  }

  private mapPoints(fn: string, points: ArrayLike<number>, t: Normalization): Float32Array {
    const n = checkTriples(fn, points, 'points');
    return this.run((h, call) => {
      const out = h.alloc(n * 12);
      call(fn, h.input(f32(points)), n, h.input(f32(t)), out);
      return h.read(Float32Array, out, n * 3);
    });
  }

  /** Mean mirror error about the x, y and z planes through the box centre, / diagonal. */
  mirrorSymmetryErrors(positions: ArrayLike<number>, faces: ArrayLike<number>): Float32Array {
    return this.meshCall('rn_mirror_symmetry_errors', positions, faces, (h, call, mesh) => {
      const out = h.alloc(12);
      call('rn_mirror_symmetry_errors', ...mesh, out);
      return h.read(Float32Array, out, 3);
    });
  }

  /** How the surface would rest with each axis direction as down (-x, +x, -y, +y, -z, +z): per
   * direction [contact, footprint, height, centroid] (rignet_core.h, rn_ground_contact). */
  groundContact(positions: ArrayLike<number>, faces: ArrayLike<number>, slab: number): Float32Array {
    return this.meshCall('rn_ground_contact', positions, faces, (h, call, mesh) => {
      const out = h.alloc(24 * 4);
      call('rn_ground_contact', ...mesh, slab, out);
      return h.read(Float32Array, out, 24);
    });
  }

  // ---- 3. simplification and transfer --------------------------------------------------------

  simplify(positions: ArrayLike<number>, faces: ArrayLike<number>, targetVertices: number): { positions: Float32Array; faces: Int32Array } {
    const nV = positions.length / 3, nF = faces.length / 3;
    return this.meshCall('rn_simplify', positions, faces, (h, call, mesh) => {
      const pV = h.alloc(nV * 12), pF = h.alloc(nF * 12), cnt = h.alloc(8);
      call('rn_simplify', ...mesh, targetVertices, pV, pF, cnt, cnt + 4);
      const [nv, nf] = h.read<Int32Array>(Int32Array, cnt, 2);
      return { positions: h.read(Float32Array, pV, nv * 3), faces: h.read(Int32Array, pF, nf * 3) };
    });
  }

  closestPoints(positions: ArrayLike<number>, faces: ArrayLike<number>, points: ArrayLike<number>): { face: Int32Array; bary: Float32Array; dist: Float32Array } {
    const nP = checkTriples('closestPoints', points, 'points');
    return this.meshCall('rn_closest_points', positions, faces, (h, call, mesh) => {
      const pf = h.alloc(nP * 4), pb = h.alloc(nP * 12), pd = h.alloc(nP * 4);
      call('rn_closest_points', ...mesh, h.input(f32(points)), nP, pf, pb, pd);
      return { face: h.read(Int32Array, pf, nP), bary: h.read(Float32Array, pb, nP * 3), dist: h.read(Float32Array, pd, nP) };
    });
  }

  /** attributes: #V x channels (flat) -> #P x channels at the surface points (face, bary). */
  interpolateAttributes(faces: ArrayLike<number>, attributes: Float32Array, channels: number, face: Int32Array, bary: Float32Array): Float32Array {
    const nF = checkTriples('interpolateAttributes', faces, 'faces');
    const nV = attributes.length / channels, nP = face.length;
    return this.run((h, call) => {
      const out = h.alloc(nP * channels * 4);
      call('rn_interpolate_attributes', h.input(i32(faces)), nF, h.input(attributes), nV, channels, h.input(face), h.input(bary), nP, out);
      return h.read(Float32Array, out, nP * channels);
    });
  }

  // ---- 4. neighbourhoods and geodesics -------------------------------------------------------

  /** #V x k one-ring neighbours padded with the vertex itself. */
  oneRing(faces: ArrayLike<number>, nV: number, k: number): Int32Array {
    const nF = checkTriples('oneRing', faces, 'faces');
    return this.run((h, call) => {
      const out = h.alloc(nV * k * 4);
      call('rn_one_ring', h.input(i32(faces)), nF, nV, k, out);
      return h.read(Int32Array, out, nV * k);
    });
  }

  /** #S x #V edge-path distances; unreachable: 8 + Euclidean. */
  geodesicDistances(positions: ArrayLike<number>, faces: ArrayLike<number>, sources: ArrayLike<number>): Float32Array {
    const nV = positions.length / 3, nS = sources.length;
    return this.meshCall('rn_geodesic_distances', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nS * nV * 4);
      call('rn_geodesic_distances', ...mesh, h.input(i32(sources)), nS, out);
      return h.read(Float32Array, out, nS * nV);
    });
  }

  /** #V x k: self, then up to k-1 vertices within the geodesic radius, padded with self. */
  geodesicNeighbors(positions: ArrayLike<number>, faces: ArrayLike<number>, radius = 0.06, k = 11, seed = 0): Int32Array {
    const nV = positions.length / 3;
    return this.meshCall('rn_geodesic_neighbors', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nV * k * 4);
      call('rn_geodesic_neighbors', ...mesh, radius, k, seed >>> 0, out);
      return h.read(Int32Array, out, nV * k);
    });
  }

  // ---- 5. rays and inside --------------------------------------------------------------------

  rayCast(positions: ArrayLike<number>, faces: ArrayLike<number>, origins: ArrayLike<number>, dirs: ArrayLike<number>): { t: Float32Array; face: Int32Array } {
    const nR = checkTriples('rayCast', origins, 'origins');
    return this.meshCall('rn_ray_cast', positions, faces, (h, call, mesh) => {
      const pt = h.alloc(nR * 4), pf = h.alloc(nR * 4);
      call('rn_ray_cast', ...mesh, h.input(f32(origins)), h.input(f32(dirs)), nR, pt, pf);
      return { t: h.read(Float32Array, pt, nR), face: h.read(Int32Array, pf, nR) };
    });
  }

  /** #P: 1 inside, 0 outside. */
  inside(positions: ArrayLike<number>, faces: ArrayLike<number>, points: ArrayLike<number>): Uint8Array {
    const nP = checkTriples('inside', points, 'points');
    return this.meshCall('rn_inside', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nP);
      call('rn_inside', ...mesh, h.input(f32(points)), nP, out);
      return h.read(Uint8Array, out, nP);
    });
  }

  segmentOutsideFraction(positions: ArrayLike<number>, faces: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>, samples = 10): Float32Array {
    const nS = checkTriples('segmentOutsideFraction', a, 'segment starts');
    return this.meshCall('rn_segment_outside_fraction', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nS * 4);
      call('rn_segment_outside_fraction', ...mesh, h.input(f32(a)), h.input(f32(b)), nS, samples, out);
      return h.read(Float32Array, out, nS);
    });
  }

  /** #pieces x #J each (component: #V piece ids from connectedComponents of this mesh; each piece
   * tested on its own faces): bones, 1 where the segment parents[j] -> j passes inside piece c (0
   * for the root); joints, 1 where joint j lies inside it. */
  bonesInPieces(positions: ArrayLike<number>, faces: ArrayLike<number>, component: Int32Array, pieces: number,
    joints: ArrayLike<number>, parents: ArrayLike<number>, samples = 16): { bones: Uint8Array; joints: Uint8Array } {
    const n = pieces * parents.length;
    return this.meshCall('rn_bones_in_pieces', positions, faces, (h, call, mesh) => {
      const bones = h.alloc(n), inside = h.alloc(n);
      call('rn_bones_in_pieces', ...mesh, h.input(component), pieces, h.input(f32(joints)), h.input(i32(parents)), parents.length, samples, bones, inside);
      return { bones: h.read(Uint8Array, bones, n), joints: h.read(Uint8Array, inside, n) };
    });
  }

  // ---- 6. volumetric geodesic, attention, shape diameter, medial offset ---------------------

  /** #V x #J distances from every vertex to every joint's bone. */
  volumetricGeodesic(positions: ArrayLike<number>, faces: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>): Float32Array {
    return this.vertexByJoint('rn_volumetric_geodesic', positions, faces, joints, parents);
  }

  /** Bone heat weights (Baran and Popovic; Blender's automatic weights): #V x #J, rows summing to 1. */
  boneHeat(positions: ArrayLike<number>, faces: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>): Float32Array {
    return this.vertexByJoint('rn_bone_heat', positions, faces, joints, parents);
  }

  /** #J x 3: each leaf's bone tail (a leaf inside the surface, along its parent's direction, at
   * min(surfaceFraction x the way to the surface, maxLength x its parent bone)); every other
   * joint's own position. */
  leafTails(positions: ArrayLike<number>, faces: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>,
    surfaceFraction: number, maxLength: number): Float32Array {
    const nJ = parents.length;
    return this.meshCall('rn_leaf_tails', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nJ * 12);
      call('rn_leaf_tails', ...mesh, h.input(f32(joints)), h.input(i32(parents)), nJ, surfaceFraction, maxLength, out);
      return h.read(Float32Array, out, 3 * nJ);
    });
  }

  /** A core function of (mesh, skeleton) -> #V x #J floats. */
  private vertexByJoint(name: 'rn_volumetric_geodesic' | 'rn_bone_heat', positions: ArrayLike<number>, faces: ArrayLike<number>,
    joints: ArrayLike<number>, parents: ArrayLike<number>): Float32Array {
    const nV = positions.length / 3, nJ = parents.length;
    return this.meshCall(name, positions, faces, (h, call, mesh) => {
      const out = h.alloc(nV * nJ * 4);
      call(name, ...mesh, h.input(f32(joints)), h.input(i32(parents)), nJ, out);
      return h.read(Float32Array, out, nV * nJ);
    });
  }

  attentionMask(positions: ArrayLike<number>, faces: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>, nRays = 14, radius = 0.02): Uint8Array {
    const nV = positions.length / 3, nJ = parents.length;
    return this.meshCall('rn_attention_mask', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nV);
      call('rn_attention_mask', ...mesh, h.input(f32(joints)), h.input(i32(parents)), nJ, nRays, radius, out);
      return h.read(Uint8Array, out, nV);
    });
  }

  /** #J, NaN for a joint none of whose rays hit. */
  localShapeDiameter(positions: ArrayLike<number>, faces: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>, nRays = 14): Float32Array {
    const nJ = parents.length;
    return this.meshCall('rn_local_shape_diameter', positions, faces, (h, call, mesh) => {
      const out = h.alloc(nJ * 4);
      call('rn_local_shape_diameter', ...mesh, h.input(f32(joints)), h.input(i32(parents)), nJ, nRays, out);
      return h.read(Float32Array, out, nJ);
    });
  }

  /** Per joint, its distance from the centre of the mesh's cross-section over the section's
   * half-width (0 on the centre line; +Infinity outside the surface) and that half-width (the mean
   * half-chord of nRays / 2 antipodal pairs of its fan; NaN outside); NaN, NaN where no pair hit.
   * nRays even. */
  medialOffset(positions: ArrayLike<number>, faces: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>, nRays = 16): { offset: Float32Array; radius: Float32Array } {
    const nJ = parents.length;
    return this.meshCall('rn_medial_offset', positions, faces, (h, call, mesh) => {
      const offset = h.alloc(nJ * 4), radius = h.alloc(nJ * 4);
      call('rn_medial_offset', ...mesh, h.input(f32(joints)), h.input(i32(parents)), nJ, nRays, offset, radius);
      return { offset: h.read(Float32Array, offset, nJ), radius: h.read(Float32Array, radius, nJ) };
    });
  }

  /** Outward vertex normals (#V x 3) and the thickness along -normal (#V; 0 where the ray leaves
   * the mesh), the joint network's extra inputs. */
  vertexThickness(positions: ArrayLike<number>, faces: ArrayLike<number>, maxThickness = 1): { normals: Float32Array; thickness: Float32Array } {
    const nV = positions.length / 3;
    return this.meshCall('rn_vertex_thickness', positions, faces, (h, call, mesh) => {
      const normals = h.alloc(nV * 12), thickness = h.alloc(nV * 4);
      call('rn_vertex_thickness', ...mesh, maxThickness, normals, thickness);
      return { normals: h.read(Float32Array, normals, 3 * nV), thickness: h.read(Float32Array, thickness, nV) };
    });
  }

  // ---- 7. mean shift -------------------------------------------------------------------------

  meanShift(points: ArrayLike<number>, weights: ArrayLike<number>, o: MeanShiftOptions & { densityThreshold?: number }): MeanShiftModes {
    return this.meanShiftAtThresholds(points, weights, o, [o.densityThreshold ?? 1e-5])[0]!;
  }

  /** meanShift at each density threshold, for the cost of one: the seeds converge once
   * (rn_mean_shift_thresholds); result t is exactly meanShift's at thresholds[t]. */
  meanShiftAtThresholds(points: ArrayLike<number>, weights: ArrayLike<number>, o: MeanShiftOptions, thresholds: readonly number[]): MeanShiftModes[] {
    const nP = checkTriples('meanShift', points, 'points');
    if (weights.length !== nP) throw new RigError(this.stage, 'RN_ERR_INVALID_ARGUMENT', `meanShift: ${weights.length} weights for ${nP} points`);
    const nT = thresholds.length;
    return this.run((h, call) => {
      const cap = Math.max(2 * nP, 1);
      const pm = h.alloc(nT * cap * 12), pd = h.alloc(nT * cap * 4), cnt = h.alloc(nT * 4);
      call('rn_mean_shift_thresholds', h.input(f32(points)), h.input(f32(weights)), nP, o.bandwidth, o.step ?? 0.3, o.maxIters ?? 40,
        h.input(f32(thresholds)), nT, o.symmetric === false ? 0 : 1, pm, pd, cnt);
      const counts = h.read<Int32Array>(Int32Array, cnt, nT);
      return Array.from(counts, (n, t) => ({
        joints: h.read(Float32Array, pm + t * cap * 12, n * 3),
        density: h.read(Float32Array, pd + t * cap * 4, n),
      }));
    });
  }

  // ---- 8. connectivity and skinning ----------------------------------------------------------

  /** cost: #J x #J (+Infinity forbids an edge) -> parents (-1 at root). */
  minimumSpanningTree(cost: Float32Array, nJ: number, root: number, joints?: ArrayLike<number>, symmetric = false): Int32Array {
    return this.run((h, call) => {
      const out = h.alloc(nJ * 4);
      const pJ = h.input(f32(joints ?? new Float32Array(nJ * 3)));
      call('rn_minimum_spanning_tree', h.input(cost), nJ, root, pJ, symmetric ? 1 : 0, out);
      return h.read(Int32Array, out, nJ);
    });
  }

  /** -> bones #V x k, features #V x (3 + 8k). */
  skinFeatures(positions: ArrayLike<number>, joints: ArrayLike<number>, parents: ArrayLike<number>, distances: Float32Array, k = 5): { bones: Int32Array; features: Float32Array } {
    const nV = checkTriples('skinFeatures', positions, 'positions'), nJ = parents.length;
    return this.run((h, call) => {
      const pb = h.alloc(nV * k * 4), pf = h.alloc(nV * (3 + 8 * k) * 4);
      call('rn_skin_features', h.input(f32(positions)), nV, h.input(f32(joints)), h.input(i32(parents)), nJ, h.input(distances), k, pb, pf);
      return { bones: h.read(Int32Array, pb, nV * k), features: h.read(Float32Array, pf, nV * (3 + 8 * k)) };
    });
  }

  /** weights: #V x #J dense -> post-processed #V x #J. */
  skinPostprocess(faces: ArrayLike<number>, nV: number, weights: Float32Array, nJ: number, relativeThreshold = 0.35, smoothIterations = 1): Float32Array {
    const nF = checkTriples('skinPostprocess', faces, 'faces');
    return this.run((h, call) => {
      const out = h.alloc(nV * nJ * 4);
      call('rn_skin_postprocess', h.input(i32(faces)), nF, nV, h.input(weights), nJ, relativeThreshold, smoothIterations, out);
      return h.read(Float32Array, out, nV * nJ);
    });
  }

  /** -> joints #V x k, weights #V x k (renormalised). */
  topInfluences(weights: Float32Array, nV: number, nJ: number, k = 4): { joints: Int32Array; weights: Float32Array } {
    return this.run((h, call) => {
      const pj = h.alloc(nV * k * 4), pw = h.alloc(nV * k * 4);
      call('rn_top_influences', h.input(weights), nV, nJ, k, pj, pw);
      return { joints: h.read(Int32Array, pj, nV * k), weights: h.read(Float32Array, pw, nV * k) };
    });
  }

  /**
   * Weights of the network-resolution mesh (#Vnet x #J, on netFaces) -> the k largest influences
   * of each of the nV full-resolution vertices, in one trip through the core's heap: carried to
   * every vertex at transfer's face + barycentric point (rn_interpolate_attributes; taken as they
   * are when transfer is null, the two meshes then being one), thresholded and renormalised on the
   * full mesh (rn_skin_postprocess over `faces`, no smoothing, in place), cut to k
   * (rn_top_influences). The same as those three calls one after the other, without copying the
   * #V x #J matrix out and back in twice (and without the heap holding it twice).
   */
  transferInfluences(netFaces: ArrayLike<number>, weights: Float32Array, nJ: number, transfer: { face: Int32Array; bary: Float32Array } | null,
    faces: ArrayLike<number>, nV: number, relativeThreshold: number, k: number): { joints: Int32Array; weights: Float32Array } {
    const nNetF = checkTriples('transferInfluences', netFaces, 'netFaces');
    const nF = checkTriples('transferInfluences', faces, 'faces');
    const nNet = weights.length / nJ;
    if (transfer ? transfer.face.length !== nV || transfer.bary.length !== 3 * nV : nNet !== nV) {
      throw new RigError(this.stage, 'RN_ERR_INVALID_ARGUMENT', `transferInfluences: ${nV} vertices, but ${transfer ? `${transfer.face.length} transfer points` : `weights for ${nNet}`}`);
    }
    return this.run((h, call) => {
      let full: number;
      if (transfer) {
        full = h.alloc(nV * nJ * 4);
        call('rn_interpolate_attributes', h.input(i32(netFaces)), nNetF, h.input(weights), nNet, nJ, h.input(transfer.face), h.input(transfer.bary), nV, full);
      } else full = h.input(weights);
      call('rn_skin_postprocess', h.input(i32(faces)), nF, nV, full, nJ, relativeThreshold, 0, full);
      const pj = h.alloc(nV * k * 4), pw = h.alloc(nV * k * 4);
      call('rn_top_influences', full, nV, nJ, k, pj, pw);
      return { joints: h.read(Int32Array, pj, nV * k), weights: h.read(Float32Array, pw, nV * k) };
    });
  }

  /** Copies the mesh in once and hands (V, nV, F, nF) pointers to body. */
  private meshCall<T>(fn: string, positions: ArrayLike<number>, faces: ArrayLike<number>,
    body: (h: HeapFrame, call: (fn: string, ...args: number[]) => void, mesh: [number, number, number, number]) => T): T {
    const nV = checkTriples(fn, positions, 'positions');
    const nF = checkTriples(fn, faces, 'faces');
    return this.run((h, call) => body(h, call, [h.input(f32(positions)), nV, h.input(i32(faces)), nF]));
  }
}
