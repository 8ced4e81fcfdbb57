/**
 * On a mesh mirror-symmetric about x (RigNet's left/right plane), every joint off the plane should
 * have a partner at its mirror image; a joint without one means a limb was found on one side only,
 * or differently on each.
 */
import type { Candidate, StructureCheckKind } from './structureCheckKind.ts';
import { jointName } from './structureCheckKind.ts';
import { length, sub } from './segmentGeometry.ts';

/** Below this rn_mirror_symmetry_errors x error the mesh counts as symmetric. */
export const SYMMETRIC_MESH_ERROR = 0.004;
/** A joint within this share of its radius from the plane x = 0 is on the plane (its own mirror). */
const ON_PLANE = 0.5;

export const brokenSymmetry: StructureCheckKind = {
  kind: 'broken-symmetry',
  floor: 1,
  severity: "distance from a joint's mirror image to the nearest joint / the joint's radius (symmetric meshes)",
  candidates: (inputs) => {
    const { skeleton, at, radius } = inputs;
    if (!(inputs.mirrorError < SYMMETRIC_MESH_ERROR)) return [];
    const nJ = skeleton.parents.length, out: Candidate[] = [];
    for (let j = 0; j < nJ; j++) {
      const p = at(j);
      if (Math.abs(p[0]) <= ON_PLANE * radius[j]!) continue;
      const mirror: [number, number, number] = [-p[0], p[1], p[2]];
      let nearest = Infinity;
      for (let k = 0; k < nJ; k++) if (k !== j) nearest = Math.min(nearest, length(sub(at(k), mirror)));
      out.push({
        kind: 'broken-symmetry', severity: nearest / radius[j]!, joints: [j], bones: [],
        message: `the joint ${jointName(inputs, j)} has no partner on the other side of the symmetric mesh`,
        fix: { action: 'redetect', detail: 'lower', symmetry: true },
      });
    }
    return out;
  },
  merge: (inputs, found) => ({
    kind: 'broken-symmetry', joints: found.flatMap((f) => f.joints), bones: [],
    message: `the mesh is mirror-symmetric but the skeleton is not: ${found.map((f) => jointName(inputs, f.joints[0]!)).join(', ')} ${found.length === 1 ? 'has' : 'have'} no partner on the other side`,
    fix: found[0]!.fix,
  }),
};
