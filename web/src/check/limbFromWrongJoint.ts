/**
 * A bone that runs past another joint, within that joint's radius and away from its own ends: the
 * limb below it hangs from the wrong joint (thighs from the neck, passing the hips on the way), and
 * re-hanging it from the joint it passes is the likely fix.
 */
import type { Candidate, StructureCheckKind } from './structureCheckKind.ts';
import { boneList, boneName, isConstruction, jointName } from './structureCheckKind.ts';
import { pointSegment } from './segmentGeometry.ts';

/** A joint closest to a bone within this share of either end is the bone's neighbour, not passed. */
const END_MARGIN = 0.15;

export const limbFromWrongJoint: StructureCheckKind = {
  kind: 'limb-from-wrong-joint',
  floor: 1,
  severity: "a joint's radius / its distance from a bone that runs past it",
  candidates: (inputs) => {
    const { skeleton, at, radius } = inputs;
    const nJ = skeleton.parents.length, out: Candidate[] = [];
    for (const c of boneList(inputs)) {
      const p = skeleton.parents[c]!;
      let worst: Candidate | undefined;
      // c's siblings may lie along the bone by design (an artist's twist joint halfway down an
      // upper arm, under the shoulder like the elbow); any other joint there is passed by.
      const near = new Set([p, c, ...inputs.children[p]!].map((j) => inputs.site[j]!));
      for (let q = 0; q < nJ; q++) {
        if (near.has(inputs.site[q]!)) continue;
        const d = pointSegment(at(q), at(p), at(c));
        if (d.t < END_MARGIN || d.t > 1 - END_MARGIN || isConstruction(d.distance, radius[q]!)) continue;
        const severity = radius[q]! / Math.max(d.distance, 1e-6);
        if (worst && worst.severity >= severity) continue;
        worst = {
          kind: 'limb-from-wrong-joint', severity, joints: [p, c, q], bones: [c],
          message: `the bone ${boneName(inputs, c)} runs past ${jointName(inputs, q)}: ${jointName(inputs, c)} probably belongs under ${jointName(inputs, q)}`,
          fix: { action: 'set-parent', joint: c, parent: q },
        };
      }
      if (worst) out.push(worst);
    }
    return out;
  },
};
