/**
 * Deterministic benchmark inputs of a chosen vertex count, made from a built-in sample with no
 * external data: quadric simplification (rn_simplify) to go down; midpoint subdivision (every
 * triangle into four, one new vertex per edge) until the count passes the target, then
 * simplification to the target, to go up. The same input gives the same mesh on every machine.
 */
import type { RignetCore } from '../core/rignetCore';
import type { TriangleMesh } from '../rig/types';

/** Targets of `rignet bench` (vertices). */
export const BENCH_SIZES = [1000, 5000, 20000, 100000];

/** A mesh within this fraction of the target is used as it is. */
const CLOSE_ENOUGH = 0.05;

/** Loop-free midpoint subdivision: #V + #E vertices, 4 #F faces, the surface unchanged. */
export function midpointSubdivide(mesh: TriangleMesh): TriangleMesh {
  const nV = mesh.positions.length / 3, nF = mesh.faces.length / 3;
  const midpoint = new Map<number, number>();
  const positions: number[] = Array.from(mesh.positions);
  // Edge key: (lo, hi) packed in one exact double (vertex indices stay far below 2^26).
  const mid = (a: number, b: number): number => {
    const key = a < b ? a * 67108864 + b : b * 67108864 + a;
    let m = midpoint.get(key);
    if (m === undefined) {
      m = positions.length / 3;
      for (let c = 0; c < 3; c++) positions.push((mesh.positions[3 * a + c] + mesh.positions[3 * b + c]) / 2);
      midpoint.set(key, m);
    }
    return m;
  };
  if (nV >= 67108864) throw new Error('midpointSubdivide: too many vertices');
  const faces = new Int32Array(12 * nF);
  for (let f = 0; f < nF; f++) {
    const a = mesh.faces[3 * f], b = mesh.faces[3 * f + 1], c = mesh.faces[3 * f + 2];
    const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    faces.set([a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca], 12 * f);
  }
  return { positions: new Float32Array(positions), faces };
}

/** The sample at about `target` vertices (within CLOSE_ENOUGH, or exactly after simplification). */
export function meshOfSize(core: RignetCore, sample: TriangleMesh, target: number): TriangleMesh {
  let mesh = sample;
  const count = (m: TriangleMesh) => m.positions.length / 3;
  while (count(mesh) < target * (1 - CLOSE_ENOUGH)) mesh = midpointSubdivide(mesh);
  if (Math.abs(count(mesh) - target) <= CLOSE_ENOUGH * target) return mesh;
  return core.simplify(mesh.positions, mesh.faces, target);
}
