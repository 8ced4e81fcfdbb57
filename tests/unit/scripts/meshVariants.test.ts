// The pure mesh operations of scripts/tessellation-check.ts (scripts/tessellation/meshVariants.ts):
// subdivision counts and conformity, the shells keep the surface (same triangles, more vertices,
// more pieces), the shuffle keeps the triangles.
import { describe, expect, it } from 'vitest';
import type { TriangleMesh } from '../../../web/src/base/types.ts';
import { centroids, connectedComponentCount, refine, shuffled, splitShells } from '../../../scripts/tessellation/meshVariants.ts';

/** A closed octahedron: 6 vertices, 12 edges, 8 faces, outward-facing. */
function octahedron(): TriangleMesh {
  const positions = Float32Array.from([1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1]);
  const faces = Int32Array.from([0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5]);
  return { positions, faces };
}

/** Each undirected edge -> how many faces use it (2 everywhere: closed, no crack or T-junction). */
function edgeUses(faces: Int32Array): Map<string, number> {
  const uses = new Map<string, number>();
  for (let i = 0; i < faces.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const a = faces[i + k]!, b = faces[i + ((k + 1) % 3)]!;
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      uses.set(key, (uses.get(key) ?? 0) + 1);
    }
  }
  return uses;
}

function area(m: TriangleMesh): number {
  let total = 0;
  const p = m.positions, t = m.faces;
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [t[i]!, t[i + 1]!, t[i + 2]!].map((v) => [p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!]);
    const u = [0, 1, 2].map((d) => b![d]! - a![d]!), w = [0, 1, 2].map((d) => c![d]! - a![d]!);
    total += Math.hypot(u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!) / 2;
  }
  return total;
}

/** Sum of the face normals (twice the area-weighted): 0 for a closed, consistently oriented mesh;
 * with the signed volume it tells that the orientation was kept. */
function signedVolume(m: TriangleMesh): number {
  let v = 0;
  const p = m.positions, t = m.faces;
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [t[i]!, t[i + 1]!, t[i + 2]!].map((k) => [p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!]);
    v += (a![0]! * (b![1]! * c![2]! - b![2]! * c![1]!) - a![1]! * (b![0]! * c![2]! - b![2]! * c![0]!) + a![2]! * (b![0]! * c![1]! - b![1]! * c![0]!)) / 6;
  }
  return v;
}

describe('refine', () => {
  it('subdivides every triangle 4-to-1: V + E vertices, 4F faces, the surface unchanged and closed', () => {
    const m = octahedron();
    const once = refine(m);
    expect(once.positions.length / 3).toBe(6 + 12);
    expect(once.faces.length / 3).toBe(32);
    const twice = refine(once);
    expect(twice.positions.length / 3).toBe(18 + 48);  // E = 3F / 2 = 48
    expect(twice.faces.length / 3).toBe(128);
    for (const s of [once, twice]) {
      expect([...edgeUses(s.faces).values()].every((n) => n === 2)).toBe(true);  // welded: no crack
      expect(area(s)).toBeCloseTo(area(m), 5);
      expect(signedVolume(s)).toBeCloseTo(signedVolume(m), 5);  // same orientation
    }
  });

  it('subdivides only the marked triangles and stays conforming along the cut', () => {
    const m = octahedron();
    const k = centroids(m);
    const half = refine(m, (f) => k[3 * f]! > 0);  // the four faces touching +x
    // The 4 marked faces have 8 distinct edges -> 8 midpoints; they become 16, and each of the 4
    // unmarked neighbours with one split edge becomes 2.
    expect(half.positions.length / 3).toBe(6 + 8);
    expect(half.faces.length / 3).toBe(4 * 4 + 4 * 2);
    expect([...edgeUses(half.faces).values()].every((n) => n === 2)).toBe(true);
    expect(area(half)).toBeCloseTo(area(m), 5);
    expect(signedVolume(half)).toBeCloseTo(signedVolume(m), 5);
    const k2 = centroids(half);
    const again = refine(half, (f) => k2[3 * f]! > 0);
    expect([...edgeUses(again.faces).values()].every((n) => n === 2)).toBe(true);
    expect(signedVolume(again)).toBeCloseTo(signedVolume(m), 5);
  });
});

describe('splitShells', () => {
  it('keeps the triangles, duplicates the seam vertices and comes apart into one piece per cell', () => {
    const m = refine(refine(octahedron()));
    const cell = (x: number, y: number) => (y > 0.3 ? 0 : x > 0 ? 1 : 2);
    const s = splitShells(m, cell, 0);
    expect(s.faces.length).toBe(m.faces.length);
    expect(s.positions.length).toBeGreaterThan(m.positions.length);
    expect(connectedComponentCount(m.faces, m.positions.length / 3)).toBe(1);
    expect(connectedComponentCount(s.faces, s.positions.length / 3)).toBe(3);
    // With no gap every triangle is exactly where it was.
    expect(centroids(s)).toEqual(centroids(m));
    expect(area(s)).toBeCloseTo(area(m), 6);
  });

  it('pulls each copy of a seam vertex the gap into its own piece, so the shells no longer touch', () => {
    const m = refine(refine(octahedron()));
    const gap = 0.01;
    const s = splitShells(m, (_x, y) => (y > 0 ? 0 : 1), gap);
    const n = s.positions.length / 3;
    const moved: number[] = [];
    let nearest = Infinity;
    for (let v = 0; v < n; v++) {
      for (let w = v + 1; w < n; w++) {
        const d = Math.hypot(...[0, 1, 2].map((c) => s.positions[3 * v + c]! - s.positions[3 * w + c]!));
        nearest = Math.min(nearest, d);
      }
    }
    for (let v = 0; v < n; v++) if (Math.abs(s.positions[3 * v + 1]!) < gap * 1.01 && Math.abs(s.positions[3 * v + 1]!) > gap * 0.2) moved.push(v);
    expect(nearest).toBeGreaterThan(gap / 2);  // no two vertices near: the weld cannot join the shells
    expect(moved.length).toBe(2 * 16);  // the 16 equator vertices, one copy above and one below
    expect(connectedComponentCount(s.faces, n)).toBe(2);
  });
});

describe('shuffled', () => {
  it('keeps the set of triangles (as point triples) and the orientation', () => {
    const m = refine(octahedron());
    const s = shuffled(m, 7);
    const triangles = (x: TriangleMesh) => {
      const out: string[] = [];
      for (let i = 0; i < x.faces.length; i += 3) {
        const pts = [0, 1, 2].map((k) => Array.from(x.positions.subarray(3 * x.faces[i + k]!, 3 * x.faces[i + k]! + 3)).join(','));
        const r = pts.indexOf([...pts].sort()[0]!);  // rotate to the smallest first: orientation kept
        out.push([pts[r], pts[(r + 1) % 3], pts[(r + 2) % 3]].join(' '));
      }
      return out.sort();
    };
    expect(triangles(s)).toEqual(triangles(m));
    expect(s.faces).not.toEqual(m.faces);
  });
});
