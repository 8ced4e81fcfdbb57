/**
 * The loaded triangle meshes checked once, for every format: each position finite and each index
 * naming a vertex that exists. three's loaders pass both faults through (a PLY "nan", a corrupt
 * glTF index buffer); the viewer would frame a NaN bounding box and extractMesh would read an
 * index past its vertex map as vertex 0, so the rig would be made for a mesh the file does not
 * hold. Linear in the number of vertices and indices.
 */
import type { BufferGeometry, Mesh, Object3D } from 'three';
import { LoadError } from './loadError.ts';
import { triangleCount } from './modelStats.ts';

export function checkGeometry(name: string, object: Object3D): void {
  object.traverse((node) => {
    const mesh = node as Mesh;
    if (!mesh.isMesh || !mesh.geometry || triangleCount(mesh.geometry as BufferGeometry) === 0) return;
    const geometry = mesh.geometry as BufferGeometry;
    const label = mesh.name ? `mesh "${mesh.name}"` : 'a mesh';
    const position = geometry.getAttribute('position');
    for (let i = 0; i < position.count; i++) {
      const x = position.getX(i), y = position.getY(i), z = position.getZ(i);
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
        throw new LoadError(name, `vertex ${i} of ${label} has a coordinate that is not a finite number (${x}, ${y}, ${z})`);
      }
    }
    const index = geometry.getIndex();
    if (!index) return;
    for (let i = 0; i < index.count; i++) {
      const v = index.getX(i);
      if (!(v >= 0 && v < position.count)) {
        throw new LoadError(name, `face corner ${i} of ${label} refers to vertex ${v}, but it has ${position.count} vertices`);
      }
    }
  });
}
