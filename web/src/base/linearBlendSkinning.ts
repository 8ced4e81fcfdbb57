/**
 * Linear blend skinning: x'_v = sum_j w_vj T_j x_v, with T_j the rest-to-posed transform of joint j
 * (forwardKinematics.ts). The skinning metrics deform the mesh with it under random poses.
 *
 * Weights are used as given (no renormalisation), so the map is linear in the weights: skinning with
 * (w_ref - w_pred) gives the difference of the two deformed meshes directly, without cancellation.
 */

/**
 * vertices: #V x 3 rest positions; weights: #V x #J row-major; transforms: #J x 12 (3 x 4 [R | t]).
 * out: #V x 3 destination (Float64Array for exact differences), allocated as Float32Array when omitted.
 * Returns out.
 */
export function linearBlendSkinning<T extends Float32Array | Float64Array = Float32Array>(
  vertices: Float32Array,
  weights: ArrayLike<number>,
  transforms: Float64Array,
  out?: T,
): T {
  const vertexCount = vertices.length / 3;
  const jointCount = transforms.length / 12;
  if (!Number.isInteger(vertexCount) || !Number.isInteger(jointCount)) {
    throw new Error('linearBlendSkinning: vertices or transforms have a partial entry');
  }
  if (weights.length !== vertexCount * jointCount) {
    throw new Error(
      `linearBlendSkinning: ${weights.length} weights for ${vertexCount} vertices x ${jointCount} joints`,
    );
  }
  const result = (out ?? new Float32Array(3 * vertexCount)) as T;
  if (result.length !== 3 * vertexCount) {
    throw new Error(`linearBlendSkinning: out has ${result.length} floats, expected ${3 * vertexCount}`);
  }
  for (let v = 0; v < vertexCount; v++) {
    const x = vertices[3 * v];
    const y = vertices[3 * v + 1];
    const z = vertices[3 * v + 2];
    let ox = 0;
    let oy = 0;
    let oz = 0;
    const row = v * jointCount;
    for (let j = 0; j < jointCount; j++) {
      const w = weights[row + j];
      if (w === 0) continue; // most weights are zero: skip their 12 multiplies
      const t = 12 * j;
      ox += w * (transforms[t] * x + transforms[t + 1] * y + transforms[t + 2] * z + transforms[t + 3]);
      oy += w * (transforms[t + 4] * x + transforms[t + 5] * y + transforms[t + 6] * z + transforms[t + 7]);
      oz += w * (transforms[t + 8] * x + transforms[t + 9] * y + transforms[t + 10] * z + transforms[t + 11]);
    }
    result[3 * v] = ox;
    result[3 * v + 1] = oy;
    result[3 * v + 2] = oz;
  }
  return result;
}
