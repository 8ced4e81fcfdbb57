/**
 * fitHumanoid: a mesh read (or declared) as a biped -> the standard humanoid skeleton, the 22
 * Mixamo body joints, the 30 finger joints and the ends (HeadTop_End, Left/RightToe_End, each
 * finger's 4), fitted to the mesh's geometry so the rig never depends on the networks having found
 * every joint. The predicted skeleton, when given and read as a humanoid, only pulls a fitted joint towards its own where the
 * two agree (agreeWithPredicted).
 *
 * Frames: the mesh comes in its input frame with Y up; its facing (+Z, +X, -Z or -X) is found from
 * the feet (toes point forward) and the arms (the wider horizontal axis is left-right) unless the
 * caller names it. Every step works in the canonical frame (facing +Z, left at +X) and the result
 * is turned back to the input frame.
 *
 * Steps (each a function below):
 *  1. frame:      facing (bodyFacing.ts), height, the symmetry plane x = cx.
 *  2. feet:       the lowest regions left and right of the plane: heel, toe tip, ankle above them.
 *  3. crotch:     the highest point of the gap between the legs (rays up from the ground at x = cx).
 *  4. legs:       the leg's centre line (ray-cast section centres) from the ankle up; the hip
 *                 joint just above the crotch on it (or where a thin leg enters a round body),
 *                 the knee where the line bends (at its proportion when straight), the toe base
 *                 along the foot.
 *  5. arms:       the hand tip is the farthest point out on each side (T- and A-pose); the arm's
 *                 centre line is marched in from it (ray-cast section centres) until the section
 *                 grows into the torso: the shoulder joint; elbow and wrist along that line.
 *  6. trunk:      hips above the hip joints, spine joints at human proportions up to the neck,
 *                 centred front to back in the torso's section.
 *  7. neck, head: about the narrowest section just above the shoulders (NECK_WINDOW); the head
 *                 top is the highest point.
 *  8. fingers:    five chains per hand from the hand's geometry past the wrist (fitHand.ts); the
 *                 predicted skeleton does not move them.
 */
import { median } from '../base/median.ts';
import type { Point3 } from '../base/skeletonTopology.ts';
import type { Skeleton, TriangleMesh } from '../base/types.ts';
import type { RignetCore } from '../core/rignetCore.ts';
import { facingFromLabels, findFacing, SOLE, turn, type Facing } from './bodyFacing.ts';
import { FINGERS, fitHand } from './fitHand.ts';
import { BODY_JOINTS, bodyIndex, FIT_BODY_NAMES, FIT_JOINTS } from './fitJoints.ts';
import type { JointLabels } from './humanoidLabels.ts';
import { MIXAMO_PREFIX } from './mixamoNames.ts';
import { add, along, dist, distanceToLine, lerp, neg, scale } from '../base/point3.ts';

export interface HumanoidFitOptions {
  /** Where the character faces in the input frame; default: found from the feet and the arms. */
  facing?: Facing;
  /** The networks' skeleton (input frame) with its humanoid labels, when the detection read one. */
  predicted?: { skeleton: Skeleton; labels: JointLabels };
  /** Largest distance (fraction of the height) at which a predicted joint counts as agreeing; default 0.04. */
  agreement?: number;
}

export interface HumanoidFit {
  /** FIT_JOINTS in order, input frame, names as Mixamo spells them ("mixamorig:LeftArm"). */
  skeleton: Skeleton;
  /** Per joint: its VRM humanoid bone (null for the ends). */
  labels: JointLabels;
  facing: Facing;
  /** The mesh's height (input units), the unit the fit's tolerances are fractions of. */
  height: number;
  /** Per hand: how many separate fingers its geometry showed (the five chains are there whatever it is). */
  fingersFound: { left: number; right: number };
  /** What the fit guessed or could not find, for the user. */
  notes: string[];
}

// Human proportions, fractions of the character's height H unless said otherwise. They place a
// joint where the geometry has no feature for it (a straight limb, the spine). Those a rig's own
// joints show (HUMAN_PROPORTIONS) are the medians of train.txt's humanoid reference rigs
// (scripts/humanoid-proportions.ts, docs/HUMAN-PROPORTIONS.md); the others need the mesh.
/** Ankle height above the ground. */
const ANKLE = 0.06;
/** The ankle stands this far from the heel towards the toe tip (fraction of the foot's length). */
const ANKLE_ALONG_FOOT = 0.3;
/** The ball of the foot (toe base) this far from the heel towards the toe tip. */
const TOE_ALONG_FOOT = 0.72;
/** The hip joints sit this far above the crotch. */
const HIP_ABOVE_CROTCH = 0.02;
/** The hips (pelvis) joint this far above the hip joints. */
const PELVIS_ABOVE_HIPS = 0.03;
/** Knee at this fraction of hip -> ankle when the leg is straight. */
const KNEE = 0.5;
/** Elbow at this fraction of shoulder joint -> wrist when the arm is straight. */
const ELBOW = 0.5;
/** Wrist at this fraction of shoulder joint -> fingertip. */
const WRIST = 0.73;
/** Spine joints at these fractions of hips -> neck. */
const SPINE = [0.25, 0.5, 0.67] as const;
/** The clavicle (Mixamo Shoulder) starts this far out from the plane to the shoulder joint. */
const CLAVICLE = 0.33;
/** A leg's section wider than this many times its median below has entered the body. */
const LEG_INTO_BODY = 4;
/** The neck and head joints this far below and above the narrowest section of the neck. */
const NECK_SPAN = 0.02;
/** The neck is looked for at most this far above the shoulder joints. */
const NECK_WINDOW = 0.15;
/** A limb's centre line bends (elbow, knee) when it strays this far (fraction of H) from the straight line. */
const BEND = 0.03;

/** The proportions above that a rig's own joints show, for scripts/humanoid-proportions.ts, which
 * measures them on a data set's reference humanoids. */
export const HUMAN_PROPORTIONS = {
  knee: { what: 'knee along hip -> ankle', value: KNEE },
  elbow: { what: 'elbow along shoulder joint -> wrist', value: ELBOW },
  spine: { what: 'Spine height along hips -> neck', value: SPINE[0] },
  chest: { what: 'Spine1 height along hips -> neck', value: SPINE[1] },
  upperChest: { what: 'Spine2 height along hips -> neck', value: SPINE[2] },
  pelvisAboveHips: { what: 'hips above the hip joints (x H)', value: PELVIS_ABOVE_HIPS },
  ankle: { what: 'ankle above the ground (x H)', value: ANKLE },
  clavicle: { what: 'clavicle out from the plane, of the shoulder joint\'s', value: CLAVICLE },
} as const;

type Ray = { origin: Point3; dir: Point3 };

/** The mesh in the canonical frame and the ray queries on it. */
class Body {
  readonly positions: Float32Array;
  readonly min: Point3;
  readonly max: Point3;
  readonly height: number;
  /** x of the symmetry plane. */
  readonly cx: number;
  constructor(private readonly core: RignetCore, positions: Float32Array, readonly faces: Int32Array) {
    this.positions = positions;
    const min: Point3 = [Infinity, Infinity, Infinity];
    const max: Point3 = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < positions.length; i++) {
      min[i % 3] = Math.min(min[i % 3]!, positions[i]!);
      max[i % 3] = Math.max(max[i % 3]!, positions[i]!);
    }
    this.min = min;
    this.max = max;
    this.height = max[1] - min[1];
    this.cx = (min[0] + max[0]) / 2;
  }
  get vertexCount(): number {
    return this.positions.length / 3;
  }
  vertex(v: number): Point3 {
    return [this.positions[3 * v]!, this.positions[3 * v + 1]!, this.positions[3 * v + 2]!];
  }
  /** First-hit distances (Infinity: no hit). */
  cast(rays: Ray[]): number[] {
    if (!rays.length) return [];
    const t = this.core.rayCast(this.positions, this.faces, rays.flatMap((r) => r.origin), rays.flatMap((r) => r.dir)).t;
    return Array.from(t);
  }
  inside(points: Point3[]): boolean[] {
    if (!points.length) return [];
    return Array.from(this.core.inside(this.positions, this.faces, points.flat()), (v) => v === 1);
  }
  /**
   * The centre of the section through p across the given axes (unit vectors): for each axis the
   * midpoint of the chord along it through p, repeated so the chords cross at the centre. Also the
   * half-length of each chord. A point outside the surface stays where it is (half-lengths NaN).
   */
  centre(points: Point3[], axes: Point3[], rounds = 2): { centre: Point3[]; half: number[][] } {
    let centre = points.map((p) => [...p] as Point3);
    const half = points.map(() => axes.map(() => NaN));
    // One inside test, then per round one batch of rays (both ways along every axis, every point).
    const inside = this.inside(centre);
    for (let r = 0; r < rounds; r++) {
      const rays = centre.flatMap((p) => axes.flatMap((axis) => [{ origin: p, dir: axis }, { origin: p, dir: neg(axis) }]));
      const t = this.cast(rays);
      centre = centre.map((p, i) => {
        if (!inside[i]) return p;
        let moved = p;
        axes.forEach((axis, a) => {
          const [tp, tn] = [t[2 * (i * axes.length + a)]!, t[2 * (i * axes.length + a) + 1]!];
          if (!Number.isFinite(tp) || !Number.isFinite(tn)) return;
          half[i]![a] = (tp + tn) / 2;
          moved = add(moved, scale(axis, (tp - tn) / 2));
        });
        return moved;
      });
    }
    return { centre, half };
  }
}

export function fitHumanoid(core: RignetCore, mesh: TriangleMesh, options: HumanoidFitOptions = {}): HumanoidFit {
  const notes: string[] = [];
  const facing = options.facing ?? chooseFacing(core, mesh, options.predicted, notes);
  const body = new Body(core, turn(mesh.positions, facing, 'in'), mesh.faces);
  const H = body.height;
  if (!(H > 0)) throw new Error('fitHumanoid: the mesh has no height');

  const feet = ([1, -1] as const).map((side) => findFoot(body, side));
  const crotch = findCrotch(body, feet);
  const legs = ([0, 1] as const).map((i) => fitLeg(body, feet[i]!, crotch, i === 0 ? 1 : -1));
  const arms = ([1, -1] as const).map((side) => fitArm(body, side, crotch, notes));
  const trunk = fitTrunk(body, legs, arms);

  const at: Record<string, Point3> = {
    Hips: trunk.hips, Spine: trunk.spine[0], Spine1: trunk.spine[1], Spine2: trunk.spine[2],
    Neck: trunk.neck, Head: trunk.head, HeadTop_End: trunk.top,
  };
  (['Left', 'Right'] as const).forEach((side, i) => {
    const arm = arms[i]!;
    const leg = legs[i]!;
    Object.assign(at, {
      [`${side}Shoulder`]: arm.clavicle, [`${side}Arm`]: arm.shoulder, [`${side}ForeArm`]: arm.elbow, [`${side}Hand`]: arm.wrist,
      [`${side}UpLeg`]: leg.hip, [`${side}Leg`]: leg.knee, [`${side}Foot`]: leg.ankle, [`${side}ToeBase`]: leg.toeBase, [`${side}Toe_End`]: leg.toeTip,
    });
  });
  let bodyPoints = BODY_JOINTS.map((j) => at[j.name]!);
  if (options.predicted) {
    const predicted = turn(options.predicted.skeleton.joints, facing, 'in');
    bodyPoints = agreeWithPredicted(bodyPoints, predicted, options.predicted.labels, (options.agreement ?? 0.04) * H, notes);
  }
  const fingersFound = { left: 0, right: 0 };
  const fingers = (['Left', 'Right'] as const).flatMap((side, i) => {
    const [wrist, elbow] = [bodyPoints[bodyIndex(`${side}Hand`)]!, bodyPoints[bodyIndex(`${side}ForeArm`)]!];
    const fit = fitHand({ positions: body.positions, faces: body.faces, elbow, wrist, tip: arms[i]!.tip, cx: body.cx, side: i === 0 ? 1 : -1 });
    const lower = side === 'Left' ? 'left' : 'right';
    fingersFound[lower] = fit.found;
    if (fit.found < 5) notes.push(`the ${lower} hand shows ${fit.found === 0 ? 'no hand past the wrist' : `${fit.found} separate finger${fit.found === 1 ? '' : 's'}`}: the finger chains not found are spread across the hand`);
    return FINGERS.flatMap((f) => fit.chains[f]);
  });
  const points = [...bodyPoints, ...fingers];
  const joints = turn(new Float32Array(points.flat()), facing, 'out');
  return {
    skeleton: {
      joints,
      parents: Int32Array.from(FIT_JOINTS, (j) => j.parent),
      names: FIT_JOINTS.map((j) => MIXAMO_PREFIX + j.name),
      root: 0,
    },
    labels: FIT_JOINTS.map((j) => j.bone),
    facing,
    height: H,
    fingersFound,
    notes,
  };
}

// ------------------------------------------------------------------ 1. frame

/**
 * The facing from the feet when they tell; else from the predicted skeleton's labels (its left
 * side), which can be wrong when the predicted feet are (restPose.ts reads them); else the
 * glTF convention along the axis the feet cue picked.
 */
function chooseFacing(core: RignetCore, mesh: TriangleMesh, predicted: HumanoidFitOptions['predicted'], notes: string[]): Facing {
  const found = findFacing(core, mesh.positions, mesh.faces);
  if (found.sure) return found.facing;
  const labelled = predicted ? facingFromLabels(predicted.skeleton, predicted.labels) : null;
  if (labelled) {
    notes.push(`the feet do not show which way the character faces: took the predicted skeleton's (${labelled})`);
    return labelled;
  }
  notes.push(`the feet do not show which way the character faces: took ${found.facing}`);
  return found.facing;
}

// ------------------------------------------------------------------ 2. feet

interface Foot {
  heel: Point3;
  tip: Point3;
  /** Mean x of the sole. */
  x: number;
}

/** The sole on one side of the plane (side +1: left, +x): its back (heel) and front (toe tip). */
function findFoot(body: Body, side: 1 | -1): Foot {
  const H = body.height;
  const sole: Point3[] = [];
  for (let v = 0; v < body.vertexCount; v++) {
    const p = body.vertex(v);
    if (p[1] - body.min[1] < SOLE * H && side * (p[0] - body.cx) > 0.01 * H) sole.push(p);
  }
  if (!sole.length) {
    // Nothing low on this side (a robe to the ground, a single foot): mirror a point under the plane.
    const x = body.cx + side * 0.06 * H;
    return { heel: [x, body.min[1], body.min[2]], tip: [x, body.min[1], body.max[2]], x };
  }
  const x = sole.reduce((s, p) => s + p[0], 0) / sole.length;
  const heel = sole.reduce((a, p) => (p[2] < a[2] ? p : a));
  const tip = sole.reduce((a, p) => (p[2] > a[2] ? p : a));
  return { heel, tip, x };
}

// ------------------------------------------------------------------ 3. crotch

/** Height of the crotch: the highest first hit of rays cast up at x = cx, over the legs' depth. */
function findCrotch(body: Body, feet: Foot[]): number {
  const H = body.height;
  const zs = feet.flatMap((f) => [f.heel[2], f.tip[2]]);
  const [z0, z1] = [Math.min(...zs), Math.max(...zs)];
  const rays: Ray[] = [];
  for (let i = 0; i <= 8; i++) rays.push({ origin: [body.cx, body.min[1] - 0.01 * H, z0 + ((z1 - z0) * i) / 8], dir: [0, 1, 0] });
  const hits = body.cast(rays).map((t) => body.min[1] - 0.01 * H + t).filter((y) => y < body.min[1] + 0.7 * H);
  // No hit under 70% of the height: the legs are not apart at the plane; half the height, a guess.
  return hits.length ? Math.max(...hits) : body.min[1] + 0.45 * H;
}

// ------------------------------------------------------------------ 4. legs

interface Leg {
  hip: Point3;
  knee: Point3;
  ankle: Point3;
  toeBase: Point3;
  toeTip: Point3;
}

function fitLeg(body: Body, foot: Foot, crotch: number, side: 1 | -1): Leg {
  const H = body.height;
  const ground = body.min[1];
  const horizontal: Point3[] = [[1, 0, 0], [0, 0, 1]];
  const length = foot.tip[2] - foot.heel[2];
  const ankleStart: Point3 = [foot.x, ground + ANKLE * H, foot.heel[2] + ANKLE_ALONG_FOOT * length];
  // The leg's centre line: section centres from the ankle to just under the crotch.
  const top = crotch - 0.02 * H;
  const stations = 12;
  const starts: Point3[] = [];
  for (let i = 0; i <= stations; i++) {
    const y = ankleStart[1] + ((top - ankleStart[1]) * i) / stations;
    starts.push([foot.x, y, ankleStart[2]]);
  }
  // Start each station on the centre of the one below (the leg may lean), then centre it. The
  // leg ends where its section grows into the body (a thin leg under a round body, whose hip
  // joint is where the leg enters it rather than at the lowest point between the legs).
  const line: Point3[] = [];
  const widths: number[] = [];
  let guess = ankleStart;
  for (const s of starts) {
    const { centre, half } = body.centre([[guess[0], s[1], guess[2]]], horizontal);
    const w = half[0]![0]!;
    if (Number.isFinite(w) && widths.length >= 3 && w > LEG_INTO_BODY * median(widths)) break;
    if (Number.isFinite(w)) widths.push(w);
    line.push(centre[0]!);
    guess = centre[0]!;
  }
  const ankle = line[0]!;
  // Stations pulled to the plane (inside a pelvis the legs run into, chords spanning both legs)
  // are no longer the leg's: the leg is the stations at least half as far out as the ankle.
  const entered = line.length < starts.length;
  const own = line.findIndex((p) => side * (p[0] - body.cx) <= 0.5 * side * (ankle[0] - body.cx));
  if (own >= 2) line.splice(own);
  const hipSection = line[line.length - 1]!;
  const hip: Point3 = [hipSection[0], entered ? hipSection[1] : crotch + HIP_ABOVE_CROTCH * H, hipSection[2]];
  // The knee: where the centre line bends, else at KNEE of hip -> ankle, centred in the section there.
  const bent = bendAt(line, BEND * H);
  const knee = bent ?? body.centre([lerp(hip, ankle, KNEE)], horizontal).centre[0]!;
  const toeTip: Point3 = [ankle[0], ground, foot.tip[2]];
  const toeBase: Point3 = [ankle[0], ground + 0.015 * H, foot.heel[2] + TOE_ALONG_FOOT * length];
  return { hip, knee, ankle, toeBase, toeTip };
}

/**
 * Where a limb's centre line (root first) bends: the sample farthest from the straight root -> end
 * line when that is more than `bend` away and in the middle part of the limb (a bent knee or
 * elbow); null for a straight limb.
 */
function bendAt(line: Point3[], bend: number): Point3 | null {
  const [a, b] = [line[0]!, line[line.length - 1]!];
  let best = -1, far = bend;
  line.forEach((p, i) => {
    if (i === 0 || i === line.length - 1) return;
    const d = distanceToLine(p, a, b);
    if (d > far) [best, far] = [i, d];
  });
  if (best < 0) return null;
  const u = along(line[best]!, a, b);
  return u > 0.3 && u < 0.7 ? line[best]! : null;
}

// ------------------------------------------------------------------ 5. arms

interface Arm {
  clavicle: Point3;
  shoulder: Point3;
  elbow: Point3;
  wrist: Point3;
  tip: Point3;
}

function fitArm(body: Body, side: 1 | -1, crotch: number, notes: string[]): Arm {
  const H = body.height;
  // The hand tip: the vertex farthest out on this side above the crotch (a T- or A-pose).
  let tip: Point3 = [body.cx, body.min[1] + 0.75 * H, 0];
  for (let v = 0; v < body.vertexCount; v++) {
    const p = body.vertex(v);
    if (p[1] > crotch && side * (p[0] - tip[0]) > 0) tip = p;
  }
  if (side * (tip[0] - body.cx) < 0.2 * H) notes.push(`the ${side > 0 ? 'left' : 'right'} arm does not reach out (arms down?): the fit assumes a T- or A-pose`);
  // March in from the tip: each station's section centre (across y and z), started from the
  // centroid of the mesh's vertices in a thin slab at that x near the last centre (the tip vertex
  // itself lies on the surface, and the straight line in from it may leave a bent hand).
  const across: Point3[] = [[0, 1, 0], [0, 0, 1]];
  const stations = 24;
  const step = Math.abs(tip[0] - body.cx) / stations;
  const line: Point3[] = [];
  const thickness: number[] = [];
  let guess: Point3 = tip;
  for (let i = 1; i <= stations; i++) {
    const x = tip[0] - side * step * i;
    const start = slabCentroid(body, x, step, guess, 0.12 * H) ?? [x, guess[1], guess[2]];
    const { centre, half } = body.centre([start], across);
    const c = centre[0]!;
    const t = half[0]![0]!;
    if (!Number.isFinite(t)) {
      guess = start;
      continue;
    }
    // The torso: the vertical chord grows well past the arm's (2.5 times its median so far), or
    // grows and the centre jumps up or down by more than the arm is thick (into a helmet).
    if (thickness.length >= 3 && (t > 2.5 * median(thickness) || (t > 1.5 * median(thickness) && Math.abs(c[1] - line[line.length - 1]![1]) > 2 * median(thickness)))) break;
    line.push(c);
    thickness.push(t);
    guess = c;
  }
  if (line.length < 2) {
    notes.push(`no ${side > 0 ? 'left' : 'right'} arm found: placed by proportion`);
    const y = body.min[1] + 0.8 * H;
    line.splice(0, line.length, [tip[0], y, tip[2]], [body.cx + side * 0.15 * H, y, tip[2]]);
  }
  // line runs tip -> torso; the shoulder joint is its inner end.
  const inward = [...line].reverse();
  const shoulder = inward[0]!;
  const full = [...inward, tip];
  const wrist = pointAlong(full, WRIST);
  const upper = full.filter((p) => side * (p[0] - wrist[0]) <= 0);
  const elbow = bendAt([...upper, wrist], BEND * H) ?? body.centre([lerp(shoulder, wrist, ELBOW)], across).centre[0]!;
  const clavicle: Point3 = [body.cx + CLAVICLE * (shoulder[0] - body.cx), shoulder[1], shoulder[2]];
  return { clavicle, shoulder, elbow, wrist, tip };
}

/** The centroid of the vertices within `half` of x (a slab across the arm) and within `reach` of near (y, z); null if none. */
function slabCentroid(body: Body, x: number, half: number, near: Point3, reach: number): Point3 | null {
  let y = 0, z = 0, n = 0;
  for (let v = 0; v < body.vertexCount; v++) {
    const p = body.vertex(v);
    if (Math.abs(p[0] - x) <= half && Math.abs(p[1] - near[1]) < reach && Math.abs(p[2] - near[2]) < reach) [y, z, n] = [y + p[1], z + p[2], n + 1];
  }
  return n ? [x, y / n, z / n] : null;
}

// ------------------------------------------------------------------ 6-7. trunk, neck, head

interface Trunk {
  hips: Point3;
  spine: [Point3, Point3, Point3];
  neck: Point3;
  head: Point3;
  top: Point3;
}

function fitTrunk(body: Body, legs: Leg[], arms: Arm[]): Trunk {
  const H = body.height;
  const hipY = (legs[0]!.hip[1] + legs[1]!.hip[1]) / 2 + PELVIS_ABOVE_HIPS * H;
  const shoulderY = (arms[0]!.shoulder[1] + arms[1]!.shoulder[1]) / 2;
  const topY = body.max[1];
  // The neck: the narrowest section (x chord at the plane) between the shoulders and the top.
  const depth = (y: number, z: number) => body.centre([[body.cx, y, z]], [[0, 0, 1]]).centre[0]!;
  const z0 = (legs[0]!.hip[2] + legs[1]!.hip[2]) / 2;
  // Searched up to NECK_WINDOW above the shoulders: a crown (leaves, a hat) may be narrower.
  const samples = 12;
  const ceiling = Math.min(topY, shoulderY + NECK_WINDOW * H);
  let narrowest = shoulderY, width = Infinity;
  let z = depth(shoulderY, z0)[2];
  for (let i = 1; i < samples; i++) {
    const y = shoulderY + ((ceiling - shoulderY) * i) / samples;
    const { centre, half } = body.centre([[body.cx, y, z]], [[1, 0, 0], [0, 0, 1]]);
    const w = half[0]![0]!;
    if (!Number.isFinite(w)) continue;
    z = centre[0]![2];
    if (w < width) [narrowest, width] = [y, w];
  }
  const neckY = Math.min(narrowest, shoulderY + 0.5 * (topY - shoulderY));
  const onPlane = (y: number): Point3 => [body.cx, y, depth(y, z0)[2]];
  const hips = onPlane(hipY);
  const neck = onPlane(Math.max(shoulderY, neckY - NECK_SPAN * H));
  const head = onPlane(neckY + NECK_SPAN * H);
  const spine = SPINE.map((f) => onPlane(hipY + f * (neck[1] - hipY))) as [Point3, Point3, Point3];
  const top: Point3 = [body.cx, topY, head[2]];
  return { hips, spine, neck, head, top };
}

// ------------------------------------------------------------------ predicted joints

/** Each fitted joint with a predicted joint of the same label within `tolerance` moves half way to it. */
function agreeWithPredicted(points: Point3[], predicted: Float32Array, labels: JointLabels, tolerance: number, notes: string[]): Point3[] {
  let used = 0;
  const out = points.map((p, i) => {
    const bone = FIT_JOINTS[i]!.bone;
    const j = bone ? labels.indexOf(bone) : -1;
    if (j < 0) return p;
    const q: Point3 = [predicted[3 * j]!, predicted[3 * j + 1]!, predicted[3 * j + 2]!];
    if (dist(p, q) > tolerance) return p;
    used++;
    return lerp(p, q, 0.5);
  });
  notes.push(`${used} of ${FIT_BODY_NAMES.length} fitted joints agree with the predicted skeleton`);
  return out;
}

// ------------------------------------------------------------------ helpers

/** The point at fraction t of a polyline's length. */
function pointAlong(line: Point3[], t: number): Point3 {
  const lengths = line.slice(1).map((p, i) => dist(p, line[i]!));
  let left = t * lengths.reduce((s, l) => s + l, 0);
  for (let i = 0; i < lengths.length; i++) {
    if (left <= lengths[i]! || i === lengths.length - 1) return lerp(line[i]!, line[i + 1]!, Math.min(1, left / Math.max(lengths[i]!, 1e-12)));
    left -= lengths[i]!;
  }
  return line[0]!;
}
