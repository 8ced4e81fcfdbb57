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

export interface ExtractedMesh {
  /** #V x 3 vertex positions, world space, in the model's own units. */
  positions: Float32Array;
  /** #F x 3 vertex indices into positions, counter-clockwise as in the source. */
  indices: Uint32Array;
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

  const positions: number[] = [];
  const indices: number[] = [];
  const parts: MeshPart[] = [];
  for (const mesh of meshes) {
    const geometry = mesh.geometry as BufferGeometry;
    const weld = options.weld === 'all' || geometry.getIndex() === null;
    const vertexOffset = positions.length / 3;
    const triangleOffset = indices.length / 3;
    const vertexMap = appendVertices(geometry, mesh.matrixWorld, weld, positions);
    for (let i = 0; i < vertexMap.length; i++) vertexMap[i]! += vertexOffset;
    // A mirroring transform (negative determinant) flips winding; swap back to keep outward faces.
    appendTriangles(geometry, vertexMap, mesh.matrixWorld.determinant() < 0, indices);
    parts.push({
      mesh,
      vertexOffset,
      vertexCount: positions.length / 3 - vertexOffset,
      triangleOffset,
      triangleCount: indices.length / 3 - triangleOffset,
      vertexMap,
    });
  }
  return { positions: new Float32Array(positions), indices: new Uint32Array(indices), parts };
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

/** Appends world-space vertices; returns source vertex -> local merged index. */
function appendVertices(geometry: BufferGeometry, matrixWorld: Matrix4, weld: boolean, out: number[]): Uint32Array {
  const position = geometry.getAttribute('position');
  const map = new Uint32Array(position.count);
  const seen = weld ? new Map<string, number>() : null;
  let next = 0;
  for (let i = 0; i < position.count; i++) {
    // +0 folds -0 into 0 so the two weld together.
    const x = position.getX(i) + 0;
    const y = position.getY(i) + 0;
    const z = position.getZ(i) + 0;
    if (seen) {
      const key = `${x},${y},${z}`;
      const existing = seen.get(key);
      if (existing !== undefined) {
        map[i] = existing;
        continue;
      }
      seen.set(key, next);
    }
    _p.set(x, y, z).applyMatrix4(matrixWorld);
    out.push(_p.x, _p.y, _p.z);
    map[i] = next++;
  }
  return map;
}

/** Appends triangles through vertexMap, skipping those whose corners welded together. */
function appendTriangles(geometry: BufferGeometry, vertexMap: Uint32Array, flip: boolean, out: number[]): void {
  const index = geometry.getIndex();
  const count = index ? index.count : geometry.getAttribute('position').count;
  for (let t = 0; t + 2 < count; t += 3) {
    const a = vertexMap[index ? index.getX(t) : t]!;
    const b = vertexMap[index ? index.getX(t + 1) : t + 1]!;
    const c = vertexMap[index ? index.getX(t + 2) : t + 2]!;
    if (a === b || b === c || a === c) continue;
    if (flip) out.push(a, c, b);
    else out.push(a, b, c);
  }
}
