/**
 * readSkeleton: a loaded model with a skin -> its skeleton and weights in the pipeline's terms.
 *
 * Joints are the bones of the model's skins (every SkinnedMesh's Skeleton, merged by bone). Their
 * rest positions come from the inverse bind matrices, not from the bones' current pose (a file may
 * be saved mid-animation), and are expressed in the same world frame extractMesh gives the mesh:
 * joint = meshWorld x bindMatrix^-1 x boneInverse^-1 x origin, the point that vertex-space rotations
 * of the bone turn about. Parents follow the node hierarchy, skipping nodes that are not joints.
 * Weights land on extractMesh's merged vertices; a mesh without a skin follows the joint it hangs
 * from (or the root) rigidly. Used by `rignet skin` and to read reference rigs for evaluation.
 */
import { Matrix4, Vector3, type Object3D, type SkinnedMesh } from 'three';
import { RigError } from '../base/rigError.ts';
import type { SkinInfluences, Skeleton } from '../base/types.ts';
import { boneNames } from './boneNames.ts';
import { extractMesh, type ExtractedMesh, type MeshPart } from './extractMesh.ts';
import { influenceSets } from './influenceSets.ts';

export interface ReadSkeletonOptions {
  /** The merge to put the weights on; defaults to extractMesh(object). */
  extracted?: ExtractedMesh;
  /** Most influences kept per vertex (default 8: two glTF sets); the rest are dropped and renormalised. */
  maxInfluences?: number;
}

export interface SkeletonReading {
  skeleton: Skeleton;
  /** On extractMesh's merged vertices. */
  influences: SkinInfluences;
  /** bones[j]: the scene node of joint j. */
  bones: Object3D[];
  /** Repairs made (several joint trees joined, vertices without weight), for the user. */
  warnings: string[];
}

const _m = new Matrix4();
const _p = new Vector3();

export function readSkeleton(object: Object3D, options: ReadSkeletonOptions = {}): SkeletonReading {
  const extracted = options.extracted ?? extractMesh(object);
  const skinned = extracted.parts.filter((part) => (part.mesh as SkinnedMesh).isSkinnedMesh && (part.mesh as SkinnedMesh).skeleton);
  if (skinned.length === 0) {
    throw new RigError('load', 'NO_SKELETON', `${object.name || 'The model'} has no skinned mesh, so there is no skeleton to read.`);
  }
  const warnings: string[] = [];

  // Joints: each bone once, positioned by the first skin that uses it.
  const bones: Object3D[] = [];
  const jointOf = new Map<Object3D, number>();
  const positions: number[] = [];
  for (const part of skinned) {
    const mesh = part.mesh as SkinnedMesh;
    const toWorld = new Matrix4().copy(mesh.matrixWorld).multiply(_m.copy(mesh.bindMatrix).invert());
    mesh.skeleton.bones.forEach((bone, i) => {
      if (!bone || jointOf.has(bone)) return;
      const inverse = mesh.skeleton.boneInverses[i];
      if (!inverse) return;
      jointOf.set(bone, bones.length);
      bones.push(bone);
      _p.setFromMatrixPosition(_m.copy(inverse).invert()).applyMatrix4(toWorld);
      positions.push(_p.x, _p.y, _p.z);
    });
  }

  const { parents, root } = jointParents(bones, jointOf, warnings);
  const skeleton: Skeleton = {
    joints: new Float32Array(positions),
    parents,
    names: boneNames(bones.map((b) => b.name)),
    root,
  };
  const influences = mergedInfluences(extracted, jointOf, skeleton, options.maxInfluences ?? 8, warnings);
  return { skeleton, influences, bones, warnings };
}

/** Parent = nearest ancestor that is a joint. Several trees are joined under the largest one's root. */
function jointParents(bones: Object3D[], jointOf: Map<Object3D, number>, warnings: string[]): { parents: Int32Array; root: number } {
  const parents = new Int32Array(bones.length).fill(-1);
  bones.forEach((bone, j) => {
    for (let node = bone.parent; node; node = node.parent) {
      const p = jointOf.get(node);
      if (p !== undefined) {
        parents[j] = p;
        break;
      }
    }
  });
  const roots = [...parents.keys()].filter((j) => parents[j] === -1);
  if (roots.length === 1) return { parents, root: roots[0]! };

  const size = new Array<number>(bones.length).fill(0);
  for (let j = 0; j < bones.length; j++) {
    let r = j;
    while (parents[r]! >= 0) r = parents[r]!;
    size[r]!++;
  }
  const root = roots.reduce((best, r) => (size[r]! > size[best]! ? r : best));
  for (const r of roots) if (r !== root) parents[r] = root;
  warnings.push(`the skin has ${roots.length} separate joint trees; joined them under ${bones[root]!.name || 'the largest one'}`);
  return { parents, root };
}

/** Per merged vertex: its joints and weights, duplicates summed, sorted descending, top k renormalised. */
function mergedInfluences(
  extracted: ExtractedMesh,
  jointOf: Map<Object3D, number>,
  skeleton: Skeleton,
  maxInfluences: number,
  warnings: string[],
): SkinInfluences {
  const vertexCount = extracted.positions.length / 3;
  const lists: [number, number][][] = new Array(vertexCount);
  for (const part of extracted.parts) {
    const mesh = part.mesh as SkinnedMesh;
    if (mesh.isSkinnedMesh && mesh.skeleton) appendSkinned(part, mesh, jointOf, lists);
    else appendRigid(part, hangingJoint(mesh, jointOf) ?? skeleton.root, lists);
  }

  let unweighted = 0;
  let k = 1;
  for (let v = 0; v < vertexCount; v++) {
    let list = (lists[v] ?? []).filter(([, w]) => w > 0);
    if (list.length === 0) {
      unweighted++;
      list = [[nearestJoint(skeleton, extracted.positions, v), 1]];
    }
    list.sort((a, b) => b[1] - a[1] || a[0] - b[0]);
    lists[v] = list;
    k = Math.max(k, Math.min(list.length, maxInfluences));
  }
  if (unweighted > 0) warnings.push(`${unweighted} vertices had no skin weight; bound them to their nearest joint`);

  const joints = new Uint16Array(vertexCount * k);
  const weights = new Float32Array(vertexCount * k);
  for (let v = 0; v < vertexCount; v++) {
    const list = lists[v]!.slice(0, k);
    const sum = list.reduce((s, [, w]) => s + w, 0);
    list.forEach(([j, w], s) => {
      joints[v * k + s] = j;
      weights[v * k + s] = w / sum;
    });
  }
  return { k, joints, weights };
}

/** Adds a skinned part's influences (every JOINTS_n / WEIGHTS_n set) to the merged vertices it became. */
function appendSkinned(part: MeshPart, mesh: SkinnedMesh, jointOf: Map<Object3D, number>, lists: [number, number][][]): void {
  const sets = influenceSets(mesh.geometry);
  const bones = mesh.skeleton.bones;
  for (let i = 0; i < part.vertexMap.length; i++) {
    const v = part.vertexMap[i]!;
    if (lists[v]) continue; // welded duplicates: the first copy's weights stand for all
    const list: [number, number][] = [];
    for (const [index, weight] of sets) {
      for (let c = 0; c < index.itemSize; c++) {
        const w = weight.getComponent(i, c);
        if (!(w > 0)) continue;
        const bone = bones[index.getComponent(i, c)];
        const j = bone ? jointOf.get(bone) : undefined;
        if (j === undefined) continue;
        const same = list.find((e) => e[0] === j);
        if (same) same[1] += w;
        else list.push([j, w]);
      }
    }
    lists[v] = list;
  }
}

function appendRigid(part: MeshPart, joint: number, lists: [number, number][][]): void {
  for (let i = 0; i < part.vertexMap.length; i++) lists[part.vertexMap[i]!] ??= [[joint, 1]];
}

function hangingJoint(node: Object3D, jointOf: Map<Object3D, number>): number | undefined {
  for (let p = node.parent; p; p = p.parent) {
    const j = jointOf.get(p);
    if (j !== undefined) return j;
  }
  return undefined;
}

function nearestJoint(skeleton: Skeleton, positions: Float32Array, v: number): number {
  let best = skeleton.root;
  let bestDistance = Infinity;
  for (let j = 0; j < skeleton.parents.length; j++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d += (skeleton.joints[3 * j + c]! - positions[3 * v + c]!) ** 2;
    if (d < bestDistance) [best, bestDistance] = [j, d];
  }
  return best;
}
