// The structural check (web/src/check): for each kind of finding, a rig built to have it is
// reported, with its joints and the fix, and a rig that does not have it is not. Thresholds are
// the kinds' floors here, so the cases do not depend on the fitted values (which are never lower).
import { beforeAll, describe, expect, it } from 'vitest';
import { FINDING_KINDS, type FindingKind } from '../../../web/src/base/finding.ts';
import type { Skeleton, TriangleMesh } from '../../../web/src/base/types.ts';
import { FINDING_THRESHOLDS } from '../../../web/src/check/findingThresholds.ts';
import { STRUCTURE_CHECKS, checkStructure } from '../../../web/src/check/structureCheck.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

type P = [number, number, number];

/** Closed cylinder along y, axis at (x, z). */
function cylinder(radius: number, y0: number, y1: number, x = 0, z = 0, segments = 48): TriangleMesh {
  const positions: number[] = [], faces: number[] = [];
  for (let i = 0; i < segments; i++) {
    const a = (2 * Math.PI * i) / segments;
    positions.push(x + radius * Math.cos(a), y0, z + radius * Math.sin(a), x + radius * Math.cos(a), y1, z + radius * Math.sin(a));
  }
  const bottom = positions.length / 3, top = bottom + 1;
  positions.push(x, y0, z, x, y1, z);
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % segments, a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * j, b1 = 2 * j + 1;
    faces.push(a0, b0, b1, a0, b1, a1, bottom, b0, a0, top, a1, b1);
  }
  return { positions: Float32Array.from(positions), faces: Int32Array.from(faces) };
}

/** Axis-aligned box. */
function box(min: P, max: P): TriangleMesh {
  const positions: number[] = [];
  for (let i = 0; i < 8; i++) positions.push(i & 1 ? max[0] : min[0], i & 2 ? max[1] : min[1], i & 4 ? max[2] : min[2]);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const faces = quads.flatMap(([a, b, c, d]) => [a!, b!, c!, a!, c!, d!]);
  return { positions: Float32Array.from(positions), faces: Int32Array.from(faces) };
}

function union(...meshes: TriangleMesh[]): TriangleMesh {
  const positions: number[] = [], faces: number[] = [];
  for (const m of meshes) {
    const offset = positions.length / 3;
    positions.push(...m.positions);
    faces.push(...Array.from(m.faces, (f) => f + offset));
  }
  return { positions: Float32Array.from(positions), faces: Int32Array.from(faces) };
}

function skeleton(joints: P[], parents: number[], root = parents.indexOf(-1)): Skeleton {
  return { joints: Float32Array.from(joints.flat()), parents: Int32Array.from(parents), root, names: joints.map((_, j) => `j${j}`) };
}

const floors = Object.fromEntries(STRUCTURE_CHECKS.map((c) => [c.kind, c.floor]));

function kinds(mesh: TriangleMesh, s: Skeleton): FindingKind[] {
  return checkStructure(core, mesh, s, floors).map((f) => f.kind);
}

function findingOf(mesh: TriangleMesh, s: Skeleton, kind: FindingKind) {
  return checkStructure(core, mesh, s, floors).find((f) => f.kind === kind);
}

/** An upright tube (radius 0.1, y 0..1) with a chain of joints up its axis, root in the middle. */
const tube = cylinder(0.1, 0, 1);
const axisChain = skeleton([[0, 0.5, 0], [0, 0.7, 0], [0, 0.9, 0], [0, 0.3, 0], [0, 0.1, 0]], [-1, 0, 1, 0, 3]);

describe('structural check', () => {
  it('a chain down the middle of a tube has no finding at all', () => {
    expect(kinds(tube, axisChain)).toEqual([]);
  });

  it('bone-outside: a bone that leaves the tube, named with its share outside; not one through a narrow gap between two pieces', () => {
    const s = skeleton([[0, 0.5, 0], [0, 0.7, 0], [0.6, 0.7, 0]], [-1, 0, 1]);
    const f = findingOf(tube, s, 'bone-outside');
    expect(f?.bones).toEqual([2]);
    expect(f?.message).toMatch(/^the bone j1 → j2 leaves the body \(\d+% of its length outside the mesh\)$/);
    expect(kinds(tube, axisChain)).not.toContain('bone-outside');
    // A head modelled apart from the neck: the bone crosses a gap of a quarter of the radius.
    const twoPieces = union(cylinder(0.1, 0, 0.6), cylinder(0.1, 0.625, 1));
    expect(kinds(twoPieces, axisChain)).not.toContain('bone-outside');
  });

  it('bones-cross: two bones crossing in an X inside a slab, not two apart', () => {
    const slab = box([-0.5, -0.5, -0.1], [0.5, 0.5, 0.1]);
    // Detected joints never lie exactly on another bone: the two pass 0.02 apart.
    const crossing = skeleton([[0, -0.45, 0], [-0.4, -0.4, 0.01], [0.4, 0.4, 0.01], [0.4, -0.4, -0.01], [-0.4, 0.4, -0.01]], [-1, 0, 1, 0, 3]);
    expect(findingOf(slab, crossing, 'bones-cross')?.bones.sort()).toEqual([2, 4]);
    const apart = skeleton([[0, -0.45, 0], [-0.3, -0.4, 0], [-0.3, 0.4, 0], [0.3, -0.4, 0], [0.3, 0.4, 0]], [-1, 0, 1, 0, 3]);
    expect(kinds(slab, apart)).not.toContain('bones-cross');
  });

  it('joint-off-centre: an elbow against the wall of the tube, or outside it', () => {
    const nearWall = skeleton([[0, 0.2, 0], [0.08, 0.5, 0], [0, 0.8, 0]], [-1, 0, 1]);
    expect(findingOf(tube, nearWall, 'joint-off-centre')?.joints).toEqual([1]);
    const outside = skeleton([[0, 0.2, 0], [0.3, 0.5, 0], [0, 0.8, 0]], [-1, 0, 1]);
    expect(findingOf(tube, outside, 'joint-off-centre')?.message).toBe('the joint j1 lies outside the mesh');
    expect(kinds(tube, axisChain)).not.toContain('joint-off-centre');
  });

  it('parallel-chains: two chains side by side in one thick limb, not in two legs, nor one pair of bones alone', () => {
    const thick = cylinder(0.2, 0, 1);
    const twice = skeleton([[0, 0.05, 0], [-0.05, 0.1, 0], [-0.05, 0.5, 0], [-0.05, 0.9, 0], [0.05, 0.1, 0], [0.05, 0.5, 0], [0.05, 0.9, 0]],
      [-1, 0, 1, 2, 0, 4, 5]);
    const f = findingOf(thick, twice, 'parallel-chains');
    expect(f?.fix).toEqual({ action: 'redetect', detail: 'lower' });
    const legs = union(cylinder(0.1, 0, 0.8, -0.25), cylinder(0.1, 0, 0.8, 0.25), box([-0.4, 0.8, -0.15], [0.4, 1, 0.15]));
    const twoLegs = skeleton([[0, 0.9, 0], [-0.25, 0.7, 0], [-0.25, 0.4, 0], [-0.25, 0.1, 0], [0.25, 0.7, 0], [0.25, 0.4, 0], [0.25, 0.1, 0]],
      [-1, 0, 1, 2, 0, 4, 5]);
    expect(kinds(legs, twoLegs)).not.toContain('parallel-chains');
    // One bone beside another (metacarpals in a palm) is an artist's rig, not a doubled chain.
    const onePair = skeleton([[0, 0.05, 0], [-0.05, 0.1, 0], [-0.05, 0.5, 0], [0.05, 0.1, 0], [0.05, 0.5, 0]], [-1, 0, 1, 0, 3]);
    expect(kinds(thick, onePair)).not.toContain('parallel-chains');
  });

  it('limb-from-wrong-joint: a bone that runs back down past a joint, fixed by re-hanging it there', () => {
    const s = skeleton([[0, 0.1, 0], [0, 0.5, 0], [0, 0.9, 0], [0.02, 0.3, 0]], [-1, 0, 1, 2]);
    const f = findingOf(tube, s, 'limb-from-wrong-joint');
    expect(f?.fix).toEqual({ action: 'set-parent', joint: 3, parent: 1 });
    expect(f?.message).toBe('the bone j2 → j3 runs past j1: j3 probably belongs under j1');
    expect(kinds(tube, axisChain)).not.toContain('limb-from-wrong-joint');
  });

  it('broken-symmetry: an arm on one side of a symmetric body only', () => {
    const body = union(box([-0.1, 0, -0.1], [0.1, 1, 0.1]), box([-0.5, 0.6, -0.05], [-0.1, 0.7, 0.05]), box([0.1, 0.6, -0.05], [0.5, 0.7, 0.05]));
    const oneArm = skeleton([[0, 0.5, 0], [0, 0.65, 0], [0.3, 0.65, 0], [0, 0.9, 0]], [-1, 0, 1, 1]);
    const f = findingOf(body, oneArm, 'broken-symmetry');
    expect(f?.joints).toEqual([2]);
    const bothArms = skeleton([[0, 0.5, 0], [0, 0.65, 0], [0.3, 0.65, 0], [-0.3, 0.65, 0], [0, 0.9, 0]], [-1, 0, 1, 1, 1]);
    expect(kinds(body, bothArms)).not.toContain('broken-symmetry');
  });

  it('root-off-centre: a root at one end of a lying body, with the joint nearer the centre offered; not one at the top or bottom', () => {
    const bar = box([-0.5, -0.2, -0.2], [0.5, 0.2, 0.2]);
    const s = skeleton([[0.45, 0, 0], [0.2, 0, 0], [0, 0, 0], [-0.2, 0, 0]], [-1, 0, 1, 2]);
    const f = findingOf(bar, s, 'root-off-centre');
    expect(f?.fix).toEqual({ action: 'set-root', joint: 2 });
    expect(kinds(tube, axisChain)).not.toContain('root-off-centre');
    // A game rig's root on the floor between the feet, or one at the top: on the centre line.
    const floorRoot = skeleton([[0, 0, 0], [0, 0.3, 0], [0, 0.7, 0], [0, 0.9, 0]], [-1, 0, 1, 2]);
    expect(kinds(tube, floorRoot)).not.toContain('root-off-centre');
  });

  it('every kind has a check, and the fitted thresholds are never below a floor', () => {
    expect(STRUCTURE_CHECKS.map((c) => c.kind).sort()).toEqual([...FINDING_KINDS].sort());
    for (const c of STRUCTURE_CHECKS) expect(FINDING_THRESHOLDS[c.kind] ?? c.floor).toBeGreaterThanOrEqual(c.floor);
  });
});
