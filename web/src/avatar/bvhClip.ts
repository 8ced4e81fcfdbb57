/**
 * bvhMotion: BVH motion capture text -> a SourceMotion, through three's BVHLoader (its parse is
 * pure). The BVH rest pose is its OFFSET skeleton with every joint unrotated (CMU's is a T-pose);
 * end sites become bone tips named after their joint ("LeftToeBase_end"), so labels and bone
 * directions can use them. CMU names (Hips, LeftUpLeg, LeftLeg, LeftFoot, Spine, Spine1, LeftArm,
 * ...) are Mixamo's and label by name; other conventions label by the skeleton's shape.
 */
import { Group } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { RigError } from '../base/rigError.ts';
import { sourceMotion, type SourceMotion } from './sourceMotion.ts';

export function bvhMotion(text: string, name = 'motion.bvh'): SourceMotion {
  if (!/^\s*HIERARCHY/.test(text)) throw new RigError('load', 'NOT_BVH', `${name} is not a BVH file (no HIERARCHY at the start).`);
  // A malformed file can get through BVHLoader and fail only when its skeleton is read (a
  // joint without a name, say): either way it is a file that could not be read.
  try {
    return readBvh(text, name);
  } catch (cause) {
    if (cause instanceof RigError) throw cause;  // already says what is wrong
    throw new RigError('load', 'BAD_BVH', `${name} could not be read as BVH (${(cause as Error).message}).`);
  }
}

function readBvh(text: string, name: string): SourceMotion {
  const parsed = new BVHLoader().parse(text);
  const bones = parsed.skeleton.bones;
  // BVHLoader reads a number it cannot parse as NaN and goes on.
  if (!bones.every((b) => [b.position.x, b.position.y, b.position.z].every(Number.isFinite))) throw new Error('a joint OFFSET is not a number');
  for (const track of parsed.clip.tracks) {
    if (!track.values.every(Number.isFinite) || !track.times.every(Number.isFinite)) throw new Error(`the motion of ${track.name.split('.')[0]} holds a value that is not a number`);
  }
  const ends = new Uint8Array(bones.length);
  bones.forEach((bone, j) => {
    if (bone.name !== 'ENDSITE') return;
    ends[j] = 1;
    bone.name = `${bone.parent?.name ?? 'joint'}_end`;
  });
  const root = new Group();
  root.name = name;
  root.add(bones[0]!);
  parsed.clip.name = name.replace(/\.bvh$/i, '');
  return sourceMotion(name, root, bones, parsed.clip, ends);
}
