/**
 * The material given to geometry that arrives without one (STL, PLY, OBJ without .mtl): a neutral
 * matte grey, both sides drawn (scans and exports often have flipped faces), vertex colours kept.
 */
import { BufferGeometry, DoubleSide, Mesh, MeshStandardMaterial } from 'three';

export function defaultMaterial(geometry: BufferGeometry, name = 'default'): MeshStandardMaterial {
  const material = new MeshStandardMaterial({
    color: geometry.hasAttribute('color') ? 0xffffff : 0xb9bec9,
    roughness: 0.8,
    metalness: 0.0,
    side: DoubleSide,
    vertexColors: geometry.hasAttribute('color'),
  });
  material.name = name;
  return material;
}

/** A mesh with the default material; normals computed where the file had none. */
export function meshWithDefaultMaterial(geometry: BufferGeometry, name: string): Mesh {
  if (!geometry.hasAttribute('normal')) geometry.computeVertexNormals();
  const mesh = new Mesh(geometry, defaultMaterial(geometry));
  mesh.name = name;
  return mesh;
}
