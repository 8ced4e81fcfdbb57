/**
 * detectHumanoid: a skeleton (avatar frame: Y up, facing +Z, left at +X) -> its VRM humanoid labels,
 * or null when it is not a biped with arms. Geometry and topology only, so it works on RigNet's
 * unnamed joints, on game rigs and on BVH skeletons alike.
 *
 * Stages:
 *  1. Extremities: the two lowest leaves on either side (feet), the highest central leaf (head),
 *     the leaves reaching furthest out on either side above the legs (hands).
 *  2. Body frame from tree meeting points (the tree is taken undirected, so the root may be
 *     anywhere): hips = where the feet and the head meet, the arm branch points = where each hand
 *     joins the trunk; the higher of them is the chest joint C the arms hang from (unless it lies
 *     off the symmetry plane, a predicted head chain leaving from one shoulder: then the other).
 *  3. Checks that make it a biped: an upright trunk, hips between feet and head, arms branching
 *     from the trunk above the hips, hands out to the sides rather than forward, two feet side by
 *     side (not four, not one behind the other). Each failed check is a reason for the user.
 *  4. Chains labelled by position along them (a small assignment of labels to joints in order,
 *     against human proportions): legs, spine, neck and head, arms, fingers. A required bone with
 *     no joint becomes an Insertion: a joint to add on the segment between two labelled ones.
 */
import { jointBounds, meetingJoint, neighbourLists, position, treeLeaves, treePath, type Point3 } from '../base/skeletonTopology.ts';
import type { Skeleton } from '../base/types.ts';
import type { HumanBoneName, JointLabels } from './humanoidLabels.ts';

/** A joint to add: on the straight segment from joint `from` (towards the hips) to joint `to`, at fraction t. */
export interface Insertion {
  bone: HumanBoneName;
  from: number;
  to: number;
  t: number;
}

/** A joint to hang from another (its bone's weights going along): a head chain off a shoulder. */
export interface Reattachment {
  child: number;
  parent: number;
}

export interface HumanoidDetection {
  labels: JointLabels;
  /** Applied first (after rooting at the hips), then the insertions. */
  reattachments: Reattachment[];
  insertions: Insertion[];
}

/** The body frame: extremities and the joints where the body's parts meet. */
export interface HumanoidFrame {
  hips: number;
  chest: number;
  head: number;
  feet: [left: number, right: number];
  hands: [left: number, right: number];
  /** Where each arm leaves the trunk (equal to chest for a symmetric rig). */
  armRoots: [left: number, right: number];
}

// Fractions of the joints' height (H) that place the extremities.
const FOOT_BAND = 0.15;
const HEAD_BAND = 0.7;
const CENTRAL = 0.15;
const HAND_REACH = 0.1;
/** Least sideways reach of an arm (shoulder to hand) per unit of forward reach: arms held 60
 * degrees forward of the sides still pass. */
const ARM_SIDEWAYS = 0.55;
/** A trunk joint on the symmetry plane is at most this far from the hips' x (fraction of the height). */
const ON_PLANE = 0.05;
/** Farthest a low leaf may stand from its side's foot (toe and heel tips of one foot). */
const FOOT_SPREAD = 0.25;
/** Most the feet may be apart front to back (a walking pose), as a fraction of the height. */
const STRIDE = 0.4;
/** A wrist lies at least this far along the arm, trunk to fingertip (a human's: about 0.75). */
const WRIST_REACH = 0.6;
/** Cost of a required label with no joint, and of skipping an optional one (assignChain). */
const MISSING = 0.3;
const SKIPPED = 0.08;

/** Finds the body frame, or null. Mirror-blind: "left" is only the +x side here. */
export function findHumanoidFrame(s: Skeleton): HumanoidFrame | null {
  const found = humanoidFrameOrReason(s);
  return typeof found === 'string' ? null : found;
}

/** The body frame, or why the skeleton is not a biped with arms (for the user: "no foot on the right"). */
export function humanoidFrameOrReason(s: Skeleton): HumanoidFrame | string {
  const n = s.parents.length;
  if (n < 8) return `${n} joints are too few for a biped with arms`;
  const [min, max] = jointBounds(s);
  const height = max[1] - min[1];
  if (!(height > 0)) return 'the joints are all at one height';
  const cx = (min[0] + max[0]) / 2;
  const leaves = treeLeaves(s.parents);
  const depth = depths(s);
  const p = (j: number) => position(s, j);

  // Feet: per side the lowest low leaf; near-ties go to the deeper one (a toe tip, not an ankle tip).
  const foot = (sign: number) => {
    const low = leaves.filter((j) => p(j)[1] - min[1] < FOOT_BAND * height && sign * (p(j)[0] - cx) > 0.02 * height);
    if (!low.length) return -1;
    const lowest = Math.min(...low.map((j) => p(j)[1]));
    return low.filter((j) => p(j)[1] - lowest < 0.03 * height).sort((a, b) => depth[b]! - depth[a]!)[0]!;
  };
  const footL = foot(1);
  const footR = foot(-1);
  // Two feet, not four: every low leaf on a side stands near that side's foot (toe and heel tips
  // do); a quadruped's front and hind feet are far apart.
  for (const [sign, f] of [[1, footL], [-1, footR]] as const) {
    if (f < 0) continue;
    const far = leaves.some((j) => p(j)[1] - min[1] < FOOT_BAND * height && sign * (p(j)[0] - cx) > 0.02 * height &&
      Math.hypot(p(j)[0] - p(f)[0], p(j)[2] - p(f)[2]) > FOOT_SPREAD * height);
    if (far) return 'more than two feet on the ground (a quadruped?)';
  }
  const heads = leaves.filter((j) => p(j)[1] - min[1] > HEAD_BAND * height && Math.abs(p(j)[0] - cx) < CENTRAL * height);
  if (footL < 0 || footR < 0) return `no foot on the ${footL < 0 ? (footR < 0 ? 'left or the right' : 'left') : 'right'} (a low leaf joint off the middle)`;
  if (!heads.length) return 'no head (a high leaf joint near the middle)';
  const head = heads.sort((a, b) => p(b)[1] - p(a)[1])[0]!;
  const hand = (sign: number) => {
    const out = leaves.filter((j) => j !== head && j !== footL && j !== footR && p(j)[1] - min[1] > 0.25 * height && sign * (p(j)[0] - cx) > HAND_REACH * height);
    return out.length ? out.sort((a, b) => sign * (p(b)[0] - p(a)[0]))[0]! : -1;
  };
  const handL = hand(1);
  const handR = hand(-1);
  if (handL < 0 || handR < 0) return `no hand on the ${handL < 0 ? (handR < 0 ? 'left or the right' : 'left') : 'right'} (a leaf joint reaching out to the side)`;

  const hips = meetingJoint(s.parents, footL, footR, head);
  const trunk = treePath(s.parents, hips, head);
  const armL = meetingJoint(s.parents, handL, head, hips);
  const armR = meetingJoint(s.parents, handR, head, hips);
  const at = (j: number) => trunk.indexOf(j);
  if (at(armL) <= 0 || at(armR) <= 0 || at(armL) === trunk.length - 1 || at(armR) === trunk.length - 1) {
    return 'the arms do not join the trunk between the hips and the head';
  }
  let chest = at(armL) >= at(armR) ? armL : armR;
  let armRoots: [number, number] = [armL, armR];
  // A predicted head chain may leave from one shoulder: the higher arm root is then off the plane.
  // The chest is the other root when that one is on it, and both arms start there (symmetric labels).
  const other = chest === armL ? armR : armL;
  const offPlane = (j: number) => Math.abs(p(j)[0] - p(hips)[0]) > ON_PLANE * height;
  if (offPlane(chest) && !offPlane(other)) [chest, armRoots] = [other, [other, other]];

  // An upright trunk, hips between feet and head, feet well below the hips.
  const up = sub(p(head), p(hips));
  if (!(up[1] > 0.6 * Math.hypot(...up))) return 'the trunk (hips to head) does not stand upright';
  const hipsHeight = (p(hips)[1] - min[1]) / height;
  if (hipsHeight < 0.2 || hipsHeight > 0.75) return `the legs meet ${hipsHeight < 0.2 ? 'too low' : 'too high'} (at ${Math.round(100 * hipsHeight)}% of the height)`;
  if (p(chest)[1] <= p(hips)[1]) return 'the arms branch off below the hips';
  for (const f of [footL, footR]) if (p(hips)[1] - p(f)[1] < 0.25 * height) return 'a foot is not well below the hips';
  // Side by side, not one behind the other: a stride is well under half the height; the front and
  // hind feet of a quadruped turned a quarter are not.
  if (Math.abs(p(footL)[2] - p(footR)[2]) > STRIDE * height) return 'the feet are one behind the other, not side by side';
  // Arms reach out to the sides more than forward: the front legs of a quadruped reared up (read
  // with another axis up) point ahead.
  for (const [hand, root] of [[handL, armL], [handR, armR]] as const) {
    const d = sub(p(hand), p(root));
    if (Math.abs(d[0]) < ARM_SIDEWAYS * Math.abs(d[2])) return 'the arms point forward, not out to the sides (a quadruped reared up?)';
  }
  // The feet's paths must not cross the arms' and vice versa (the meeting points guarantee the rest).
  const legL = new Set(treePath(s.parents, hips, footL));
  if (legL.has(footR) || legL.has(handL) || legL.has(handR)) return 'a leg runs through the other leg or an arm';
  return { hips, chest, head, feet: [footL, footR], hands: [handL, handR], armRoots };
}

/** Labels (and joints to insert) for a biped with arms; `ends` flags bone tips (endFlags), left unlabelled. */
export function detectHumanoid(s: Skeleton, ends: Uint8Array): HumanoidDetection | null {
  const frame = findHumanoidFrame(s);
  if (!frame) return null;
  const labels: JointLabels = new Array(s.parents.length).fill(null);
  const insertions: Insertion[] = [];
  const reattachments: Reattachment[] = [];
  const label = (j: number, bone: HumanBoneName) => (labels[j] = bone);
  const neighbours = neighbourLists(s.parents);
  const trimEnds = (path: number[], keep: number) => {
    const out = [...path];
    while (out.length > keep && ends[out[out.length - 1]!]) out.pop();
    return out;
  };

  label(frame.hips, 'hips');
  (['left', 'right'] as const).forEach((side, i) => labelLeg(s, frame.hips, trimEnds(treePath(s.parents, frame.hips, frame.feet[i]), 3), side, label, insertions));
  labelTrunk(s, frame, trimEnds(treePath(s.parents, frame.chest, frame.head), 2), label, insertions, reattachments);
  (['left', 'right'] as const).forEach((side, i) => {
    const path = treePath(s.parents, frame.armRoots[i], frame.hands[i]);
    labelArm(s, path, trimEnds(path, 3), side, neighbours, ends, label, insertions);
  });
  return { labels, reattachments, insertions };
}

// ------------------------------------------------------------------ chains

type Label = (j: number, bone: HumanBoneName) => void;

function labelLeg(s: Skeleton, hips: number, path: number[], side: 'left' | 'right', label: Label, insertions: Insertion[]): void {
  // path: hips ... foot tip, ends trimmed. The foot (ankle) is the first joint near the chain's floor.
  const p = (j: number) => position(s, j);
  const chain = path.slice(1);
  const floor = Math.min(...chain.map((j) => p(j)[1]));
  const top = p(hips)[1];
  let f = chain.findIndex((j) => (p(j)[1] - floor) / Math.max(top - floor, 1e-9) < 0.15);
  if (f < 0) f = chain.length - 1;
  const foot = chain[f]!;
  label(foot, `${side}Foot`);
  const toe = chain[f + 1];
  if (toe !== undefined) {
    const d = sub(p(toe), p(foot));
    if (Math.hypot(d[0], d[2]) > Math.abs(d[1])) label(toe, `${side}Toes`);
  }
  const before = chain.slice(0, f);
  const coords = before.map((j) => along(p(j), p(hips), p(foot)));
  const picked = assignChain(coords, [0.08, 0.5], [false, false]);
  placeChain(before, coords, picked, [`${side}UpperLeg`, `${side}LowerLeg`], [0.08, 0.5], hips, foot, label, insertions);
}

function labelTrunk(s: Skeleton, frame: HumanoidFrame, headPath: number[], label: Label, insertions: Insertion[], reattachments: Reattachment[]): void {
  const p = (j: number) => position(s, j);
  const { hips, chest } = frame;
  const between = treePath(s.parents, hips, chest).slice(1, -1).filter((j) => along(p(j), p(hips), p(chest)) > 0.05);
  if (between.length === 0) {
    label(chest, 'chest');
    insertions.push({ bone: 'spine', from: hips, to: chest, t: 0.5 });
  } else if (between.length === 1) {
    label(between[0]!, 'spine');
    label(chest, 'chest');
  } else {
    label(between[0]!, 'spine');
    label(between[between.length - 1]!, 'chest');
    label(chest, 'upperChest');
  }
  // headPath: chest ... head tip, ends trimmed (one kept when nothing else is left).
  // Joints off the plane on the way up (a shoulder the head chain leaves from) belong to an arm.
  const [lo, hi] = jointBounds(s);
  const central = headPath.slice(1).filter((j) => Math.abs(p(j)[0] - p(hips)[0]) <= ON_PLANE * (hi[1] - lo[1]));
  const up = central.length ? central : headPath.slice(1);
  // Skipped joints: the head chain hangs from an arm; it is hung from the chest instead.
  if (central.length && central[0] !== headPath[1]) reattachments.push({ child: central[0]!, parent: chest });
  if (up.length >= 2) {
    label(up[0]!, 'neck');
    label(up[up.length - 1]!, 'head');
  } else {
    label(up[0]!, 'head');
    insertions.push({ bone: 'neck', from: chest, to: up[0]!, t: 0.5 });
  }
}

function labelArm(
  s: Skeleton, path: number[], trimmed: number[], side: 'left' | 'right', neighbours: number[][], ends: Uint8Array,
  label: Label, insertions: Insertion[],
): void {
  // path: arm root (on the trunk) ... fingertip. The hand is the first joint where fingers branch
  // at least WRIST_REACH of the way out (a predicted arm can sprout side joints near the elbow),
  // else the last joint before the tips.
  const p = (j: number) => position(s, j);
  const root = path[0]!;
  const tip = p(path[path.length - 1]!);
  let h = trimmed.findIndex((j, i) => i >= 2 && neighbours[j]!.length >= 3 && along(p(j), p(root), tip) >= WRIST_REACH);
  if (h < 0) h = trimmed.length - 1;
  const expected = [0.12, 0.3, 0.65];
  const fit = (hand: number) => {
    const before = trimmed.slice(1, hand);
    const coords = before.map((j) => along(p(j), p(root), p(trimmed[hand]!)));
    return { before, coords, picked: assignChain(coords, expected, [true, false, false]) };
  };
  let { before, coords, picked } = fit(h);
  // A rig may branch the fingers past the wrist (a palm joint first): the wrist is where a forearm
  // as long as 0.85 upper arms ends, among the joints up to the branch.
  const [upper, lower] = [picked[1]!, picked[2]!];
  if (upper >= 0 && lower >= 0) {
    const u = p(before[upper]!);
    const l = p(before[lower]!);
    const wrist: Point3 = [l[0] + 0.85 * (l[0] - u[0]), l[1] + 0.85 * (l[1] - u[1]), l[2] + 0.85 * (l[2] - u[2])];
    const firstAfter = trimmed.indexOf(before[lower]!) + 1;
    let best = h;
    for (let i = firstAfter; i <= h; i++) if (dist(p(trimmed[i]!), wrist) < dist(p(trimmed[best]!), wrist)) best = i;
    if (best !== h) ({ before, coords, picked } = fit((h = best)));
  }
  const hand = trimmed[h]!;
  label(hand, `${side}Hand`);
  placeChain(before, coords, picked, [`${side}Shoulder`, `${side}UpperArm`, `${side}LowerArm`], expected, root, hand, label, insertions);
  labelFingers(s, hand, path[path.indexOf(hand) - 1]!, side, neighbours, ends, label);
}

/** Fingers: each chain leaving the hand; the thumb is the most forward (+z) when there are several. */
function labelFingers(s: Skeleton, hand: number, towardsArm: number, side: 'left' | 'right', neighbours: number[][], ends: Uint8Array, label: Label): void {
  const chains = neighbours[hand]!.filter((k) => k !== towardsArm).map((start) => {
    const chain = [start];
    // A finger is an unbranched run: a rig that hangs one finger off another stops it there.
    for (let prev = hand, at = start; ; ) {
      const next = neighbours[at]!.filter((k) => k !== prev);
      if (next.length !== 1) break;
      [prev, at] = [at, next[0]!];
      chain.push(at);
    }
    return chain.filter((j) => !ends[j]);
  }).filter((c) => c.length > 0);
  if (chains.length === 0 || (chains.length === 1 && chains[0]!.length < 2)) return;
  const z = (c: number[]) => position(s, c[0]!)[2];
  const sorted = [...chains].sort((a, b) => z(b) - z(a));
  const thumb = chains.length >= 2 ? sorted.shift()! : null;
  const names: Record<number, string[]> = { 1: ['Middle'], 2: ['Index', 'Little'], 3: ['Index', 'Middle', 'Little'], 4: ['Index', 'Middle', 'Ring', 'Little'] };
  const fingers = names[Math.min(sorted.length, 4)] ?? [];
  if (thumb) thumb.slice(0, 3).forEach((j, i) => label(j, `${side}Thumb${['Metacarpal', 'Proximal', 'Distal'][i]}` as HumanBoneName));
  sorted.slice(0, 4).forEach((chain, c) =>
    chain.slice(0, 3).forEach((j, i) => label(j, `${side}${fingers[c]}${['Proximal', 'Intermediate', 'Distal'][i]}` as HumanBoneName)));
}

/**
 * Assigns labels (in chain order, expected positions `expected` in [0, 1]) to joints at `coords`
 * (in chain order), minimising the summed distance; a joint may stay unlabelled (free), an
 * optional label may be skipped (SKIPPED), a required one may go without joint (MISSING, to be
 * inserted). Returns per label its joint's index in the chain or -1.
 */
export function assignChain(coords: number[], expected: number[], optional: boolean[]): number[] {
  const n = coords.length;
  const m = expected.length;
  const cost = Array.from({ length: n + 1 }, () => new Array<number>(m + 1).fill(Infinity));
  const move = Array.from({ length: n + 1 }, () => new Array<number>(m + 1).fill(0));
  cost[0]![0] = 0;
  for (let i = 0; i <= n; i++) {
    for (let l = 0; l <= m; l++) {
      const c = cost[i]![l]!;
      if (c === Infinity) continue;
      const relax = (a: number, b: number, value: number, kind: number) => {
        if (value < cost[a]![b]!) [cost[a]![b], move[a]![b]] = [value, kind];
      };
      if (i < n) relax(i + 1, l, c, 1); // joint i stays free
      if (i < n && l < m) relax(i + 1, l + 1, c + Math.abs(coords[i]! - expected[l]!), 2); // joint i gets label l
      if (l < m) relax(i, l + 1, c + (optional[l] ? SKIPPED : MISSING), 3); // label l gets no joint
    }
  }
  const picked = new Array<number>(m).fill(-1);
  for (let i = n, l = m; i > 0 || l > 0; ) {
    const kind = move[i]![l]!;
    if (kind === 1) i--;
    else if (kind === 2) picked[--l] = --i;
    else l--;
  }
  return picked;
}

/** Labels the picked joints; required labels without a joint become insertions between their neighbours. */
function placeChain(
  chain: number[], coords: number[], picked: number[], bones: HumanBoneName[], expected: number[], start: number, end: number,
  label: Label, insertions: Insertion[],
): void {
  picked.forEach((i, l) => {
    if (i >= 0) label(chain[i]!, bones[l]!);
  });
  picked.forEach((i, l) => {
    if (i >= 0 || bones[l]!.endsWith('Shoulder')) return;
    // Between the nearest labelled (or end) joints before and after it on the chain.
    let before = -1;
    for (let k = l - 1; k >= 0 && before < 0; k--) before = picked[k]!;
    let after = -1;
    for (let k = l + 1; k < picked.length && after < 0; k++) after = picked[k]!;
    const from = before >= 0 ? chain[before]! : start;
    const to = after >= 0 ? chain[after]! : end;
    const fFrom = before >= 0 ? coords[before]! : 0;
    const fTo = after >= 0 ? coords[after]! : 1;
    const t = Math.min(0.8, Math.max(0.2, (expected[l]! - fFrom) / Math.max(fTo - fFrom, 1e-9)));
    insertions.push({ bone: bones[l]!, from, to, t });
  });
}

// ------------------------------------------------------------------ helpers

function dist(a: Point3, b: Point3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

function sub(a: Point3, b: Point3): Point3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/** Position of x along a -> b: 0 at a, 1 at b (projection). */
function along(x: Point3, a: Point3, b: Point3): number {
  const d = sub(b, a);
  const len2 = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
  return len2 > 0 ? (sub(x, a)[0] * d[0] + sub(x, a)[1] * d[1] + sub(x, a)[2] * d[2]) / len2 : 0;
}

function depths(s: Skeleton): number[] {
  const out = new Array<number>(s.parents.length).fill(0);
  for (let j = 0; j < s.parents.length; j++) for (let k = s.parents[j]!; k >= 0; k = s.parents[k]!) out[j]!++;
  return out;
}
