/** RootNet: softmax over joints of being the skeleton's root. */
import { runNet, type Nets } from './netSession';

/** joints #J x 3 -> #J probabilities. */
export async function runRootNet(nets: Nets, vertices: Float32Array, oneRing: Int32Array, geoNeighbors: Int32Array,
  joints: Float32Array): Promise<Float32Array> {
  const nV = vertices.length / 3, nJ = joints.length / 3;
  const out = await runNet(nets, 'root', {
    vertices: { data: vertices, dims: [nV, 3] },
    one_ring: { data: oneRing, dims: [nV, oneRing.length / nV] },
    geo_neighbors: { data: geoNeighbors, dims: [nV, geoNeighbors.length / nV] },
    joints: { data: joints, dims: [nJ, 3] },
  });
  return out.root_prob;
}
