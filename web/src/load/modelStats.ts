/** Counts of what a loaded model holds: the status line shows them, loaders check for no faces. */
import type { BufferGeometry, Object3D } from 'three';

export interface ModelStats {
  meshes: number;
  vertices: number;
  triangles: number;
  skinned: boolean;
}

export function triangleCount(geometry: BufferGeometry): number {
  const index = geometry.getIndex();
  const position = geometry.getAttribute('position');
  if (!position) return 0;
  return Math.floor((index ? index.count : position.count) / 3);
}

/** Only triangle meshes count: lines and points have no surface to rig. */
export function modelStats(object: Object3D): ModelStats {
  const stats: ModelStats = { meshes: 0, vertices: 0, triangles: 0, skinned: false };
  object.traverse((node) => {
    const mesh = node as Object3D & { isMesh?: boolean; isSkinnedMesh?: boolean; geometry?: BufferGeometry };
    if (!mesh.isMesh || !mesh.geometry) return;
    const triangles = triangleCount(mesh.geometry);
    if (triangles === 0) return;
    stats.meshes++;
    stats.triangles += triangles;
    stats.vertices += mesh.geometry.getAttribute('position')?.count ?? 0;
    if (mesh.isSkinnedMesh) stats.skinned = true;
  });
  return stats;
}
