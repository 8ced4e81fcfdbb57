/**
 * Skinning baseline (a), the floor: each vertex weighted to its nearest bones by inverse squared
 * distance, w_vj ~ 1 / max(d(v, bone_j)^2, eps), the `maxInfluences` largest kept (default 4) and
 * renormalised. No visibility, no geodesics, no learning.
 *
 * Bones follow the pipeline's convention (RigNet: rn_volumetric_geodesic, rn_skin_features): joint
 * j's bone is the segments from j to each of its children; a leaf's is the zero-length bone at the
 * joint itself (the RigNet data do weight some leaves, e.g. heads). So a vertex's weight goes to the
 * joint its nearest bone starts at, as in the data.
 */

/** Squared distance floor, in squared input units: a vertex on a bone would otherwise divide by 0. */
const MIN_SQUARED_DISTANCE = 1e-12;

/**
 * vertices: #V x 3; joints: #J x 3 and parents #J (-1 at the root), all in one frame.
 * Returns #V x #J row-major weights, rows summing to 1, at most maxInfluences non-zero per row.
 */
export function inverseDistanceSkinning(vertices: Float32Array, joints: Float32Array, parents: Int32Array,
  maxInfluences = 4): Float32Array {
  const nV = vertices.length / 3, nJ = parents.length;
  if (joints.length !== 3 * nJ) throw new Error(`inverseDistanceSkinning: ${joints.length} joint floats for ${nJ} parents`);
  if (nJ === 0) throw new Error('inverseDistanceSkinning: no joint');
  const children: number[][] = Array.from({ length: nJ }, () => []);
  for (let j = 0; j < nJ; j++) if (parents[j] >= 0) children[parents[j]].push(j);

  const k = Math.min(maxInfluences, nJ);
  const weights = new Float32Array(nV * nJ);
  const inverse = new Float64Array(nJ);
  const order = new Int32Array(nJ);
  for (let v = 0; v < nV; v++) {
    const x = vertices[3 * v], y = vertices[3 * v + 1], z = vertices[3 * v + 2];
    for (let j = 0; j < nJ; j++) {
      let best = Infinity;
      if (children[j].length === 0) best = squaredPointDistance(x, y, z, joints, j);
      for (const c of children[j]) best = Math.min(best, squaredSegmentDistance(x, y, z, joints, j, c));
      inverse[j] = 1 / Math.max(best, MIN_SQUARED_DISTANCE);
      order[j] = j;
    }
    // The k largest (ties: lower joint first), by partial selection: k is tiny.
    let sum = 0;
    for (let s = 0; s < k; s++) {
      let pick = s;
      for (let t = s + 1; t < nJ; t++) {
        const a = order[t], b = order[pick];
        if (inverse[a] > inverse[b] || (inverse[a] === inverse[b] && a < b)) pick = t;
      }
      [order[s], order[pick]] = [order[pick], order[s]];
      sum += inverse[order[s]];
    }
    for (let s = 0; s < k; s++) weights[v * nJ + order[s]] = inverse[order[s]] / sum;
  }
  return weights;
}

function squaredPointDistance(x: number, y: number, z: number, joints: Float32Array, j: number): number {
  const dx = x - joints[3 * j], dy = y - joints[3 * j + 1], dz = z - joints[3 * j + 2];
  return dx * dx + dy * dy + dz * dz;
}

/** Squared distance from (x, y, z) to the segment joint a -> joint b. */
function squaredSegmentDistance(x: number, y: number, z: number, joints: Float32Array, a: number, b: number): number {
  const ax = joints[3 * a], ay = joints[3 * a + 1], az = joints[3 * a + 2];
  const ex = joints[3 * b] - ax, ey = joints[3 * b + 1] - ay, ez = joints[3 * b + 2] - az;
  const length2 = ex * ex + ey * ey + ez * ez;
  let t = length2 > 0 ? ((x - ax) * ex + (y - ay) * ey + (z - az) * ez) / length2 : 0;
  t = Math.min(1, Math.max(0, t));
  const dx = x - (ax + t * ex), dy = y - (ay + t * ey), dz = z - (az + t * ez);
  return dx * dx + dy * dy + dz * dz;
}
