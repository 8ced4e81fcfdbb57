/** BoneNet: probability that two joints are connected by a bone. */
import { runNet, type Nets } from './netSession';

/** joints #J x 3, outside #J x #J (fraction of the straight segment outside the mesh)
 * -> #J x #J symmetric probabilities. */
export async function runBoneNet(nets: Nets, vertices: Float32Array, oneRing: Int32Array, geoNeighbors: Int32Array,
  joints: Float32Array, outside: Float32Array): Promise<Float32Array> {
  const nV = vertices.length / 3, nJ = joints.length / 3;
  const out = await runNet(nets, 'bone', {
    vertices: { data: vertices, dims: [nV, 3] },
    one_ring: { data: oneRing, dims: [nV, oneRing.length / nV] },
    geo_neighbors: { data: geoNeighbors, dims: [nV, geoNeighbors.length / nV] },
    joints: { data: joints, dims: [nJ, 3] },
    outside: { data: outside, dims: [nJ, nJ] },
  });
  return out.bone_prob;
}
