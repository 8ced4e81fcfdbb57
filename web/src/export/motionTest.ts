/**
 * motionTestClip: a procedural AnimationClip that exercises a rig, to judge its weights by eye.
 *
 * The skeleton is cut into chains (runs of joints, each the only child of the one before, starting
 * below the root or below a branching joint); the chains swing one after another. During its
 * turn every joint of a chain rotates about an axis perpendicular to its bone, through a sine
 * that starts and ends at the rest pose, by a few tens of degrees; axes and amplitudes are drawn
 * from a seeded generator, so a clip is the same everywhere. The root stays still.
 *
 * Tracks are "<bone>.quaternion" with the bone names buildSkinnedObject gives, and values are
 * absolute local rotations: right for its bones, whose rest rotations are the identity. The clip
 * plays in the preview (AnimationMixer on the rigged group) and bakes into the GLB (exportGlb).
 */
import { AnimationClip, Quaternion, QuaternionKeyframeTrack, Vector3 } from 'three';
import { mulberry32 } from '../base/seededRandom.ts';
import type { Skeleton } from '../base/types.ts';
import { boneNames } from '../load/boneNames.ts';

export interface MotionTestOptions {
  /** Seed of the axes and amplitudes (default 1). */
  seed?: number;
  /** Largest swing in degrees (default 35); each joint gets 60-100% of it. */
  amplitudeDegrees?: number;
  /** Length of one chain's turn in seconds (default 0.8). */
  secondsPerChain?: number;
  /** Keyframes per second (default 30). */
  fps?: number;
}

export const MOTION_TEST_NAME = 'motion_test';

export function motionTestClip(skeleton: Skeleton, options: MotionTestOptions = {}): AnimationClip {
  const { seed = 1, amplitudeDegrees = 35, secondsPerChain = 0.8, fps = 30 } = options;
  const names = boneNames(skeleton.names);
  const chains = jointChains(skeleton.parents, skeleton.root);
  const random = mulberry32(seed);
  const duration = Math.max(chains.length, 1) * secondsPerChain;
  const steps = Math.max(2, Math.ceil(secondsPerChain * fps));

  const tracks: QuaternionKeyframeTrack[] = [];
  const q = new Quaternion();
  chains.forEach((chain, c) => {
    const start = c * secondsPerChain;
    const end = start + secondsPerChain;
    for (const j of chain) {
      const axis = perpendicularAxis(boneDirection(skeleton, j), random);
      const amplitude = ((amplitudeDegrees * Math.PI) / 180) * (0.6 + 0.4 * random()) * (random() < 0.5 ? -1 : 1);
      const times: number[] = [];
      const values: number[] = [];
      if (start > 0) times.push(0), values.push(0, 0, 0, 1);
      for (let s = 0; s <= steps; s++) {
        const u = s / steps;
        q.setFromAxisAngle(axis, amplitude * Math.sin(2 * Math.PI * u));
        times.push(start + u * secondsPerChain);
        values.push(q.x, q.y, q.z, q.w);
      }
      if (end < duration - 1e-9) times.push(duration), values.push(0, 0, 0, 1);
      tracks.push(new QuaternionKeyframeTrack(`${names[j]}.quaternion`, times, values));
    }
  });
  return new AnimationClip(MOTION_TEST_NAME, duration, tracks);
}

/** The chains of non-root joints, in depth-first order from the root; each joint is in exactly one. */
export function jointChains(parents: Int32Array, root: number): number[][] {
  const children: number[][] = Array.from({ length: parents.length }, () => []);
  parents.forEach((p, j) => p >= 0 && children[p]!.push(j));
  const chains: number[][] = [];
  const startChainsBelow = (j: number) => {
    for (const head of children[j]!) {
      const chain = [head];
      let last = head;
      while (children[last]!.length === 1) chain.push((last = children[last]![0]!));
      chains.push(chain);
      startChainsBelow(last);
    }
  };
  startChainsBelow(root);
  return chains;
}

/** Where joint j's bone points: towards its children (their mean), or on from its parent at a leaf. */
function boneDirection(skeleton: Skeleton, j: number): Vector3 {
  const { joints, parents } = skeleton;
  const at = new Vector3().fromArray(joints, 3 * j);
  const direction = new Vector3();
  parents.forEach((p, c) => p === j && direction.add(new Vector3().fromArray(joints, 3 * c).sub(at)));
  if (direction.lengthSq() < 1e-20 && parents[j]! >= 0) direction.copy(at).sub(new Vector3().fromArray(joints, 3 * parents[j]!));
  if (direction.lengthSq() < 1e-20) direction.set(0, 1, 0);
  return direction.normalize();
}

/** A random unit axis perpendicular to `direction`. */
function perpendicularAxis(direction: Vector3, random: () => number): Vector3 {
  const axis = new Vector3();
  do {
    axis.set(random() * 2 - 1, random() * 2 - 1, random() * 2 - 1);
    axis.addScaledVector(direction, -axis.dot(direction));
  } while (axis.lengthSq() < 1e-4);
  return axis.normalize();
}
