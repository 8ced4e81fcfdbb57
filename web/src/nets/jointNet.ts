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

export interface JointNetInput {
  /** #V x 3 normalised vertices. */
  positions: Float32Array;
  /** #V x ring_k and #V x geo_k neighbour lists. */
  oneRing: Int32Array;
  geoNeighbors: Int32Array;
  /** #V x 4 outward normal and inward thickness; fed only to a network trained with them. */
  surface: Float32Array;
}

export async function runJointNet(nets: Nets, m: JointNetInput): Promise<JointField> {
  const nV = m.positions.length / 3;
  const inputs: Parameters<typeof runNet>[2] = {
    vertices: { data: m.positions, dims: [nV, 3] },
    one_ring: { data: m.oneRing, dims: [nV, m.oneRing.length / nV] },
    geo_neighbors: { data: m.geoNeighbors, dims: [nV, m.geoNeighbors.length / nV] },
  };
  if (nets.sessions.joint.inputNames.includes('surface')) inputs.surface = { data: m.surface, dims: [nV, m.surface.length / nV] };
  const out = await runNet(nets, 'joint', inputs);
  return { displaced: out.displaced, attention: out.attention, bandwidth: out.bandwidth[0] };
}
