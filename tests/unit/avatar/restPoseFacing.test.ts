// Facing from the soles (web/src/avatar/restPose.ts facingTurn): a skeleton whose legs end at the
// ankles says nothing of where it faces; the mesh's soles, reaching further past the ankles
// towards the toes than towards the heels, do. With its arms along x (as the detection finds a
// biped, after its own quarter turn) a biped faces +z or -z: each is read from the soles; without
// the mesh, the file's facing stays.
import { Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Skeleton } from '../../../web/src/base/types';
import { findHumanoidFrame } from '../../../web/src/avatar/detectHumanoid';
import { facingTurn } from '../../../web/src/avatar/restPose';

// Hips, spine, neck, head; arms along x; legs down to the ankles (no toes).
const JOINTS = [
  [0, 1, 0], [0, 1.3, 0], [0, 1.5, 0], [0, 1.7, 0],
  [0.2, 1.45, 0], [0.45, 1.45, 0], [0.7, 1.45, 0],
  [-0.2, 1.45, 0], [-0.45, 1.45, 0], [-0.7, 1.45, 0],
  [0.1, 0.55, 0], [0.1, 0.1, 0], [-0.1, 0.55, 0], [-0.1, 0.1, 0],
];
const PARENTS = [-1, 0, 1, 2, 2, 4, 5, 2, 7, 8, 0, 10, 0, 12];

/** Sole points of both feet, toes towards +z (the heel 0.04 behind the ankle, the toes 0.16 ahead), and the head top. */
function soles(): number[][] {
  const points: number[][] = [[0, 1.8, 0]];
  for (const x of [0.1, -0.1]) for (let dx = -0.04; dx <= 0.04; dx += 0.02) for (let z = -0.04; z <= 0.16; z += 0.02) points.push([x + dx, 0.01, z]);
  return points;
}

function turned(points: number[][], quarters: number): Float32Array {
  const m = new Matrix4().makeRotationY((quarters * Math.PI) / 2), v = new Vector3();
  return Float32Array.from(points.flatMap((p) => v.fromArray(p).applyMatrix4(m).toArray()));
}

describe('facingTurn from the soles', () => {
  it.each([0, 2])('reads a toeless biped turned %i quarters as facing that way', (quarters) => {
    const skeleton: Skeleton = { joints: turned(JOINTS, quarters), parents: Int32Array.from(PARENTS), root: 0, names: PARENTS.map((_, j) => `j${j}`) };
    const frame = findHumanoidFrame(skeleton);
    expect(frame).not.toBeNull();
    expect(facingTurn(skeleton, frame!, turned(soles(), quarters)).quarters).toBe(quarters);
    expect(facingTurn(skeleton, frame!).quarters).toBe(0);
  });
});
