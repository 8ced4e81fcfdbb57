/**
 * One model's evaluation (docs/EVALUATION.md): every method's skeleton against the reference skeleton
 * (Table 1) and every method's weights on the reference skeleton against the reference weights
 * (Table 2), all in the metric frame (input units x reference.scale).
 *
 * Methods: 'rignet' (the full pipeline: rig() for the skeleton, skin() on the reference skeleton
 * for the weights), 'geometric' (skeleton baseline, geometricSkeleton.ts), 'inverseDistance'
 * (skinning floor, inverseDistanceSkinning.ts), 'heat' (skin() with bone heat in place of the skin
 * network: the geometric method of Blender's automatic weights, rig/boneHeatSkinning.ts) and 'bbw' (weights
 * computed elsewhere, e.g.
 * scripts/baseline_bbw.py, handed in). A method that throws makes only its own row invalid, with
 * the error as the reason; one bad model or method never stops a data set's run.
 */
import type { Finding, FindingKind } from '../base/finding';
import type { Skeleton, TriangleMesh } from '../base/types';
import type { RignetCore } from '../core/rignetCore';
import type { RigEnvironment } from '../rig/rig';
import { rig, skin } from '../rig/rig';
import { denseWeights } from './denseWeights';
import { geometricSkeleton } from './geometricSkeleton';
import type { SkinMethod } from '../rig/boneHeatSkinning';
import { inverseDistanceSkinning } from './inverseDistanceSkinning';
import { scaled } from './normalisation';
import type { ReferenceRig } from './referenceRig';
import { skeletonMetrics, type InvalidModel, type SkeletonMetrics } from './skeletonMetrics';
import { skinningMetrics, type SkinningMetrics } from './skinningMetrics';

export const METHODS = ['rignet', 'geometric', 'inverseDistance', 'heat', 'bbw'] as const;
export type MethodName = (typeof METHODS)[number];

/** Which table each method has a row in. */
export const METHOD_TASKS: Record<MethodName, { skeleton: boolean; skinning: boolean }> = {
  rignet: { skeleton: true, skinning: true },
  geometric: { skeleton: true, skinning: false },
  inverseDistance: { skeleton: false, skinning: true },
  heat: { skeleton: false, skinning: true },
  bbw: { skeleton: false, skinning: true },
};

export interface Scored<M> {
  metrics: M | InvalidModel;
  /** Wall-clock seconds of the method (not of the scoring). */
  seconds: number;
}

export interface MethodEvaluation {
  skeleton?: Scored<SkeletonMetrics>;
  skinning?: Scored<SkinningMetrics>;
}

export interface ModelEvaluation {
  name: string;
  vertices: number;
  faces: number;
  /** Joints of the reference as scored (the deforming subset for game rigs) and in the file. */
  referenceJoints: number;
  fileJoints: number;
  /** Vertices left out of the skinning figures: used by no face after repair (no method weights them). */
  droppedVertices: number;
  methods: Partial<Record<MethodName, MethodEvaluation>>;
  /** The kinds of the structural findings (one entry per finding) of the predicted skeleton and of
   * the reference's, as the pipeline checks them; absent when the method does not check. */
  findings?: { predicted?: FindingKind[]; reference?: FindingKind[] };
}

/** The method under test as evaluateModel calls it: a skeleton for the bare mesh, and dense #V x #J
 * weights on the mesh's vertices for a given skeleton (both in input units). */
export interface RiggingMethod {
  skeleton(mesh: TriangleMesh): Promise<Skeleton>;
  weights(mesh: TriangleMesh, skeleton: Skeleton): Promise<Float32Array>;
  /** The structural findings of a skeleton this method returned or weighted, when it checks them. */
  findings?(skeleton: Skeleton): Finding[] | undefined;
}

/** The pipeline as a RiggingMethod: rig() for the skeleton, skin() for the weights (by the skin
 * network, or by bone heat). */
export function pipelineMethod(env: RigEnvironment, weights: SkinMethod = 'network'): RiggingMethod {
  // Every rig and skin result carries its skeleton's findings: kept, not computed again.
  const found = new WeakMap<Skeleton, Finding[]>();
  return {
    skeleton: async (mesh) => {
      const r = await rig(env, mesh);
      found.set(r.skeleton, r.findings);
      return r.skeleton;
    },
    weights: async (mesh, skeleton) => {
      const r = await skin(env, mesh, skeleton, undefined, '+y', weights);
      found.set(skeleton, r.findings);
      return denseWeights(r.influences, mesh.positions.length / 3, skeleton.parents.length, { vertexMap: r.vertexMap });
    },
    findings: (skeleton) => found.get(skeleton),
  };
}

export interface EvaluateOptions {
  methods: readonly MethodName[];
  /** What the 'rignet' rows run; default pipelineMethod(env) (tests hand in a known prediction). */
  rignet?: RiggingMethod;
  /** Precomputed #V x #J weights on reference.mesh per external method (bbw); absent: that method is skipped. */
  externalWeights?: Partial<Record<MethodName, Float32Array | InvalidModel>>;
  /** Seconds the external method took on this model, for its row. */
  externalSeconds?: Partial<Record<MethodName, number>>;
}

/**
 * Scores #V x #J weights on reference.mesh against the reference's. Skinning is scored on the
 * vertices the pipeline's repair keeps (the same 1e-6 weld), for every method alike.
 */
export function skinningScorer(core: RignetCore, reference: ReferenceRig): { score: (predicted: Float32Array) => SkinningMetrics; keptVertices: number } {
  const { mesh, skeleton } = reference;
  const nV = mesh.positions.length / 3, nJ = skeleton.parents.length;
  const repair = core.repairMesh(mesh.positions, mesh.faces, 1e-6);
  const kept: number[] = [];
  for (let v = 0; v < nV; v++) if (repair.vertexMap[v] >= 0) kept.push(v);
  const keptVertices = rows(scaled(mesh.positions, reference.scale), kept, 3);
  const joints = scaled(skeleton.joints, reference.scale);
  const referenceWeights = rows(reference.weights, kept, nJ);
  const score = (predicted: Float32Array) => skinningMetrics({
    vertices: keptVertices, joints, parents: skeleton.parents,
    referenceWeights, predictedWeights: rows(predicted, kept, nJ),
  });
  return { score, keptVertices: kept.length };
}

/** env.nets is only needed for 'rignet' without options.rignet. */
export async function evaluateModel(env: { core: RignetCore; nets?: RigEnvironment['nets'] }, name: string,
  reference: ReferenceRig, o: EvaluateOptions): Promise<ModelEvaluation> {
  const core = env.core.forStage('eval');
  const { mesh, skeleton } = reference;
  const s = reference.scale;
  const nV = mesh.positions.length / 3, nJ = skeleton.parents.length;
  const referenceScaled = { joints: scaled(skeleton.joints, s), parents: skeleton.parents };
  const vertices = scaled(mesh.positions, s);

  // The threshold of the joint matches, once per model; a broken reference fails every skeleton row.
  let diameters: Float32Array | InvalidModel | undefined;
  const referenceDiameters = () => {
    diameters ??= attempt(() => core.localShapeDiameter(vertices, mesh.faces, referenceScaled.joints, skeleton.parents), 'reference shape diameters');
    return diameters;
  };
  const scoreSkeleton = (predicted: Skeleton): SkeletonMetrics | InvalidModel => {
    const d = referenceDiameters();
    if (!(d instanceof Float32Array)) return d;
    return skeletonMetrics({ joints: scaled(predicted.joints, s), parents: predicted.parents }, referenceScaled, d);
  };

  const { score: scoreSkinning, keptVertices } = skinningScorer(core, reference);

  const methods: ModelEvaluation['methods'] = {};
  let findings: ModelEvaluation['findings'];
  for (const method of o.methods) {
    const e: MethodEvaluation = {};
    switch (method) {
      case 'rignet': {
        const method = o.rignet ?? (env.nets ? pipelineMethod({ core: env.core, nets: env.nets }) : undefined);
        if (!method) throw new Error('evaluateModel: the rignet method needs the networks');
        let predicted: Skeleton | undefined;
        e.skeleton = await timed(async () => (predicted = await method.skeleton(mesh)), scoreSkeleton);
        e.skinning = await timed(() => method.weights(mesh, skeleton), scoreSkinning);
        if (method.findings) {
          const kinds = (s: Skeleton | undefined) => (s ? method.findings!(s)?.map((f) => f.kind) : undefined);
          findings = { predicted: kinds(predicted), reference: kinds(skeleton) };
        }
        break;
      }
      case 'geometric':
        e.skeleton = await timed(async () => geometricSkeleton(env.core, mesh), scoreSkeleton);
        break;
      case 'inverseDistance':
        e.skinning = await timed(async () => inverseDistanceSkinning(vertices, referenceScaled.joints, skeleton.parents), scoreSkinning);
        break;
      case 'heat': {
        if (!env.nets) throw new Error('evaluateModel: the heat method runs the pipeline, which needs the networks');
        const method = pipelineMethod({ core: env.core, nets: env.nets }, 'heat');
        e.skinning = await timed(() => method.weights(mesh, skeleton), scoreSkinning);
        break;
      }
      case 'bbw': {
        const w = o.externalWeights?.[method];
        if (w === undefined) continue;
        const seconds = o.externalSeconds?.[method] ?? Number.NaN;
        if (!(w instanceof Float32Array)) e.skinning = { metrics: w, seconds };
        else if (w.length !== nV * nJ) e.skinning = { metrics: invalid(`${method} weights have ${w.length} entries, expected ${nV} x ${nJ}`), seconds };
        else e.skinning = { metrics: attempt(() => scoreSkinning(w), 'scoring'), seconds };
        break;
      }
    }
    methods[method] = e;
  }
  return {
    name, vertices: nV, faces: mesh.faces.length / 3, referenceJoints: nJ, fileJoints: reference.fileJoints,
    droppedVertices: nV - keptVertices, methods, ...(findings ? { findings } : {}),
  };
}

/** Runs the method (timed), then scores its output (not timed); a throw in either is an invalid row. */
async function timed<T, M>(run: () => Promise<T>, score: (out: T) => M | InvalidModel): Promise<Scored<M>> {
  const t0 = performance.now();
  let out: T;
  try {
    out = await run();
  } catch (error) {
    return { metrics: invalid(errorMessage(error)), seconds: (performance.now() - t0) / 1000 };
  }
  const seconds = (performance.now() - t0) / 1000;
  return { metrics: attempt(() => score(out), 'scoring'), seconds };
}

function attempt<T>(f: () => T, what: string): T | InvalidModel {
  try {
    return f();
  } catch (error) {
    return invalid(`${what}: ${errorMessage(error)}`);
  }
}

function invalid(reason: string): InvalidModel {
  return { valid: false, reason };
}

function errorMessage(error: unknown): string {
  const e = error as { code?: string; message?: string };
  const message = (e?.message ?? String(error)).replace(/\s*\n\s*/g, '; ');
  return e?.code && !message.includes(e.code) ? `${e.code}: ${message}` : message;
}

/** The listed rows (#rows x width) of a row-major array. */
function rows(a: Float32Array, list: number[], width: number): Float32Array {
  if (list.length * width === a.length) return a;
  const out = new Float32Array(list.length * width);
  list.forEach((r, i) => out.set(a.subarray(r * width, (r + 1) * width), i * width));
  return out;
}
