/**
 * Median of a list of numbers: the middle value, or the mean of the two middle values for an even
 * count. Used for the shape-diameter fallback, a data set's seconds per model and the benchmarks'
 * timings, where one slow outlier (a first run compiling wasm, a huge mesh) must not move the figure.
 *
 * values: any length >= 1, all finite; returns NaN for an empty list so callers decide what that
 * means (they check for it rather than report it).
 */
export function median(values: ArrayLike<number>): number {
  const n = values.length;
  if (n === 0) return Number.NaN;
  const sorted = Float64Array.from(values).sort();
  const mid = n >> 1;
  return n % 2 === 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}
