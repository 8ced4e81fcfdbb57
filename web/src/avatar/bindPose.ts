/**
 * Changing a rig's bind pose: each joint j gets a transform T_j (world, 4x4) that takes the old
 * bind pose to the new one, as forward kinematics would give it (T_j = T_parent * L_j). Joint j
 * moves to T_j(p_j); every vertex moves by linear blend skinning, x' = sum_j w_j T_j x; normals by
 * the blended linear part. The new pose is then the rest pose: the bones keep identity rotations.
 *
 * One transform for all joints is a plain similarity (re-orienting and scaling a model); rotating
 * the arm subtrees about the shoulders straightens an A-pose to a T-pose. The same T_j apply to
 * the rig (its repaired mesh, rebindRig) and to the built three.js object (its source-resolution
 * meshes, rebindRigged), so the two stay the same character.
 */
import { Matrix3, Matrix4, Vector3, type SkinnedMesh } from 'three';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult, Skeleton, SkinInfluences } from '../base/types.ts';
import { rememberedInfluences } from '../export/skinAttributes.ts';

const _v = new Vector3();
const _n = new Vector3();

/** T_j = R_j about the rest joints, composed down the tree: per-joint local rotations -> world transforms. */
export function kinematicTransforms(skeleton: Skeleton, local: (j: number) => Matrix4 | null): Matrix4[] {
  const out: Matrix4[] = new Array(skeleton.parents.length);
  const visit = (j: number) => {
    const p = skeleton.parents[j]!;
    const base = p >= 0 ? out[p]!.clone() : new Matrix4();
    const r = local(j);
    if (r) {
      const at = new Vector3().fromArray(skeleton.joints, 3 * j);
      // rotation about the joint: translate(at) * R * translate(-at)
      const about = new Matrix4().makeTranslation(at.x, at.y, at.z).multiply(r).multiply(new Matrix4().makeTranslation(-at.x, -at.y, -at.z));
      base.multiply(about);
    }
    out[j] = base;
  };
  const order = [skeleton.root];
  for (let i = 0; i < order.length; i++) skeleton.parents.forEach((p, c) => p === order[i] && order.push(c));
  for (const j of order) visit(j);
  return out;
}

/** #J x 3 joints moved by their own transforms. */
export function movedJoints(skeleton: Skeleton, transforms: Matrix4[]): Float32Array {
  const out = new Float32Array(skeleton.joints.length);
  for (let j = 0; j < skeleton.parents.length; j++) out.set(_v.fromArray(skeleton.joints, 3 * j).applyMatrix4(transforms[j]!).toArray(), 3 * j);
  return out;
}

/** x' = sum_j w_j T_j x for #V x 3 positions under sparse influences. */
export function blendPositions(positions: Float32Array, influences: SkinInfluences, transforms: Matrix4[]): Float32Array {
  const out = new Float32Array(positions.length);
  const { k, joints, weights } = influences;
  for (let v = 0; v < positions.length / 3; v++) {
    let x = 0, y = 0, z = 0;
    for (let s = 0; s < k; s++) {
      const w = weights[v * k + s]!;
      if (!(w > 0)) continue;
      _v.fromArray(positions, 3 * v).applyMatrix4(transforms[joints[v * k + s]!]!);
      x += w * _v.x; y += w * _v.y; z += w * _v.z;
    }
    out[3 * v] = x; out[3 * v + 1] = y; out[3 * v + 2] = z;
  }
  return out;
}

/** The rig in its new bind pose: joints and repaired mesh moved, weights unchanged. */
export function rebindRig(rig: RigResult, transforms: Matrix4[]): RigResult {
  const skeleton = { ...rig.skeleton, joints: movedJoints(rig.skeleton, transforms), names: [...rig.skeleton.names] };
  const positions = blendPositions(rig.mesh.positions, rig.influences, transforms);
  return { ...rig, skeleton, mesh: { positions, faces: rig.mesh.faces } };
}

/**
 * The built object in its new bind pose, in place: every skinned vertex (and normal) moved by its
 * own influences, bones moved to `joints` (the rebound skeleton's), inverse bind matrices redone.
 * transforms[j] is joint j's; the meshes must have identity transforms (buildSkinnedObject's).
 */
export function rebindRigged(rigged: RiggedObject, transforms: Matrix4[], skeleton: Skeleton): void {
  const jointOfBone = rigged.skeleton.bones.map((b) => rigged.bones.indexOf(b));
  for (const mesh of rigged.meshes) rebindGeometry(mesh, transforms, jointOfBone);
  const { joints, parents } = skeleton;
  rigged.bones.forEach((bone, j) => {
    const p = parents[j]!;
    bone.position.set(joints[3 * j]!, joints[3 * j + 1]!, joints[3 * j + 2]!);
    if (p >= 0) bone.position.sub(_v.set(joints[3 * p]!, joints[3 * p + 1]!, joints[3 * p + 2]!));
    bone.quaternion.identity();
    bone.scale.set(1, 1, 1);
  });
  rigged.group.updateMatrixWorld(true);
  rigged.skeleton.calculateInverses();
  for (const mesh of rigged.meshes) {
    mesh.bind(rigged.skeleton, new Matrix4());
    // Stale bounds would cull the moved mesh; three recomputes them from the bones when asked.
    mesh.computeBoundingBox();
    mesh.computeBoundingSphere();
  }
}

function rebindGeometry(mesh: SkinnedMesh, transforms: Matrix4[], jointOfBone: number[]): void {
  const geometry = mesh.geometry;
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  // The full influences (up to 8) when buildSkinnedObject kept them, else the 4 in the attributes.
  const remembered = rememberedInfluences(geometry);
  const skinIndex = geometry.getAttribute('skinIndex');
  const skinWeight = geometry.getAttribute('skinWeight');
  const normalMatrices = transforms.map((t) => new Matrix3().getNormalMatrix(t));
  const blended = new Matrix4();
  const blendedNormal = new Matrix3();
  for (let v = 0; v < position.count; v++) {
    blended.elements.fill(0);
    blendedNormal.elements.fill(0);
    const slots = remembered ? remembered.k : 4;
    for (let s = 0; s < slots; s++) {
      const w = remembered ? remembered.weights[v * remembered.k + s]! : skinWeight.getComponent(v, s);
      if (!(w > 0)) continue;
      const bone = remembered ? remembered.joints[v * remembered.k + s]! : skinIndex.getComponent(v, s);
      const j = jointOfBone[bone]!;
      for (let e = 0; e < 16; e++) blended.elements[e]! += w * transforms[j]!.elements[e]!;
      for (let e = 0; e < 9; e++) blendedNormal.elements[e]! += w * normalMatrices[j]!.elements[e]!;
    }
    _v.fromBufferAttribute(position, v).applyMatrix4(blended);
    position.setXYZ(v, _v.x, _v.y, _v.z);
    if (normal) {
      _n.fromBufferAttribute(normal, v).applyMatrix3(blendedNormal).normalize();
      normal.setXYZ(v, _n.x, _n.y, _n.z);
    }
  }
  position.needsUpdate = true;
  if (normal) normal.needsUpdate = true;
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
}
