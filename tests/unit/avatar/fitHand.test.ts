// The finger chains of the fitted humanoid body (web/src/avatar/fitHand.ts) on synthetic hands
// built from voxels (a closed, welded surface): five separate fingers get five chains along their
// own centre lines; a thumb and a block of fingers (a Quaternius hand) the thumb's own and four
// spread over the block; a mitten five chains spread evenly across its width, the thumb forward.
// The arm lies along +x (palm down, a T-pose's left arm), the body faces +z.
import { describe, expect, it } from 'vitest';
import type { Point3 } from '../../../web/src/base/skeletonTopology.ts';
import { FINGERS, fitHand, type HandFit } from '../../../web/src/avatar/fitHand.ts';

const VOXEL = 0.0125;

/** The boundary of the voxels whose centres `solid` holds, over the box [lo, hi]: quads of shared corners, two triangles each. */
function voxelMesh(solid: (p: Point3) => boolean, lo: Point3, hi: Point3): { positions: Float32Array; faces: Int32Array } {
  const n = [0, 1, 2].map((a) => Math.ceil((hi[a]! - lo[a]!) / VOXEL));
  const [nx, ny, nz] = n as [number, number, number];
  const filled = (i: number, j: number, k: number) =>
    i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && solid([lo[0] + (i + 0.5) * VOXEL, lo[1] + (j + 0.5) * VOXEL, lo[2] + (k + 0.5) * VOXEL]);
  const corners = new Map<number, number>();
  const positions: number[] = [];
  const faces: number[] = [];
  const corner = (i: number, j: number, k: number) => {
    const key = (i * (ny + 1) + j) * (nz + 1) + k;
    let v = corners.get(key);
    if (v === undefined) {
      v = positions.length / 3;
      corners.set(key, v);
      positions.push(lo[0] + i * VOXEL, lo[1] + j * VOXEL, lo[2] + k * VOXEL);
    }
    return v;
  };
  const quad = (a: number, b: number, c: number, d: number) => faces.push(a, b, c, a, c, d);
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    if (!filled(i, j, k)) continue;
    if (!filled(i + 1, j, k)) quad(corner(i + 1, j, k), corner(i + 1, j + 1, k), corner(i + 1, j + 1, k + 1), corner(i + 1, j, k + 1));
    if (!filled(i - 1, j, k)) quad(corner(i, j, k), corner(i, j, k + 1), corner(i, j + 1, k + 1), corner(i, j + 1, k));
    if (!filled(i, j + 1, k)) quad(corner(i, j + 1, k), corner(i, j + 1, k + 1), corner(i + 1, j + 1, k + 1), corner(i + 1, j + 1, k));
    if (!filled(i, j - 1, k)) quad(corner(i, j, k), corner(i + 1, j, k), corner(i + 1, j, k + 1), corner(i, j, k + 1));
    if (!filled(i, j, k + 1)) quad(corner(i, j, k + 1), corner(i + 1, j, k + 1), corner(i + 1, j + 1, k + 1), corner(i, j + 1, k + 1));
    if (!filled(i, j, k - 1)) quad(corner(i, j, k), corner(i, j + 1, k), corner(i + 1, j + 1, k), corner(i + 1, j, k));
  }
  return { positions: new Float32Array(positions), faces: new Int32Array(faces) };
}

const inBox = (p: Point3, lo: Point3, hi: Point3) => p.every((v, a) => v >= lo[a]! && v <= hi[a]!);
/** Distance from p to the segment a -> b. */
function toSegment(p: Point3, a: Point3, b: Point3): number {
  const d = [0, 1, 2].map((i) => b[i]! - a[i]!);
  const t = Math.min(1, Math.max(0, [0, 1, 2].reduce((s, i) => s + (p[i]! - a[i]!) * d[i]!, 0) / d.reduce((s, v) => s + v * v, 0)));
  return Math.hypot(...[0, 1, 2].map((i) => p[i]! - (a[i]! + t * d[i]!)));
}

// The forearm reaches the wrist at x = 1; the palm runs to x = 1.5, 0.4 wide (z), 0.1 thick (y).
const WRIST: Point3 = [1, 0, 0];
const ELBOW: Point3 = [0.4, 0, 0];
const forearm = (p: Point3) => inBox(p, [0.3, -0.06, -0.12], [1, 0.06, 0.12]);
const palm = (p: Point3) => inBox(p, [1, -0.05, -0.2], [1.5, 0.05, 0.2]);
/** Four fingers 0.07 wide with 0.03 gaps, index at the front (+z), out to x = 1.9 (the middle) and shorter beside it. */
const FINGER_Z = [0.15, 0.05, -0.05, -0.15];
const FINGER_END = [1.85, 1.9, 1.85, 1.75];
const finger = (f: number) => (p: Point3) => inBox(p, [1.45, -0.035, FINGER_Z[f]! - 0.035], [FINGER_END[f]!, 0.035, FINGER_Z[f]! + 0.035]);
/** The thumb: a rod of radius 0.04 leaving the palm's front edge forward and out. */
const THUMB: [Point3, Point3] = [[1.1, 0, 0.15], [1.45, 0, 0.42]];
const thumb = (p: Point3) => toSegment(p, ...THUMB) <= 0.04;

function fit(solid: (p: Point3) => boolean, tipX: number): HandFit {
  const mesh = voxelMesh(solid, [0.3, -0.1, -0.3], [2, 0.1, 0.5]);
  return fitHand({ ...mesh, elbow: ELBOW, wrist: WRIST, tip: [tipX, 0, 0], cx: 0, side: 1 });
}

describe('fitHand', () => {
  it('five separate fingers: five found, each chain along its own finger, out to its tip', () => {
    const hand = fit((p) => forearm(p) || palm(p) || thumb(p) || [0, 1, 2, 3].some((f) => finger(f)(p)), 1.9);
    expect(hand.found).toBe(5);
    FINGERS.slice(1).forEach((name, f) => {
      const chain = hand.chains[name];
      // Joints 2 to 4 on the finger's centre line (1, the knuckle, lies back in the palm).
      for (const j of chain.slice(1)) {
        expect(Math.abs(j[2] - FINGER_Z[f]!), `${name} across`).toBeLessThan(0.02);
        expect(Math.abs(j[1]), `${name} through`).toBeLessThan(0.02);
      }
      for (let k = 1; k < 4; k++) expect(chain[k]![0], `${name} ${k + 1} past ${k}`).toBeGreaterThan(chain[k - 1]![0]);
      expect(Math.abs(chain[3][0] - FINGER_END[f]!), `${name} tip`).toBeLessThan(0.03);
      expect(chain[0][0], `${name} knuckle`).toBeLessThan(1.5);
    });
    const t = hand.chains.Thumb;
    // Joints 2 and 3 on the rod's axis, the tip at its rounded end (the rod's radius past the axis' end).
    for (const j of t.slice(1, 3)) expect(toSegment(j, ...THUMB), 'thumb on its rod').toBeLessThan(0.03);
    expect(Math.hypot(...[0, 1, 2].map((i) => t[3][i]! - THUMB[1][i]!)), 'thumb tip').toBeLessThan(0.06);
    // The thumb's base lies between the wrist and where the thumb leaves the palm.
    expect(t[0][0]).toBeGreaterThan(WRIST[0]);
    expect(t[0][0]).toBeLessThan(t[1][0]);
  });

  it('a thumb and a block of fingers: two found, the thumb along its own, four chains spread over the block', () => {
    const block = (p: Point3) => inBox(p, [1.45, -0.035, -0.2], [1.85, 0.035, 0.2]);
    const hand = fit((p) => forearm(p) || palm(p) || thumb(p) || block(p), 1.85);
    expect(hand.found).toBe(2);
    for (const j of hand.chains.Thumb.slice(1, 3)) expect(toSegment(j, ...THUMB)).toBeLessThan(0.03);
    const across = FINGERS.slice(1).map((name) => hand.chains[name][2][2]);
    // Evenly across the block's 0.4, the index at the front.
    across.forEach((z, i) => expect(Math.abs(z - (0.15 - 0.1 * i)), FINGERS[i + 1]).toBeLessThan(0.02));
    for (const name of FINGERS.slice(1)) for (const j of hand.chains[name].slice(0, 3)) expect(block(j) || palm(j), `${name} inside`).toBe(true);
  });

  it('a mitten: no separate fingers, five chains spread evenly across its width, the thumb at the front', () => {
    const mitten = (p: Point3) => inBox(p, [1, -0.05, -0.2], [1.9, 0.05, 0.2]);
    const hand = fit((p) => forearm(p) || mitten(p), 1.9);
    expect(hand.found).toBe(1);
    const across = FINGERS.map((name) => hand.chains[name][1][2]);
    across.forEach((z, i) => expect(Math.abs(z - (0.16 - 0.08 * i)), FINGERS[i]).toBeLessThan(0.015));
    for (const name of FINGERS) {
      const chain = hand.chains[name];
      for (let k = 1; k < 4; k++) expect(chain[k]![0]).toBeGreaterThan(chain[k - 1]![0]);
      for (const j of chain.slice(0, 3)) expect(mitten(j), `${name} inside`).toBe(true);
      expect(chain[3][0]).toBeGreaterThan(1.85);
    }
    // The thumb starts nearer the wrist than the fingers' knuckles.
    expect(hand.chains.Thumb[0][0]).toBeLessThan(hand.chains.Index[0][0]);
  });

  it('nothing past the wrist: five chains by proportion along the arm, none found', () => {
    const hand = fit(forearm, 1);
    expect(hand.found).toBe(0);
    for (const name of FINGERS) expect(hand.chains[name][3][0]).toBeGreaterThan(WRIST[0]);
  });
});
