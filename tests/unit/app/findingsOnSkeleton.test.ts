// findingsOnSkeleton and flaggedParts on a hand-made rig with findings: the same skeleton, one
// edited by the edits the user makes (renumbering joints), a fix made, a joint gone.
import { describe, expect, it } from 'vitest';
import type { Finding } from '../../../web/src/base/finding.ts';
import { deleteJoint, setParent, setRoot } from '../../../web/src/base/skeletonEdits.ts';
import type { Skeleton } from '../../../web/src/base/types.ts';
import { findingsOnSkeleton, flaggedParts } from '../../../web/src/app/findingsOnSkeleton.ts';

// hips (root) -> spine -> chest -> hand: the hand should hang from the spine.
const rig: Skeleton = {
  joints: new Float32Array([0, 1, 0, 0, 1.2, 0, 0, 1.4, 0, 0.3, 1.5, 0]),
  parents: new Int32Array([-1, 0, 1, 2]),
  names: ['hips', 'spine', 'chest', 'hand'],
  root: 0,
};

const findings: Finding[] = [
  { kind: 'limb-from-wrong-joint', joints: [3, 1], bones: [3], message: 'the bone chest -> hand runs past spine', fix: { action: 'set-parent', joint: 3, parent: 1 } },
  { kind: 'bones-cross', joints: [1, 2], bones: [2], message: 'the bones spine -> chest and chest -> hand cross each other', fix: { action: 'reconnect' } },
  { kind: 'root-off-centre', joints: [0, 1], bones: [], message: 'the root hips is far from the centre of the body; spine is nearer', fix: { action: 'set-root', joint: 1 } },
  { kind: 'joint-off-centre', joints: [2], bones: [], message: 'the joint chest is off centre' },
];

describe('findingsOnSkeleton', () => {
  it("shows the rig's findings as they are on its own skeleton", () => {
    const shown = findingsOnSkeleton(findings, rig, rig);
    expect(shown.map((s) => s.index)).toEqual([0, 1, 2, 3]);
    expect(shown[0]).toMatchObject({ joints: [3, 1], bones: [3], fix: { action: 'set-parent', joint: 3, parent: 1 }, done: false });
    expect(shown[1]!.fix).toEqual({ action: 'reconnect' });
    expect(shown[3]!.fix).toBeNull();
    expect(shown.every((s) => !s.done)).toBe(true);
  });

  it('marks a set-parent or set-root fix done once the skeleton has it', () => {
    const parented = findingsOnSkeleton(findings, rig, setParent(rig, 3, 1));
    expect(parented.map((s) => s.done)).toEqual([true, false, false, false]);
    const rooted = findingsOnSkeleton(findings, rig, setRoot(rig, 1));
    expect(rooted.map((s) => s.done)).toEqual([false, false, true, false]);
  });

  it('drops a bone whose child became the root (it has no bone any more)', () => {
    const crossing: Finding = { kind: 'bones-cross', joints: [1, 2], bones: [1, 2], message: 'the bones hips -> spine and spine -> chest cross' };
    expect(findingsOnSkeleton([crossing], rig, setRoot(rig, 1))[0]!.bones).toEqual([2]);
  });

  it('follows joints by name through a delete that renumbers them, dropping what is gone', () => {
    const edited = deleteJoint(rig, 1);  // spine gone: chest and hand move down one
    expect(edited.names).toEqual(['hips', 'chest', 'hand']);
    const shown = findingsOnSkeleton(findings, rig, edited);
    // The set-parent fix named the spine: the finding stays (its hand), its fix does not.
    expect(shown[0]).toMatchObject({ index: 0, joints: [2], bones: [2], fix: null, done: false });
    expect(shown[1]).toMatchObject({ index: 1, joints: [1], bones: [1], fix: { action: 'reconnect' } });
    expect(shown[2]).toMatchObject({ index: 2, joints: [0], fix: null });
    expect(shown[3]).toMatchObject({ index: 3, joints: [1], fix: null });
  });

  it('re-indexes a fix whose joints moved, and drops a finding left with nothing to show', () => {
    const moved = deleteJoint(rig, 2);  // chest gone: hand becomes 2, hangs from spine
    const only: Finding[] = [
      { kind: 'joint-off-centre', joints: [2], bones: [], message: 'the joint chest is off centre' },
      { kind: 'limb-from-wrong-joint', joints: [3], bones: [3], message: 'the hand belongs under the hips', fix: { action: 'set-parent', joint: 3, parent: 0 } },
    ];
    const shown = findingsOnSkeleton(only, rig, moved);
    expect(shown).toHaveLength(1);
    expect(shown[0]).toMatchObject({ index: 1, joints: [2], bones: [2], fix: { action: 'set-parent', joint: 2, parent: 0 }, done: false });
  });

  it('cannot tell which joint a repeated name is', () => {
    const twice: Skeleton = { ...rig, names: ['hips', 'spine', 'hand', 'hand'], joints: rig.joints.slice() };
    const edited = { ...twice, joints: twice.joints.slice() };
    edited.joints[0] = 0.1;  // moved: an edit, so names must say which joint is which
    const shown = findingsOnSkeleton([findings[0]!], twice, edited);
    expect(shown[0]).toMatchObject({ joints: [1], bones: [], fix: null });
  });
});

describe('flaggedParts', () => {
  const shown = findingsOnSkeleton(findings, rig, rig);

  it('flags the joints and bones of every finding', () => {
    const all = flaggedParts(shown, null);
    expect([...all.joints].sort()).toEqual([0, 1, 2, 3]);
    expect([...all.bones].sort()).toEqual([2, 3]);
  });

  it('narrows to the finding in focus, by its index in the rig', () => {
    const one = flaggedParts(shown, 1);
    expect([...one.joints]).toEqual([1, 2]);
    expect([...one.bones]).toEqual([2]);
    // A focus no longer shown (its finding dropped) falls back to all.
    expect(flaggedParts(shown.slice(0, 1), 3).joints).toEqual(new Set([3, 1]));
  });

  it('flags nothing without findings', () => {
    const none = flaggedParts([], null);
    expect(none.joints.size + none.bones.size).toBe(0);
  });
});
