/**
 * Deterministic seeded PRNG: mulberry32 (Tommy Ettinger's 32-bit generator, public domain).
 *
 * Why our own: Math.random cannot be seeded, and the deformation metric must give the same random
 * poses in Node, in every browser and on every run, so figures are reproducible and comparable
 * between methods. mulberry32 is one 32-bit state word, uses only Math.imul and shifts (exact in every
 * JS engine), and passes gjrand/PractRand far enough for choosing a few hundred rotations.
 *
 * Returns a function yielding uniform floats in [0, 1) (multiples of 2^-32).
 */
export function mulberry32(seed: number): () => number {
  let state = seed >>> 0;
  return function next(): number {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
