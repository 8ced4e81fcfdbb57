/**
 * Which way a standing character faces (+Z, +X, -Z or -X, about +Y): from its feet (toes reach
 * further forward than heels) or from a labelled skeleton's left and right; and the quarter turns
 * between that facing and the canonical +Z.
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import type { Skeleton } from '../base/types.ts';
import type { RignetCore } from '../core/rignetCore.ts';
import type { JointLabels } from './humanoidLabels.ts';

export type Facing = '+z' | '+x' | '-z' | '-x';

/** Sole band: vertices this close to the ground belong to the feet. */
export const SOLE = 0.04;

/** The feet's forward cue below this (fraction of H) says nothing: the glTF convention (+z, or +x when the arms lie along z) is kept. */
const WEAK_FACING = 0.01;

/**
 * Where the character faces: the wider of the two horizontal axes over the upper body is left to
 * right (a T-pose's arms, or the shoulders); along the other, each foot's sole reaches further
 * forward (toes) than backward (heel) of the leg above it. Both ends are found by rays cast level
 * from in front and from behind (a low-poly shin may have no vertex at the height looked at).
 * sure: false when the feet reach about as far back as forward (then +z or +x, glTF's convention).
 */
export function findFacing(core: RignetCore, positions: Float32Array, faces: Int32Array): { facing: Facing; sure: boolean } {
  const n = positions.length / 3;
  const min: Point3 = [Infinity, Infinity, Infinity];
  const max: Point3 = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) [min[i % 3], max[i % 3]] = [Math.min(min[i % 3]!, positions[i]!), Math.max(max[i % 3]!, positions[i]!)];
  const H = max[1] - min[1];
  const extent = (axis: number) => {
    let lo = Infinity, hi = -Infinity;
    for (let v = 0; v < n; v++) if (positions[3 * v + 1]! - min[1] > 0.45 * H) [lo, hi] = [Math.min(lo, positions[3 * v + axis]!), Math.max(hi, positions[3 * v + axis]!)];
    return hi - lo;
  };
  const forward = extent(0) >= extent(2) ? 2 : 0;
  const lateral = 2 - forward;
  const mid = (min[lateral]! + max[lateral]!) / 2;
  const far = max[forward]! - min[forward]! + H;
  const point = (l: number, y: number, f: number): Point3 => {
    const p: Point3 = [0, y, 0];
    p[lateral] = l;
    p[forward] = f;
    return p;
  };
  const dir = (sign: number): Point3 => point(0, 0, sign);
  // Cue 1 (vertices): the mean of the sole's vertices against the mean of the shins'.
  const mean = (y0: number, y1: number) => {
    let sum = 0, count = 0;
    for (let v = 0; v < n; v++) {
      const y = positions[3 * v + 1]! - min[1];
      if (y >= y0 * H && y < y1 * H) [sum, count] = [sum + positions[3 * v + forward]!, count + 1];
    }
    return count ? sum / count : NaN;
  };
  const byVertices = mean(0, SOLE) - mean(0.1, 0.25);
  // Cue 2 (rays): per foot, how much further the sole reaches forward than backward of the leg.
  let byRays = 0;
  for (const side of [1, -1]) {
    // The foot's lateral position: the mean of its lowest vertices on this side.
    let sum = 0, count = 0;
    for (let v = 0; v < n; v++) {
      if (positions[3 * v + 1]! - min[1] < SOLE * H && side * (positions[3 * v + lateral]! - mid) > 0) [sum, count] = [sum + positions[3 * v + lateral]!, count + 1];
    }
    if (!count) continue;
    const l = sum / count;
    // Front and back of the section at a height: rays from beyond the front and the back.
    const section = (y: number): [number, number] | null => {
      const y0 = min[1] + y * H;
      const t = core.rayCast(positions, faces, [...point(l, y0, max[forward]! + H), ...point(l, y0, min[forward]! - H)], [...dir(-1), ...dir(1)]).t;
      if (!(t[0]! < far + H && t[1]! < far + H)) return null;
      return [min[forward]! - H + t[1]!, max[forward]! + H - t[0]!];
    };
    const sole = section(0.015);
    const leg = section(0.12) ?? section(0.09);
    if (!sole || !leg) continue;
    const column = (leg[0] + leg[1]) / 2;
    byRays += (sole[1] - column) - (column - sole[0]);
  }
  const reach = (Number.isFinite(byVertices) ? byVertices : 0) + byRays;
  const axis = forward === 2 ? 'z' : 'x';
  if (Math.abs(reach) < WEAK_FACING * H) return { facing: `+${axis}`, sure: false };
  return { facing: `${reach < 0 ? '-' : '+'}${axis}`, sure: true };
}

/**
 * The facing a labelled humanoid skeleton implies: its left (right upper arm -> left upper arm,
 * else the hands, else the upper legs) crossed with up, snapped to the nearest axis; null without
 * such a pair.
 */
export function facingFromLabels(s: Skeleton, labels: JointLabels): Facing | null {
  for (const part of ['UpperArm', 'Hand', 'UpperLeg'] as const) {
    const [l, r] = [labels.indexOf(`left${part}`), labels.indexOf(`right${part}`)];
    if (l < 0 || r < 0) continue;
    const left: Point3 = [s.joints[3 * l]! - s.joints[3 * r]!, 0, s.joints[3 * l + 2]! - s.joints[3 * r + 2]!];
    // left x up = (-left.z, 0, left.x): +x left faces +z.
    const [fx, fz] = [-left[2], left[0]];
    if (Math.hypot(fx, fz) === 0) continue;
    return Math.abs(fz) >= Math.abs(fx) ? (fz > 0 ? '+z' : '-z') : (fx > 0 ? '+x' : '-x');
  }
  return null;
}

/** Rotation about +Y taking `facing` to +Z ('in'), or back ('out'). */
export function turn(points: ArrayLike<number>, facing: Facing, way: 'in' | 'out'): Float32Array {
  const angle = { '+z': 0, '+x': -Math.PI / 2, '-z': Math.PI, '-x': Math.PI / 2 }[facing] * (way === 'in' ? 1 : -1);
  const [c, s] = [Math.round(Math.cos(angle)), Math.round(Math.sin(angle))];
  const out = new Float32Array(points.length);
  for (let i = 0; i < points.length; i += 3) {
    const [x, y, z] = [points[i]!, points[i + 1]!, points[i + 2]!];
    out[i] = x * c + z * s;
    out[i + 1] = y;
    out[i + 2] = -x * s + z * c;
  }
  return out;
}
