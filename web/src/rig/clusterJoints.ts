/**
 * Stage 2b: joints from the joint network's field by attention-weighted mean-shift (RigNet):
 * keep displaced points with attention > 1e-3 that lie inside the mesh, cluster with bandwidth h,
 * keep modes above the density threshold (scaled to the number of points clustered); symmetric
 * mode mirrors across x = 0. Re-running this with another h or threshold needs no network: the
 * viewer's level-of-detail control calls it directly.
 */
import { RigError, type RigStage } from '../base/rigError';
import type { RignetCore } from '../core/rignetCore';
import type { JointField } from '../nets/jointNet';
import { DEFAULT_BANDWIDTH, DEFAULT_THRESHOLD } from './clusteringDefaults';
import { DEFAULT_MEMORY_BUDGET, memoryRefusal } from './memoryEstimate';
import type { NetMesh } from './preprocess';

export interface ClusterOptions {
  /** Mean-shift bandwidth h in the normalised frame; default: chosen on val (clusteringDefaults.ts). */
  bandwidth?: number;
  /** Minimum share of the total density for a mode to become a joint, for 1,000 clustered points
   * (DENSITY_REFERENCE_POINTS: scaled by 1,000 / #points); default chosen on val. */
  threshold?: number;
  symmetry?: boolean;
}

/** Beyond this many joints connectivity stalls and no rig is usable: refuse with advice. */
export const MAX_JOINTS = 200;

/** Why #J joints on the network mesh's full-resolution mesh do not fit its memory budget (the
 * memory estimate of the stages still to come, with these joints), as a TOO_LARGE RigError under
 * `where`, or null (rig checks its joints here, skin the skeleton it is given). */
export function weightBudgetExceeded(nJ: number, net: NetMesh, where: RigStage, advice: string): RigError | null {
  const counts = { vertices: net.fullVertices, faces: net.fullFaces ?? 2 * net.fullVertices, joints: nJ, netVertices: net.positions.length / 3 };
  // The stages still to come: the bone network's J x J (joints), the weights (both).
  return memoryRefusal(counts, net.memoryBudget ?? DEFAULT_MEMORY_BUDGET, where, { networks: advice, skinning: advice }, where === 'skinning' ? 'skinning' : 'networks');
}

/** With the default threshold, a mesh unlike the training data can leave one dominant mode (a
 * T-posed CC0 character: 1 joint at 3e-5, 15 at 1e-5). Below this many joints the default is
 * lowered LADDER_STEP-fold at a time, down to MIN_THRESHOLD, with a warning; an explicit threshold
 * is kept. */
const MIN_DEFAULT_JOINTS = 2;
const MIN_THRESHOLD = 1e-8;
/** Likewise above MAX_JOINTS the default is raised, up to MAX_THRESHOLD (a blob of a character,
 * Slime: 240 joints at 3e-5), so the user gets a rig to correct rather than an error. */
const MAX_THRESHOLD = 0.1;
/** Twofold rungs: tenfold ones jumped from too many joints to none (500 separate boxes: 212 joints
 * at 10x the default, 0 at 100x). All rungs come from one mean-shift convergence, so they are cheap. */
const LADDER_STEP = 2;

/** t, then t / 2, t / 4 ... down to MIN_THRESHOLD, then t x 2 ... up to MAX_THRESHOLD. */
function thresholdLadder(t: number): number[] {
  const ladder = [t];
  for (let x = t / LADDER_STEP; x >= MIN_THRESHOLD; x /= LADDER_STEP) ladder.push(x);
  for (let x = t * LADDER_STEP; x <= MAX_THRESHOLD; x *= LADDER_STEP) ladder.push(x);
  return ladder;
}

/** Density thresholds are meant for this many clustered points. A mode's share of the density
 * (rn_mean_shift) falls as 1 / #points when the same shape has more vertices, so a fixed share
 * kept nearly every mode of a 300-vertex low-poly animal (96 joints for 20) and few of a
 * 4,000-vertex one (8 for 29); the share asked is threshold x 1,000 / #points. Measured with
 * an earlier joint network at threshold 3e-5: val IoU 54.0 -> 54.8% (270 models; the square root of
 * the ratio: 54.4%), CC0 35.3 -> 36.4% (64), CC0 humanoids read as bipeds 6 -> 11 of 30. */
export const DENSITY_REFERENCE_POINTS = 1000;

/** The joints (#J x 3, normalised frame, densest first) at each density threshold (meant for
 * DENSITY_REFERENCE_POINTS points), from one convergence of the mean-shift; no count checks
 * (clusterJoints makes them). */
export function clusterAtThresholds(core: RignetCore, field: JointField, net: NetMesh, o: Omit<ClusterOptions, 'threshold'>, thresholds: readonly number[]): Float32Array[] {
  const c = core.forStage('joints');
  const nV = field.attention.length;
  const inside = c.inside(net.positions, net.faces, field.displaced);
  let keep: number[] = [];
  for (let i = 0; i < nV; i++) if (field.attention[i] > 1e-3 && inside[i]) keep.push(i);
  // An open or inverted mesh can make every point "outside": fall back to attention alone.
  if (keep.length === 0) for (let i = 0; i < nV; i++) if (field.attention[i] > 1e-3) keep.push(i);
  if (keep.length === 0) keep = Array.from({ length: nV }, (_, i) => i);
  const points = new Float32Array(keep.length * 3), weights = new Float32Array(keep.length);
  keep.forEach((v, i) => {
    points.set(field.displaced.subarray(3 * v, 3 * v + 3), 3 * i);
    weights[i] = Math.max(field.attention[v], 1e-6);
  });
  const options = { bandwidth: o.bandwidth ?? DEFAULT_BANDWIDTH ?? field.bandwidth, symmetric: o.symmetry ?? true };
  const perPoints = DENSITY_REFERENCE_POINTS / keep.length;
  return c.meanShiftAtThresholds(points, weights, options, thresholds.map((t) => Math.min(1, t * perPoints))).map((r) => r.joints);
}

/** Why #J joints cannot be rigged (none, too many, too many weights), or null when they can. */
export function jointCountProblem(nJ: number, net: NetMesh): RigError | null {
  if (nJ === 0) return new RigError('joints', 'NO_JOINTS', 'no joint found: lower the density threshold');
  if (nJ > MAX_JOINTS) {
    return new RigError('joints', 'TOO_MANY_JOINTS', `${nJ} joints found (at most ${MAX_JOINTS}): raise the bandwidth or the density threshold`);
  }
  return weightBudgetExceeded(nJ, net, 'joints', 'raise the bandwidth or the density threshold for fewer joints');
}

/** -> joints #J x 3, normalised frame, densest first. Notes for the user go to `warnings`. */
export function clusterJoints(core: RignetCore, net: NetMesh, field: JointField, o: ClusterOptions = {}, warnings: string[] = []): Float32Array {
  // The fallback's thresholds come from the same converged seeds: all in one core call.
  const ladder = o.threshold === undefined ? thresholdLadder(DEFAULT_THRESHOLD) : [o.threshold];
  const results = clusterAtThresholds(core, field, net, o, ladder);
  let threshold = ladder[0]!, joints = results[0]!;
  const found = joints.length / 3;
  // Only the default moves: a rung at a time towards the allowed joint count, within its bounds,
  // and never past it into the other problem (too many -> too few, or the reverse).
  const lower = found < MIN_DEFAULT_JOINTS, raise = found > MAX_JOINTS;
  if (lower || raise) {
    const tooFew = (j: Float32Array) => j.length / 3 < MIN_DEFAULT_JOINTS, tooMany = (j: Float32Array) => j.length / 3 > MAX_JOINTS;
    const outside = lower ? tooFew : tooMany, overshot = lower ? tooMany : tooFew;
    for (let t = 1; t < ladder.length && outside(joints); t++) {
      if (lower !== ladder[t]! < ladder[0]!) continue;  // the other direction's rungs
      if (overshot(results[t]!)) break;
      threshold = ladder[t]!;
      joints = results[t]!;
    }
    if (joints.length / 3 !== found) {
      warnings.push(`${found} joint${found === 1 ? '' : 's'} at the default density threshold ${DEFAULT_THRESHOLD}: ${lower ? 'lowered' : 'raised'} it to ${Number(threshold.toPrecision(2))} for ${joints.length / 3} (${raise ? `at most ${MAX_JOINTS}; ` : ''}the mesh may be unlike the training data: check the skeleton)`);
    }
  }
  const problem = jointCountProblem(joints.length / 3, net);
  if (problem) throw problem;
  return joints;
}
