/**
 * The pure part of scripts/gallery.ts: which way a character is looked at, how its mesh and
 * skeletons are fitted into a square thumbnail, the caption under each pair, and the split into
 * sheets. No browser, no files.
 */
import type { Finding } from '../../web/src/base/finding.ts';

/**
 * Where the camera looks from, the model's +y up in all but 'top': 'front' from +z (the glTF
 * front), 'side' from +x, 'top' from +y with the model's +z (its front) at the top of the picture.
 */
export type ViewName = 'front' | 'side' | 'top';

/**
 * Front unless the model is much longer front to back than it is wide or tall (a quadruped, a fish:
 * then from the side) or flat (a ray, a coiled snake: then from above). The camera looks along the
 * thinnest side of the bounding box, the front winning unless another side is thinner than
 * `preferFront` x its depth.
 */
export function chooseView(extent: [number, number, number], preferFront = 0.8): ViewName {
  const [x, y, z] = extent;
  if (Math.min(x, y) >= preferFront * z) return 'front';
  return x <= y ? 'side' : 'top';
}

/**
 * Points (#N x 3) in a view's frame: u to the right of the picture, v up it, d towards the camera
 * (a proper rotation, so the mesh's faces keep their winding).
 */
export function toView(view: ViewName, points: ArrayLike<number>): Float32Array {
  const n = Math.floor(points.length / 3);
  const out = new Float32Array(n * 3);
  for (let i = 0; i < n; i++) {
    const x = points[3 * i]!, y = points[3 * i + 1]!, z = points[3 * i + 2]!;
    const [u, v, d] = view === 'front' ? [x, y, z] : view === 'side' ? [-z, y, x] : [-x, z, y];
    out[3 * i] = u;
    out[3 * i + 1] = v;
    out[3 * i + 2] = d;
  }
  return out;
}

/** The bounding box (lowest and highest corner) of some point sets (#N x 3 each); null when they are empty. */
export function boundsOf(...sets: ArrayLike<number>[]): { lo: [number, number, number]; hi: [number, number, number] } | null {
  const lo: [number, number, number] = [Infinity, Infinity, Infinity], hi: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const p of sets) {
    for (let i = 0; i + 2 < p.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k]!, p[i + k]!);
        hi[k] = Math.max(hi[k]!, p[i + k]!);
      }
    }
  }
  return lo[0] === Infinity ? null : { lo, hi };
}

/** The bounding box's sides (x, y, z) of some point sets (#N x 3 each). */
export function extentOf(...sets: ArrayLike<number>[]): [number, number, number] {
  const b = boundsOf(...sets);
  return b ? [b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]] : [0, 0, 0];
}

/** A view's frame mapped onto a square of `size` pixels: x = (u - centre u) * scale + size / 2, y (up) likewise. */
export interface Framing {
  view: ViewName;
  size: number;
  scale: number;
  /** The centre of what is framed, in view units (u, v, d). */
  centre: [number, number, number];
}

/**
 * The framing that shows every point of the sets (view frame, #N x 3), centred, the longer side
 * filling the square but for `margin` pixels on each side.
 */
export function fitFrame(view: ViewName, size: number, margin: number, ...viewSets: ArrayLike<number>[]): Framing {
  const b = boundsOf(...viewSets);
  if (!b) return { view, size, scale: 1, centre: [0, 0, 0] };
  const { lo, hi } = b;
  const span = Math.max(hi[0] - lo[0], hi[1] - lo[1]);
  const scale = span > 0 ? (size - 2 * margin) / span : 1;
  const centre: [number, number, number] = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  return { view, size, scale, centre };
}

/**
 * View-frame points in pixels: x from the left, y UP from the bottom, depth towards the camera,
 * all in pixels (what an orthographic camera with left 0, right size, bottom 0, top size draws;
 * a 2D canvas wants size - y).
 */
export function toPixels(f: Framing, viewPoints: ArrayLike<number>): Float32Array {
  const out = new Float32Array(viewPoints.length - (viewPoints.length % 3));
  for (let i = 0; i < out.length; i += 3) {
    out[i] = (viewPoints[i]! - f.centre[0]) * f.scale + f.size / 2;
    out[i + 1] = (viewPoints[i + 1]! - f.centre[1]) * f.scale + f.size / 2;
    out[i + 2] = (viewPoints[i + 2]! - f.centre[2]) * f.scale;
  }
  return out;
}

/** The findings in a few words: each kind once, worst first, with its count ("parallel-chains ×2, bone-outside"). */
export function findingSummary(findings: Pick<Finding, 'kind'>[]): string {
  if (findings.length === 0) return 'no findings';
  const counts = new Map<string, number>();
  for (const f of findings) counts.set(f.kind, (counts.get(f.kind) ?? 0) + 1);
  return [...counts].map(([kind, n]) => (n > 1 ? `${kind} ×${n}` : kind)).join(', ');
}

/** The joints and bones (each by its child joint) that some finding names. */
export function flagged(findings: Pick<Finding, 'joints' | 'bones'>[]): { joints: number[]; bones: number[] } {
  const joints = new Set<number>(), bones = new Set<number>();
  for (const f of findings) {
    f.joints.forEach((j) => joints.add(j));
    f.bones.forEach((b) => bones.add(b));
  }
  return { joints: [...joints].sort((a, b) => a - b), bones: [...bones].sort((a, b) => a - b) };
}

/** What the caption says about one character. */
export interface CaptionInput {
  name: string;
  view: ViewName;
  ours: { joints: number; findings: Pick<Finding, 'kind'>[] } | { error: string };
  reference: { joints: number; findings: Pick<Finding, 'kind'>[] } | { error: string };
}

/** The caption's lines: the name (and where the camera is when not in front), the joint counts, each side's findings. */
export function captionLines(c: CaptionInput): string[] {
  const count = (s: CaptionInput['ours']) => ('error' in s ? 'failed' : `${s.joints} joints`);
  const found = (s: CaptionInput['ours']) => ('error' in s ? `failed: ${s.error}` : findingSummary(s.findings));
  return [
    c.view === 'front' ? c.name : `${c.name} (seen from ${c.view === 'side' ? '+x' : 'above'})`,
    `ours ${count(c.ours)} / reference ${count(c.reference)}`,
    `ours: ${found(c.ours)}`,
    `reference: ${found(c.reference)}`,
  ];
}

/** Items in sheets of at most `perSheet`, the last one shorter. */
export function sheetsOf<T>(items: T[], perSheet: number): T[][] {
  if (perSheet < 1) throw new Error('perSheet must be at least 1');
  const out: T[][] = [];
  for (let i = 0; i < items.length; i += perSheet) out.push(items.slice(i, i + perSheet));
  return out;
}
