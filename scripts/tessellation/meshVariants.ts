/**
 * The pure mesh operations of scripts/tessellation-check.ts: the same surface with another
 * tessellation, or cut into separate shells. Plain TypeScript on flat arrays (positions #V x 3,
 * faces #F x 3); nothing here moves a point off the input surface except the shells' gap.
 *
 * - refine(mesh, marked): midpoint subdivision of the marked triangles, kept conforming (no
 *   T-junction): every edge of a marked triangle gets its midpoint (one new vertex per edge, shared
 *   by both its triangles: welded by construction); a marked triangle, or any triangle with all
 *   three edges split, becomes 4 (1-to-4); a triangle with one or two split edges (an unmarked
 *   neighbour) is cut into 2 or 3 so it meets them. Every new vertex lies on a flat input triangle's
 *   edge, so the surface is unchanged. All triangles marked: the classic 4-to-1 subdivision,
 *   V' = V + E, F' = 4F.
 * - splitShells(mesh, cellOf, gap): each triangle goes to the cell of its centroid; a vertex used by
 *   triangles of k cells becomes k vertices, one per cell, so the cells come apart into separate
 *   pieces with seams along the cuts. Each copy of a seam vertex is then moved `gap` (input units)
 *   into its own cell's triangles (towards the mean centroid of its triangles there), so the shells
 *   no longer touch: the 1e-6 weld of the pipeline's repair (repairMesh) would otherwise join them
 *   back into the same mesh. The triangles are the same, in the same order.
 * - shuffled(mesh, seed): the same triangles, vertices and faces in a random order (the control:
 *   what the pipeline's tie-breaks alone change).
 * - connectedComponentCount(faces, nV): pieces by shared vertices (union-find), as a check.
 */
import { mulberry32 } from '../../web/src/base/seededRandom.ts';
import type { TriangleMesh } from '../../web/src/base/types.ts';

/** marked: #F flags (or a predicate on the triangle index), which triangles to subdivide. */
export function refine(mesh: TriangleMesh, marked: (face: number) => boolean = () => true): TriangleMesh {
  const { positions, faces } = mesh;
  const nV = positions.length / 3, nF = faces.length / 3;
  const midpoint = new Map<number, number>();  // edge key (lo * nV + hi) -> new vertex
  const added: number[] = [];
  const edgeKey = (a: number, b: number) => (a < b ? a * nV + b : b * nV + a);
  const split = (a: number, b: number): number => {
    const key = edgeKey(a, b);
    let m = midpoint.get(key);
    if (m === undefined) {
      m = nV + added.length / 3;
      for (let c = 0; c < 3; c++) added.push((positions[3 * a + c]! + positions[3 * b + c]!) / 2);
      midpoint.set(key, m);
    }
    return m;
  };
  for (let f = 0; f < nF; f++) {
    if (!marked(f)) continue;
    const a = faces[3 * f]!, b = faces[3 * f + 1]!, c = faces[3 * f + 2]!;
    split(a, b); split(b, c); split(c, a);
  }
  const out: number[] = [];
  for (let f = 0; f < nF; f++) {
    const v = [faces[3 * f]!, faces[3 * f + 1]!, faces[3 * f + 2]!];
    // m[i]: midpoint of edge v[i] -> v[i+1], or -1.
    const m = v.map((a, i) => midpoint.get(edgeKey(a, v[(i + 1) % 3]!)) ?? -1);
    const n = m.filter((x) => x >= 0).length;
    if (n === 0) { out.push(...v); continue; }
    if (n === 3) {
      out.push(v[0]!, m[0]!, m[2]!, m[0]!, v[1]!, m[1]!, m[2]!, m[1]!, v[2]!, m[0]!, m[1]!, m[2]!);
      continue;
    }
    // Rotate so that edge 0 (v0 -> v1) is split, and for two, edge 1 (v1 -> v2) too.
    let r = 0;
    if (n === 1) r = m.findIndex((x) => x >= 0);
    else r = m.findIndex((x, i) => x >= 0 && m[(i + 1) % 3]! >= 0);
    const [a, b, c] = [v[r]!, v[(r + 1) % 3]!, v[(r + 2) % 3]!];
    const mab = m[r]!, mbc = m[(r + 1) % 3]!;
    if (n === 1) out.push(a, mab, c, mab, b, c);
    else out.push(mab, b, mbc, a, mab, mbc, a, mbc, c);
  }
  const p = new Float32Array(positions.length + added.length);
  p.set(positions);
  p.set(added, positions.length);
  return { positions: p, faces: Int32Array.from(out) };
}

/** Triangle centroids, #F x 3. */
export function centroids(mesh: TriangleMesh): Float32Array {
  const { positions: p, faces: t } = mesh;
  const out = new Float32Array(t.length);
  for (let i = 0; i < t.length; i++) {
    const f = i - (i % 3), c = i % 3;
    out[i] = (p[3 * t[f]! + c]! + p[3 * t[f + 1]! + c]! + p[3 * t[f + 2]! + c]!) / 3;
  }
  return out;
}

/** cellOf: a triangle centroid -> its cell (any integer). gap: how far (input units) each copy of
 * a seam vertex moves into its own shell; 0 leaves the copies coincident. */
export function splitShells(mesh: TriangleMesh, cellOf: (x: number, y: number, z: number) => number, gap: number): TriangleMesh {
  const { positions, faces } = mesh;
  const nF = faces.length / 3;
  const c = centroids(mesh);
  const cell = Int32Array.from({ length: nF }, (_, f) => cellOf(c[3 * f]!, c[3 * f + 1]!, c[3 * f + 2]!));
  // (vertex, cell) -> new vertex, in order of first use.
  const copyOf = new Map<string, number>();
  const source: number[] = [];
  const out = new Int32Array(faces.length);
  for (let i = 0; i < faces.length; i++) {
    const v = faces[i]!, k = cell[Math.floor(i / 3)]!;
    const key = `${v}:${k}`;
    let n = copyOf.get(key);
    if (n === undefined) {
      n = source.length;
      copyOf.set(key, n);
      source.push(v);
    }
    out[i] = n;
  }
  const p = new Float32Array(3 * source.length);
  source.forEach((v, n) => p.set(positions.subarray(3 * v, 3 * v + 3), 3 * n));
  if (gap > 0) {
    const copies = new Int32Array(positions.length / 3);
    for (const v of source) copies[v]!++;
    // Mean centroid of each seam copy's triangles (all in its own cell).
    const sum = new Float64Array(3 * source.length), count = new Int32Array(source.length);
    for (let i = 0; i < out.length; i++) {
      const n = out[i]!, f = Math.floor(i / 3);
      if (copies[source[n]!]! < 2) continue;
      for (let d = 0; d < 3; d++) sum[3 * n + d]! += c[3 * f + d]!;
      count[n]!++;
    }
    for (let n = 0; n < source.length; n++) {
      if (!count[n]) continue;
      const dir = [0, 1, 2].map((d) => sum[3 * n + d]! / count[n]! - p[3 * n + d]!);
      const len = Math.hypot(...dir);
      if (len > 0) for (let d = 0; d < 3; d++) p[3 * n + d]! += (gap * dir[d]!) / len;
    }
  }
  return { positions: p, faces: out };
}

/** Pieces connected through shared vertices (a vertex used by no face is a piece of its own). */
export function connectedComponentCount(faces: Int32Array, nV: number): number {
  const parent = Int32Array.from({ length: nV }, (_, i) => i);
  const find = (x: number): number => {
    while (parent[x] !== x) { parent[x] = parent[parent[x]!]!; x = parent[x]!; }
    return x;
  };
  for (let i = 0; i < faces.length; i += 3) {
    const a = find(faces[i]!);
    for (const v of [faces[i + 1]!, faces[i + 2]!]) {
      const b = find(v);
      if (a !== b) parent[b] = a;
    }
  }
  let n = 0;
  for (let i = 0; i < nV; i++) if (find(i) === i) n++;
  return n;
}

/** The same triangles with the vertices and the faces in another (seeded, random) order: nothing
 * about the surface changes, only the order the pipeline meets it in (its simplification breaks
 * ties by vertex index). */
export function shuffled(mesh: TriangleMesh, seed: number): TriangleMesh {
  const random = mulberry32(seed);
  const permutation = (n: number) => {
    const p = Int32Array.from({ length: n }, (_, i) => i);
    for (let i = n - 1; i > 0; i--) {
      const j = Math.floor(random() * (i + 1));
      [p[i], p[j]] = [p[j]!, p[i]!];
    }
    return p;
  };
  const nV = mesh.positions.length / 3, nF = mesh.faces.length / 3;
  const newIndex = permutation(nV);  // old vertex -> new
  const positions = new Float32Array(mesh.positions.length);
  for (let v = 0; v < nV; v++) positions.set(mesh.positions.subarray(3 * v, 3 * v + 3), 3 * newIndex[v]!);
  const order = permutation(nF), faces = new Int32Array(mesh.faces.length);
  for (let f = 0; f < nF; f++) {
    const g = order[f]!;
    for (let k = 0; k < 3; k++) faces[3 * f + k] = newIndex[mesh.faces[3 * g + k]!]!;
  }
  return { positions, faces };
}
