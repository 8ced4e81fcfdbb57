/**
 * extraChains: the parts of a character the standard humanoid body does not have (a tail, ears,
 * hair strands, a skirt, wings, a cape), kept from the networks' predicted skeleton as extra
 * chains hung from the fitted body (fitHumanoid.ts), so they get weights of their own and move.
 *
 * A predicted joint is unexplained by the body when it lies far from every fitted bone, further
 * than the body is thick there (the largest empty sphere about the nearest bone point: its
 * distance to the nearest mesh vertex) and than an absolute margin (so a finger or toe joint a
 * little off the fitted one is not taken). Each connected group of unexplained joints that
 * reaches a leaf of the predicted tree (an extremity) and sticks out of the body (MIN_REACH)
 * becomes a chain: from an anchor half way
 * between its first joint and the predicted joint it hangs from (near the body's surface) out to
 * its farthest leaf, side branches chains of their own. Where the predicted skeleton has no joint
 * outside the body nothing is added: the chains are only ever the network's joints.
 *
 * The chain hangs from the fitted bone nearest the predicted joint it hangs from, read by region:
 * the neck and head -> Head (hair, ears), the hips, lower spine and thighs -> Hips (a tail, a
 * skirt), the chest and shoulders -> Spine2 (wings, a cape); anything else from that bone (Extra).
 * Its kind and names come from where it goes, in the fit's canonical frame (facing +z, left +x).
 */
import type { Point3 } from '../base/skeletonTopology.ts';
import type { Skeleton } from '../base/types.ts';
import { extraChainJointName, type ExtraChainKind, type ExtraChainTag } from './extraChainNames.ts';
import { turn } from './bodyFacing.ts';
import { type HumanoidFit } from './fitHumanoid.ts';
import { FIT_JOINTS } from './fitJoints.ts';
import { MIXAMO_PREFIX } from './mixamoNames.ts';
import { add, along, dist, lerp, scale } from '../base/point3.ts';

/** A predicted joint is unexplained beyond this many times the body's thickness at the nearest bone... */
const THICKNESS_RATIO = 1.5;
/** ...and beyond this fraction of the height from every fitted bone. */
const MIN_OFFSET = 0.05;
/** A chain sticks out: its farthest joint is at least this fraction of the height from every
 * fitted bone (a predicted hand or shoulder a little off the fitted one is not a chain). */
const MIN_REACH = 0.08;
/** A tail reaches back (behind the hips) at least this fraction of the height. */
const TAIL_REACH = 0.08;
/** A chain whose mean is this far (fraction of the height) off the middle is on one side. */
const SIDE_OFFSET = 0.03;

export interface ExtraChain {
  kind: ExtraChainKind;
  tag: ExtraChainTag;
  /** Joint names, body outwards, without Mixamo's prefix ("Tail1", ...). */
  names: string[];
  /** Joint positions, input frame. */
  points: Point3[];
  /** The joint of the fitted skeleton (extras included) the chain's first joint hangs from. */
  parent: number;
  /** The predicted joints the chain was made from (the anchor not counted). */
  predicted: number[];
}

const fitIndex = (name: string) => FIT_JOINTS.findIndex((j) => j.name === name);
const REGION: Record<string, string> = {
  Neck: 'Head', Head: 'Head', HeadTop_End: 'Head',
  Hips: 'Hips', Spine: 'Hips', LeftUpLeg: 'Hips', RightUpLeg: 'Hips',
  Spine1: 'Spine2', Spine2: 'Spine2', LeftShoulder: 'Spine2', RightShoulder: 'Spine2',
};

/** The predicted joints no fitted bone explains, as chains hung from the fit (input frame). */
export function findExtraChains(fit: HumanoidFit, positions: Float32Array, predicted: Skeleton): ExtraChain[] {
  const H = fit.height;
  const body = fit.skeleton;
  const at = (s: Skeleton, j: number): Point3 => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
  const bones = [...body.parents.keys()].filter((j) => body.parents[j]! >= 0).map((j) => ({ owner: body.parents[j]!, a: at(body, body.parents[j]!), b: at(body, j) }));
  const nearest = (x: Point3) => {
    let best = { owner: 0, q: at(body, 0), d: Infinity };
    for (const { owner, a, b } of bones) {
      const q = lerp(a, b, Math.min(1, Math.max(0, along(x, a, b))));
      const d = dist(x, q);
      if (d < best.d) best = { owner, q, d };
    }
    return best;
  };
  const thickness = (q: Point3) => {
    let r2 = Infinity;
    for (let v = 0; v < positions.length; v += 3) {
      const d2 = (positions[v]! - q[0]) ** 2 + (positions[v + 1]! - q[1]) ** 2 + (positions[v + 2]! - q[2]) ** 2;
      if (d2 < r2) r2 = d2;
    }
    return Math.sqrt(r2);
  };

  const n = predicted.parents.length;
  const children: number[][] = Array.from({ length: n }, () => []);
  predicted.parents.forEach((p, j) => { if (p >= 0) children[p]!.push(j); });
  const offset = Array.from({ length: n }, (_, j) => nearest(at(predicted, j)));
  const unexplained = offset.map(({ q, d }) => d > MIN_OFFSET * H && d > THICKNESS_RATIO * thickness(q));

  const canonical = (p: Point3): Point3 => Array.from(turn(p, fit.facing, 'in')) as Point3;
  const centreX = canonical(at(body, fitIndex('Hips')))[0];
  const chains: ExtraChain[] = [];
  const copies = new Map<string, number>();
  for (let root = 0; root < n; root++) {
    const hangsFrom = predicted.parents[root]!;
    if (!unexplained[root] || (hangsFrom >= 0 && unexplained[hangsFrom])) continue;
    const group = reachable(root, children, unexplained);
    if (!group.some((j) => children[j]!.length === 0)) continue; // ends inside the body: no extremity
    if (Math.max(...group.map((j) => offset[j]!.d)) < MIN_REACH * H) continue;
    const from = hangsFrom >= 0 ? at(predicted, hangsFrom) : at(predicted, root);
    const owner = FIT_JOINTS[nearest(from).owner]!.name;
    const parent = fitIndex(REGION[owner] ?? owner);
    const anchor = hangsFrom >= 0 ? lerp(from, at(predicted, root), 0.5) : null;
    // The main chain out to the farthest leaf, then each side branch off it (and off those).
    // A branch is of its main chain's kind (a strand of the same hair).
    const pending: { start: number; parent: number; anchor: Point3 | null; kind?: { kind: ExtraChainKind; tag: ExtraChainTag } }[] = [{ start: root, parent, anchor }];
    while (pending.length) {
      const { start, parent: hang, anchor: first, kind: inherited } = pending.shift()!;
      const path = farthestPath(start, children, unexplained, predicted);
      const points = [...(first ? [first] : []), ...path.map((j) => at(predicted, j))];
      const { kind, tag } = inherited ?? classify(hang, points.map(canonical), canonical(at(body, hang)), centreX, H);
      const key = kind + tag;
      const copy = copies.get(key) ?? 0;
      copies.set(key, copy + 1);
      const firstIndex = body.parents.length + chains.reduce((sum, c) => sum + c.points.length, 0);
      chains.push({ kind, tag, names: points.map((_, i) => extraChainJointName(kind, tag, copy, i + 1)), points, parent: hang, predicted: path });
      const onPath = new Set(path);
      path.forEach((j, i) => {
        for (const c of children[j]!) {
          if (!onPath.has(c) && unexplained[c]) pending.push({ start: c, parent: firstIndex + (first ? 1 : 0) + i, anchor: null, kind: { kind, tag } });
        }
      });
    }
  }
  return chains;
}

/** The fit with the chains appended (after FIT_JOINTS, in order), their joints unlabelled. */
export function withExtraChains(fit: HumanoidFit, chains: readonly ExtraChain[]): HumanoidFit {
  const s = fit.skeleton;
  const joints = [...s.joints];
  const parents = [...s.parents];
  const names = [...s.names];
  for (const chain of chains) {
    chain.points.forEach((p, i) => {
      parents.push(i === 0 ? chain.parent : parents.length - 1);
      joints.push(...p);
      names.push(MIXAMO_PREFIX + chain.names[i]!);
    });
  }
  return {
    ...fit,
    skeleton: { ...s, joints: new Float32Array(joints), parents: Int32Array.from(parents), names },
    labels: [...fit.labels, ...new Array<null>(parents.length - s.parents.length).fill(null)],
  };
}

/** The joints reached from `root` through unexplained joints. */
function reachable(root: number, children: number[][], unexplained: boolean[]): number[] {
  const out: number[] = [];
  const stack = [root];
  while (stack.length) {
    const j = stack.pop()!;
    out.push(j);
    for (const c of children[j]!) if (unexplained[c]) stack.push(c);
  }
  return out;
}

/** From `start` down to its farthest unexplained descendant (by bone length). */
function farthestPath(start: number, children: number[][], unexplained: boolean[], s: Skeleton): number[] {
  const p = (j: number): Point3 => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
  const walk = (j: number): { length: number; path: number[] } => {
    let best = { length: 0, path: [j] };
    for (const c of children[j]!) {
      if (!unexplained[c]) continue;
      const sub = walk(c);
      const length = sub.length + dist(p(j), p(c));
      if (length > best.length) best = { length, path: [j, ...sub.path] };
    }
    return best;
  };
  return walk(start).path;
}

/** A chain's kind and tag from the fitted joint it hangs from and where it goes (canonical frame). */
function classify(parent: number, points: Point3[], from: Point3, centreX: number, H: number): { kind: ExtraChainKind; tag: ExtraChainTag } {
  const tip = points[points.length - 1]!;
  const mean = scale(points.reduce((a, b) => add(a, b), [0, 0, 0] as Point3), 1 / points.length);
  const lateral = mean[0] - centreX;
  const side: ExtraChainTag = Math.abs(lateral) <= SIDE_OFFSET * H ? '' : lateral > 0 ? 'L' : 'R';
  const name = FIT_JOINTS[parent]?.name;
  if (name === 'Head') return { kind: tip[1] > from[1] && side !== '' ? 'Ear' : 'Hair', tag: side };
  if (name === 'Hips') {
    const back = from[2] - tip[2];
    const down = from[1] - tip[1];
    if (side === '' && back > TAIL_REACH * H && back > 0.5 * down) return { kind: 'Tail', tag: '' };
    const [dx, dz] = [points[0]![0] - centreX, points[0]![2] - from[2]];
    return { kind: 'Skirt', tag: Math.abs(dz) >= Math.abs(dx) ? (dz >= 0 ? '_F' : '_B') : dx > 0 ? '_L' : '_R' };
  }
  if (name === 'Spine2') {
    const out = Math.abs(tip[0] - centreX);
    return { kind: out > Math.abs(tip[2] - from[2]) && out > Math.abs(tip[1] - from[1]) && side !== '' ? 'Wing' : 'Cape', tag: side };
  }
  return { kind: 'Extra', tag: side };
}
