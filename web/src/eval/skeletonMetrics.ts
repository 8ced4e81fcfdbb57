/**
 * Skeleton quality of one model against its reference (docs/EVALUATION.md, the paper's Table 1):
 * IoU / precision / recall of Hungarian-matched joints, and the Chamfer distances CD-J2J, CD-J2B,
 * CD-B2B.
 *
 * Everything is in the normalised frame (see normalisation.ts); figures are fractions and distances,
 * the report multiplies by 100 for its percentage columns.
 */
import { boneSamples } from './boneSamples';
import { meanNearestDistance, symmetricChamfer } from './chamfer';
import { hungarian } from './hungarian';
import { fillMissingDiameters } from './shapeDiameters';

/** A skeleton as the metrics see it. */
export interface SkeletonInput {
  /** #J x 3 joint positions, normalised frame. */
  joints: Float32Array;
  /** #J parent index per joint, -1 for the root. */
  parents: Int32Array;
}

export interface SkeletonMetrics {
  valid: true;
  /** 2M / (P + G), M = matched pairs closer than the reference joint's shape diameter. */
  iou: number;
  /** M / P. */
  precision: number;
  /** M / G. */
  recall: number;
  /** (mean predicted joint -> nearest reference joint + mean reference -> nearest predicted) / 2. */
  cdJ2J: number;
  /**
   * (mean predicted joint -> nearest reference bone sample
   *  + mean reference joint -> nearest predicted bone sample) / 2.
   */
  cdJ2B: number;
  /** Symmetric Chamfer between predicted and reference bone samples, halved. */
  cdB2B: number;
  /** M, P and G, so a data set's counts can be audited. */
  matchedJoints: number;
  predictedJoints: number;
  referenceJoints: number;
  /** 1 for a gross failure, else 0 (its mean is the data set's share): CD-J2J above
   * GROSS_CD_J2J, or P / G outside [1 / GROSS_JOINT_RATIO, GROSS_JOINT_RATIO]. */
  grossFailure: number;
}

/** A skeleton no animator would start from: joints this far off on average (metric frame) ... */
export const GROSS_CD_J2J = 0.08;
/** ... or a joint count off the reference's by more than this factor either way. */
export const GROSS_JOINT_RATIO = 1.5;

/** A model the method failed on; the aggregate counts these rather than averaging NaN. */
export interface InvalidModel {
  valid: false;
  reason: string;
}

/**
 * predicted, reference: the two skeletons (#P and #G joints).
 * referenceDiameters: #G raw local shape diameters at the reference joints, NaN where no ray hit
 * (as rn_local_shape_diameter returns them); the NaN ones take the median of the others.
 * An empty prediction makes the model invalid. Throws when the reference itself is unusable (no
 * joint, wrong sizes, no finite diameter).
 */
export function skeletonMetrics(
  predicted: SkeletonInput,
  reference: SkeletonInput,
  referenceDiameters: Float32Array,
): SkeletonMetrics | InvalidModel {
  const p = jointCount(predicted, 'predicted');
  const g = jointCount(reference, 'reference');
  if (g === 0) throw new Error('skeletonMetrics: the reference skeleton has no joint');
  if (referenceDiameters.length !== g) {
    throw new Error(
      `skeletonMetrics: ${referenceDiameters.length} shape diameters for ${g} reference joints`,
    );
  }
  if (p === 0) return { valid: false, reason: 'no predicted joint' };

  const diameters = fillMissingDiameters(referenceDiameters);
  const matched = countMatchedJoints(predicted.joints, reference.joints, diameters);

  const predictedSamples = boneSamples(predicted.joints, predicted.parents);
  const referenceSamples = boneSamples(reference.joints, reference.parents);

  const cdJ2J = symmetricChamfer(predicted.joints, reference.joints);
  const gross = cdJ2J > GROSS_CD_J2J || p > GROSS_JOINT_RATIO * g || GROSS_JOINT_RATIO * p < g;
  return {
    valid: true,
    iou: (2 * matched) / (p + g),
    precision: matched / p,
    recall: matched / g,
    cdJ2J,
    cdJ2B:
      (meanNearestDistance(predicted.joints, referenceSamples) +
        meanNearestDistance(reference.joints, predictedSamples)) /
      2,
    cdB2B: symmetricChamfer(predictedSamples, referenceSamples),
    matchedJoints: matched,
    predictedJoints: p,
    referenceJoints: g,
    grossFailure: gross ? 1 : 0,
  };
}

/**
 * Pair the #P predicted with the #G reference joints one to one at minimum total Euclidean distance
 * and count the pairs closer than the reference joint's diameter (#G). Returns M <= min(P, G).
 */
export function countMatchedJoints(
  predictedJoints: Float32Array,
  referenceJoints: Float32Array,
  diameters: Float32Array,
): number {
  return matchedReferenceJoints(predictedJoints, referenceJoints, diameters).filter(Boolean).length;
}

/** The same matching, per reference joint (#G): whether it is paired with a predicted joint closer
 * than its diameter (what scripts/missed-joints.ts breaks down). */
export function matchedReferenceJoints(
  predictedJoints: Float32Array,
  referenceJoints: Float32Array,
  diameters: Float32Array,
): boolean[] {
  const p = predictedJoints.length / 3;
  const g = referenceJoints.length / 3;
  const matched = new Array<boolean>(g).fill(false);
  if (p === 0) return matched;
  const distance = new Float64Array(p * g); // #P x #G
  for (let i = 0; i < p; i++) {
    for (let j = 0; j < g; j++) {
      distance[i * g + j] = Math.hypot(
        predictedJoints[3 * i] - referenceJoints[3 * j],
        predictedJoints[3 * i + 1] - referenceJoints[3 * j + 1],
        predictedJoints[3 * i + 2] - referenceJoints[3 * j + 2],
      );
    }
  }
  const { rowToColumn } = hungarian(distance, p, g);
  for (let i = 0; i < p; i++) {
    const j = rowToColumn[i];
    if (j >= 0 && distance[i * g + j] < diameters[j]) matched[j] = true;
  }
  return matched;
}

function jointCount(skeleton: SkeletonInput, name: string): number {
  const n = skeleton.parents.length;
  if (skeleton.joints.length !== 3 * n) {
    throw new Error(
      `skeletonMetrics: ${name} skeleton has ${skeleton.joints.length} joint floats for ${n} parents`,
    );
  }
  return n;
}
