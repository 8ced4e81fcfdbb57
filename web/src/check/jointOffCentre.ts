/**
 * A joint inside a chain (one parent, one child: an elbow, a knee, a vertebra) far off the centre
 * of its cross-section, or outside the mesh. Branching joints sit where limbs meet and tips at the
 * ends of limbs, where a cross-section has no centre to speak of: they are not judged.
 */
import { jointName, percent, type StructureCheckKind } from './structureCheckKind.ts';

export const jointOffCentre: StructureCheckKind = {
  kind: 'joint-off-centre',
  floor: 0.5,
  severity: "a chain joint's offset from its cross-section's centre / half-width (outside: 1 + its distance from the surface / the typical radius)",
  candidates: (inputs) => {
    const { skeleton, children, jointOffset } = inputs;
    const out = [];
    for (let j = 0; j < skeleton.parents.length; j++) {
      if (skeleton.parents[j]! < 0 || children[j]!.length !== 1) continue;
      const o = jointOffset[j]!;
      if (Number.isNaN(o)) continue;
      const outside = !Number.isFinite(o);
      out.push({
        kind: 'joint-off-centre' as const, severity: outside ? 1 + inputs.jointOutsideDepth[j]! : o, joints: [j], bones: [j, children[j]![0]!],
        message: outside
          ? `the joint ${jointName(inputs, j)} lies outside the mesh`
          : `the joint ${jointName(inputs, j)} is off the centre of the limb (${percent(Math.min(o, 1))} of the way to the surface)`,
      });
    }
    return out;
  },
};
