/**
 * Stage 4, skinning (RigNet): volumetric geodesic distances from the network-resolution vertices
 * to every bone pick each vertex's k nearest bones; the skin network spreads the vertex's weight
 * over them; the weights are averaged over the one-ring, carried to every full-resolution vertex
 * by barycentric interpolation on the simplified surface (smooth, not blocky), thresholded at a
 * fraction of the vertex's largest weight, renormalised and cut to the 8 largest influences (the
 * passes and the fraction: skinningDefaults.ts). RigSession.skin then makes separate rigid pieces
 * move with one bone (rigidPieces.ts).
 *
 * Two steps, so that post-processings can be compared on one network run
 * (scripts/choose-skinning.ts).
 */
import type { SkinInfluences } from '../base/types';
import type { RignetCore } from '../core/rignetCore';
import { withTails } from '../base/leafTails';
import type { FeatureConfig, Nets } from '../nets/netSession';
import { runSkinNet } from '../nets/skinNet';
import type { Prepared } from './preprocess';
import { SKIN_RELATIVE_THRESHOLD, SKIN_SMOOTHING_ITERATIONS } from './skinningDefaults';

export const INFLUENCES_PER_VERTEX = 8;

/** The network's weights at its resolution: #net vertices x #J, rows summing to 1. */
export interface SkinField {
  weights: Float32Array;
  jointCount: number;
}

/** Distance given to the tails' own columns so they are never among a vertex's k nearest bones (a
 * skeleton of fewer than k bones aside): a tail only lengthens its leaf's bone. */
const FAR = 1e6;

/** The skin network's input on a skeleton (models/rignet/features.py skin_inputs, the same steps):
 * with the network's leaf tails each inside leaf gets a virtual child at its tail, so its bone is
 * the segment to it; bone indices of virtual joints map to their leaf through `owner`. */
export function skinInputs(core: RignetCore, features: FeatureConfig, positions: Float32Array, faces: Int32Array,
  joints: Float32Array, parents: Int32Array): { bones: Int32Array; features: Float32Array; owner: Int32Array } {
  const c = core.forStage('skinning');
  const nJ = parents.length;
  const tailed = (features.leaf_tail_length ?? 0) > 0
    ? withTails(joints, parents, c.leafTails(positions, faces, joints, parents, features.leaf_tail_surface ?? 0, features.leaf_tail_length!))
    : { joints, parents, owner: Int32Array.from(parents, (_, j) => j) };
  const nT = tailed.parents.length;
  const distances = c.volumetricGeodesic(positions, faces, tailed.joints, tailed.parents);
  if (nT > nJ) for (let v = 0; v < distances.length / nT; v++) distances.fill(FAR, v * nT + nJ, (v + 1) * nT);
  const k = features.skin_k;
  const { bones, features: x } = c.skinFeatures(positions, tailed.joints, tailed.parents, distances, k);
  // A tailed leaf is still a leaf: its flag stays, only its bone's end moved.
  const tailedLeaf = new Uint8Array(nT);
  for (let j = nJ; j < nT; j++) tailedLeaf[tailed.parents[j]!] = 1;
  for (let i = 0; i < bones.length; i++) if (tailedLeaf[bones[i]!]) x[Math.floor(i / k) * (3 + 8 * k) + 3 + 8 * (i % k) + 7] = 1;
  return { bones, features: x, owner: tailed.owner };
}

/** joints: #J x 3 normalised, parents #J. -> the network's weights on p.net. */
export async function skinField(core: RignetCore, nets: Nets, p: Prepared, joints: Float32Array, parents: Int32Array): Promise<SkinField> {
  const k = nets.features.skin_k, nJ = parents.length;
  const net = p.net, nNet = net.positions.length / 3;
  const { bones, features, owner } = skinInputs(core, nets.features, net.positions, net.faces, joints, parents);
  const probs = await runSkinNet(nets, features, net.oneRing, net.geoNeighbors, k, net.surface);
  // The k slots -> a dense #V x #J row (a bone repeated when #J < k adds up; a tail's to its leaf).
  const dense = new Float32Array(nNet * nJ);
  for (let v = 0; v < nNet; v++) for (let s = 0; s < k; s++) dense[v * nJ + owner[bones[v * k + s]!]!] += probs[v * k + s]!;
  return { weights: dense, jointCount: nJ };
}

export interface SkinPostprocessing {
  /** Influences below this fraction of the vertex's largest are dropped. */
  relativeThreshold?: number;
  /** One-ring averaging passes on the network's mesh. */
  smoothingIterations?: number;
}

/** The field smoothed, carried to every vertex of p.mesh, thresholded, renormalised, cut to
 * INFLUENCES_PER_VERTEX. */
export function skinInfluences(core: RignetCore, p: Prepared, field: SkinField, o: SkinPostprocessing = {}): SkinInfluences {
  const c = core.forStage('skinning');
  const nJ = field.jointCount, nV = p.normalized.length / 3, nNet = p.net.positions.length / 3;
  const kOut = Math.min(INFLUENCES_PER_VERTEX, nJ);
  const smooth = c.skinPostprocess(p.net.faces, nNet, field.weights, nJ, 0, o.smoothingIterations ?? SKIN_SMOOTHING_ITERATIONS);
  // Inside the core: the full-resolution #V x #J matrix stays there.
  const top = c.transferInfluences(p.net.faces, smooth, nJ, p.transfer, p.mesh.faces, nV, o.relativeThreshold ?? SKIN_RELATIVE_THRESHOLD, kOut);
  return { k: kOut, joints: Uint16Array.from(top.joints), weights: top.weights };
}
