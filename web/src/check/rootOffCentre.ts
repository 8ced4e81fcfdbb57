/**
 * A root far from the body's centre line (the vertical through the area-weighted centroid of its
 * surface): a rig rooted at a hand or a tail tip moves the whole character from there, and
 * RootNet's choice was wrong. Only the horizontal distance counts: along the vertical a root sits
 * anywhere from the floor (game rigs root at the ground between the feet) to the chest.
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import type { TriangleMesh } from '../base/types.ts';
import { jointName, type StructureCheckKind } from './structureCheckKind.ts';

export function surfaceCentroid({ positions: V, faces: F }: TriangleMesh): Point3 {
  let ax = 0, ay = 0, az = 0, total = 0;
  for (let f = 0; f < F.length; f += 3) {
    const a = 3 * F[f]!, b = 3 * F[f + 1]!, c = 3 * F[f + 2]!;
    const ux = V[b]! - V[a]!, uy = V[b + 1]! - V[a + 1]!, uz = V[b + 2]! - V[a + 2]!;
    const vx = V[c]! - V[a]!, vy = V[c + 1]! - V[a + 1]!, vz = V[c + 2]! - V[a + 2]!;
    const area = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    ax += area * (V[a]! + V[b]! + V[c]!); ay += area * (V[a + 1]! + V[b + 1]! + V[c + 1]!); az += area * (V[a + 2]! + V[b + 2]! + V[c + 2]!);
    total += 3 * area;
  }
  return total > 0 ? [ax / total, ay / total, az / total] : [0, 0, 0];
}

/** Distance in the horizontal (x, z) plane: y is up in the networks' frame. */
function horizontal(a: Point3, b: Point3): number {
  return Math.hypot(a[0] - b[0], a[2] - b[2]);
}

export const rootOffCentre: StructureCheckKind = {
  kind: 'root-off-centre',
  floor: 0.2,
  severity: "the root's horizontal distance from the surface's centroid / the mesh's longest side",
  candidates: (inputs) => {
    const { skeleton, at } = inputs;
    const centre = surfaceCentroid(inputs.mesh);
    let best = skeleton.root;
    for (let j = 0; j < skeleton.parents.length; j++) if (horizontal(at(j), centre) < horizontal(at(best), centre)) best = j;
    return [{
      kind: 'root-off-centre', severity: horizontal(at(skeleton.root), centre), joints: [skeleton.root], bones: [],
      message: `the root ${jointName(inputs, skeleton.root)} is far from the centre line of the body${best !== skeleton.root ? `; ${jointName(inputs, best)} is nearer` : ''}`,
      ...(best !== skeleton.root ? { fix: { action: 'set-root' as const, joint: best } } : {}),
    }];
  },
};
