/** Joint network: per vertex a displaced point (towards the nearest joint) and an attention
 * weight, plus the learnt mean-shift bandwidth. Inputs in normalised space. */
import { runNet, type Nets } from './netSession';

export interface JointField {
  /** #V x 3 displaced vertices q = v + d. */
  displaced: Float32Array;
  /** #V attention in [0, 1]. */
  attention: Float32Array;
  /** The learnt bandwidth h. */
  bandwidth: number;
}

/** vertices #V x 3, oneRing #V x ring_k, geoNeighbors #V x geo_k. */
export async function runJointNet(nets: Nets, vertices: Float32Array, oneRing: Int32Array, geoNeighbors: Int32Array): Promise<JointField> {
  const nV = vertices.length / 3;
  const out = await runNet(nets, 'joint', {
    vertices: { data: vertices, dims: [nV, 3] },
    one_ring: { data: oneRing, dims: [nV, oneRing.length / nV] },
    geo_neighbors: { data: geoNeighbors, dims: [nV, geoNeighbors.length / nV] },
  });
  return { displaced: out.displaced, attention: out.attention, bandwidth: out.bandwidth[0] };
}
