/**
 * Stage 3, connectivity (RigNet): BoneNet gives each joint pair a bone probability, RootNet the
 * root; the skeleton is the minimum spanning tree from the root with edge cost -log p, where a bone
 * whose straight segment leaves the mesh costs more; symmetric mode mirrors bones across x = 0.
 */
import type { RignetCore } from '../core/rignetCore';
import { runBoneNet } from '../nets/boneNet';
import type { Nets } from '../nets/netSession';
import { runRootNet } from '../nets/rootNet';
import type { NetMesh } from './preprocess';

/** Cost added per unit of segment length fraction outside the mesh. */
const OUTSIDE_PENALTY = 4;

/** #J x #J fraction of each straight joint-to-joint segment outside the mesh (diagonal 0). */
export function pairOutsideFractions(core: RignetCore, net: NetMesh, joints: Float32Array, samples: number): Float32Array {
  const nJ = joints.length / 3;
  const pairs: [number, number][] = [];
  for (let i = 0; i < nJ; i++) for (let j = i + 1; j < nJ; j++) pairs.push([i, j]);
  const a = new Float32Array(pairs.length * 3), b = new Float32Array(pairs.length * 3);
  pairs.forEach(([i, j], p) => {
    a.set(joints.subarray(3 * i, 3 * i + 3), 3 * p);
    b.set(joints.subarray(3 * j, 3 * j + 3), 3 * p);
  });
  const frac = pairs.length ? core.segmentOutsideFraction(net.positions, net.faces, a, b, samples) : new Float32Array(0);
  const out = new Float32Array(nJ * nJ);
  pairs.forEach(([i, j], p) => { out[i * nJ + j] = out[j * nJ + i] = frac[p]; });
  return out;
}

export interface Connectivity {
  parents: Int32Array;
  root: number;
  boneProb: Float32Array;
  rootProb: Float32Array;
}

/** joints: #J x 3 normalised. A fixed root (user's choice) overrides RootNet. */
export async function connectJoints(core: RignetCore, nets: Nets, net: NetMesh, joints: Float32Array,
  o: { symmetry?: boolean; root?: number } = {}): Promise<Connectivity> {
  const c = core.forStage('connectivity');
  const nJ = joints.length / 3;
  if (nJ === 1) return { parents: Int32Array.of(-1), root: 0, boneProb: Float32Array.of(0), rootProb: Float32Array.of(1) };
  const outside = pairOutsideFractions(c, net, joints, nets.features.outside_samples);
  const boneProb = await runBoneNet(nets, net.positions, net.oneRing, net.geoNeighbors, joints, outside);
  const rootProb = await runRootNet(nets, net.positions, net.oneRing, net.geoNeighbors, joints);
  let root = o.root ?? 0;
  if (o.root === undefined) for (let j = 1; j < nJ; j++) if (rootProb[j] > rootProb[root]) root = j;
  const cost = new Float32Array(nJ * nJ);
  for (let i = 0; i < nJ * nJ; i++) cost[i] = -Math.log(Math.max(boneProb[i], 1e-9)) + OUTSIDE_PENALTY * outside[i];
  const parents = c.minimumSpanningTree(cost, nJ, root, joints, o.symmetry ?? true);
  return { parents, root, boneProb, rootProb };
}
