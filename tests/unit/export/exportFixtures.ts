// Hand-built rigs for the export tests: a cylinder standing on y, cut by a chain of joints along
// its axis, weights falling off smoothly with height; and helpers to pose and deform.
import { CylinderGeometry, Group, Mesh, MeshStandardMaterial, Quaternion, Vector3, type Object3D, type SkinnedMesh } from 'three';
import type { RigResult } from '../../../web/src/base/types.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';

/** A cylinder 3 high (x 2 by its parent's scale), placed off the origin through two transforms. */
export function cylinderModel(): Group {
  const mesh = new Mesh(new CylinderGeometry(0.2, 0.25, 1.5, 12, 24), new MeshStandardMaterial({ name: 'skin', color: 0x3366aa }));
  mesh.name = 'body';
  mesh.position.set(0.1, 0.75, 0);
  const parent = new Group();
  parent.name = 'model';
  parent.position.set(0.5, 0, -0.2);
  parent.scale.setScalar(2);
  parent.add(mesh);
  parent.updateMatrixWorld(true);
  return parent;
}

export interface ChainOptions {
  joints: number;
  /** Influences kept per vertex. */
  k: number;
  /** Index of the root joint; the chain runs up and down from it. */
  root?: number;
  /** Weight falloff, in joint spacings. */
  spread?: number;
}

/**
 * A RigResult for `source` as the pipeline would give it: the repaired mesh welds the cylinder's
 * seam duplicates (so vertexMap is not the identity), joints evenly along the axis, named j0...
 */
export function chainRig(source: Object3D, options: ChainOptions): RigResult {
  const { joints: jointCount, k, root = 0, spread = 0.6 } = options;
  const merged = extractMesh(source);
  const weld = new Map<string, number>();
  const vertexMap = new Int32Array(merged.positions.length / 3);
  const repaired: number[] = [];
  for (let v = 0; v < vertexMap.length; v++) {
    const p = [...merged.positions.subarray(3 * v, 3 * v + 3)];
    const key = p.map((x) => x.toFixed(5)).join(',');
    if (!weld.has(key)) weld.set(key, repaired.push(...p) / 3 - 1);
    vertexMap[v] = weld.get(key)!;
  }
  const positions = new Float32Array(repaired);
  let [ymin, ymax, cx, cz] = [Infinity, -Infinity, 0, 0];
  for (let v = 0; v < positions.length / 3; v++) {
    ymin = Math.min(ymin, positions[3 * v + 1]!);
    ymax = Math.max(ymax, positions[3 * v + 1]!);
    cx += positions[3 * v]! / (positions.length / 3);
    cz += positions[3 * v + 2]! / (positions.length / 3);
  }
  const spacing = (ymax - ymin) / (jointCount - 1);
  const joints = new Float32Array(jointCount * 3);
  const parents = new Int32Array(jointCount);
  for (let j = 0; j < jointCount; j++) {
    joints.set([cx, ymin + j * spacing, cz], 3 * j);
    parents[j] = j === root ? -1 : j < root ? j + 1 : j - 1;
  }
  const vertexCount = positions.length / 3;
  const jointsOut = new Uint16Array(vertexCount * k);
  const weights = new Float32Array(vertexCount * k);
  for (let v = 0; v < vertexCount; v++) {
    const y = positions[3 * v + 1]!;
    const all = [...Array(jointCount).keys()].map((j) => [j, Math.exp(-(((y - joints[3 * j + 1]!) / (spread * spacing)) ** 2))] as const);
    const top = all.sort((a, b) => b[1] - a[1]).slice(0, k);
    const sum = top.reduce((s, [, w]) => s + w, 0);
    top.forEach(([j, w], s) => {
      jointsOut[v * k + s] = j;
      weights[v * k + s] = w / sum;
    });
  }
  return {
    mesh: { positions, faces: merged.faces.map((i) => vertexMap[i]!) },
    vertexMap,
    skeleton: { joints, parents, names: [...Array(jointCount).keys()].map((j) => `j${j}`), root },
    influences: { k, joints: jointsOut, weights },
    seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 },
    warnings: [], findings: [],
  };
}

/** Rotates named bones (local, on top of their rest rotation) and updates world matrices. */
export function pose(root: Object3D, rotations: Record<string, [Vector3, number]>): void {
  root.traverse((node) => {
    const r = rotations[node.name];
    if (r && (node as { isBone?: boolean }).isBone) node.quaternion.multiply(new Quaternion().setFromAxisAngle(r[0].clone().normalize(), r[1]));
  });
  root.updateMatrixWorld(true);
}

/** World positions of every skinned vertex as three deforms them, meshes in traversal order. */
export function deformedPositions(root: Object3D): Float32Array {
  const out: number[] = [];
  const p = new Vector3();
  root.updateMatrixWorld(true);
  root.traverse((node) => {
    const mesh = node as SkinnedMesh;
    if (!mesh.isSkinnedMesh) return;
    for (let v = 0; v < mesh.geometry.getAttribute('position').count; v++) {
      mesh.getVertexPosition(v, p).applyMatrix4(mesh.matrixWorld);
      out.push(p.x, p.y, p.z);
    }
  });
  return new Float32Array(out);
}

export function maxDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i]! - b[i]!));
  return d;
}

/** Per vertex, joint name -> weight (weights 0 left out), for comparing rigs joint-order-free. */
export function weightsByName(influences: { k: number; joints: Uint16Array; weights: Float32Array }, names: string[], vertices: ArrayLike<number>): Map<string, number>[] {
  return Array.from(vertices, (v) => {
    const m = new Map<string, number>();
    for (let s = 0; s < influences.k; s++) {
      const w = influences.weights[v * influences.k + s]!;
      if (w > 0) m.set(names[influences.joints[v * influences.k + s]!]!, w);
    }
    return m;
  });
}
