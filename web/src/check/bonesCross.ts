/**
 * Two bones that pass through each other: bones sharing no joint whose segments come closer than
 * the local radius somewhere inside both (not at their ends) at a clear angle (side by side is
 * the parallel-chains check's).
 */
import type { Candidate, StructureCheckKind } from './structureCheckKind.ts';
import { boneList, boneName, bonesMeet, isConstruction } from './structureCheckKind.ts';
import { absCosine, segmentSegment, sub } from './segmentGeometry.ts';

/** Closest points within this margin of a bone's end are a near-joint, not a crossing. */
const END_MARGIN = 0.1;
/** Crossing means at more than this angle; closer to parallel is parallel-chains. */
const MAX_ABS_COSINE = Math.cos(Math.PI / 6);

export const bonesCross: StructureCheckKind = {
  kind: 'bones-cross',
  floor: 1,
  severity: 'local radius / closest distance of two crossing bones',
  candidates: (inputs) => {
    const { skeleton, at, radius } = inputs;
    const bones = boneList(inputs), out: Candidate[] = [];
    for (let x = 0; x < bones.length; x++) {
      for (let y = x + 1; y < bones.length; y++) {
        const a = bones[x]!, b = bones[y]!, pa = skeleton.parents[a]!, pb = skeleton.parents[b]!;
        if (bonesMeet(inputs, a, b)) continue;
        const c = segmentSegment(at(pa), at(a), at(pb), at(b));
        if (c.s < END_MARGIN || c.s > 1 - END_MARGIN || c.t < END_MARGIN || c.t > 1 - END_MARGIN) continue;
        if (absCosine(sub(at(a), at(pa)), sub(at(b), at(pb))) > MAX_ABS_COSINE) continue;
        const r = Math.min(radius[pa]! + radius[a]!, radius[pb]! + radius[b]!) / 2;
        if (isConstruction(c.distance, r)) continue;
        out.push({
          kind: 'bones-cross', severity: r / Math.max(c.distance, 1e-6), joints: [pa, a, pb, b], bones: [a, b],
          message: `the bones ${boneName(inputs, a)} and ${boneName(inputs, b)} cross each other`,
          fix: { action: 'reconnect' },
        });
      }
    }
    return out;
  },
};
