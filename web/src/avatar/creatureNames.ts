/**
 * Descriptive joint names from the skeleton's shape, for characters that are not humanoid
 * (animals, monsters, fish), and for the joints a humanoid's labels leave out.
 *
 * Creatures (avatar frame: Y up, facing +Z, left at +X):
 *  1. The body axis is the longest path between two central leaves (x near the middle of the
 *     joints' width) off the ground, or the longest path of all when there are not two such.
 *     Its head end is the front (+z) end, or the upper one when the axis stands upright.
 *  2. Every branch off the axis is a limb: a leg when it reaches the ground, a wing when it
 *     reaches far out sideways, an arm when less far, a fin when it stays central; L/R by side.
 *     Legs are told apart by where they attach along the axis: front / mid / back.
 *  3. The axis: the joints from the rearmost to the frontmost limb are spine_1..n (rear to front),
 *     behind them tail_1..n (outwards), in front neck_1..n and head (the last joint before the
 *     tip); tips are head_end. A limb's joints count outwards from the body: leg_front_L_1, ...;
 *     a side branch inside a limb (toes, fingers) is <limb>_<joint>_<letter><n>.
 */
import { distance, jointBounds, neighbourLists, position, treeLeaves, treePath } from '../base/skeletonTopology.ts';
import type { Skeleton } from '../base/types.ts';
import { extraChainKind } from './extraChainNames.ts';
import type { JointLabels } from './humanoidLabels.ts';

export function creatureNames(s: Skeleton, ends: Uint8Array): string[] {
  const n = s.parents.length;
  const names = new Array<string>(n).fill('');
  if (n === 0) return names;
  const [min, max] = jointBounds(s);
  const extent = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2], 1e-9);
  const cx = (min[0] + max[0]) / 2;
  const p = (j: number) => position(s, j);
  const leaves = treeLeaves(s.parents);
  // Central: within the middle of the joints' width (legs and wings sit well off it).
  const width = max[0] - min[0];
  const central = leaves.filter((j) => Math.abs(p(j)[0] - cx) <= 0.15 * width + 1e-6 * extent);
  // Feet are no end of the body (a bird's legs hang near its middle); a creature lying flat has
  // nothing off the ground, and then every central leaf counts.
  const height = max[1] - min[1];
  const raised = central.filter((j) => p(j)[1] - min[1] > 0.1 * height);

  // 1. The axis, ordered tail -> head.
  let axis = longestPath(s, raised.length >= 2 ? raised : central.length >= 2 ? central : leaves);
  const [a, b] = [p(axis[0]!), p(axis[axis.length - 1]!)];
  const upright = Math.abs(b[1] - a[1]) > Math.abs(b[2] - a[2]);
  if (upright ? b[1] < a[1] : b[2] < a[2]) axis = axis.reverse();
  const onAxis = new Map(axis.map((j, i) => [j, i]));

  // 2. Limbs: each neighbour of an axis joint that is off the axis starts one.
  const neighbours = neighbourLists(s.parents);
  interface Limb { at: number; start: number; joints: number[]; side: '' | 'L' | 'R'; kind: string }
  const limbs: Limb[] = [];
  axis.forEach((j, i) => {
    for (const start of neighbours[j]!) {
      if (onAxis.has(start)) continue;
      const joints = branch(neighbours, j, start);
      const meanX = joints.reduce((sum, k) => sum + p(k)[0], 0) / joints.length - cx;
      const side = Math.abs(meanX) <= 0.02 * extent ? '' : meanX > 0 ? 'L' : 'R';
      const lowest = Math.min(...joints.map((k) => p(k)[1]));
      const reach = Math.max(...joints.map((k) => Math.abs(p(k)[0] - p(j)[0])));
      const kind = lowest - min[1] < 0.1 * (max[1] - min[1]) ? 'leg' : side === '' ? 'fin' : reach > 0.25 * extent ? 'wing' : 'arm';
      limbs.push({ at: i, start, joints, side, kind });
    }
  });

  // Legs: front / mid / back by attachment along the axis (per kind and side, front first).
  const groups = new Map<string, Limb[]>();
  for (const limb of limbs) {
    const key = `${limb.kind}|${limb.side}`;
    groups.set(key, [...(groups.get(key) ?? []), limb]);
  }
  for (const group of groups.values()) {
    group.sort((x, y) => y.at - x.at);
    const place = group.length === 2 ? ['front', 'back'] : group.length === 3 ? ['front', 'mid', 'back'] : null;
    group.forEach((limb, g) => {
      const where = group.length === 1 ? '' : `_${place ? place[g] : g + 1}`;
      nameLimb(limb.joints, `${limb.kind}${where}${limb.side ? `_${limb.side}` : ''}`, limb.start, neighbours, names, s);
    });
  }

  // 3. The axis.
  const attached = limbs.map((l) => l.at);
  const rear = attached.length ? Math.min(...attached) : 0;
  let front = attached.length ? Math.max(...attached) : axis.length - 1;
  const tipStart = axis.findIndex((j, i) => i > front && ends[j]);
  const headEnd = tipStart >= 0 ? tipStart - 1 : axis.length - 1;
  if (!attached.length) front = Math.max(0, headEnd - 1);
  for (let i = rear; i <= Math.min(front, headEnd); i++) names[axis[i]!] = `spine_${i - rear + 1}`;
  for (let i = rear - 1; i >= 0; i--) names[axis[i]!] = `tail_${rear - i}`;
  if (headEnd > front) {
    names[axis[headEnd]!] = 'head';
    for (let i = front + 1; i < headEnd; i++) names[axis[i]!] = `neck_${i - front}`;
  }
  for (let i = headEnd + 1; i < axis.length; i++) names[axis[i]!] = i === headEnd + 1 ? 'head_end' : `head_end_${i - headEnd}`;
  return unique(names);
}

/**
 * Names for the joints labels leave out (tips, twist and helper bones): after the nearest labelled
 * joint above, "<bone>_end" for a tip, "<bone>_<n>" otherwise; an extra chain's joint keeps its
 * name ("Tail1", extraChainNames.ts). Labelled joints get their label.
 */
export function humanoidNames(s: Skeleton, labels: JointLabels, ends: Uint8Array): string[] {
  const names: string[] = labels.map((l) => l ?? '');
  const count = new Map<string, number>();
  const depthOrder = [...s.parents.keys()].sort((x, y) => depth(s, x) - depth(s, y));
  for (const j of depthOrder) {
    if (labels[j]) continue;
    if (extraChainKind(s.names[j] ?? '')) {
      names[j] = s.names[j]!.replace(/^mixamorig:/, '');
      continue;
    }
    let above = '';
    for (let a = s.parents[j]!; a >= 0 && !above; a = s.parents[a]!) above = labels[a] ?? '';
    const base = above || 'root';
    if (ends[j]) names[j] = `${base}_end`;
    else {
      const c = (count.get(base) ?? 0) + 1;
      count.set(base, c);
      names[j] = `${base}_${c}`;
    }
  }
  return unique(names);
}

function depth(s: Skeleton, j: number): number {
  let d = 0;
  for (let k = s.parents[j]!; k >= 0; k = s.parents[k]!) d++;
  return d;
}

/** The longest path (by bone length) between two of `among`, as joints from one end to the other. */
function longestPath(s: Skeleton, among: number[]): number[] {
  if (among.length < 2) return [s.root];
  // Tree distances from one candidate, then from the farthest one (exact for leaves of a tree).
  const farthest = (from: number) => {
    const d = lengthsFrom(s, from);
    return among.reduce((best, j) => (d[j]! > d[best]! ? j : best), among[0]!);
  };
  const one = farthest(among[0]!);
  const other = farthest(one);
  return treePath(s.parents, one, other === one ? among.find((j) => j !== one)! : other);
}

function lengthsFrom(s: Skeleton, from: number): number[] {
  const neighbours = neighbourLists(s.parents);
  const d = new Array<number>(s.parents.length).fill(Infinity);
  d[from] = 0;
  const stack = [from];
  while (stack.length) {
    const j = stack.pop()!;
    for (const k of neighbours[j]!) {
      if (d[k] !== Infinity) continue;
      d[k] = d[j]! + distance(position(s, j), position(s, k));
      stack.push(k);
    }
  }
  return d;
}

/** The joints reached from `start` without passing `from`. */
function branch(neighbours: number[][], from: number, start: number): number[] {
  const out: number[] = [];
  const stack: [number, number][] = [[start, from]];
  while (stack.length) {
    const [j, prev] = stack.pop()!;
    out.push(j);
    for (const k of neighbours[j]!) if (k !== prev) stack.push([k, j]);
  }
  return out;
}

/** Main chain (to the farthest joint) numbered outwards; side branches lettered. */
function nameLimb(joints: number[], base: string, start: number, neighbours: number[][], names: string[], s: Skeleton): void {
  const inLimb = new Set(joints);
  const far = joints.reduce((best, j) => (distance(position(s, j), position(s, start)) > distance(position(s, best), position(s, start)) ? j : best), start);
  const main = treePath(s.parents, start, far);
  main.forEach((j, i) => (names[j] = `${base}_${i + 1}`));
  const onMain = new Set(main);
  main.forEach((j, i) => {
    let letter = 0;
    for (const k of neighbours[j]!) {
      if (onMain.has(k) || !inLimb.has(k)) continue;
      const tag = String.fromCharCode(97 + (letter++ % 26));
      const sub = branch(neighbours, j, k);
      // branch() lists a joint after the one it hangs from: depth counts from 1 at the branch's start.
      const inSub = new Set(sub);
      const order = new Map<number, number>([[k, 1]]);
      for (const x of sub) for (const y of neighbours[x]!) if (inSub.has(y) && !order.has(y)) order.set(y, order.get(x)! + 1);
      for (const x of sub) names[x] = `${base}_${i + 1}_${tag}${order.get(x)}`;
    }
  });
}

function unique(names: string[]): string[] {
  const used = new Set<string>();
  return names.map((base, j) => {
    let name = base || `joint_${j}`;
    for (let n = 2; used.has(name); n++) name = `${base}_${n}`;
    used.add(name);
    return name;
  });
}
