/** Small vector arithmetic on [x, y, z] tuples (the humanoid fit, the structural checks). */
import type { Point3 } from './skeletonTopology.ts';

export function add(a: Point3, b: Point3): Point3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}
export function sub(a: Point3, b: Point3): Point3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
export function scale(a: Point3, k: number): Point3 {
  return [a[0] * k, a[1] * k, a[2] * k];
}
export function neg(a: Point3): Point3 {
  return scale(a, -1);
}
export function dot(a: Point3, b: Point3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
export function cross(a: Point3, b: Point3): Point3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
export function dist(a: Point3, b: Point3): number {
  return Math.hypot(...sub(a, b));
}
export function normalize(a: Point3): Point3 {
  const l = Math.hypot(...a);
  return l > 0 ? scale(a, 1 / l) : a;
}
export function lerp(a: Point3, b: Point3, t: number): Point3 {
  return add(a, scale(sub(b, a), t));
}
/** Position of x along a -> b: 0 at a, 1 at b. */
export function along(x: Point3, a: Point3, b: Point3): number {
  const d = sub(b, a);
  const l2 = dot(d, d);
  return l2 > 0 ? dot(sub(x, a), d) / l2 : 0;
}
export function distanceToLine(x: Point3, a: Point3, b: Point3): number {
  return dist(x, lerp(a, b, along(x, a, b)));
}
export function centroid(points: readonly Point3[]): Point3 {
  const s = points.reduce((acc, p) => add(acc, p), [0, 0, 0] as Point3);
  return scale(s, 1 / Math.max(points.length, 1));
}
/** The direction of largest spread of the points about their centroid (power iteration on the covariance). */
export function principalAxis(points: readonly Point3[], start: Point3): Point3 {
  const c = centroid(points);
  const m = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (const p of points) {
    const d = sub(p, c);
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) m[3 * i + j] += d[i]! * d[j]!;
  }
  let v = normalize(start);
  for (let k = 0; k < 50; k++) {
    const next = normalize([0, 1, 2].map((i) => m[3 * i]! * v[0] + m[3 * i + 1]! * v[1] + m[3 * i + 2]! * v[2]) as Point3);
    if (Math.hypot(...next) === 0) break;
    v = next;
  }
  return v;
}
