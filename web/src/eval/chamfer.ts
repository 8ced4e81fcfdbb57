/**
 * Nearest-neighbour distances between point sets and the Chamfer figures built on them
 * (docs/EVALUATION.md, CD-J2J / CD-J2B / CD-B2B).
 *
 * Brute force on purpose: the sets are joints (tens) and bone samples (a few thousand at spacing
 * 0.005 in the unit box), so the O(A B) scan is milliseconds and has no tree to get wrong.
 * Points are #N x 3 flat, in the same (normalised) frame.
 */

/** For each of the #A points of from, the Euclidean distance to its nearest point of to (#B >= 1). */
export function nearestDistances(from: Float32Array, to: Float32Array): Float64Array {
  const a = checkedCount(from, 'from');
  const b = checkedCount(to, 'to');
  if (b === 0) throw new Error('chamfer: the target point set is empty');
  const distances = new Float64Array(a);
  for (let i = 0; i < a; i++) {
    const x = from[3 * i];
    const y = from[3 * i + 1];
    const z = from[3 * i + 2];
    let best = Number.POSITIVE_INFINITY;
    for (let j = 0; j < b; j++) {
      const dx = to[3 * j] - x;
      const dy = to[3 * j + 1] - y;
      const dz = to[3 * j + 2] - z;
      const squared = dx * dx + dy * dy + dz * dz;
      if (squared < best) best = squared;
    }
    distances[i] = Math.sqrt(best);
  }
  return distances;
}

/** Mean over the points of from (#A >= 1) of the distance to the nearest point of to (#B >= 1). */
export function meanNearestDistance(from: Float32Array, to: Float32Array): number {
  const distances = nearestDistances(from, to);
  if (distances.length === 0) throw new Error('chamfer: the source point set is empty');
  let sum = 0;
  for (let i = 0; i < distances.length; i++) sum += distances[i];
  return sum / distances.length;
}

/**
 * Symmetric Chamfer distance, halved: (mean a -> nearest b + mean b -> nearest a) / 2.
 * Both sets non-empty.
 */
export function symmetricChamfer(a: Float32Array, b: Float32Array): number {
  return (meanNearestDistance(a, b) + meanNearestDistance(b, a)) / 2;
}

function checkedCount(points: Float32Array, name: string): number {
  if (points.length % 3 !== 0) {
    throw new Error(`chamfer: ${name} has ${points.length} floats, not a multiple of 3`);
  }
  return points.length / 3;
}
