/**
 * glTF 2.0 (.glb, or .gltf with its .bin and textures dropped beside it) through three's
 * GLTFLoader. Meshopt-compressed files decode (the decoder is plain JS + embedded wasm); Draco
 * files are refused with a message, as the decoder is not bundled.
 */
import type { Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import type { DroppedResources } from './droppedResources.ts';
import { checkGlb, checkGltfJson, externalUris } from './gltfContainer.ts';
import { LoadError, loaderMessage } from './loadError.ts';

const UNSUPPORTED_REQUIRED: Record<string, string> = {
  KHR_draco_mesh_compression: 'Draco compression',
};

export async function parseGltf(
  name: string,
  data: ArrayBuffer,
  binary: boolean,
  resources: DroppedResources,
  warnings: string[],
): Promise<Object3D> {
  const json = binary ? checkGlb(name, data) : checkGltfJson(name, data);

  for (const ext of (json.extensionsRequired as string[] | undefined) ?? []) {
    const what = UNSUPPORTED_REQUIRED[ext];
    if (what) throw new LoadError(name, `uses ${what} (${ext}), which is not supported; export it uncompressed`);
  }
  const uris = externalUris(json);
  const missingBuffers = uris.buffers.filter((uri) => !resources.find(uri));
  if (missingBuffers.length > 0) {
    throw new LoadError(name, `needs ${missingBuffers.join(', ')}; drop ${missingBuffers.length > 1 ? 'them' : 'it'} together with the .gltf`);
  }
  for (const uri of uris.images) {
    if (!resources.find(uri)) warnings.push(`${name}: texture ${uri} not found; drop it together with the model`);
  }

  const loader = new GLTFLoader(resources.manager).setMeshoptDecoder(MeshoptDecoder);
  try {
    const gltf = await loader.parseAsync(data, '');
    const scene = gltf.scene ?? gltf.scenes[0];
    if (!scene) throw new Error('no scene');
    scene.animations = gltf.animations;
    return scene;
  } catch (cause) {
    throw new LoadError(name, `not a valid glTF (${loaderMessage(cause)})`, { cause });
  }
}
