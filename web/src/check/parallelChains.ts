/**
 * Two chains side by side inside one limb (the symptom of a limb's joints found twice): two pairs
 * of consecutive bones, each bone nearly parallel to its partner, overlapping along most of its
 * length, closer than the limb's radius, with nothing but the body between them (the straight
 * line joining their closest points stays inside, so two fingers or two legs side by side are not
 * one limb). One such pair of bones is common in artists' rigs (metacarpals side by side in a
 * palm, a jaw under a skull); a doubled chain of two bones or more is not.
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import type { Candidate, StructureCheckKind } from './structureCheckKind.ts';
import { boneList, boneName, bonesMeet, isConstruction } from './structureCheckKind.ts';
import { absCosine, dot, length, lerp, segmentSegment, sub } from './segmentGeometry.ts';
import type { StructureInputs } from './structureInputs.ts';

const MIN_ABS_COSINE = Math.cos((25 * Math.PI) / 180);
/** Shared length along the first bone's direction / the shorter bone. */
const MIN_OVERLAP = 0.5;

/** Length of the overlap of b's projection on a's line with a itself / the shorter bone's length. */
function overlap(a0: Point3, a1: Point3, b0: Point3, b1: Point3): number {
  const d = sub(a1, a0), la = length(d), lb = length(sub(b1, b0));
  if (!(la > 0) || !(lb > 0)) return 0;
  const u = (p: Point3) => dot(sub(p, a0), d) / la;
  const lo = Math.max(0, Math.min(u(b0), u(b1))), hi = Math.min(la, Math.max(u(b0), u(b1)));
  return Math.max(0, hi - lo) / Math.min(la, lb);
}

/** Pairs of bones (by child joint) side by side within one limb, with radius / distance. */
function sideBySide(inputs: StructureInputs): Map<string, number> {
  const { skeleton, at, radius } = inputs;
  const bones = boneList(inputs);
  const pairs: { a: number; b: number; severity: number; from: Point3; to: Point3 }[] = [];
  for (let x = 0; x < bones.length; x++) {
    for (let y = x + 1; y < bones.length; y++) {
      const a = bones[x]!, b = bones[y]!, pa = skeleton.parents[a]!, pb = skeleton.parents[b]!;
      if (bonesMeet(inputs, a, b)) continue;
      if (absCosine(sub(at(a), at(pa)), sub(at(b), at(pb))) < MIN_ABS_COSINE) continue;
      if (overlap(at(pa), at(a), at(pb), at(b)) < MIN_OVERLAP) continue;
      const c = segmentSegment(at(pa), at(a), at(pb), at(b));
      const r = (radius[pa]! + radius[a]! + radius[pb]! + radius[b]!) / 4;
      if (c.distance >= r || isConstruction(c.distance, r)) continue;
      pairs.push({ a, b, severity: r / c.distance, from: lerp(at(pa), at(a), c.s), to: lerp(at(pb), at(b), c.t) });
    }
  }
  const outside = inputs.outsideFraction(pairs.map((p) => p.from), pairs.map((p) => p.to));
  const out = new Map<string, number>();
  pairs.forEach((p, i) => { if (outside[i]! === 0) out.set(`${p.a},${p.b}`, p.severity); });
  return out;
}

export const parallelChains: StructureCheckKind = {
  kind: 'parallel-chains',
  floor: 1,
  severity: 'local radius / distance of two doubled bones, the farther of two consecutive pairs',
  candidates: (inputs) => {
    const { skeleton } = inputs;
    const pairs = sideBySide(inputs);
    const pairOf = (a: number, b: number) => pairs.get(a < b ? `${a},${b}` : `${b},${a}`);
    const out: Candidate[] = [];
    for (const [key, severity] of pairs) {
      const [a, b] = key.split(',').map(Number) as [number, number];
      // The next pair down both chains: a child bone of a beside a child bone of b.
      for (const a2 of inputs.children[a]!) {
        for (const b2 of inputs.children[b]!) {
          const next = pairOf(a2, b2) ?? pairOf(b2, a2);
          if (next === undefined) continue;
          out.push({
            kind: 'parallel-chains', severity: Math.min(severity, next),
            joints: [skeleton.parents[a]!, a, a2, skeleton.parents[b]!, b, b2], bones: [a, a2, b, b2],
            message: `the chains ${boneName(inputs, a)} → ${inputs.skeleton.names[a2]} and ${boneName(inputs, b)} → ${inputs.skeleton.names[b2]} run side by side inside one limb: its joints were found twice`,
            fix: { action: 'redetect', detail: 'lower' },
          });
        }
      }
    }
    return out;
  },
};
