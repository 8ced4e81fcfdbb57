/**
 * One tree of deforming joints, rooted in the body: what production game rigs need before their
 * skeleton can be labelled or retargeted. Three repairs, in the avatar frame (Y up):
 *  1. Joints whose whole subtree carries no weight are removed (IK targets, pole targets, helper
 *     bones), except a bone tip: an unweighted leaf below a weighted joint, which shows where the
 *     bone above it ends.
 *  2. A root on the ground with feet hanging from it (the IK layout of many game rigs: the feet
 *     follow the root, not the legs) has each foot re-attached to the nearest leg joint above it,
 *     so a rotated knee carries its foot.
 *  3. An unweighted root with a single child is removed (the child becomes the root), repeatedly.
 *  4. On request (`twinTrunk`, tried when a skeleton does not read as a humanoid without it): twin
 *     joints near the symmetry plane (across x, through their parent), mirror images hanging from one
 *     joint, of which one carries the body on upwards, are merged into one joint on the plane.
 *     RigNet's symmetric clustering can split a wide torso's spine into two mirrored chains a few
 *     centimetres apart (the built-in sample does), with the legs on one and the head on the other:
 *     no biped can be read from that. Upper legs (going down) are never merged; clavicles going up
 *     to the shoulders may be, which costs the clavicles, not the arms.
 * RigNet's own rigs pass through steps 1-3 unchanged: every joint but the tips carries weight.
 */
import { deleteJoint, mergeSkeletonJoints, setParent } from '../base/skeletonEdits.ts';
import { childLists, distance, jointBounds, position, subtree, weightedFlags, type Point3 } from '../base/skeletonTopology.ts';
import type { RigResult, Skeleton } from '../base/types.ts';
import { mergeJoints, removeJoints, reparentJoint } from './rigEdits.ts';

/** Below this fraction of the joints' height above their lowest, a joint stands on the ground. */
const GROUND = 0.1;
/** A subtree entirely this low is a foot (or toe) hung from a ground root. */
const FOOT_HEIGHT = 0.2;
/** Twin trunk joints: at most this far either side of the plane, mirrored to within TWIN_MATCH,
 * below TWIN_TOP (ears and antennae above a head stay apart); fractions of the joints' height. */
const TWIN_HALF_WIDTH = 0.1;
const TWIN_MATCH = 0.02;
const TWIN_TOP = 0.85;

/** One repair; joint indices are those of the skeleton as the steps before it left it. */
export type CleanupStep = { remove: number } | { child: number; parent: number } | { merge: number; into: number; at: Point3 };

export interface CleanupOptions {
  /** Merge twin trunk joints (step 4). */
  twinTrunk?: boolean;
}

/** The skeleton and which joints carry weight, as the planning sees them. */
interface Planning {
  skeleton: Skeleton;
  weighted: Uint8Array;
  steps: CleanupStep[];
  notes: string[];
}

/**
 * The repairs for a skeleton whose weighted joints are flagged, and the skeleton after them. The
 * plan needs no weights, so trying many orientations (restPose.ts) stays cheap on big meshes.
 */
export function planCleanup(skeleton: Skeleton, weighted: Uint8Array, options: CleanupOptions = {}): Planning {
  const plan: Planning = { skeleton, weighted, steps: [], notes: [] };
  removeDeadSubtrees(plan);
  reattachGroundFeet(plan);
  if (options.twinTrunk) mergeTwinTrunk(plan);
  for (;;) {
    const s = plan.skeleton;
    const kids = childLists(s.parents)[s.root]!;
    if (plan.weighted[s.root] || kids.length !== 1) break;
    plan.notes.push(`removed the unweighted root ${s.names[s.root]}`);
    remove(plan, s.root);
  }
  return plan;
}

/** The rig with the repairs applied, weights carried along (removed joints hand theirs on). */
export function cleanRig(rig: RigResult, notes: string[] = [], options: CleanupOptions = {}): RigResult {
  const plan = planCleanup(rig.skeleton, weightedFlags(rig.influences, rig.skeleton.parents.length), options);
  notes.push(...plan.notes);
  let out = rig;
  let removals: number[] = [];
  const flush = () => {
    if (removals.length) out = removeJoints(out, removals);
    removals = [];
  };
  for (const step of plan.steps) {
    if ('remove' in step) removals.push(step.remove);
    else if ('merge' in step) {
      flush();
      out = mergeJoints(out, step.into, step.merge, step.at);
    } else {
      flush();
      out = reparentJoint(out, step.child, step.parent);
    }
  }
  flush();
  return out;
}

function remove(plan: Planning, j: number): void {
  const s = plan.skeleton;
  const heir = s.parents[j]! >= 0 ? s.parents[j]! : childLists(s.parents)[j]![0]!;
  handOnWeighted(plan, j, heir);
  plan.skeleton = deleteJoint(s, j);
  plan.steps.push({ remove: j });
}

/** Joint `from` is going: `to` carries its weight from now on, and from's flag leaves the list. */
function handOnWeighted(plan: Planning, from: number, to: number): void {
  const weighted = Uint8Array.from(plan.weighted);
  weighted[to] = weighted[to]! | weighted[from]!;
  plan.weighted = Uint8Array.from([...weighted].filter((_, k) => k !== from));
}

function removeDeadSubtrees(plan: Planning): void {
  const s = plan.skeleton;
  const n = s.parents.length;
  const weighted = plan.weighted;
  const children = childLists(s.parents);
  const live = new Uint8Array(n);
  for (let j = 0; j < n; j++) if (subtree(children, j).some((k) => weighted[k])) live[j] = 1;
  const dead = [...live.keys()].filter((j) => {
    if (live[j]) return false;
    const p = s.parents[j]!;
    const tip = children[j]!.length === 0 && p >= 0 && weighted[p];
    return !tip;
  });
  if (dead.length === 0) return;
  plan.notes.push(`removed ${dead.length} joints that move no vertex (${dead.slice(0, 4).map((j) => s.names[j]).join(', ')}${dead.length > 4 ? ', ...' : ''})`);
  // Highest index first, so the indices still to remove stay valid.
  for (const j of dead.sort((a, b) => b - a)) remove(plan, j);
}

function reattachGroundFeet(plan: Planning): void {
  const s = plan.skeleton;
  const [min, max] = jointBounds(s);
  const height = max[1] - min[1];
  if (!(height > 0)) return;
  const low = (j: number) => position(s, j)[1] - min[1] < FOOT_HEIGHT * height;
  const root = s.root;
  if (position(s, root)[1] - min[1] > GROUND * height) return;
  const children = childLists(s.parents);
  const feet = children[root]!.filter((c) => subtree(children, c).every(low));
  const body = children[root]!.filter((c) => !feet.includes(c));
  if (feet.length === 0 || body.length === 0) return;
  const weighted = plan.weighted;
  const candidates = body.flatMap((c) => subtree(children, c));
  const moved: string[] = [];
  for (const foot of feet) {
    if (!subtree(children, foot).some((k) => weighted[k])) continue;
    const at = position(s, foot);
    let best = -1;
    let bestDistance = Infinity;
    for (const k of candidates) {
      const p = position(s, k);
      const d = distance(p, at);
      if (p[1] > at[1] - 1e-6 * height && d < bestDistance) [best, bestDistance] = [k, d];
    }
    if (best < 0 || bestDistance > 0.5 * height) continue;
    // A bone tip (unweighted leaf) marks where the leg ends; the foot hangs from the leg joint itself.
    if (!weighted[best] && children[best]!.length === 0) best = s.parents[best]!;
    plan.skeleton = setParent(plan.skeleton, foot, best);
    plan.steps.push({ child: foot, parent: best });
    moved.push(`${s.names[foot]} -> ${s.names[best]}`);
  }
  if (moved.length) plan.notes.push(`re-attached feet hung from the ground root ${s.names[root]} to the legs (${moved.join(', ')})`);
}

function mergeTwinTrunk(plan: Planning): void {
  const [min, max] = jointBounds(plan.skeleton);
  const height = max[1] - min[1];
  if (!(height > 0)) return;
  const merged: string[] = [];
  // Top-down, one pair at a time: a merged joint's children may hold the next pair up the spine.
  for (let found = true; found; ) {
    found = false;
    const s = plan.skeleton;
    const p = (j: number) => position(s, j);
    const children = childLists(s.parents);
    const order = [s.root];
    for (let i = 0; i < order.length; i++) order.push(...children[order[i]!]!);
    // A child that carries the body on upwards (to the neck or the shoulders); upper legs go down.
    const carriesTrunk = (j: number) => children[j]!.some((c) => p(c)[1] > p(j)[1] + TWIN_MATCH * height);
    search: for (const parent of order) {
      const kids = children[parent]!;
      const plane = p(parent)[0]; // through the twins' parent: the input need not be centred on x = 0
      for (const a of kids) {
        const pa = p(a);
        if (pa[0] <= plane || pa[0] - plane > TWIN_HALF_WIDTH * height || pa[1] - min[1] > TWIN_TOP * height) continue;
        for (const b of kids) {
          const pb = p(b);
          if (b === a || Math.abs(pa[0] + pb[0] - 2 * plane) > TWIN_MATCH * height || Math.abs(pa[1] - pb[1]) > TWIN_MATCH * height ||
            Math.abs(pa[2] - pb[2]) > TWIN_MATCH * height) continue;
          if (!carriesTrunk(a) && !carriesTrunk(b)) continue;
          const at: Point3 = [(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2];
          merged.push(`${s.names[a]} + ${s.names[b]}`);
          handOnWeighted(plan, b, a);
          plan.skeleton = mergeSkeletonJoints(s, a, b, at);
          plan.steps.push({ merge: b, into: a, at });
          found = true;
          break search;
        }
      }
    }
  }
  if (merged.length) plan.notes.push(`merged ${merged.length} pair${merged.length === 1 ? '' : 's'} of twin spine joints onto the symmetry plane (${merged.join(', ')})`);
}

