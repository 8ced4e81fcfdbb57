/**
 * buildSkinnedObject: the loaded model + a RigResult -> a rigged three.js object, ready to show,
 * animate and export.
 *
 * The result is one Group holding one Bone hierarchy (a bone per joint, named after it, at the
 * joint's position relative to its parent, no rotation) and one SkinnedMesh per source mesh, all
 * sharing one Skeleton, bound in the rest pose. Each mesh keeps its original material (textures
 * included) and is baked into world space, so every skinned mesh has an identity transform and
 * its bind matrix is the identity: the inverse bind matrices are then just the inverse joint
 * translations, as simple as a glTF skin gets.
 *
 * Weights reach each source vertex the way the pipeline's mesh was made: source vertex ->
 * merged vertex (extractMesh's per-part vertexMap) -> repaired vertex (RigResult.vertexMap).
 * Source vertices that repair dropped (or left without weight) take the nearest joint, weight 1.
 */
import { Bone, Group, Matrix4, Skeleton as ThreeSkeleton, SkinnedMesh, Vector3, type BufferGeometry, type Object3D } from 'three';
import { RigError } from '../base/rigError.ts';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult, SkinInfluences, Skeleton } from '../base/types.ts';
import { boneNames } from '../load/boneNames.ts';
import type { ExtractedMesh, MeshPart } from '../load/extractMesh.ts';
import { MAX_INFLUENCES, rememberInfluences, skinAttributes } from './skinAttributes.ts';

export interface BuildOptions {
  /** The merge the rig was computed on: extractMesh(source) with the options the pipeline used,
   * so each source vertex finds its weights through the same vertex maps. */
  extracted: ExtractedMesh;
}

const SKIN_ATTRIBUTE = /^(skinIndex|skinWeight|joints_\d+|weights_\d+)$/;

export function buildSkinnedObject(source: Object3D, rig: RigResult, { extracted }: BuildOptions): RiggedObject {
  checkSizes(extracted, rig);
  const warnings: string[] = [];

  const { bones, order } = buildBones(rig.skeleton);
  // Node names stay unique so GLTFLoader gives them back unchanged.
  const taken = new Set(bones.map((b) => b.name));
  const group = new Group();
  group.name = uniqueName(source.name || 'rig', taken);
  group.add(bones[rig.skeleton.root]!);

  const meshes = extracted.parts.map((part) => {
    const geometry = worldGeometry(part, warnings);
    const influences = partInfluences(part, rig, order);
    rememberInfluences(geometry, influences);
    for (const [name, attribute] of Object.entries(skinAttributes(influences, 4))) geometry.setAttribute(name, attribute);
    const mesh = new SkinnedMesh(geometry, part.mesh.material);
    mesh.name = uniqueName(part.mesh.name || 'mesh', taken);
    mesh.castShadow = part.mesh.castShadow;
    mesh.receiveShadow = part.mesh.receiveShadow;
    mesh.renderOrder = part.mesh.renderOrder;
    group.add(mesh);
    return mesh;
  });

  // Bind in the rest pose: inverses from the bones' world matrices (pure translations), bind
  // matrix identity because the meshes already sit in world space.
  group.updateMatrixWorld(true);
  const skeleton = new ThreeSkeleton(order.map((j) => bones[j]!));
  for (const mesh of meshes) mesh.bind(skeleton, new Matrix4());
  return { group, skeleton, bones, meshes, warnings };
}

/**
 * One Bone per joint, parented as the skeleton says, at local offsets from world joint positions.
 * order: the skeleton's bone order, root first (GLTFExporter names skin.skeleton after bone 0, and
 * glTF wants that to be the common root), the other joints in their own order.
 */
function buildBones(skeleton: Skeleton): { bones: Bone[]; order: number[] } {
  const { joints, parents, root } = skeleton;
  const names = boneNames(skeleton.names);
  const bones = names.map((name) => Object.assign(new Bone(), { name }));
  for (let j = 0; j < bones.length; j++) {
    const p = parents[j]!;
    const bone = bones[j]!;
    if (p < 0) bone.position.set(joints[3 * j]!, joints[3 * j + 1]!, joints[3 * j + 2]!);
    else {
      bone.position.set(joints[3 * j]! - joints[3 * p]!, joints[3 * j + 1]! - joints[3 * p + 1]!, joints[3 * j + 2]! - joints[3 * p + 2]!);
      bones[p]!.add(bone);
    }
  }
  const order = [root, ...bones.keys()].filter((j, i) => i === 0 || j !== root);
  return { bones, order };
}

/** The source mesh's geometry in world space, without its own skinning or morph targets. */
function worldGeometry(part: MeshPart, warnings: string[]): BufferGeometry {
  const geometry = (part.mesh.geometry as BufferGeometry).clone();
  for (const name of Object.keys(geometry.attributes)) if (SKIN_ATTRIBUTE.test(name)) geometry.deleteAttribute(name);
  if (Object.keys(geometry.morphAttributes).length > 0) {
    geometry.morphAttributes = {};
    warnings.push(`${part.mesh.name || 'a mesh'}: morph targets are not carried into the rig`);
  }
  geometry.applyMatrix4(part.mesh.matrixWorld);
  // A mirroring transform turns the faces inside out; swap two corners to keep them facing out.
  if (part.mesh.matrixWorld.determinant() < 0) flipWinding(geometry);
  return geometry;
}

function flipWinding(geometry: BufferGeometry): void {
  const index = geometry.getIndex();
  const count = index ? index.count : geometry.getAttribute('position').count;
  const corners = new Uint32Array(count - (count % 3));
  for (let c = 0; c < corners.length; c++) corners[c] = index ? index.getX(c) : c;
  for (let t = 0; t < corners.length; t += 3) [corners[t + 1], corners[t + 2]] = [corners[t + 2]!, corners[t + 1]!];
  geometry.setIndex(Array.from(corners));
}

/** Influences of each source vertex of one part, joints renumbered to the bone order. */
function partInfluences(part: MeshPart, rig: RigResult, order: number[]): SkinInfluences {
  const source = rig.influences;
  const k = Math.min(source.k, MAX_INFLUENCES);
  const boneOf = new Uint16Array(order.length);
  order.forEach((j, b) => (boneOf[j] = b));
  const count = part.vertexMap.length;
  const joints = new Uint16Array(count * k);
  const weights = new Float32Array(count * k);
  const nearest = nearestJointFinder(rig.skeleton);
  const position = part.mesh.geometry.getAttribute('position');
  const p = new Vector3();
  for (let v = 0; v < count; v++) {
    const r = rig.vertexMap[part.vertexMap[v]!]!;
    if (r < 0 || !(source.weights[r * source.k]! > 0)) {
      p.fromBufferAttribute(position, v).applyMatrix4(part.mesh.matrixWorld);
      joints[v * k] = boneOf[nearest(p)]!;
      weights[v * k] = 1;
      continue;
    }
    for (let s = 0; s < k; s++) {
      joints[v * k + s] = boneOf[source.joints[r * source.k + s]!]!;
      weights[v * k + s] = source.weights[r * source.k + s]!;
    }
  }
  return { k, joints, weights };
}

function nearestJointFinder(skeleton: Skeleton): (p: Vector3) => number {
  const { joints } = skeleton;
  return (p) => {
    let best = skeleton.root;
    let bestDistance = Infinity;
    for (let j = 0; j < joints.length / 3; j++) {
      const d = (joints[3 * j]! - p.x) ** 2 + (joints[3 * j + 1]! - p.y) ** 2 + (joints[3 * j + 2]! - p.z) ** 2;
      if (d < bestDistance) [best, bestDistance] = [j, d];
    }
    return best;
  };
}

function uniqueName(base: string, taken: Set<string>): string {
  let name = base;
  for (let n = 1; taken.has(name); n++) name = `${base}_${n}`;
  taken.add(name);
  return name;
}

function checkSizes(extracted: ExtractedMesh, rig: RigResult): void {
  const merged = extracted.positions.length / 3;
  const repaired = rig.mesh.positions.length / 3;
  const jointCount = rig.skeleton.parents.length;
  const problem =
    rig.vertexMap.length !== merged
      ? `the rig maps ${rig.vertexMap.length} input vertices but the model has ${merged}`
      : rig.influences.weights.length !== repaired * rig.influences.k
        ? `the weights cover ${rig.influences.weights.length / rig.influences.k} vertices, the rigged mesh has ${repaired}`
        : rig.skeleton.joints.length !== 3 * jointCount || rig.skeleton.names.length !== jointCount
          ? 'the skeleton has joints, parents and names of different lengths'
          : jointCount === 0 || rig.skeleton.parents[rig.skeleton.root] !== -1
            ? 'the skeleton has no root'
            : null;
  if (problem) throw new RigError('export', 'RIG_MISMATCH', `Cannot build the rigged model: ${problem}.`);
}
