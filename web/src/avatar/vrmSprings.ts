/**
 * vrmSprings: an avatar's extra chains (a tail, hair, a skirt: extraChains.ts, named as in
 * extraChainNames.ts) -> the VRMC_springBone 1.0 extension, so a VRM viewer swings them: each
 * chain one spring (its joints root to tip; the tip is the last joint's tail, VRM's rule that a
 * joint's settings move the bone to the next one), its stiffness, gravity and drag by the chain's
 * kind, each joint's hitRadius the body's thickness there. The springs collide with spheres and
 * capsules on the head, the chest and the upper legs, sized from the body's thickness (the
 * distance from the collider's axis to the nearest vertex, so they stay inside the surface).
 *
 * Offsets are in the collider node's local space: the avatar object's bones have identity
 * rotations and unit scale (buildAvatarObject), so a local offset is the difference of avatar-frame
 * positions.
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import type { AvatarRig } from './avatarRig.ts';
import { extraChainKind, type ExtraChainKind } from './extraChainNames.ts';
import type { HumanBoneName } from './humanoidLabels.ts';
import { dist, lerp, sub } from '../base/point3.ts';

/** Per kind: how a chain swings. Ears and wings hold their shape; hair, capes and skirts hang. */
const SETTINGS: Record<ExtraChainKind, { stiffness: number; gravityPower: number; dragForce: number }> = {
  Hair: { stiffness: 1.0, gravityPower: 0.3, dragForce: 0.4 },
  Cape: { stiffness: 1.0, gravityPower: 0.5, dragForce: 0.4 },
  Skirt: { stiffness: 1.5, gravityPower: 0.5, dragForce: 0.5 },
  Tail: { stiffness: 1.5, gravityPower: 0.3, dragForce: 0.5 },
  Ear: { stiffness: 3.0, gravityPower: 0.05, dragForce: 0.6 },
  Wing: { stiffness: 3.0, gravityPower: 0.05, dragForce: 0.7 },
  Extra: { stiffness: 2.0, gravityPower: 0.2, dragForce: 0.6 },
};

type Vec3 = [number, number, number];
export interface SpringBoneJoint { node: number; hitRadius: number; stiffness: number; gravityPower: number; gravityDir: Vec3; dragForce: number }
export interface SpringBoneCollider { node: number; shape: { sphere: { offset: Vec3; radius: number } } | { capsule: { offset: Vec3; radius: number; tail: Vec3 } } }
export interface VrmcSpringBone {
  specVersion: '1.0';
  colliders: SpringBoneCollider[];
  colliderGroups: { name: string; colliders: number[] }[];
  springs: { name: string; joints: SpringBoneJoint[]; colliderGroups: number[] }[];
}

/** Per extra chain: its joints, root to tip (a chain's base is its name without the joint number). */
export function springChains(names: readonly string[], parents: Int32Array): number[][] {
  const base = (j: number) => names[j]!.replace(/\d+$/, '');
  const extra = names.map((n) => extraChainKind(n) !== null);
  const chains: number[][] = [];
  names.forEach((_, j) => {
    const p = parents[j]!;
    if (!extra[j] || (p >= 0 && extra[p] && base(p) === base(j))) return;
    const chain = [j];
    for (;;) {
      const next = names.findIndex((_, c) => parents[c] === chain[chain.length - 1] && extra[c] && base(c) === base(j));
      if (next < 0) break;
      chain.push(next);
    }
    chains.push(chain);
  });
  return chains;
}

/** The VRMC_springBone object for an avatar, `node(j)` the file's node of joint j; null without extra chains. */
export function springBoneExtension(avatar: AvatarRig, node: (joint: number) => number): VrmcSpringBone | null {
  const s = avatar.result.skeleton;
  const chains = springChains(s.names, s.parents).filter((c) => c.length >= 2);
  if (!chains.length) return null;
  const positions = avatar.result.mesh.positions;
  const at = (j: number): Point3 => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
  const thickness = (q: Point3) => {
    let r2 = Infinity;
    for (let v = 0; v < positions.length; v += 3) r2 = Math.min(r2, (positions[v]! - q[0]) ** 2 + (positions[v + 1]! - q[1]) ** 2 + (positions[v + 2]! - q[2]) ** 2);
    return Math.sqrt(r2);
  };
  const joint = (bone: HumanBoneName) => avatar.labels.indexOf(bone);
  const round = (v: number) => Math.round(v * 1e5) / 1e5;
  const offset = (p: Point3): Vec3 => [round(p[0]), round(p[1]), round(p[2])];

  const colliders: SpringBoneCollider[] = [];
  const groups: { name: string; colliders: number[] }[] = [];
  const group = (name: string, made: SpringBoneCollider[]) => {
    if (!made.length) return;
    groups.push({ name, colliders: made.map((c) => colliders.push(c) - 1) });
  };
  // The head: a sphere half way up to its tip (the end joint under it), else at the joint.
  const head = joint('head');
  const headTip = s.parents.findIndex((p, c) => p === head && avatar.ends[c] === 1);
  const headCentre = headTip >= 0 ? lerp(at(head), at(headTip), 0.5) : at(head);
  group('Head', head >= 0 ? [{ node: node(head), shape: { sphere: { offset: offset(sub(headCentre, at(head))), radius: round(thickness(headCentre)) } } }] : []);
  // The chest and each upper leg: a capsule along the bone to the next body joint.
  const capsule = (from: number, to: number): SpringBoneCollider[] => (from < 0 || to < 0 ? [] : [{
    node: node(from),
    shape: { capsule: { offset: [0, 0, 0], radius: round(thickness(lerp(at(from), at(to), 0.5))), tail: offset(sub(at(to), at(from))) } },
  }]);
  const chest = joint('chest');
  group('Chest', capsule(chest, joint('upperChest') >= 0 ? joint('upperChest') : joint('neck')));
  group('UpperLegs', [...capsule(joint('leftUpperLeg'), joint('leftLowerLeg')), ...capsule(joint('rightUpperLeg'), joint('rightLowerLeg'))]);

  const springs = chains.map((chain) => {
    const settings = SETTINGS[extraChainKind(s.names[chain[0]!]!)!];
    return {
      name: s.names[chain[0]!]!.replace(/\d+$/, ''),
      joints: chain.map((j, i) => {
        // The sphere may not reach past half the bone (it collides, the bone does not shrink).
        const bone = dist(at(j), at(chain[i + 1] ?? chain[i - 1]!));
        return { node: node(j), hitRadius: round(Math.min(thickness(at(j)), 0.5 * bone)), ...settings, gravityDir: [0, -1, 0] as Vec3 };
      }),
      colliderGroups: groups.map((_, g) => g),
    };
  });
  return { specVersion: '1.0', colliders, colliderGroups: groups, springs };
}
