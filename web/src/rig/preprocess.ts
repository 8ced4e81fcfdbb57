/**
 * Stage 1, preprocess: repair the mesh, normalise it as RigNet does, bring it to the networks'
 * resolution (quadric simplification when above the training vertex budget, with every original
 * vertex mapped to a point of the simplified surface for the smooth transfer back), turn a mesh
 * that faces sideways to face +z (orientation.ts), and compute the neighbourhoods the networks
 * read. All geometry runs in the wasm core.
 *
 * The networks' frame is the normalised one, turned when `turned`: toNetFrame / fromNetFrame.
 */
import { RigError } from '../base/rigError';
import type { TriangleMesh } from '../base/types';
import type { RignetCore, Normalization, RepairReport } from '../core/rignetCore';
import type { FeatureConfig } from '../nets/netSession';
import { badBudget, DEFAULT_MEMORY_BUDGET, memoryRefusal, verticesWithin, type MemoryBudget, type MemoryCounts } from './memoryEstimate';
import { EXPECTED, orientationWarnings, quarterTurnAboutY, symmetryPlane, turnedSymmetryErrors, turnUpToY, UP_AXES, type UpAxis } from './orientation';

/** The network-resolution mesh, normalised, with its neighbour lists. */
export interface NetMesh {
  positions: Float32Array;
  faces: Int32Array;
  oneRing: Int32Array;
  geoNeighbors: Int32Array;
  /** #V x 4: outward normal and inward thickness per vertex (rn_vertex_thickness), the joint
   * network's extra input when it was trained with one. */
  surface: Float32Array;
  /** #V of the full-resolution mesh the skinning weights are carried back to (memory budget). */
  fullVertices: number;
  /** #F of that mesh (default twice fullVertices) and the budget the run was checked against
   * (default DEFAULT_MEMORY_BUDGET): the joints and skinning check their counts against it again. */
  fullFaces?: number;
  memoryBudget?: MemoryBudget;
}

export interface Prepared {
  /** Repaired full-resolution mesh, input units. */
  mesh: TriangleMesh;
  /** Input vertex -> repaired vertex (-1: dropped). */
  vertexMap: Int32Array;
  report: RepairReport;
  /** The input's up axis (the caller's word), turned to +y before normalising. */
  up: UpAxis;
  transform: Normalization;
  /** Turned a quarter about y after normalising (the mesh faced sideways). */
  turned: boolean;
  /** Repaired mesh positions in the networks' frame. */
  normalized: Float32Array;
  net: NetMesh;
  /** Full-resolution vertex -> point of net mesh (face + barycentric); null when net mesh = mesh. */
  transfer: { face: Int32Array; bary: Float32Array } | null;
  warnings: string[];
}

/** The largest input the default memory budget accepts (two triangles per vertex, PLANNED_JOINTS
 * joints, the default vertex budget): not a limit of its own but the estimate's answer
 * (memoryEstimate.ts), which is what refuses a larger input, before any work, with advice. */
export const MAX_INPUT_VERTICES = verticesWithin({ vertices: 1_000_000, faces: 2_000_000 }, DEFAULT_MEMORY_BUDGET);

/** The lowest vertex budget accepted: on fewer vertices the networks' neighbourhoods (ring_k, geo_k)
 * would span whole limbs. */
export const MIN_VERTEX_BUDGET = 500;

export interface PrepareOptions {
  /** Which axis of the input is up (RigNet expects +y); the rig comes back in the input's frame. */
  up?: UpAxis;
  /** The most vertices the networks see: a larger mesh is simplified to this many (default: the
   * networks' training budget, features.vertex_budget). Lower needs less memory, at less detail. */
  vertexBudget?: number;
  /** The memory the run may use (memoryEstimate.ts); default the environment's (RigEnvironment.memory),
   * else DEFAULT_MEMORY_BUDGET (a browser tab). A mesh whose estimate passes it is refused before
   * any work, with the stage, the estimate and how far to decimate. */
  memoryBudget?: MemoryBudget;
}

/** What the run will do, for the memory estimate: the joints of a given skeleton (default: as many
 * as the estimate plans for, PLANNED_JOINTS), and whether the bone network will run. */
export type MemoryPlan = Pick<MemoryCounts, 'joints' | 'boneNetwork'>;

export function preprocess(core: RignetCore, input: TriangleMesh, features: FeatureConfig, options: PrepareOptions = {}, plan: MemoryPlan = {}): Prepared {
  const c = core.forStage('preprocess');
  const { up = '+y', vertexBudget = features.vertex_budget, memoryBudget = DEFAULT_MEMORY_BUDGET } = options;
  if (!(UP_AXES as readonly string[]).includes(up)) {
    throw new RigError('preprocess', 'BAD_UP_AXIS', `the up axis must be one of ${UP_AXES.join(', ')}, got ${String(up)}`);
  }
  if (!Number.isInteger(vertexBudget) || vertexBudget < MIN_VERTEX_BUDGET) {
    throw new RigError('preprocess', 'BAD_VERTEX_BUDGET', `the vertex budget must be a whole number of at least ${MIN_VERTEX_BUDGET}, got ${String(vertexBudget)}`);
  }
  const budgetProblem = badBudget(memoryBudget);
  if (budgetProblem) throw new RigError('preprocess', 'BAD_MEMORY_BUDGET', budgetProblem);
  // Before any work: every stage's memory, from the counts (repair can only lower them).
  const counts = { vertices: input.positions.length / 3, faces: input.faces.length / 3, vertexBudget, ...plan };
  const tooLarge = memoryRefusal(counts, memoryBudget, 'preprocess');
  if (tooLarge) throw tooLarge;
  const repaired = c.repairMesh(input.positions, input.faces, 1e-6);
  const warnings = repairWarnings(repaired.report);
  const mesh = { positions: repaired.positions, faces: repaired.faces };
  const upright = turnUpToY(mesh.positions, up);
  const transform = c.normalization(upright);
  let normalized = c.applyNormalization(upright, transform);

  let netPositions = normalized, netFaces = mesh.faces, transfer: Prepared['transfer'] = null;
  const nV = normalized.length / 3;
  if (nV > vertexBudget) {
    const s = c.simplify(normalized, mesh.faces, vertexBudget);
    netPositions = s.positions;
    netFaces = s.faces;
    const cp = c.closestPoints(netPositions, netFaces, normalized);
    transfer = { face: cp.face, bary: cp.bary };
  }
  // On the network-resolution mesh: the same verdict as on the full mesh, without three closest-point
  // queries per input vertex (7 s of a 1M-vertex input's preprocessing).
  let errors = c.mirrorSymmetryErrors(netPositions, netFaces);
  const turned = symmetryPlane(errors) === 'z';
  if (turned) {
    // After the simplification and the closest points: both commute with a rotation.
    const unsimplified = netPositions === normalized;
    normalized = quarterTurnAboutY(normalized);
    netPositions = unsimplified ? normalized : quarterTurnAboutY(netPositions);
    errors = turnedSymmetryErrors(errors);
    warnings.push(`the mesh looks mirror-symmetric about z, not x (facing sideways): turned a quarter about y for the networks, and the rig back (${EXPECTED})`);
  }
  warnings.push(...orientationWarnings(c, netPositions, netFaces, errors, up, turned));
  const nNet = netPositions.length / 3;
  const net: NetMesh = {
    positions: netPositions,
    faces: netFaces,
    oneRing: c.oneRing(netFaces, nNet, features.ring_k),
    geoNeighbors: c.geodesicNeighbors(netPositions, netFaces, features.geo_radius, features.geo_k, features.seed),
    surface: surfaceOf(c, netPositions, netFaces, features),
    fullVertices: nV,
    fullFaces: mesh.faces.length / 3,
    memoryBudget,
  };
  return { mesh, vertexMap: repaired.vertexMap, report: repaired.report, up, transform, turned, normalized, net, transfer, warnings };
}

/** #V x 4 rows [normal xyz, thickness], as models/rignet/features.py surface() builds them. */
function surfaceOf(c: RignetCore, positions: Float32Array, faces: Int32Array, f: FeatureConfig): Float32Array {
  const { normals, thickness } = c.vertexThickness(positions, faces, f.surface_max_thickness);
  const out = new Float32Array(thickness.length * 4);
  for (let v = 0; v < thickness.length; v++) {
    out.set(normals.subarray(3 * v, 3 * v + 3), 4 * v);
    out[4 * v + 3] = thickness[v]!;
  }
  return out;
}

/** Input-unit points -> the networks' frame. */
export function toNetFrame(core: RignetCore, p: Prepared, points: Float32Array): Float32Array {
  const normalized = core.applyNormalization(turnUpToY(points, p.up), p.transform);
  return p.turned ? quarterTurnAboutY(normalized) : normalized;
}

/** The networks' frame -> input units. */
export function fromNetFrame(core: RignetCore, p: Prepared, points: Float32Array): Float32Array {
  return turnUpToY(core.applyDenormalization(p.turned ? quarterTurnAboutY(points, true) : points, p.transform), p.up, true);
}

function repairWarnings(r: RepairReport): string[] {
  const w: string[] = [];
  if (r.welded) w.push(`welded ${r.welded} coincident vertices`);
  if (r.degenerateFaces) w.push(`dropped ${r.degenerateFaces} degenerate faces`);
  if (r.duplicateFaces) w.push(`dropped ${r.duplicateFaces} duplicate faces`);
  if (r.unreferenced) w.push(`dropped ${r.unreferenced} vertices used by no face`);
  if (r.nonManifoldEdges) w.push(`${r.nonManifoldEdges} non-manifold edges`);
  if (r.components > 50) w.push(`the mesh has ${r.components} separate pieces; joints follow the largest parts`);
  return w;
}
