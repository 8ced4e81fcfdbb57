/**
 * Wavefront OBJ through three's OBJLoader, with its .mtl (and the maps that names) when dropped
 * together; otherwise every mesh gets the default material.
 */
import type { Mesh, Object3D } from 'three';
import { MTLLoader } from 'three/examples/jsm/loaders/MTLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { defaultMaterial } from './defaultMaterial.ts';
import type { DroppedResources } from './droppedResources.ts';
import { LoadError, loaderMessage } from './loadError.ts';
import { checkObjReferences } from './objReferences.ts';
import { decodeText, looksLikeText } from './textCheck.ts';

export function parseObj(name: string, data: ArrayBuffer, resources: DroppedResources, warnings: string[]): Object3D {
  if (!looksLikeText(data)) throw new LoadError(name, 'not a valid OBJ (binary data, OBJ is a text format)');
  const text = decodeText(data);
  checkObjReferences(name, text);
  const loader = new OBJLoader(resources.manager);

  const mtlNames = [...text.matchAll(/^\s*mtllib\s+(.+?)\s*$/gm)].map((m) => m[1]!);
  let hasMaterials = false;
  for (const mtlName of mtlNames) {
    const mtl = resources.find(mtlName);
    if (!mtl) {
      warnings.push(`${name}: ${mtlName} not found; using a default material`);
      continue;
    }
    const creator = new MTLLoader(resources.manager).parse(decodeText(mtl.data), '');
    creator.preload();
    loader.setMaterials(creator);
    hasMaterials = true;
  }

  let group: Object3D;
  try {
    group = loader.parse(text);
  } catch (cause) {
    throw new LoadError(name, `not a valid OBJ (${loaderMessage(cause)})`, { cause });
  }
  if (!hasMaterials) {
    group.traverse((node) => {
      const mesh = node as Mesh;
      if (mesh.isMesh) mesh.material = defaultMaterial(mesh.geometry, mesh.name || 'default');
    });
  }
  return group;
}
