/**
 * A rigged model as the evaluation sees it: the bare mesh to rig, the reference skeleton and its
 * dense weights on that mesh, and the metric frame's scale (docs/EVALUATION.md: 1 / the longest side of the
 * reference mesh's bounding box).
 *
 * The mesh is the opened model's (pipeline/openModel.ts: merged, welded by position), so the
 * pipeline sees exactly what a user's file gives it and the weights live on the same vertices.
 * For game rigs the reference keeps only its deforming joints (deformingJoints.ts).
 */
import type { RigResult, Skeleton, TriangleMesh } from '../base/types';
import { readSkeleton } from '../load/readSkeleton';
import type { OpenedModel } from '../pipeline/openModel';
import { deformingJoints } from './deformingJoints';
import { denseWeights } from './denseWeights';
import { normalisationScale } from './normalisation';

/** 'all': every joint of the file (RigNet data); 'deforming': weighted joints and their connectors. */
export type ReferenceJoints = 'all' | 'deforming';

export interface ReferenceRig {
  /** The bare mesh, input units: positions #V x 3, faces #F x 3. */
  mesh: TriangleMesh;
  /** The reference skeleton, input units (the deforming subset when asked for). */
  skeleton: Skeleton;
  /** #V x #J reference weights on mesh's vertices, rows summing to 1. */
  weights: Float32Array;
  /** Multiply input-unit distances by this to get the metric frame's. */
  scale: number;
  /** Joints in the file, before any subset. */
  fileJoints: number;
  /** readSkeleton's repairs (separate trees joined, unweighted vertices bound). */
  warnings: string[];
}

export function referenceRig({ model, mesh }: OpenedModel, joints: ReferenceJoints = 'all'): ReferenceRig {
  const reading = readSkeleton(model.object, { extracted: mesh });
  const nV = mesh.positions.length / 3;
  const fileJoints = reading.skeleton.parents.length;
  let skeleton = reading.skeleton;
  let jointMap: Int32Array | undefined;
  if (joints === 'deforming') {
    const subset = deformingJoints(reading.skeleton, reading.influences);
    skeleton = subset.skeleton;
    jointMap = new Int32Array(fileJoints).fill(-1);
    subset.kept.forEach((j, i) => { jointMap![j] = i; });
  }
  const weights = denseWeights(reading.influences, nV, skeleton.parents.length, { jointMap });
  return { mesh, skeleton, weights, scale: normalisationScale(mesh.positions), fileJoints, warnings: reading.warnings };
}

/** A reference rig as the pipeline's result (what prepareAvatar and the exports take): its own
 * weights, the 4 largest of each vertex renormalised; no findings, no timings. */
export function referenceAsRigResult(ref: ReferenceRig): RigResult {
  const nV = ref.mesh.positions.length / 3, nJ = ref.skeleton.parents.length, k = 4;
  const joints = new Uint16Array(nV * k), weights = new Float32Array(nV * k);
  for (let v = 0; v < nV; v++) {
    const row = ref.weights.subarray(v * nJ, (v + 1) * nJ);
    const top = Array.from(row.keys()).sort((a, b) => row[b]! - row[a]!).slice(0, k);
    const sum = top.reduce((t, j) => t + row[j]!, 0) || 1;
    top.forEach((j, i) => { joints[v * k + i] = j; weights[v * k + i] = row[j]! / sum; });
  }
  return {
    mesh: ref.mesh, vertexMap: Int32Array.from({ length: nV }, (_, v) => v), skeleton: ref.skeleton, influences: { k, joints, weights },
    seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 }, findings: [], warnings: [],
  };
}
