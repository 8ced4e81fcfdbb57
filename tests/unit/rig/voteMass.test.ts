import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { clusterJoints, vertexVoteMass } from '../../../web/src/rig/clusterJoints.ts';

/** A closed square tube (half-width 0.1) along y from 0 to 1, rings of 4 vertices at the heights
 * given, capped at both ends, outward facing. */
function tube(heights: number[]) {
  const r = 0.1, corners = [[-r, -r], [r, -r], [r, r], [-r, r]] as const;
  const p: number[] = [], f: number[] = [];
  for (const y of heights) for (const [x, z] of corners) p.push(x, y, z);
  for (let k = 0; k + 1 < heights.length; k++) for (let i = 0; i < 4; i++) {
    const a = 4 * k + i, b = 4 * k + ((i + 1) % 4), c = b + 4, d = a + 4;
    f.push(a, c, b, a, d, c);
  }
  const top = 4 * (heights.length - 1);
  f.push(0, 1, 2, 0, 2, 3, top, top + 2, top + 1, top, top + 3, top + 2);
  return { positions: Float32Array.from(p), faces: Int32Array.from(f) };
}

/** Rings every `step` below y = 0.5 and every step / denser above it. */
function rings(step: number, denser: number): number[] {
  const ys: number[] = [];
  for (let y = 0; y < 0.5 - 1e-9; y += step) ys.push(y);
  for (let y = 0.5; y < 1 + 1e-9; y += step / denser) ys.push(Math.min(y, 1));
  return ys;
}

/** The joint network's field as on a three-bone limb: every vertex votes for a point on the axis
 * pulled towards the middle of its third of the tube (1/6, 1/2, 5/6), attention 1. The middle
 * third straddles the density change at y = 0.5. */
function limbField(positions: Float32Array) {
  const nV = positions.length / 3, displaced = new Float32Array(3 * nV);
  for (let v = 0; v < nV; v++) {
    const y = positions[3 * v + 1]!, centre = (Math.min(2, Math.floor(3 * y)) + 0.5) / 3;
    displaced[3 * v + 1] = centre + 0.3 * (y - centre);
  }
  return { displaced, attention: new Float32Array(nV).fill(1), bandwidth: 0.1 };
}

function netOf(m: { positions: Float32Array; faces: Int32Array }) {
  return { ...m, oneRing: new Int32Array(0), geoNeighbors: new Int32Array(0), surface: new Float32Array(0), fullVertices: m.positions.length / 3 };
}

/** Joint heights, lowest first. */
function heights(joints: Float32Array): number[] {
  return Array.from({ length: joints.length / 3 }, (_, j) => joints[3 * j + 1]!).sort((a, b) => a - b);
}

describe('joint votes weigh by the surface a vertex stands for, not by the vertex', () => {
  let core: RignetCore;
  beforeAll(async () => { core = await loadCore(); });

  it('vertexVoteMass: a mean of 1, equal halves of the surface get equal mass however finely cut, and a foreign point cloud gets 1s', () => {
    const m = tube(rings(0.02, 10));
    const mass = vertexVoteMass(m, m.positions.length / 3);
    expect(mass.reduce((a, b) => a + b, 0) / mass.length).toBeCloseTo(1, 5);
    let below = 0, above = 0;
    mass.forEach((w, v) => { const y = m.positions[3 * v + 1]!; if (y < 0.5 - 1e-6) below += w; else if (y > 0.5 + 1e-6) above += w; });
    expect(above / below).toBeCloseTo(1, 1);
    expect(Array.from(vertexVoteMass(m, 7))).toEqual([1, 1, 1, 1, 1, 1, 1]);
  });

  it('a tube whose upper half is 10x denser: its joints move far less from the even tube\'s than votes per vertex move them', () => {
    const even = tube(rings(0.02, 1)), uneven = tube(rings(0.02, 10));
    const options = { symmetry: false, bandwidth: 0.1 };
    const joints = (m: ReturnType<typeof tube>) => heights(clusterJoints(core, netOf(m), limbField(m.positions), options));
    // Votes per vertex: the core's mean-shift on the attention alone (the same points, all inside).
    const f = limbField(uneven.positions);
    const perVertex = heights(core.meanShift(f.displaced, f.attention, { ...options, symmetric: false, densityThreshold: 0 }).joints);
    const byEven = joints(even), byUneven = joints(uneven);
    expect(byEven).toHaveLength(3);
    expect(byEven[1]!).toBeCloseTo(0.5, 2);
    expect(byUneven).toHaveLength(3);
    expect(perVertex).toHaveLength(3);
    // Per vertex, the middle joint moves 0.02 up into the dense half; weighted by the square root of
    // the area (VOTE_AREA_EXPONENT), 10x the vertices vote like 3.2x: it moves 0.013.
    expect(perVertex[1]! - byEven[1]!).toBeGreaterThan(0.018);
    expect(Math.abs(byUneven[1]! - byEven[1]!)).toBeLessThan(0.015);
    byUneven.forEach((y, j) => expect(Math.abs(y - byEven[j]!)).toBeLessThan(0.015));
  });
});
