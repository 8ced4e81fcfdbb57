/**
 * fingerWeights: the fitted body's hand weights shared out among the hand and its finger bones.
 * The skin network (and bone heat) give a hand's vertices mostly to the hand joint: five chains
 * in a mitten or a small low-poly hand are too close together for either to tell apart, and most
 * finger bones end up with no vertex at all. So each vertex's weight on one hand's bones (the hand
 * and its fingers' 1 to 3) is split again among those bones by distance (inverse fourth power,
 * shares under MIN_SHARE dropped), each bone a segment from its joint to its child (the hand's to
 * its knuckles); the rest of the row (the forearm's share at the wrist) stays as predicted. The
 * ends (each finger's 4) get nothing.
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import type { Skeleton, SkinInfluences } from '../base/types.ts';
import { FIT_JOINTS } from './fitJoints.ts';
import { add, along, dist, lerp, scale } from '../base/point3.ts';

/** A bone's share of a vertex's hand weight below this is dropped. */
const MIN_SHARE = 0.02;

interface Bone {
  joint: number;
  from: Point3;
  to: Point3;
}

/** `influences` for the fitted skeleton `s` (FIT_JOINTS' order) over the vertices `positions`. */
export function fingerWeights(s: Skeleton, positions: Float32Array, influences: SkinInfluences): SkinInfluences {
  const at = (j: number): Point3 => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
  const index = (name: string) => FIT_JOINTS.findIndex((j) => j.name === name);
  const hands = (['Left', 'Right'] as const).map((side) => {
    const hand = index(`${side}Hand`);
    const fingers = FIT_JOINTS.flatMap((j, i) => (j.name.startsWith(`${side}Hand`) && j.name !== `${side}Hand` && j.bone ? [i] : []));
    const knuckles = ['Index', 'Middle', 'Ring', 'Pinky'].map((f) => at(index(`${side}Hand${f}1`)));
    const bones: Bone[] = [
      { joint: hand, from: at(hand), to: scale(knuckles.reduce((a, p) => add(a, p), [0, 0, 0] as Point3), 1 / knuckles.length) },
      ...fingers.map((j) => ({ joint: j, from: at(j), to: at(FIT_JOINTS.findIndex((c) => c.parent === j)) })),
    ];
    return { joints: new Set(bones.map((b) => b.joint)), bones };
  });
  const { k } = influences;
  const joints = influences.joints.slice();
  const weights = influences.weights.slice();
  for (let row = 0; row < joints.length; row += k) {
    for (const hand of hands) {
      let share = 0;
      const kept: [number, number][] = [];
      for (let i = row; i < row + k; i++) {
        if (weights[i]! <= 0) continue;
        if (hand.joints.has(joints[i]!)) share += weights[i]!;
        else kept.push([joints[i]!, weights[i]!]);
      }
      if (share === 0) continue;
      const v = row / k;
      const p: Point3 = [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!];
      const inverse = hand.bones.map((b) => 1 / Math.max(distanceToSegment(p, b.from, b.to), 1e-9) ** 4);
      const total = inverse.reduce((a, v) => a + v, 0);
      const split = hand.bones.map((b, i) => [b.joint, (share * inverse[i]!) / total] as [number, number]).filter(([, w]) => w >= MIN_SHARE * share);
      // Largest weight first (SkinInfluences' order), at most k, summing to 1 again.
      const slots = [...kept, ...split].sort((a, b) => b[1] - a[1]).slice(0, k);
      const sum = slots.reduce((a, [, w]) => a + w, 0);
      for (let slot = 0; slot < k; slot++) {
        const [j, w] = slots[slot] ?? [0, 0];
        joints[row + slot] = j;
        weights[row + slot] = w / sum;
      }
    }
  }
  return { k, joints, weights };
}

function distanceToSegment(p: Point3, a: Point3, b: Point3): number {
  return dist(p, lerp(a, b, Math.min(1, Math.max(0, along(p, a, b)))));
}
