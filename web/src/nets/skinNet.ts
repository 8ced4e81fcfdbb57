/** Skin network: per vertex, a distribution over its skin_k nearest bones (rn_skin_features order). */
import { runNet, type Nets } from './netSession';

/** features #V x (3 + 8k) -> #V x k probabilities. surface: #V x 4 outward normal and inward
 * thickness (preprocess.ts), fed only to a network trained with them. */
export async function runSkinNet(nets: Nets, features: Float32Array, oneRing: Int32Array, geoNeighbors: Int32Array, k: number, surface: Float32Array): Promise<Float32Array> {
  const nV = oneRing.length / nets.features.ring_k;
  const inputs: Parameters<typeof runNet>[2] = {
    skin_features: { data: features, dims: [nV, 3 + 8 * k] },
    one_ring: { data: oneRing, dims: [nV, oneRing.length / nV] },
    geo_neighbors: { data: geoNeighbors, dims: [nV, geoNeighbors.length / nV] },
  };
  if (nets.sessions.skin.inputNames.includes('surface')) inputs.surface = { data: surface, dims: [nV, 4] };
  const out = await runNet(nets, 'skin', inputs);
  return out.skin_weights;
}
