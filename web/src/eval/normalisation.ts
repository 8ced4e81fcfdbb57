/**
 * The metrics' common frame (docs/EVALUATION.md): every distance is measured after scaling by
 * 1 / the longest bounding-box side of the reference mesh. The RigNet data are already normalised
 * (scale 1 up to rounding); meshes from elsewhere (game rigs, user uploads) are not, and without this
 * their Chamfer figures would be in arbitrary units.
 *
 * Only the scale matters: the figures are distances and ratios, invariant to a common translation.
 */

/** vertices: #V x 3 reference mesh positions. Returns 1 / longest bounding-box side. */
export function normalisationScale(vertices: Float32Array): number {
  if (vertices.length === 0 || vertices.length % 3 !== 0) {
    throw new Error(`normalisation: ${vertices.length} vertex floats`);
  }
  let longest = 0;
  for (let c = 0; c < 3; c++) {
    let lo = Number.POSITIVE_INFINITY;
    let hi = Number.NEGATIVE_INFINITY;
    for (let i = c; i < vertices.length; i += 3) {
      if (vertices[i] < lo) lo = vertices[i];
      if (vertices[i] > hi) hi = vertices[i];
    }
    longest = Math.max(longest, hi - lo);
  }
  if (!(longest > 0) || !Number.isFinite(longest)) {
    throw new Error(`normalisation: the reference mesh has no extent (longest side ${longest})`);
  }
  return 1 / longest;
}

/**
 * A scaled copy of any positions or lengths (#N x 3 points, #G shape diameters, ...): every entry
 * times scale; NaN stays NaN (a missing diameter stays missing).
 */
export function scaled(values: Float32Array, scale: number): Float32Array {
  const out = new Float32Array(values.length);
  for (let i = 0; i < values.length; i++) out[i] = values[i] * scale;
  return out;
}
