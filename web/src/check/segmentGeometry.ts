/**
 * Closest points between straight segments and from a point to a segment, for the structural
 * checks' bone-to-bone and bone-to-joint distances. Points are [x, y, z].
 */
import { dot, lerp, sub } from '../base/point3.ts';
import type { Point3 } from '../base/skeletonTopology.ts';

export { dot, lerp, sub };

export function length(a: Point3): number {
  return Math.sqrt(dot(a, a));
}

function clamp01(x: number): number {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}

/** Parameter t in [0, 1] of the point of segment a-b closest to p, and the distance. */
export function pointSegment(p: Point3, a: Point3, b: Point3): { t: number; distance: number } {
  const ab = sub(b, a), l2 = dot(ab, ab);
  const t = l2 > 0 ? clamp01(dot(sub(p, a), ab) / l2) : 0;
  return { t, distance: length(sub(p, lerp(a, b, t))) };
}

/** Parameters s (on p0-p1) and t (on q0-q1) of the closest pair of points, and their distance. */
export function segmentSegment(p0: Point3, p1: Point3, q0: Point3, q1: Point3): { s: number; t: number; distance: number } {
  const d1 = sub(p1, p0), d2 = sub(q1, q0), r = sub(p0, q0);
  const a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  let s: number, t: number;
  if (a <= 0 && e <= 0) { s = 0; t = 0; }
  else if (a <= 0) { s = 0; t = clamp01(f / e); }
  else {
    const c = dot(d1, r);
    if (e <= 0) { t = 0; s = clamp01(-c / a); }
    else {
      const b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-12 * a * e ? clamp01((b * f - c * e) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) { t = 0; s = clamp01(-c / a); }
      else if (t > 1) { t = 1; s = clamp01((b - c) / a); }
    }
  }
  return { s, t, distance: length(sub(lerp(p0, p1, s), lerp(q0, q1, t))) };
}

/** |cos| of the angle between two directions (1: parallel either way); 0 for a zero vector. */
export function absCosine(u: Point3, v: Point3): number {
  const l = length(u) * length(v);
  return l > 0 ? Math.abs(dot(u, v)) / l : 0;
}
