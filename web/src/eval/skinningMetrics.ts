/**
 * Skinning quality of one model against its reference weights, both on the reference skeleton
 * (docs/EVALUATION.md, the paper's Table 2): influence precision / recall, avg L1 per vertex, and the
 * avg / max distance between the mesh deformed with reference and with predicted weights under
 * seeded random poses.
 *
 * Distances are in the normalised frame (see normalisation.ts).
 */
import { poseTransforms } from '../base/forwardKinematics';
import { linearBlendSkinning } from '../base/linearBlendSkinning';
import { DEFAULT_POSE_COUNT, DEFAULT_POSE_SEED, randomPoses } from './randomPoses';

/** A (vertex, joint) pair is an influence when its weight exceeds this (after post-processing). */
export const INFLUENCE_THRESHOLD = 1e-4;

export interface SkinningInput {
  /** #V x 3 rest vertex positions, normalised frame. */
  vertices: Float32Array;
  /** #J x 3 reference joint positions (the skin stage is given the reference skeleton). */
  joints: Float32Array;
  /** #J reference parents, -1 for the root. */
  parents: Int32Array;
  /** #V x #J reference weights, row-major. */
  referenceWeights: Float32Array;
  /** #V x #J predicted weights, row-major, after the method's own post-processing. */
  predictedWeights: Float32Array;
  /** Random poses to deform under (default 10) and their seed (default DEFAULT_POSE_SEED). */
  poseCount?: number;
  poseSeed?: number;
}

export interface SkinningMetrics {
  valid: true;
  /** Shared influences / predicted influences (0 when nothing is predicted). */
  precision: number;
  /** Shared influences / reference influences (0 when the reference has none). */
  recall: number;
  /** Mean over vertices of sum_j |w_pred - w_ref|. */
  avgL1: number;
  /** Mean over poses and vertices of |LBS_ref(v) - LBS_pred(v)|. */
  avgDistance: number;
  /** Max over poses and vertices of the same distance. */
  maxDistance: number;
}

/** Computes the five skinning figures of one model; throws on inconsistent sizes. */
export function skinningMetrics(input: SkinningInput): SkinningMetrics {
  const { vertices, joints, parents, referenceWeights, predictedWeights } = input;
  const vertexCount = vertices.length / 3;
  const jointCount = parents.length;
  if (!Number.isInteger(vertexCount) || vertexCount === 0) {
    throw new Error(`skinningMetrics: ${vertices.length} vertex floats`);
  }
  if (joints.length !== 3 * jointCount) {
    throw new Error(`skinningMetrics: ${joints.length} joint floats for ${jointCount} parents`);
  }
  const expected = vertexCount * jointCount;
  if (referenceWeights.length !== expected || predictedWeights.length !== expected) {
    throw new Error(
      `skinningMetrics: weights have ${referenceWeights.length} (reference) and ` +
        `${predictedWeights.length} (predicted) entries, expected ${vertexCount} x ${jointCount}`,
    );
  }

  const { precision, recall } = influencePrecisionRecall(referenceWeights, predictedWeights);
  const weightDifference = new Float64Array(expected); // #V x #J, reference - predicted
  let l1 = 0;
  for (let k = 0; k < expected; k++) {
    weightDifference[k] = referenceWeights[k] - predictedWeights[k];
    l1 += Math.abs(weightDifference[k]);
  }

  const { avgDistance, maxDistance } = deformationDistances(
    vertices,
    joints,
    parents,
    weightDifference,
    input.poseCount ?? DEFAULT_POSE_COUNT,
    input.poseSeed ?? DEFAULT_POSE_SEED,
  );

  return { valid: true, precision, recall, avgL1: l1 / vertexCount, avgDistance, maxDistance };
}

/** Precision and recall of the predicted influences against the reference ones (same #V x #J layout). */
export function influencePrecisionRecall(
  referenceWeights: Float32Array,
  predictedWeights: Float32Array,
): { precision: number; recall: number } {
  let predicted = 0;
  let reference = 0;
  let shared = 0;
  for (let k = 0; k < referenceWeights.length; k++) {
    const isReference = referenceWeights[k] > INFLUENCE_THRESHOLD;
    const isPredicted = predictedWeights[k] > INFLUENCE_THRESHOLD;
    if (isReference) reference++;
    if (isPredicted) predicted++;
    if (isReference && isPredicted) shared++;
  }
  return {
    precision: predicted > 0 ? shared / predicted : 0,
    recall: reference > 0 ? shared / reference : 0,
  };
}

/**
 * Mean and max over poses and vertices of |sum_j (w_ref - w_pred)_vj T_j x_v|, which is the distance
 * between the two deformed meshes because LBS is linear in the weights (computed in float64).
 * weightDifference: #V x #J.
 */
function deformationDistances(
  vertices: Float32Array,
  joints: Float32Array,
  parents: Int32Array,
  weightDifference: Float64Array,
  poseCount: number,
  poseSeed: number,
): { avgDistance: number; maxDistance: number } {
  const vertexCount = vertices.length / 3;
  const offsets = new Float64Array(3 * vertexCount);
  let sum = 0;
  let max = 0;
  for (const pose of randomPoses(parents.length, poseCount, poseSeed)) {
    linearBlendSkinning(vertices, weightDifference, poseTransforms(joints, parents, pose), offsets);
    for (let v = 0; v < vertexCount; v++) {
      const d = Math.hypot(offsets[3 * v], offsets[3 * v + 1], offsets[3 * v + 2]);
      sum += d;
      if (d > max) max = d;
    }
  }
  const samples = poseCount * vertexCount;
  return { avgDistance: samples > 0 ? sum / samples : 0, maxDistance: max };
}
