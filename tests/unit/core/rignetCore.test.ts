// The wasm build of the core, loaded in Node: the same cases as the native tests, through the
// TypeScript wrapper the pipeline uses.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError';
import { loadCore } from '../../../web/src/core/loadCore';

// A unit cube as 6 separate quads (24 vertices, coincident at the corners): welding gives 8.
function splitCube(): { positions: Float32Array; faces: Int32Array } {
  const corners = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]];
  const quads = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]];
  const positions: number[] = [], faces: number[] = [];
  quads.forEach((q, i) => {
    q.forEach((c) => positions.push(...corners[c]));
    faces.push(4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3);
  });
  return { positions: Float32Array.from(positions), faces: Int32Array.from(faces) };
}

// A closed tube of radius r around the y axis from y = 0 to 1: two rings of `segments` vertices
// and a centre vertex on each cap, faces wound outwards (as fixtures.h's cylinder).
function tube(r: number, segments: number): { positions: Float32Array; faces: Int32Array } {
  const positions: number[] = [], faces: number[] = [];
  for (let k = 0; k <= 1; k++)
    for (let j = 0; j < segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      positions.push(r * Math.cos(phi), k, r * Math.sin(phi));
    }
  const at = (k: number, j: number) => k * segments + (j % segments);
  const bottom = 2 * segments, top = bottom + 1;
  positions.push(0, 0, 0, 0, 1, 0);
  for (let j = 0; j < segments; j++) {
    faces.push(at(0, j), at(1, j + 1), at(0, j + 1), at(0, j), at(1, j), at(1, j + 1));
    faces.push(bottom, at(0, j), at(0, j + 1), top, at(1, j + 1), at(1, j));
  }
  return { positions: Float32Array.from(positions), faces: Int32Array.from(faces) };
}

describe('rignet core (wasm in Node)', () => {
  it('exports every function of the C header', async () => {
    const header = readFileSync(new URL('../../../wasm/include/rignet_core.h', import.meta.url), 'utf8');
    const names = [...header.matchAll(/^(?:int|const char\*) (rn_[a-z_0-9]+)\(/gm)].map((m) => m[1]);
    expect(names.length).toBeGreaterThan(20);
    const mod = await import('../../../wasm/dist/rignet_core.mjs');
    const m = await mod.default({ wasmBinary: readFileSync(new URL('../../../wasm/dist/rignet_core.wasm', import.meta.url)) });
    const missing = names.filter((n) => typeof (m as unknown as Record<string, unknown>)[`_${n}`] !== 'function');
    expect(missing).toEqual([]);
  });

  it('welds a split cube into 8 vertices, 12 faces, one closed component', async () => {
    const core = await loadCore();
    const { positions, faces } = splitCube();
    const r = core.repairMesh(positions, faces, 1e-6);
    expect(r.report.vertices).toBe(8);
    expect(r.report.faces).toBe(12);
    expect(r.report.welded).toBe(16);
    expect(r.report.components).toBe(1);
    expect(r.report.boundaryEdges).toBe(0);
    expect(r.positions.length).toBe(24);
    // every input corner maps onto an output vertex at the same place
    for (let v = 0; v < 24; v++) {
      const o = r.vertexMap[v];
      for (let c = 0; c < 3; c++) expect(r.positions[3 * o + c]).toBe(positions[3 * v + c]);
    }
  });

  it('refuses NaN with a RigError naming the vertex', async () => {
    const core = await loadCore();
    const { positions, faces } = splitCube();
    positions[3 * 5 + 1] = Number.NaN;
    let err: unknown;
    try { core.repairMesh(positions, faces); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(RigError);
    expect((err as RigError).code).toBe('RN_ERR_NON_FINITE');
    expect((err as RigError).message).toContain('vertex 5');
  });

  it('refuses a face index out of range and an empty mesh', async () => {
    const core = await loadCore();
    const { positions, faces } = splitCube();
    faces[7] = 99;
    expect(() => core.repairMesh(positions, faces)).toThrow(/face 2/);
    expect(() => core.repairMesh(new Float32Array(0), new Int32Array(0))).toThrow(RigError);
  });

  it('normalises as RigNet and inverts exactly', async () => {
    const core = await loadCore();
    const pts = Float32Array.of(2, 1, 3, 6, 3, 5, 4, 2, 4);  // box x [2,6] y [1,3] z [3,5]
    const t = core.normalization(pts);
    expect(Array.from(t)).toEqual([0.25, 4, 1, 4]);
    const n = core.applyNormalization(pts, t);
    expect(Array.from(n)).toEqual([-0.5, 0, -0.25, 0.5, 0.5, 0.25, 0, 0.25, 0]);
    expect(Array.from(core.applyDenormalization(n, t))).toEqual(Array.from(pts));
  });

  it('casts rays and tests inside on a closed cube', async () => {
    const core = await loadCore();
    const { positions, faces } = splitCube();
    const r = core.repairMesh(positions, faces);
    const hit = core.rayCast(r.positions, r.faces, Float32Array.of(0.5, 0.5, -1, 0.5, 0.5, -1), Float32Array.of(0, 0, 2, 0, 0, -1));
    expect(hit.t[0]).toBeCloseTo(1, 5);
    expect(hit.face[0]).toBeGreaterThanOrEqual(0);
    expect(hit.t[1]).toBe(Number.POSITIVE_INFINITY);
    expect(hit.face[1]).toBe(-1);
    const inside = core.inside(r.positions, r.faces, Float32Array.of(0.5, 0.5, 0.5, 1.5, 0.5, 0.5, 0.1, 0.9, 0.2));
    expect(Array.from(inside)).toEqual([1, 0, 1]);
  });

  it('gives a closed cube outward normals and a thickness through it; an inside-out one the same', async () => {
    const core = await loadCore();
    const { positions, faces } = splitCube();
    const cube = core.repairMesh(positions, faces, 1e-6);
    const flipped = cube.faces.slice();
    for (let f = 0; f < flipped.length; f += 3) [flipped[f + 1], flipped[f + 2]] = [flipped[f + 2]!, flipped[f + 1]!];
    const a = core.vertexThickness(cube.positions, cube.faces);
    const b = core.vertexThickness(cube.positions, flipped);
    for (let v = 0; v < 8; v++) {
      const out = [0, 1, 2].reduce((s, c) => s + a.normals[3 * v + c]! * (cube.positions[3 * v + c]! - 0.5), 0);
      expect(out).toBeGreaterThan(0.3);
      expect(a.thickness[v]).toBeGreaterThan(0.9);
      expect(a.thickness[v]).toBeLessThanOrEqual(1);  // the default cap
    }
    expect(Array.from(b.normals)).toEqual(Array.from(a.normals));
    expect(Array.from(b.thickness)).toEqual(Array.from(a.thickness));
    expect(() => core.vertexThickness(cube.positions, cube.faces, 0)).toThrow(RigError);
  });

  it('weights a unit cube by bone heat: rows of 1, the lower bone heavier at the lower corners', async () => {
    const core = await loadCore();
    const r = core.repairMesh(splitCube().positions, splitCube().faces);
    const joints = Float32Array.of(0.5, 0.2, 0.5, 0.5, 0.8, 0.5);  // a bone up the middle, then a leaf
    const W = core.boneHeat(r.positions, r.faces, joints, Int32Array.of(-1, 0));
    expect(W.length).toBe(2 * r.report.vertices);
    const lower: number[] = [], upper: number[] = [];
    for (let v = 0; v < r.report.vertices; v++) {
      expect(W[2 * v]! + W[2 * v + 1]!).toBeCloseTo(1, 5);
      (r.positions[3 * v + 1]! === 0 ? lower : upper).push(W[2 * v]!);
    }
    expect(lower.length).toBe(4);
    expect(Math.min(...lower)).toBeGreaterThan(Math.max(...upper));
    expect(() => core.boneHeat(r.positions, r.faces, joints, Int32Array.of(-1, -1))).toThrow(RigError);
  });

  it('measures a joint\'s offset from the centre of a tube\'s section: 0 on the axis, 0.5 half-way out, +inf outside', async () => {
    const core = await loadCore();
    const r = 0.3, { positions, faces } = tube(r, 64);
    // 0-1: up the axis; 2-3: a bone parallel to it, r / 2 off along x; 4: outside.
    const joints = Float32Array.of(0, 0.3, 0, 0, 0.7, 0, 0.15, 0.4, 0, 0.15, 0.6, 0, 2, 0.5, 0);
    const parents = Int32Array.of(-1, 0, 0, 2, 0);
    const { offset, radius } = core.medialOffset(positions, faces, joints, parents);
    // The 64-gon's sides lie within r (1 - cos(pi / 64)) = 3.6e-4 of the circle.
    for (const j of [0, 1]) {
      expect(offset[j]).toBeLessThan(1e-4);
      expect(Math.abs(radius[j]! - r)).toBeLessThan(4e-4);
    }
    // Half-way out: each chord's half-length and its distance from the centre give r exactly.
    for (const j of [2, 3]) {
      expect(Math.abs(offset[j]! - 0.5)).toBeLessThan(3e-3);
      expect(Math.abs(radius[j]! - r)).toBeLessThan(1e-3);
    }
    expect(offset[4]).toBe(Number.POSITIVE_INFINITY);
    expect(radius[4]).toBeNaN();
    expect(() => core.medialOffset(positions, faces, joints, parents, 15)).toThrow(RigError);
  });
});
