/**
 * Sparse influences (k per vertex) -> the dense #V x #J weight matrix the skinning metrics compare,
 * optionally through a vertex map (the pipeline's repaired mesh numbers vertices its own way) and a
 * joint map (a reference restricted to its deforming joints).
 */
import type { SkinInfluences } from '../base/types';

export interface DenseWeightOptions {
  /** #V output vertices: the row of influences each takes; -1 leaves the row zero. Default identity. */
  vertexMap?: Int32Array;
  /** Per influence joint index: its column, -1 to drop it. Default identity. */
  jointMap?: Int32Array;
}

/** Returns #V x jointCount row-major; vertexCount is the output's #V. */
export function denseWeights(influences: SkinInfluences, vertexCount: number, jointCount: number,
  o: DenseWeightOptions = {}): Float32Array {
  const { k, joints, weights } = influences;
  const rows = joints.length / k;
  const dense = new Float32Array(vertexCount * jointCount);
  for (let v = 0; v < vertexCount; v++) {
    const r = o.vertexMap ? o.vertexMap[v] : v;
    if (r < 0) continue;
    if (r >= rows) throw new Error(`denseWeights: vertex ${v} maps to row ${r} of ${rows}`);
    for (let s = 0; s < k; s++) {
      const w = weights[r * k + s];
      if (w === 0) continue;
      const j = o.jointMap ? o.jointMap[joints[r * k + s]] : joints[r * k + s];
      if (j < 0) continue;
      if (j >= jointCount) throw new Error(`denseWeights: joint ${j} of ${jointCount}`);
      dense[v * jointCount + j] += w;
    }
  }
  return dense;
}
