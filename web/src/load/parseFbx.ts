/**
 * Autodesk FBX (binary or ASCII, version 7.x) through three's FBXLoader: meshes, skins,
 * materials, animations. Textures resolve against the files dropped with it, by base name.
 */
import type { Object3D } from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import type { DroppedResources } from './droppedResources.ts';
import { LoadError, loaderMessage } from './loadError.ts';

export function parseFbx(name: string, data: ArrayBuffer, resources: DroppedResources): Object3D {
  try {
    return new FBXLoader(resources.manager).parse(data, '');
  } catch (cause) {
    throw new LoadError(name, `not a valid FBX (${loaderMessage(cause)})`, { cause });
  }
}
