/**
 * fitHand: the five finger chains of one hand of the fitted humanoid body (fitHumanoid.ts), from
 * the mesh's geometry past the wrist, in Mixamo's layout: per finger four joints from the hand out,
 * 1 the knuckle (the thumb's 1 is its base by the wrist), 4 the tip (an end, unweighted).
 *
 * Frames: the canonical frame of the body fit (facing +Z, left at +X). Steps:
 *  1. region:  the hand is the vertices past the wrist along the hand's axis (elbow -> wrist, then
 *              wrist -> the region's centroid), near that axis, out on the arm's side; welded by
 *              position and cut into connected parts, the parts near the axis kept.
 *  2. fingers: each fingertip is a local maximum of the distance from a point one hand length
 *              behind the wrist (far enough back that a flat mitten's corners are not maxima, near
 *              enough that a thumb pointing sideways is one). Its finger is the part of the hand
 *              that it alone reaches down to where it joins another significant part (0-dimensional
 *              persistence on the mesh graph); a finger is significant when that reach is at least
 *              FINGER_PERSISTENCE of the hand's length.
 *  3. chains:  the thumb is the finger furthest forward (across the hand, +Z) when it ends well
 *              short of the others (or when five are found); five found fingers, or a thumb and
 *              four, each get a chain along their own centre line (the principal axis of their
 *              part). Fingers not told apart (a mitten, a cartoon hand of three or four) get their
 *              chains spread evenly across the hand's width, the thumb on the forward side, so the
 *              rig is always complete; `found` says how many fingers the geometry showed.
 * The proportions along a chain are a human hand's (phalanx lengths roughly 0.5 : 0.28 : 0.22 of
 * knuckle -> tip; the thumb's metacarpal, proximal and distal about 0.43 : 0.3 : 0.27).
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import { add, centroid, cross, dist, dot, lerp, neg, normalize, principalAxis, scale, sub } from '../base/point3.ts';

export const FINGERS = ['Thumb', 'Index', 'Middle', 'Ring', 'Pinky'] as const;
export type FingerName = (typeof FINGERS)[number];
/** A finger's four joints from the hand out (Mixamo's 1 to 4). */
type Chain = [Point3, Point3, Point3, Point3];
export type FingerChains = Record<FingerName, Chain>;

export interface HandFit {
  chains: FingerChains;
  /** How many separate fingers the geometry showed (0 where no hand was found past the wrist). */
  found: number;
}

export interface HandInput {
  /** The mesh in the canonical frame. */
  positions: Float32Array;
  faces: Int32Array;
  elbow: Point3;
  wrist: Point3;
  /** The arm's farthest point out (a fingertip in a T- or A-pose). */
  tip: Point3;
  /** x of the body's symmetry plane and the arm's side (+1 left, at +x). */
  cx: number;
  side: 1 | -1;
}

/** A fingertip's own part must reach at least this far (fraction of the hand's length) to count as a finger. */
const FINGER_PERSISTENCE = 0.12;
/** The forward-most finger is the thumb when its tip reaches at most this fraction as far along the hand as the others'. */
const THUMB_REACH = 0.8;
/** A found finger's free part (web -> tip) is this fraction of its knuckle -> tip length. */
const FREE_PART = 0.75;
/** Knuckle -> tip fractions of a finger's joints 1 to 4. */
const FINGER_JOINTS = [0, 0.5, 0.78, 1] as const;
/** Thumb base -> tip fractions of the thumb's joints 1 to 4, where it is not told apart. */
const THUMB_JOINTS = [0, 0.43, 0.73, 1] as const;
/** The thumb's proximal phalanx: this fraction of a found thumb's free part (web -> tip). */
const THUMB_PROXIMAL = 0.55;
/** A found thumb's base (joint 1) this far from the wrist to its web. */
const THUMB_BASE = 0.35;
/** Where fingers are not told apart: the knuckles this far along the hand, the thumb's base this far. */
const KNUCKLE = 0.55;
const THUMB_BASE_ALONG = 0.15;
/** Past this fraction of the hand's length a vertex belongs to the fingers, for the width they spread over. */
const DISTAL = 0.5;
/** A section of the hand: the points this far (fraction of its length) along it from a joint. */
const SECTION = 0.06;

interface Finger {
  tip: Point3;
  own: Point3[];
  persistence: number;
  /** Across the hand (+ forward) and along it, of the part's centroid and of the tip. */
  across: number;
  reach: number;
}

interface HandFrame {
  wrist: Point3;
  axis: Point3;
  /** Across the hand, towards the front. */
  forward: Point3;
  /** Through the hand's thickness. */
  normal: Point3;
  /** The hand's length: the farthest vertex along the axis. */
  length: number;
}

export function fitHand(input: HandInput): HandFit {
  const { hand, frame } = handRegion(input);
  if (hand.length < 4) return { chains: assemble(spreadChains(placeholder(frame), frame, 5)), found: 0 };
  const fingers = findFingers(hand, frame);
  const chosen = [...fingers].sort((a, b) => b.persistence - a.persistence).slice(0, 5).sort((a, b) => b.across - a.across);
  const [first, ...rest] = chosen;
  const thumb = first && (chosen.length === 5 || (rest.length > 0 && first.reach < THUMB_REACH * Math.max(...rest.map((f) => f.reach)))) ? first : null;
  const points = hand.map((v) => v.p);
  if (!thumb) return { chains: assemble(spreadChains(points, frame, 5)), found: fingers.length };
  const own = new Set(thumb.own);
  const four = rest.length === 4 ? rest.map(fingerLine) : spreadChains(points.filter((p) => !own.has(p)), frame, 4);
  return { chains: assemble([thumbLine(thumb, frame), ...four]), found: fingers.length };
}

/** Thumb, index, middle, ring, pinky in that order -> the chains by name. */
function assemble(chains: Chain[]): FingerChains {
  return Object.fromEntries(FINGERS.map((f, i) => [f, chains[i]!])) as FingerChains;
}

// ------------------------------------------------------------------ 1. region

interface HandVertex {
  p: Point3;
  neighbours: number[];
}

function handRegion(input: HandInput): { hand: HandVertex[]; frame: HandFrame } {
  const { positions, faces, elbow, wrist, tip, cx, side } = input;
  let axis = normalize(sub(wrist, elbow));
  const reach = Math.max(dist(tip, wrist), 0.3 * dist(wrist, elbow));
  const pick = () => {
    const picked: number[] = [];
    for (let v = 0; v < positions.length / 3; v++) {
      const p: Point3 = [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!];
      const d = sub(p, wrist);
      const s = dot(d, axis);
      // Past the wrist, within a hand's length of the axis, and out on this side (not a thigh the hand hangs by).
      if (s <= 0 || s > 1.5 * reach || dist(d, scale(axis, s)) > reach || side * (p[0] - cx) < 0.5 * side * (wrist[0] - cx)) continue;
      picked.push(v);
    }
    return picked;
  };
  let picked = pick();
  if (picked.length) {
    // The hand's own axis: towards the centroid of what lies past the wrist (a bent wrist).
    axis = normalize(sub(centroid(picked.map((v) => vertexAt(positions, v))), wrist));
    picked = pick();
  }
  const hand = connectedNearAxis(positions, faces, picked, wrist, axis, reach);
  const length = hand.length ? Math.max(...hand.map((v) => dot(sub(v.p, wrist), axis))) : reach;
  const z: Point3 = [0, 0, 1];
  let forward = normalize(sub(z, scale(axis, dot(z, axis))));
  if (Math.hypot(...forward) < 0.5) forward = normalize(cross(axis, [0, 1, 0]));
  return { hand, frame: { wrist, axis, forward, normal: cross(axis, forward), length } };
}

function vertexAt(positions: Float32Array, v: number): Point3 {
  return [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!];
}

/**
 * The picked vertices welded by position (a seam splits a mesh's vertices, not its surface), with
 * their mesh edges among themselves; the connected parts that come within half a hand's length of
 * the axis (separate finger shells count; a stray piece of the body off to the side does not).
 */
function connectedNearAxis(positions: Float32Array, faces: Int32Array, picked: number[], wrist: Point3, axis: Point3, reach: number): HandVertex[] {
  const grid = 1e-4 * reach;
  const byKey = new Map<string, number>();
  const local = new Map<number, number>();
  const hand: HandVertex[] = [];
  for (const v of picked) {
    const p = vertexAt(positions, v);
    const key = p.map((c) => Math.round(c / grid)).join(',');
    let id = byKey.get(key);
    if (id === undefined) {
      id = hand.length;
      byKey.set(key, id);
      hand.push({ p, neighbours: [] });
    }
    local.set(v, id);
  }
  for (let f = 0; f < faces.length; f += 3) {
    for (let e = 0; e < 3; e++) {
      const a = local.get(faces[f + e]!), b = local.get(faces[f + ((e + 1) % 3)]!);
      if (a === undefined || b === undefined || a === b) continue;
      hand[a]!.neighbours.push(b);
      hand[b]!.neighbours.push(a);
    }
  }
  const part = new Int32Array(hand.length).fill(-1);
  const near: boolean[] = [];
  hand.forEach((_, start) => {
    if (part[start] >= 0) return;
    const id = near.length;
    let close = false;
    const stack = [start];
    part[start] = id;
    while (stack.length) {
      const v = stack.pop()!;
      const d = sub(hand[v]!.p, wrist);
      if (dist(d, scale(axis, dot(d, axis))) < 0.5 * reach) close = true;
      for (const n of hand[v]!.neighbours) {
        if (part[n]! >= 0) continue;
        part[n] = id;
        stack.push(n);
      }
    }
    near.push(close);
  });
  // Renumber the kept vertices and their edges.
  const kept = new Int32Array(hand.length).fill(-1);
  const out: HandVertex[] = [];
  hand.forEach((v, i) => {
    if (near[part[i]!]) kept[i] = out.push({ p: v.p, neighbours: v.neighbours }) - 1;
  });
  for (const v of out) v.neighbours = [...new Set(v.neighbours.map((n) => kept[n]!))].filter((n) => n >= 0);
  return out;
}

// ------------------------------------------------------------------ 2. fingers

/** The significant fingertips and each one's own part (see the module's step 2). */
function findFingers(hand: HandVertex[], frame: HandFrame): Finger[] {
  const origin = sub(frame.wrist, scale(frame.axis, frame.length));
  const f = hand.map((v) => dist(v.p, origin));
  const order = hand.map((_, i) => i).sort((a, b) => f[b]! - f[a]!);
  const threshold = FINGER_PERSISTENCE * frame.length;
  // Union-find over the vertices added so far (highest f first); per root its tip, members and,
  // once it has met another significant part, its own part frozen at that moment.
  const root = new Int32Array(hand.length).fill(-1);
  const find = (v: number): number => {
    while (root[v] !== v) v = root[v] = root[root[v]!]!;
    return v;
  };
  const parts = new Map<number, { tip: number; members: number[]; own: number[] | null }>();
  const fingers: Finger[] = [];
  const finger = (tip: number, own: number[], persistence: number): Finger => {
    const points = own.map((v) => hand[v]!.p);
    const c = centroid(points);
    const p = hand[tip]!.p;
    return { tip: p, own: points, persistence, across: dot(sub(c, frame.wrist), frame.forward), reach: dot(sub(p, frame.wrist), frame.axis) };
  };
  for (const v of order) {
    root[v] = v;
    const roots = [...new Set(hand[v]!.neighbours.filter((n) => root[n]! >= 0).map(find))].sort((a, b) => f[parts.get(b)!.tip]! - f[parts.get(a)!.tip]!);
    if (!roots.length) {
      parts.set(v, { tip: v, members: [v], own: null });
      continue;
    }
    const survivor = parts.get(roots[0]!)!;
    root[v] = roots[0]!;
    for (const other of roots.slice(1)) {
      const dying = parts.get(other)!;
      const persistence = f[dying.tip]! - f[v]!;
      if (persistence >= threshold) {
        fingers.push(finger(dying.tip, dying.own ?? dying.members, persistence));
        survivor.own ??= [...survivor.members];
      }
      survivor.members.push(...dying.members);
      root[other] = roots[0]!;
      parts.delete(other);
    }
    survivor.members.push(v);
  }
  for (const part of parts.values()) {
    const persistence = f[part.tip]! - Math.min(...part.members.map((m) => f[m]!));
    if (persistence >= threshold) fingers.push(finger(part.tip, part.own ?? part.members, persistence));
  }
  return fingers;
}

// ------------------------------------------------------------------ 3. chains

/** A found finger's centre line, from its part's principal axis: the knuckle back from its free part. */
function fingerLine(finger: Finger): Chain {
  const { base, end } = centreLine(finger);
  const length = dist(base, end) / FREE_PART;
  const d = normalize(sub(end, base));
  const knuckle = sub(end, scale(d, length));
  return FINGER_JOINTS.map((t) => add(knuckle, scale(d, t * length))) as Chain;
}

/** A found thumb: its joint 2 at the web, 3 along its free part, its base between the wrist and the web. */
function thumbLine(thumb: Finger, frame: HandFrame): Chain {
  const { base, end } = centreLine(thumb);
  return [lerp(frame.wrist, base, THUMB_BASE), base, lerp(base, end, THUMB_PROXIMAL), end];
}

/** The part's extent along its principal axis (pointed at the tip): where it joins the hand, and its end. */
function centreLine(finger: Finger): { base: Point3; end: Point3 } {
  const c = centroid(finger.own);
  let d = principalAxis(finger.own, sub(finger.tip, c));
  if (dot(d, sub(finger.tip, c)) < 0) d = neg(d);
  const t = finger.own.map((p) => dot(sub(p, c), d));
  return { base: add(c, scale(d, Math.min(...t))), end: add(c, scale(d, Math.max(...t))) };
}

/**
 * `count` chains (5: the thumb and four fingers; 4: the fingers), front to back, along the hand's axis, spread
 * evenly across the hand's width (the front one the thumb), each out to the farthest point of its
 * strip of the fingers' width (the points past DISTAL). Each joint keeps its strip's place in the
 * section of the hand where it stands and the middle of that strip's thickness, so the chains
 * follow a hand that narrows to the wrist or tapers to the tips.
 */
function spreadChains(points: Point3[], frame: HandFrame, count: 4 | 5): Chain[] {
  const local = points.map((p) => {
    const d = sub(p, frame.wrist);
    return { s: dot(d, frame.axis), across: dot(d, frame.forward), through: dot(d, frame.normal) };
  });
  type Local = (typeof local)[number];
  const range = (qs: Local[], key: 'across' | 'through'): [number, number] => [Math.min(...qs.map((q) => q[key])), Math.max(...qs.map((q) => q[key]))];
  const distal = local.filter((q) => q.s > DISTAL * frame.length);
  const [lo, hi] = range(distal.length ? distal : local, 'across');
  const width = (hi - lo) / count;
  /** The points about s along the hand: within a slab, or the nearest few. */
  const section = (s: number): Local[] => {
    const slab = local.filter((q) => Math.abs(q.s - s) <= SECTION * frame.length);
    return slab.length >= 3 ? slab : [...local].sort((a, b) => Math.abs(a.s - s) - Math.abs(b.s - s)).slice(0, 6);
  };
  /** Strip j's point at s: its place across the section there, the middle of its thickness. */
  const place = (s: number, j: number): Point3 => {
    const qs = section(s);
    const [a, b] = range(qs, 'across');
    const step = (b - a) / count;
    const across = b - (j + 0.5) * step;
    const strip = qs.filter((q) => Math.abs(q.across - across) <= step / 2 + 1e-9);
    const [t0, t1] = range(strip.length ? strip : qs, 'through');
    return add(frame.wrist, add(scale(frame.axis, s), add(scale(frame.forward, across), scale(frame.normal, (t0 + t1) / 2))));
  };
  const chains: Chain[] = [];
  for (let j = 0; j < count; j++) {
    const [a, b] = [hi - (j + 1) * width, hi - j * width];
    const strip = local.filter((q) => q.across >= a - 1e-9 && q.across <= b + 1e-9);
    const tipS = Math.max(...(strip.length ? strip : local).map((q) => q.s));
    const thumb = count === 5 && j === 0;
    const start = thumb ? THUMB_BASE_ALONG * frame.length : Math.min(KNUCKLE * frame.length, 0.75 * tipS);
    chains.push((thumb ? THUMB_JOINTS : FINGER_JOINTS).map((t) => place(start + t * (tipS - start), j)) as Chain);
  }
  return chains;
}

/** Where nothing lies past the wrist: a hand-sized patch along the axis, for chains by proportion. */
function placeholder(frame: HandFrame): Point3[] {
  const length = Math.max(frame.length, 1e-6);
  const out: Point3[] = [];
  for (const s of [0.2, 0.6, 1]) for (const a of [-0.25, 0.25]) out.push(add(frame.wrist, add(scale(frame.axis, s * length), scale(frame.forward, a * length))));
  return out;
}
