/**
 * Stage 4, skinning (RigNet): volumetric geodesic distances from the network-resolution vertices
 * to every bone pick each vertex's k nearest bones; the skin network spreads the vertex's weight
 * over them; the weights are smoothed over the one-ring, carried to every full-resolution vertex by
 * barycentric interpolation on the simplified surface (smooth, not blocky), thresholded at
 * SKIN_RELATIVE_THRESHOLD x the vertex's largest weight, renormalised and cut to the 8 largest influences.
 */
import type { RignetCore } from '../core/rignetCore';
import type { Nets } from '../nets/netSession';
import { runSkinNet } from '../nets/skinNet';
import type { Prepared } from './preprocess';
import type { SkinInfluences } from './types';

export const INFLUENCES_PER_VERTEX = 8;

/**
 * Influences below this fraction of a vertex's largest weight are dropped. The paper's 0.35 suits
 * its network; ours spreads more weight over the 5 bones, so it was chosen again on the first 80 val
 * models (`rignet eval --list val.txt --limit 80`, session 3; precision / recall % / avg L1):
 * 0.35: 78.0 / 88.7 / 0.383; 0.5: 83.1 / 83.7 / 0.363; 0.65: 86.7 / 78.9 / 0.359; 0.5 without the
 * one-ring smoothing: 84.2 / 77.6 / 0.405. 0.5 is where precision meets recall; on the CC0 set it
 * gives 81.8 / 56.0 / 0.672 against 78.6 / 63.5 / 0.667 at 0.35.
 */
export const SKIN_RELATIVE_THRESHOLD = 0.5;

/** joints: #J x 3 normalised, parents #J. -> influences on prepared.mesh (full resolution). */
export async function predictSkin(core: RignetCore, nets: Nets, p: Prepared, joints: Float32Array, parents: Int32Array,
  o: { relativeThreshold?: number } = {}): Promise<SkinInfluences> {
  const c = core.forStage('skinning');
  const k = nets.features.skin_k, nJ = parents.length;
  const net = p.net, nNet = net.positions.length / 3;
  const distances = c.volumetricGeodesic(net.positions, net.faces, joints, parents);
  const { bones, features } = c.skinFeatures(net.positions, joints, parents, distances, k);
  const probs = await runSkinNet(nets, features, net.oneRing, net.geoNeighbors, k);
  // The k slots -> a dense #V x #J row (a bone repeated when #J < k adds up).
  const dense = new Float32Array(nNet * nJ);
  for (let v = 0; v < nNet; v++) for (let s = 0; s < k; s++) dense[v * nJ + bones[v * k + s]] += probs[v * k + s];
  const smooth = c.skinPostprocess(net.faces, nNet, dense, nJ, 0, 1);
  const nV = p.normalized.length / 3;
  const kOut = Math.min(INFLUENCES_PER_VERTEX, nJ);
  // Carried to the full mesh, thresholded, cut to kOut: inside the core (the #V x #J matrix stays there).
  const top = c.transferInfluences(net.faces, smooth, nJ, p.transfer, p.mesh.faces, nV, o.relativeThreshold ?? SKIN_RELATIVE_THRESHOLD, kOut);
  return { k: kOut, joints: Uint16Array.from(top.joints), weights: top.weights };
}
