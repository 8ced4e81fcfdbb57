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
import type { Nets } from '../nets/netSession';
import { runSkinNet } from '../nets/skinNet';
import type { Prepared } from './preprocess';
import { SKIN_RELATIVE_THRESHOLD, SKIN_SMOOTHING_ITERATIONS } from './skinningDefaults';

export const INFLUENCES_PER_VERTEX = 8;

/** The network's weights at its resolution: #net vertices x #J, rows summing to 1. */
export interface SkinField {
  weights: Float32Array;
  jointCount: number;
}

/** joints: #J x 3 normalised, parents #J. -> the network's weights on p.net. */
export async function skinField(core: RignetCore, nets: Nets, p: Prepared, joints: Float32Array, parents: Int32Array): Promise<SkinField> {
  const c = core.forStage('skinning');
  const k = nets.features.skin_k, nJ = parents.length;
  const net = p.net, nNet = net.positions.length / 3;
  const distances = c.volumetricGeodesic(net.positions, net.faces, joints, parents);
  const { bones, features } = c.skinFeatures(net.positions, joints, parents, distances, k);
  const probs = await runSkinNet(nets, features, net.oneRing, net.geoNeighbors, k, net.surface);
  // The k slots -> a dense #V x #J row (a bone repeated when #J < k adds up).
  const dense = new Float32Array(nNet * nJ);
  for (let v = 0; v < nNet; v++) for (let s = 0; s < k; s++) dense[v * nJ + bones[v * k + s]] += probs[v * k + s];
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
