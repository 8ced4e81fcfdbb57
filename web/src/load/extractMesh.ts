/**
 * extractMesh: a loaded model -> one triangle mesh for the rigging pipeline.
 *
 * All visible triangle meshes are merged in world space (each node's transform applied). A
 * skinned mesh is taken in its bind pose: its stored vertices under its world matrix, with no
 * bone deformation (morph targets ignored too). Geometry without an index (STL, many exporters)
 * is welded by exact position so the merged mesh has connectivity; indexed geometry keeps its
 * vertices unless `weld: 'all'`. Triangles that welding collapses are dropped. Runs in Node.
 */
import { Vector3, type BufferGeometry, type Matrix4, type Mesh, type Object3D } from 'three';
import type { TriangleMesh } from '../base/types.ts';

export interface MeshPart {
  /** The source mesh (a SkinnedMesh for skinned input): later stages write weights back onto it. */
  mesh: Mesh;
  /** First merged vertex of this part and how many it has. */
  vertexOffset: number;
  vertexCount: number;
  /** First merged triangle of this part and how many it has. */
  triangleOffset: number;
  triangleCount: number;
  /** #source vertices: the merged vertex each vertex of mesh.geometry became. */
  vertexMap: Uint32Array;
}

/** The merged mesh (positions world space, in the model's own units; faces counter-clockwise as
 * in the source): the triangle mesh the pipeline rigs, with where each part of it came from. */
export interface ExtractedMesh extends TriangleMesh {
  /** One entry per source mesh, in traversal order. */
  parts: MeshPart[];
}

export interface ExtractOptions {
  /** 'unindexed' (default): weld only geometry that has no index; 'all': weld every mesh. */
  weld?: 'unindexed' | 'all';
}

const _p = new Vector3();

export function extractMesh(object: Object3D, options: ExtractOptions = {}): ExtractedMesh {
  object.updateWorldMatrix(true, true);
  const meshes = visibleTriangleMeshes(object);

  // Typed arrays sized for the most the merge can hold (no welding, no triangle dropped), trimmed
  // at the end: a 100K-vertex model makes no million-entry JS arrays.
  let vertexCapacity = 0, cornerCapacity = 0;
  for (const mesh of meshes) {
    const count = mesh.geometry.getAttribute('position').count;
    vertexCapacity += count;
    cornerCapacity += cornerCount(mesh.geometry);
  }
  const out: Merged = { positions: new Float32Array(3 * vertexCapacity), vertices: 0, faces: new Int32Array(cornerCapacity), corners: 0 };
  const parts: MeshPart[] = [];
  for (const mesh of meshes) {
    const geometry = mesh.geometry as BufferGeometry;
    const weld = options.weld === 'all' || geometry.getIndex() === null;
    const vertexOffset = out.vertices;
    const triangleOffset = out.corners / 3;
    const vertexMap = appendVertices(geometry, mesh.matrixWorld, weld, out);
    // A mirroring transform (negative determinant) flips winding; swap back to keep outward faces.
    appendTriangles(geometry, vertexMap, mesh.matrixWorld.determinant() < 0, out);
    parts.push({
      mesh,
      vertexOffset,
      vertexCount: out.vertices - vertexOffset,
      triangleOffset,
      triangleCount: out.corners / 3 - triangleOffset,
      vertexMap,
    });
  }
  const positions = out.vertices === vertexCapacity ? out.positions : out.positions.slice(0, 3 * out.vertices);
  const faces = out.corners === cornerCapacity ? out.faces : out.faces.slice(0, out.corners);
  return { positions, faces, parts };
}

/** The merge being built: positions[0, 3 vertices) and faces[0, corners) are filled. */
interface Merged {
  positions: Float32Array;
  vertices: number;
  faces: Int32Array;
  corners: number;
}

function cornerCount(geometry: BufferGeometry): number {
  const count = geometry.getIndex()?.count ?? geometry.getAttribute('position').count;
  return count - (count % 3);
}

function visibleTriangleMeshes(root: Object3D): Mesh[] {
  const found: Mesh[] = [];
  const visit = (node: Object3D) => {
    if (!node.visible) return;
    // isMesh, not instanceof: the object may come from another copy of three (a bundled app).
    if ((node as Mesh).isMesh && (node as Mesh).geometry?.getAttribute('position')) {
      const geometry = (node as Mesh).geometry as BufferGeometry;
      const count = geometry.getIndex()?.count ?? geometry.getAttribute('position').count;
      if (count >= 3) found.push(node as Mesh);
    }
    for (const child of node.children) visit(child);
  };
  visit(root);
  return found;
}

const _bits = new Float64Array(3);
const _words = new Uint32Array(_bits.buffer);

/** Same number, NaN equal to NaN (what comparing the numbers' strings did before). */
const same = (a: number, b: number) => a === b || (a !== a && b !== b);

/**
 * Appends world-space vertices to `out`; returns source vertex -> merged index. Welding merges
 * vertices whose stored coordinates are exactly equal (-0 as 0), the first one kept: an
 * open-addressing hash table over the coordinates' bits, typed arrays only.
 */
function appendVertices(geometry: BufferGeometry, matrixWorld: Matrix4, weld: boolean, out: Merged): Uint32Array {
  const position = geometry.getAttribute('position');
  const n = position.count;
  const map = new Uint32Array(n);
  const offset = out.vertices;
  // Welded: the kept vertices' source coordinates, and the table (slot -> kept vertex + 1, 0 empty).
  let mask = 0;
  let table: Int32Array | null = null;
  let kept: Float64Array | null = null;
  if (weld) {
    let size = 16;
    while (size < 2 * n) size *= 2;
    mask = size - 1;
    table = new Int32Array(size);
    kept = new Float64Array(3 * n);
  }
  let next = 0;
  for (let i = 0; i < n; i++) {
    // +0 folds -0 into 0 so the two weld together.
    const x = position.getX(i) + 0;
    const y = position.getY(i) + 0;
    const z = position.getZ(i) + 0;
    if (table && kept) {
      _bits[0] = x;
      _bits[1] = y;
      _bits[2] = z;
      let h = 0;
      for (let w = 0; w < 6; w++) {
        h = Math.imul(h ^ _words[w]!, 0x85ebca6b);
        h ^= h >>> 13;
      }
      h = Math.imul(h ^ (h >>> 16), 0xc2b2ae35);
      let slot = (h ^ (h >>> 16)) & mask;
      let found = -1;
      for (let e = table[slot]!; e !== 0; slot = (slot + 1) & mask, e = table[slot]!) {
        const k = 3 * (e - 1);
        if (same(kept[k]!, x) && same(kept[k + 1]!, y) && same(kept[k + 2]!, z)) {
          found = e - 1;
          break;
        }
      }
      if (found >= 0) {
        map[i] = offset + found;
        continue;
      }
      table[slot] = next + 1;
      kept[3 * next] = x;
      kept[3 * next + 1] = y;
      kept[3 * next + 2] = z;
    }
    _p.set(x, y, z).applyMatrix4(matrixWorld);
    const at = 3 * (offset + next);
    out.positions[at] = _p.x;
    out.positions[at + 1] = _p.y;
    out.positions[at + 2] = _p.z;
    map[i] = offset + next++;
  }
  out.vertices += next;
  return map;
}

/** Appends triangles through vertexMap, skipping those whose corners welded together. */
function appendTriangles(geometry: BufferGeometry, vertexMap: Uint32Array, flip: boolean, out: Merged): void {
  const index = geometry.getIndex();
  const count = index ? index.count : geometry.getAttribute('position').count;
  const faces = out.faces;
  let at = out.corners;
  for (let t = 0; t + 2 < count; t += 3) {
    const a = vertexMap[index ? index.getX(t) : t]!;
    const b = vertexMap[index ? index.getX(t + 1) : t + 1]!;
    const c = vertexMap[index ? index.getX(t + 2) : t + 2]!;
    if (a === b || b === c || a === c) continue;
    faces[at] = a;
    faces[at + 1] = flip ? c : b;
    faces[at + 2] = flip ? b : c;
    at += 3;
  }
  out.corners = at;
}
