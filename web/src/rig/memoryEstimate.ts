/**
 * How much memory rigging a mesh will take, from its counts alone, before any of the work is done:
 * per stage, the bytes the geometry core's wasm heap must hold at once (its largest call), the
 * bytes onnxruntime's heap needs for the networks' tensors, and the JavaScript arrays alive then.
 * Pure: the pipeline checks the estimate against the environment's MemoryBudget and refuses with
 * advice (memoryRefusal) instead of running out of memory half-way.
 *
 * The constants are bytes per vertex (V, the full-resolution mesh), per face (F), per network
 * vertex (Vn, at most the vertex budget), per weight entry (V x J) and per joint pair (J x J), read
 * off the data structures of the calls each stage makes (wasm/src/*.cpp, rignetCore.ts, the stage's
 * TypeScript); each says which. Where one depends on memory layouts the source does not fix
 * (onnxruntime's arena, V8's objects), it is measured: `rignet bench memory` (docs/BENCHMARKS.md,
 * "Memory") rigs ~1K to 1M-vertex meshes and records the real peaks beside this estimate.
 *
 * The core's heap never shrinks (emscripten memory growth), so each stage's total counts the
 * largest core need up to that stage, not the stage's own; onnxruntime's heap likewise.
 */
import { RigError, type RigStage } from '../base/rigError';

export const MEMORY_STAGES = ['load', 'preprocess', 'networks', 'skinning', 'export'] as const;
export type MemoryStage = (typeof MEMORY_STAGES)[number];

/** What rigging may use of an environment (bytes), beyond what the environment holds before the
 * rig starts (the page or process, the loaded networks). */
export interface MemoryBudget {
  /** The most the geometry core's wasm memory may grow to: its maximum (CORE_HEAP_MAXIMUM) or less. */
  coreHeapBytes: number;
  /** The most the whole run may hold at once: both wasm heaps (core and onnxruntime) and the
   * JavaScript arrays. */
  totalBytes: number;
}

const MiB = 2 ** 20;
const GiB = 2 ** 30;

/** The core's wasm memory maximum (scripts/build-wasm: -sMAXIMUM_MEMORY=4GB; wasm32 allows no more). */
export const CORE_HEAP_MAXIMUM = 4 * GiB;

/** The budget when the environment names none: a browser tab on an ordinary desktop or laptop (the
 * core's wasm maximum, and 3 GiB for the whole run: the page, the viewer and the GPU process need
 * their share of an 8 GB machine). Node sets its own from the machine (pipeline/nodeEnvironment.ts). */
export const DEFAULT_MEMORY_BUDGET: MemoryBudget = { coreHeapBytes: CORE_HEAP_MAXIMUM, totalBytes: 3 * GiB };

/** Joints assumed before the joint network has run (the bench's meshes find 34-57, the CC0
 * characters 24 on average): the estimate is checked again with the joints found, before the bone
 * network and skinning. */
export const PLANNED_JOINTS = 64;

/** The networks' vertex budget when none is given (models/onnx/tensors.json vertex_budget). */
const DEFAULT_VERTEX_BUDGET = 3000;

/** Influences kept per vertex (predictSkin.ts INFLUENCES_PER_VERTEX). */
const INFLUENCES = 8;

// ---- the geometry core's heap (wasm/src), bytes live at the stage's largest call -----------------

/** The heap before any call: emscripten's INITIAL_MEMORY (32 MiB: static data, the 1 MiB stack,
 * the first free space); needs below it grow nothing. */
const CORE_INITIAL = 32 * MiB;
/** emscripten grows the heap to max(need, min(1.2 x old size, need + 96 MiB)): up to this share
 * of the need, and never more than GROWTH_CAP, above it (rignet_core.mjs _emscripten_resize_heap). */
const GROWTH_SHARE = 0.2;
const GROWTH_CAP = 96 * MiB;

/** rn_repair_mesh at its peak (count_edge_kinds, every other buffer still alive), per vertex: the
 * input and output positions (12 + 12), the vertex map (4), rep / new_index / component (3 x 4),
 * and malloc's 8-byte rounding of each buffer. */
const REPAIR_PER_VERTEX = 42;
/** ... per face: input and output faces (12 + 12), kept (4), the duplicate-face set (an 8-byte
 * node header + 12-byte key in a 24-byte chunk, and a 4-byte bucket: 28), the sorted edge keys
 * (3 x 8 = 24). */
const REPAIR_PER_FACE = 80;

/** rn_simplify (run when V > the vertex budget), per vertex: the input positions and the output
 * buffer sized for the whole mesh (12 + 12), the doubles (24), the quadric (11 doubles: 88), four
 * flag bytes and a stamp (8), and the vertex -> faces lists (a 12-byte header and ~6 faces in a
 * 40-byte chunk: 52), which grow as survivors take over their neighbours' faces (x2: 104), ~250
 * in all; taken as 300. */
const SIMPLIFY_PER_VERTEX = 300;
/** ... per face: the input faces and the output buffer (12 + 12), the working copy and alive flag
 * (13), and the queue of collapses: 1.5 edges per face as 16-byte candidates, reserved to three
 * times that (72), which collapses can overflow (each queues its survivor's edges again; stale
 * entries wait in the queue until they come up): one doubling while the old buffer is still alive
 * triples it (216), ~250 in all. That is not enough for what was measured, so the constant is the
 * measurement's: the sample subdivided to 1M vertices (bench memory) peaked at a 1,347 MiB heap,
 * 1,410 bytes per vertex of two faces each; 318K vertices of the same at 810; a smooth sphere
 * (uvSphere 1000 x 1000, tests/unit/robustness/largeMesh.test.ts) at 523 MiB for 1M. 550 per face
 * covers the largest. Large exactly flat regions queue far more (zero-cost ties): a 300K-vertex
 * box of flat 224 x 224 grids exhausted the core's 4 GiB. No count tells such a mesh; the core
 * then fails with RN_ERR_OUT_OF_MEMORY, a RigError, not a crash. */
const SIMPLIFY_PER_FACE = 550;

/** rn_closest_points of every full-resolution vertex on the network mesh, per vertex: the points
 * (12) and face, barycentre and distance out (4 + 12 + 4). */
const CLOSEST_PER_VERTEX = 32;

/** Network-mesh calls of preprocess and skinning, per network vertex: geodesic neighbours and
 * thickness (the edge graph, a BVH and Dijkstra's heap: ~400) dominate; rn_volumetric_geodesic's
 * per-bone buffers (25). Small at the default 3,000 vertices; not measured beyond. */
const NET_MESH_PER_VERTEX = 600;
/** Per network vertex and joint: rn_skin_postprocess holds the field in, its working copy, the next
 * pass and the output (4 x 4), rn_volumetric_geodesic's distances are one of them. */
const NET_FIELD_PER_ENTRY = 16;
/** rn_mean_shift_thresholds: modes and densities (16 bytes) for twice the points, for each of the
 * ~24 rungs of the threshold ladder (clusterJoints.ts). */
const MEAN_SHIFT_PER_NET_VERTEX = 16 * 2 * 24;

/** transferInfluences (skinning) per weight entry (V x J): the full-resolution weights interpolated
 * into the heap (4) and rn_skin_postprocess's working copy of them (4). */
const TRANSFER_PER_ENTRY = 8;
/** ... per vertex: the transfer's face and barycentre (4 + 12), the k joints and weights out
 * (INFLUENCES x 8). */
const TRANSFER_PER_VERTEX = 16 + 8 * INFLUENCES;
/** ... per face: the full mesh's faces (12). */
const TRANSFER_PER_FACE = 12;

/** rn_bones_in_pieces on the full mesh (rigidPieces.ts, a mesh of several pieces), per vertex: the
 * positions and piece ids in (12 + 4), each piece's own copy of its vertices and the local index
 * (12 + 4). */
const PIECES_PER_VERTEX = 32;
/** ... per face: faces in (12), the pieces' copies (12), a piece's BVH (triangle vertices 36,
 * their ids 16, nodes ~11) and its build's per-triangle bounds and centroids (40). */
const PIECES_PER_FACE = 127;

// ---- onnxruntime's heap (the networks on the network mesh) --------------------------------------

/** The joint, bone and root networks per network vertex: an edge convolution holds a few
 * #Vn x K x h tensors at once (K = 10 or 11 neighbours, h up to 64 floats: 2.8 KB each); measured
 * (bench memory): 23 MiB for 3,000 vertices. */
const NETS_JOINT_PER_NET_VERTEX = 10_000;
/** The skin network per network vertex: the same convolutions, the 138 input features, and its
 * head scoring each of the k = 5 bones from 128 + 256 + 21 features through a 256-wide MLP
 * (~8 KB); measured: 47 MiB for 3,000 vertices. */
const NETS_SKIN_PER_NET_VERTEX = 18_000;
/** Per joint pair (the bone network scores all J x J): the pair features through the pair MLP
 * (8 + 32 + 64 + 128 floats) and, with the shape and skeleton codes (128), the head (256 + 64), a
 * few alive at once: ~2.3 KB; measured: 200 joints add 74 MiB. */
const NETS_PER_JOINT_PAIR = 2_500;
/** What the first inference adds to onnxruntime's heap whatever the size (arena, kernels' scratch). */
const NETS_BASE = 8 * MiB;

// ---- JavaScript arrays ------------------------------------------------------------------------

/** The input mesh the caller holds throughout (positions 12, faces 12). */
const INPUT_PER_VERTEX = 12;
const INPUT_PER_FACE = 12;
/** Copies of the model file alive while the rig runs: the bytes as read, the GLB's binary chunk
 * and the loader's buffer views (the collector frees the first two some time later). */
const FILE_COPIES = 3;
/** Preprocess, per vertex: repaired positions (12) and vertex map (4), the upright and normalised
 * copies (12 + 12), the quarter-turned one for a mesh facing sideways (12), the closest points'
 * face, barycentre and distance (20); per face: the repaired faces (12). */
const PREPARED_PER_VERTEX = 72;
const PREPARED_PER_FACE = 12;
/** Skinning, per vertex: the influences read out (8 per slot: joints and weights, Int32 + Float32),
 * the Uint16 joints (2 per slot), the rigid pieces' copies (6 per slot), their piece ids (4) and
 * areas (8). */
const INFLUENCES_PER_VERTEX = 16 * INFLUENCES + 12;
/** Loading a file, per vertex: the merged mesh as extracted (positions 12 and its trimmed copy 12),
 * the weld's table and kept coordinates (16 + 24), the part's vertex map (4); per face: the faces
 * and their trimmed copy (12 + 12). */
const LOAD_PER_VERTEX = 68;
const LOAD_PER_FACE = 24;
/** A model file's bytes when not given: a glTF of positions, normals, texture coordinates (32) and
 * 32-bit indices (12). */
const FILE_PER_VERTEX = 32;
const FILE_PER_FACE = 12;
/** Export (a GLB), per vertex: the skin attributes put on the model (8 joints as Uint16 and 8
 * weights: 48), and every attribute written (positions, normals, joints, weights: 72) four times:
 * the exporter's copy, the Blob of its buffers, that Blob read back, the GLB (288); per face: the
 * indices, likewise (48). Measured: 721 MiB of arrays at 1M vertices, 86 at 100K. */
const EXPORT_PER_VERTEX = 360;
const EXPORT_PER_FACE = 48;
/** The JavaScript heap's own growth (three.js objects, closures, strings) and the pages the
 * collector has not given back: measured, a constant. */
const JS_OVERHEAD = 64 * MiB;

export interface MemoryCounts {
  /** Vertices and triangles of the full-resolution mesh (the one the weights are carried to). */
  vertices: number;
  faces: number;
  /** Joints of the skeleton, or planned before the joint network has run (default PLANNED_JOINTS). */
  joints?: number;
  /** Vertices the networks see (default: the smaller of the mesh's and the vertex budget). */
  netVertices?: number;
  /** The networks' vertex budget (default 3,000). */
  vertexBudget?: number;
  /** Bytes of the model file when known (load and export hold it). */
  fileBytes?: number;
  /** Whether the bone network scores the joints' pairs (default true: rig, re-connect; not skin
   * with a given skeleton, whose networks stage runs nothing). */
  boneNetwork?: boolean;
}

export interface StageMemory {
  stage: MemoryStage;
  /** What the stage holds most of, for messages. */
  work: string;
  /** Bytes the core's heap must hold at once during the stage (its largest call). */
  core: number;
  /** Bytes onnxruntime's heap grows to for the stage's networks (0: none run). */
  nets: number;
  /** Bytes of JavaScript arrays alive during the stage. */
  js: number;
  /** The core's wasm memory after the stage: the largest need so far, with its growth margin. */
  coreHeap: number;
  /** The core's largest need up to this stage (the pages it has touched) and onnxruntime's. */
  coreSoFar: number;
  netsSoFar: number;
  /** Everything the run adds at the stage's peak: coreSoFar, netsSoFar, the stage's arrays and the
   * JS heap's overhead. */
  total: number;
}

export interface MemoryEstimate {
  counts: Required<Omit<MemoryCounts, 'vertexBudget' | 'boneNetwork'>>;
  stages: StageMemory[];
  /** The core's wasm memory at the end (the largest coreHeap). */
  coreHeap: number;
  /** The largest stage total. */
  total: number;
}

/** The core's memory size once it has had to hold `need` bytes (past CORE_HEAP_MAXIMUM: it cannot). */
export function coreHeapFor(need: number): number {
  if (need <= CORE_INITIAL) return CORE_INITIAL;
  return need + Math.min(GROWTH_SHARE * need, GROWTH_CAP);
}

/** Bytes per stage for a mesh of these counts (see the constants for what each term is). */
export function estimateMemory(c: MemoryCounts): MemoryEstimate {
  const V = c.vertices, F = c.faces, J = c.joints ?? PLANNED_JOINTS;
  const Vn = c.netVertices ?? Math.min(V, c.vertexBudget ?? DEFAULT_VERTEX_BUDGET);
  const simplified = V > Vn;
  const file = c.fileBytes ?? FILE_PER_VERTEX * V + FILE_PER_FACE * F;
  const held = FILE_COPIES * file + INPUT_PER_VERTEX * V + INPUT_PER_FACE * F;
  const prepared = PREPARED_PER_VERTEX * V + PREPARED_PER_FACE * F;
  const influences = INFLUENCES_PER_VERTEX * V;
  const netMesh = NET_MESH_PER_VERTEX * Vn;
  const raw: Omit<StageMemory, 'coreHeap' | 'coreSoFar' | 'netsSoFar' | 'total'>[] = [
    { stage: 'load', work: 'reading the file and merging its meshes', core: 0, nets: 0, js: FILE_COPIES * file + LOAD_PER_VERTEX * V + LOAD_PER_FACE * F },
    {
      stage: 'preprocess', work: simplified ? 'repair and simplification of the full mesh' : 'repair of the mesh',
      core: Math.max(REPAIR_PER_VERTEX * V + REPAIR_PER_FACE * F, simplified ? SIMPLIFY_PER_VERTEX * V + SIMPLIFY_PER_FACE * F : 0,
        simplified ? CLOSEST_PER_VERTEX * V + netMesh : 0, netMesh),
      nets: 0,
      js: held + prepared,
    },
    c.boneNetwork === false
      ? { stage: 'networks', work: 'no network (the skeleton is given)', core: 0, nets: 0, js: held + prepared }
      : {
        stage: 'networks', work: `the networks on ${Vn.toLocaleString('en')} vertices and ${J} joints`,
        core: netMesh + MEAN_SHIFT_PER_NET_VERTEX * Vn,
        nets: NETS_BASE + NETS_JOINT_PER_NET_VERTEX * Vn + NETS_PER_JOINT_PAIR * J * J,
        js: held + prepared,
      },
    {
      stage: 'skinning', work: `the weights of ${V.toLocaleString('en')} vertices x ${J} joints`,
      core: Math.max(TRANSFER_PER_ENTRY * V * J + TRANSFER_PER_VERTEX * V + TRANSFER_PER_FACE * F,
        PIECES_PER_VERTEX * V + PIECES_PER_FACE * F, netMesh + NET_FIELD_PER_ENTRY * Vn * J),
      nets: NETS_BASE + NETS_SKIN_PER_NET_VERTEX * Vn,
      js: held + prepared + influences,
    },
    {
      stage: 'export', work: 'writing the rigged file', core: 0, nets: 0,
      js: held + prepared + influences + EXPORT_PER_VERTEX * V + EXPORT_PER_FACE * F,
    },
  ];
  let coreNeed = 0, netsNeed = 0;
  const stages = raw.map((s) => {
    coreNeed = Math.max(coreNeed, s.core);
    netsNeed = Math.max(netsNeed, s.nets);
    return { ...s, coreHeap: coreHeapFor(coreNeed), coreSoFar: coreNeed, netsSoFar: netsNeed, total: coreNeed + netsNeed + s.js + JS_OVERHEAD };
  });
  return {
    counts: { vertices: V, faces: F, joints: J, netVertices: Vn, fileBytes: file },
    stages,
    coreHeap: Math.max(...stages.map((s) => s.coreHeap)),
    total: Math.max(...stages.map((s) => s.total)),
  };
}

export interface MemoryProblem {
  stage: StageMemory;
  /** Which limit it passes: the core's heap, or the whole run's. */
  limit: 'core' | 'total';
  needed: number;
  allowed: number;
}

/** The first stage from `from` on whose estimate passes the budget, or null when all fit: its own
 * core heap (an earlier stage's was checked with that stage), or the run's total then (the heaps
 * grown by earlier stages included: they never shrink). The pipeline checks from 'preprocess'
 * (the file is loaded by then), again from 'networks' with the joints found and from 'skinning'
 * with a given skeleton. */
export function memoryProblem(c: MemoryCounts, budget: MemoryBudget = DEFAULT_MEMORY_BUDGET, from: MemoryStage = 'preprocess'): MemoryProblem | null {
  const first = MEMORY_STAGES.indexOf(from);
  for (const stage of estimateMemory(c).stages.slice(first)) {
    const own = coreHeapFor(stage.core);
    if (own > budget.coreHeapBytes) return { stage, limit: 'core', needed: own, allowed: budget.coreHeapBytes };
    if (stage.total > budget.totalBytes) return { stage, limit: 'total', needed: stage.total, allowed: budget.totalBytes };
  }
  return null;
}

/** The most vertices (faces in the same ratio, the other counts kept) whose estimate fits the
 * budget, rounded down to a thousand; 0 when none does (too many joints, a budget too small). */
export function verticesWithin(c: MemoryCounts, budget: MemoryBudget = DEFAULT_MEMORY_BUDGET, from: MemoryStage = 'preprocess'): number {
  const facesPerVertex = c.vertices > 0 ? c.faces / c.vertices : 2;
  const fits = (v: number) => memoryProblem({ ...c, vertices: v, faces: Math.ceil(v * facesPerVertex), netVertices: undefined }, budget, from) === null;
  let lo = 0, hi = Math.max(1000, c.vertices);
  while (fits(hi) && hi < 2 ** 26) hi *= 2;
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (fits(mid)) lo = mid;
    else hi = mid;
  }
  return Math.floor(lo / 1000) * 1000;
}

const mib = (bytes: number) => `${Math.ceil(bytes / MiB).toLocaleString('en')} MiB`;
const mibNumber = (bytes: number) => Math.ceil(bytes / MiB).toLocaleString('en');

/** What else helps when a stage does not fit, besides decimating (the caller may say it better). */
const STAGE_ADVICE: Partial<Record<MemoryStage, string>> = {
  networks: 'lower the vertex budget (fewer vertices for the networks)',
  skinning: 'use fewer joints',
};

/**
 * A TOO_LARGE RigError (under `where`, the stage checking) when the estimate passes the budget
 * (memoryProblem from `from`), naming the stage, the estimate, the budget and what to do; null when
 * it fits. `advice`: what else would help per stage, besides decimating (default STAGE_ADVICE).
 */
export function memoryRefusal(c: MemoryCounts, budget: MemoryBudget, where: RigStage, advice: Partial<Record<MemoryStage, string>> = {},
  from: MemoryStage = 'preprocess'): RigError | null {
  const problem = memoryProblem(c, budget, from);
  if (!problem) return null;
  const { stage, limit, needed, allowed } = problem;
  const what = limit === 'core' ? "of the geometry core's wasm memory"
    : `in all (the core's heap ${mibNumber(stage.coreSoFar)}, onnxruntime's ${mibNumber(stage.netsSoFar)}, arrays and the JS heap ${mibNumber(stage.total - stage.coreSoFar - stage.netsSoFar)} MiB)`;
  const fit = verticesWithin(c, budget, from);
  const also = advice[stage.stage] ?? STAGE_ADVICE[stage.stage];
  const counts = `${c.vertices.toLocaleString('en')} vertices, ${c.faces.toLocaleString('en')} triangles`;
  const todo = fit > 0 ? `decimate the mesh to at most ${fit.toLocaleString('en')} vertices first${also ? `, or ${also}` : ''}` : also ?? 'this budget is too small for any mesh';
  return new RigError(where, 'TOO_LARGE',
    `not enough memory for this mesh (${counts}): the ${stage.stage} stage (${stage.work}) would need about ${mib(needed)} ${what}, more than the ${mib(allowed)} allowed; ${todo}`);
}

/** A budget's problem (not two positive numbers), or null. */
export function badBudget(b: MemoryBudget): string | null {
  const ok = (x: unknown) => typeof x === 'number' && Number.isFinite(x) && x > 0;
  return ok(b.coreHeapBytes) && ok(b.totalBytes) ? null
    : `the memory budget must give coreHeapBytes and totalBytes as positive numbers of bytes, got ${JSON.stringify(b)}`;
}
