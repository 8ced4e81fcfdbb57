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
 * RigNet's own rigs pass through unchanged: every joint but the tips carries weight.
 */
import { deleteJoint, setParent } from '../app/skeletonEdits.ts';
import type { RigResult, Skeleton } from '../rig/types.ts';
import { removeJoints, reparentJoint } from './rigEdits.ts';
import { childLists, distance, jointBounds, position, subtree, weightedFlags } from './skeletonTopology.ts';

/** Below this fraction of the joints' height above their lowest, a joint stands on the ground. */
const GROUND = 0.1;
/** A subtree entirely this low is a foot (or toe) hung from a ground root. */
const FOOT_HEIGHT = 0.2;

/** One repair; joint indices are those of the skeleton as the steps before it left it. */
export type CleanupStep = { remove: number } | { child: number; parent: number };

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
export function planCleanup(skeleton: Skeleton, weighted: Uint8Array): Planning {
  const plan: Planning = { skeleton, weighted, steps: [], notes: [] };
  removeDeadSubtrees(plan);
  reattachGroundFeet(plan);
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
export function cleanRig(rig: RigResult, notes: string[] = []): RigResult {
  const plan = planCleanup(rig.skeleton, weightedFlags(rig.influences, rig.skeleton.parents.length));
  notes.push(...plan.notes);
  let out = rig;
  let removals: number[] = [];
  const flush = () => {
    if (removals.length) out = removeJoints(out, removals);
    removals = [];
  };
  for (const step of plan.steps) {
    if ('remove' in step) removals.push(step.remove);
    else {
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
  const weighted = Uint8Array.from(plan.weighted);
  weighted[heir] = weighted[heir]! | weighted[j]!;
  plan.weighted = Uint8Array.from([...weighted].filter((_, k) => k !== j));
  plan.skeleton = deleteJoint(s, j);
  plan.steps.push({ remove: j });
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
