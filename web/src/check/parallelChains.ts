/**
 * A limb's joints found twice: bones side by side inside one limb, each nearly parallel to its
 * partner, overlapping along most of its length, closer than the limb's radius, with nothing but
 * the body between them (the straight line joining their closest points stays inside, so two
 * fingers or two legs side by side are not one limb). Two shapes of it: a chain that runs down the
 * limb and back up it (partners pointing opposite ways, parent to child, one below the other in
 * the tree), and two chains down it
 * (two consecutive pairs pointing the same way). One same-way pair alone is common in artists'
 * rigs (metacarpals side by side in a palm); neither shape is.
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

interface SidePair {
  severity: number;
  /** The partners point opposite ways, parent to child. */
  opposite: boolean;
}

/** Pairs of bones (by child joint, "a,b" with a < b) side by side within one limb. */
function sideBySide(inputs: StructureInputs): Map<string, SidePair> {
  const { skeleton, at, radius } = inputs;
  const bones = boneList(inputs);
  const pairs: { a: number; b: number; severity: number; opposite: boolean; from: Point3; to: Point3 }[] = [];
  for (let x = 0; x < bones.length; x++) {
    for (let y = x + 1; y < bones.length; y++) {
      const a = bones[x]!, b = bones[y]!, pa = skeleton.parents[a]!, pb = skeleton.parents[b]!;
      if (bonesMeet(inputs, a, b)) continue;
      const da = sub(at(a), at(pa)), db = sub(at(b), at(pb));
      if (absCosine(da, db) < MIN_ABS_COSINE) continue;
      if (overlap(at(pa), at(a), at(pb), at(b)) < MIN_OVERLAP) continue;
      const c = segmentSegment(at(pa), at(a), at(pb), at(b));
      const r = (radius[pa]! + radius[a]! + radius[pb]! + radius[b]!) / 4;
      if (c.distance >= r || isConstruction(c.distance, r)) continue;
      pairs.push({ a, b, severity: r / c.distance, opposite: dot(da, db) < 0, from: lerp(at(pa), at(a), c.s), to: lerp(at(pb), at(b), c.t) });
    }
  }
  const outside = inputs.outsideFraction(pairs.map((p) => p.from), pairs.map((p) => p.to));
  const out = new Map<string, SidePair>();
  pairs.forEach((p, i) => { if (outside[i]! === 0) out.set(`${p.a},${p.b}`, { severity: p.severity, opposite: p.opposite }); });
  return out;
}

/** Whether bone b (by child joint) lies below bone a: a is an ancestor of b's parent or is it. */
function isBelow(parents: Int32Array, a: number, b: number): boolean {
  for (let k = parents[b]!; k >= 0; k = parents[k]!) if (k === a) return true;
  return false;
}

export const parallelChains: StructureCheckKind = {
  kind: 'parallel-chains',
  floor: 1,
  severity: 'local radius / distance of two bones side by side (a folded chain; or the farther of two consecutive pairs)',
  candidates: (inputs) => {
    const { skeleton } = inputs;
    const pairs = sideBySide(inputs);
    const pairOf = (a: number, b: number) => pairs.get(a < b ? `${a},${b}` : `${b},${a}`);
    const out: Candidate[] = [];
    const found = (joints: number[], bones: number[], severity: number, message: string) => out.push({
      kind: 'parallel-chains', severity, joints, bones, message: `${message}: its joints were found twice`,
      fix: { action: 'redetect', detail: 'lower' },
    });
    for (const [key, pair] of pairs) {
      const [a, b] = key.split(',').map(Number) as [number, number];
      const pa = skeleton.parents[a]!, pb = skeleton.parents[b]!;
      if (pair.opposite) {
        // Only a chain that turns back on itself: one bone below the other in the tree.
        if (!isBelow(skeleton.parents, a, b) && !isBelow(skeleton.parents, b, a)) continue;
        found([pa, a, pb, b], [a, b], pair.severity, `the bones ${boneName(inputs, a)} and ${boneName(inputs, b)} run down and back up one limb`);
        continue;
      }
      // The next pair down both chains: a child bone of a beside a child bone of b.
      for (const a2 of inputs.children[a]!) {
        for (const b2 of inputs.children[b]!) {
          const next = pairOf(a2, b2);
          if (next === undefined || next.opposite) continue;
          found([pa, a, a2, pb, b, b2], [a, a2, b, b2], Math.min(pair.severity, next.severity),
            `the chains ${boneName(inputs, a)} → ${skeleton.names[a2]} and ${boneName(inputs, b)} → ${skeleton.names[b2]} run side by side inside one limb`);
        }
      }
    }
    return out;
  },
};
