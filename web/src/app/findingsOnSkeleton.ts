/**
 * A rig's findings carried over to the skeleton as the user edits it. The check ran on the rig's
 * skeleton, but edits renumber joints (delete, add, split) and the overlay draws the edited one,
 * so each finding's joints, bones and fix follow their joints by name, the way the user knows
 * them. A joint no longer there drops out; a finding left with nothing to point at is dropped; a
 * fix naming a joint no longer there is dropped, and one the skeleton already has is marked done.
 */
import type { Finding, FindingFix } from '../base/finding.ts';
import { sameSkeleton } from '../base/skeletonEdits.ts';
import type { Skeleton } from '../base/types.ts';

export interface ShownFinding {
  /** Its place in the rig's findings: what hovering and picking one name, stable while the rig is shown. */
  index: number;
  finding: Finding;
  /** Joints and bones (a bone by its child joint) in the edited skeleton. */
  joints: number[];
  bones: number[];
  /** The fix in the edited skeleton's indices; null when the finding has none or it no longer applies. */
  fix: FindingFix | null;
  /** The skeleton already is as the fix would make it (a set-parent or set-root made since the rig). */
  done: boolean;
}

export interface FlaggedParts {
  joints: ReadonlySet<number>;
  bones: ReadonlySet<number>;
}

export function findingsOnSkeleton(findings: readonly Finding[], rigSkeleton: Skeleton, edited: Skeleton): ShownFinding[] {
  const at = jointMap(rigSkeleton, edited);
  const out: ShownFinding[] = [];
  findings.forEach((finding, index) => {
    const joints = mapped(finding.joints, at);
    // A bone is named by its child; one whose child became the root has no bone any more.
    const bones = mapped(finding.bones, at).filter((j) => edited.parents[j]! >= 0);
    if (!joints.length && !bones.length) return;
    const fix = finding.fix ? fixOn(finding.fix, at) : null;
    out.push({ index, finding, joints, bones, fix, done: fix !== null && isDone(fix, edited) });
  });
  return out;
}

/** The joints and bones to highlight: of the finding `focus` (a rig's finding index) if shown, else of all. */
export function flaggedParts(shown: readonly ShownFinding[], focus: number | null): FlaggedParts {
  const focused = shown.filter((s) => s.index === focus);
  const from = focused.length ? focused : shown;
  return { joints: new Set(from.flatMap((s) => s.joints)), bones: new Set(from.flatMap((s) => s.bones)) };
}

/** Rig joint -> edited joint (-1: gone). The same skeleton maps to itself whatever its names. */
function jointMap(from: Skeleton, to: Skeleton): Int32Array {
  const count = from.parents.length;
  if (sameSkeleton(from, to)) return Int32Array.from({ length: count }, (_, j) => j);
  const byName = new Map<string, number>();
  const repeated = new Set<string>();
  to.names.forEach((name, j) => (byName.has(name) ? repeated.add(name) : byName.set(name, j)));
  // A name used twice cannot say which joint it is.
  return Int32Array.from(from.names, (name) => (repeated.has(name) ? -1 : byName.get(name) ?? -1));
}

function mapped(indices: readonly number[], at: Int32Array): number[] {
  return [...new Set(indices.map((j) => at[j] ?? -1).filter((j) => j >= 0))];
}

function fixOn(fix: FindingFix, at: Int32Array): FindingFix | null {
  if (fix.action === 'set-parent') {
    const joint = at[fix.joint] ?? -1, parent = at[fix.parent] ?? -1;
    return joint >= 0 && parent >= 0 ? { ...fix, joint, parent } : null;
  }
  if (fix.action === 'set-root') {
    const joint = at[fix.joint] ?? -1;
    return joint >= 0 ? { ...fix, joint } : null;
  }
  return fix;
}

function isDone(fix: FindingFix, s: Skeleton): boolean {
  if (fix.action === 'set-parent') return s.parents[fix.joint] === fix.parent;
  if (fix.action === 'set-root') return s.root === fix.joint;
  return false;  // a reconnect or a re-detect makes a new rig, whose own findings replace these
}
