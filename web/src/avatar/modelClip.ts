/**
 * motionFromFile: a clip file -> a SourceMotion. BVH (bvhClip.ts); glTF / GLB clips, Mixamo's
 * included (their "mixamorig" names label by name); VRM animations (.vrma: glTF with the
 * VRMC_vrm_animation extension, whose humanoid.humanBones say which node is which bone, read here
 * directly, so no VRM model is needed to play them); FBX clips through three's FBXLoader. The
 * first animation in the file is the clip. Works in Node (after installNodePolyfills) and the browser.
 */
import type { AnimationClip, Bone, Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import { RigError } from '../base/rigError.ts';
import { bvhMotion } from './bvhClip.ts';
import { isHumanBoneName, type JointLabels } from './humanoidLabels.ts';
import { sourceMotion, type SourceMotion } from './sourceMotion.ts';

export interface ClipFile {
  name: string;
  data: ArrayBuffer;
}

export async function motionFromFile(file: ClipFile): Promise<SourceMotion> {
  const ext = /\.([a-z0-9]+)$/i.exec(file.name)?.[1]?.toLowerCase() ?? '';
  if (ext === 'bvh') return bvhMotion(new TextDecoder().decode(file.data), file.name);
  if (ext === 'glb' || ext === 'gltf' || ext === 'vrma' || ext === 'vrm') return gltfMotion(file);
  if (ext === 'fbx') {
    let object: Object3D;
    try {
      object = new FBXLoader().parse(file.data, '');
    } catch (cause) {
      throw new RigError('load', 'BAD_CLIP', `${file.name} could not be read as FBX (${(cause as Error).message}).`);
    }
    return motionFromObject(file.name, object, firstClip(file.name, object.animations));
  }
  throw new RigError('load', 'CLIP_FORMAT', `${file.name}: clips can be BVH, GLB/glTF, VRMA or FBX files.`);
}

async function gltfMotion(file: ClipFile): Promise<SourceMotion> {
  let gltf;
  try {
    gltf = await new GLTFLoader().parseAsync(file.data, '');
  } catch (cause) {
    throw new RigError('load', 'BAD_CLIP', `${file.name} could not be read as glTF (${(cause as Error).message}).`);
  }
  const clip = firstClip(file.name, gltf.animations);
  const extension = (gltf.parser.json.extensions as Record<string, { humanoid?: { humanBones?: Record<string, { node: number }> } }> | undefined)
    ?.VRMC_vrm_animation;
  let labelOf: Map<Object3D, JointLabels[number]> | undefined;
  if (extension?.humanoid?.humanBones) {
    labelOf = new Map();
    for (const [bone, { node }] of Object.entries(extension.humanoid.humanBones)) {
      if (!isHumanBoneName(bone)) continue;
      const object = (await gltf.parser.getDependency('node', node)) as Object3D;
      labelOf.set(object, bone);
    }
  }
  return motionFromObject(file.name, gltf.scene, clip, labelOf);
}

function firstClip(name: string, clips: AnimationClip[] | undefined): AnimationClip {
  const clip = clips?.find((c) => c.tracks.length > 0);
  if (!clip) throw new RigError('load', 'NO_CLIP', `${name} holds no animation.`);
  return clip;
}

/**
 * The motion of a loaded scene: its skeleton is its Bones (or, in a file without skins such as a
 * VRMA, every node that is not a mesh), tips are the leaves the clip does not animate.
 */
export function motionFromObject(name: string, scene: Object3D, clip: AnimationClip, labelOf?: Map<Object3D, JointLabels[number]>): SourceMotion {
  const all: Object3D[] = [];
  scene.traverse((o) => {
    if (o !== scene) all.push(o);
  });
  let bones = all.filter((o) => (o as Bone).isBone || (labelOf?.has(o) ?? false));
  if (bones.length === 0) bones = all.filter((o) => !(o as { isMesh?: boolean }).isMesh && !(o as { isCamera?: boolean }).isCamera && !(o as { isLight?: boolean }).isLight);
  const animated = new Set(clip.tracks.map((t) => t.name.slice(0, t.name.lastIndexOf('.'))));
  const ends = Uint8Array.from(bones, (b) => (b.children.every((c) => !bones.includes(c)) && !animated.has(b.name) && !animated.has(b.uuid) ? 1 : 0));
  const labels = labelOf ? bones.map((b) => labelOf.get(b) ?? null) : undefined;
  return sourceMotion(name, scene, bones, clip, ends, labels);
}
