/**
 * Separate rigid pieces move with one bone: a mech plate, a sword in a hand, an eye, a button. A
 * piece of the mesh (a connected component of the repaired mesh) through whose inside at most one
 * bone passes, and which holds no joint, has nowhere to bend, so every vertex of it takes one
 * bone: the one with the largest share of the piece's weight, by surface area. (The geometry says
 * whether a piece can bend; which bone it follows is the weights' word: a bone's segment that
 * only grazes a piece is no evidence against a confident network.) A piece that holds a joint or
 * two bones spans a joint and keeps its blended weights; so does a mesh of one piece, where
 * nothing is separate. (A joint's influence is the bone starting at it; the segment
 * parents[j] -> j belongs to the influence parents[j]; a leaf's, to a short tail past it.)
 */
import type { SkinInfluences, TriangleMesh } from '../base/types';
import { withLeafTails } from '../base/leafTails';
import type { RignetCore } from '../core/rignetCore';

/** Leaf tail length over the leaf's own bone: a leaf's influence reaches past its joint (a head
 * beyond the head joint, a finger tip), which a point alone would not show inside a piece. */
const LEAF_TAIL = 0.5;

/** Per piece: the influence all its vertices take, or -1 where it keeps its weights. */
export function rigidPieceBones(core: RignetCore, mesh: TriangleMesh, joints: Float32Array, parents: Int32Array,
  influences: SkinInfluences): { component: Int32Array; bone: Int32Array } {
  const nV = mesh.positions.length / 3, nJ = parents.length;
  const { component, count } = core.connectedComponents(mesh.faces, nV);
  const bone = new Int32Array(count).fill(-1);
  if (count < 2) return { component, bone };
  const tailed = withLeafTails(joints, parents, LEAF_TAIL);
  const nT = tailed.parents.length, owner = tailed.owner;
  const inside = core.bonesInPieces(mesh.positions, mesh.faces, component, count, tailed.joints, tailed.parents);
  const share = weightShares(mesh, component, count, influences, nJ);
  for (let c = 0; c < count; c++) {
    const held = new Set<number>();
    for (let j = 0; j < nT; j++) {
      // A joint inside also ends its segment inside: both its influence and its parent's are
      // held. A tail's end stands for its leaf.
      if (inside.joints[c * nT + j]) held.add(owner[j]!);
      if (inside.bones[c * nT + j]) held.add(owner[tailed.parents[j]!]!);
    }
    if (held.size < 2) bone[c] = largest(share, c * nJ, nJ);
  }
  return { component, bone };
}

/** The influences with every rigid piece's vertices bound wholly to its bone. */
export function makePiecesRigid(core: RignetCore, mesh: TriangleMesh, joints: Float32Array, parents: Int32Array,
  influences: SkinInfluences): SkinInfluences {
  const { component, bone } = rigidPieceBones(core, mesh, joints, parents, influences);
  if (!bone.some((b) => b >= 0)) return influences;
  const { k } = influences;
  const out = { k, joints: influences.joints.slice(), weights: influences.weights.slice() };
  for (let v = 0; v < component.length; v++) {
    const b = bone[component[v]!]!;
    if (b < 0) continue;
    out.joints.fill(b, v * k, v * k + k);
    out.weights.fill(0, v * k, v * k + k);
    out.weights[v * k] = 1;
  }
  return out;
}

/** #pieces x #J: each piece's weight per influence, each vertex counting with a third of the area
 * of its faces (so a densely tessellated corner does not outvote the rest). */
function weightShares(mesh: TriangleMesh, component: Int32Array, count: number, w: SkinInfluences, nJ: number): Float64Array {
  const p = mesh.positions, f = mesh.faces;
  const area = new Float64Array(p.length / 3);
  for (let t = 0; t < f.length; t += 3) {
    const a = f[t]! * 3, b = f[t + 1]! * 3, c = f[t + 2]! * 3;
    const ux = p[b]! - p[a]!, uy = p[b + 1]! - p[a + 1]!, uz = p[b + 2]! - p[a + 2]!;
    const vx = p[c]! - p[a]!, vy = p[c + 1]! - p[a + 1]!, vz = p[c + 2]! - p[a + 2]!;
    const third = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 6;
    area[f[t]!] += third; area[f[t + 1]!] += third; area[f[t + 2]!] += third;
  }
  const share = new Float64Array(count * nJ);
  for (let v = 0; v < area.length; v++) {
    for (let s = 0; s < w.k; s++) share[component[v]! * nJ + w.joints[v * w.k + s]!] += area[v]! * w.weights[v * w.k + s]!;
  }
  return share;
}

function largest(a: Float64Array, start: number, n: number): number {
  let best = 0;
  for (let j = 1; j < n; j++) if (a[start + j]! > a[start + best]!) best = j;
  return best;
}
