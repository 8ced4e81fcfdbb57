/**
 * The skeleton as the user edits it, apart from the rig shown: the selected joint, picking a new
 * parent, dragging a joint, the corrections of base/skeletonEdits.ts. Edits change only this
 * skeleton; the rig shown (its weights, the posable mesh, the exports) changes when an update
 * comes back, and the workspace then sets the skeleton (setSkeleton), as it does on undo / redo.
 * Every edit, and posing (a gizmo drag, a slider gesture, Reset pose), is undoable: before each
 * the host remembers the whole rig state (rigState.ts's RigHistory).
 */
import type { Vector3 } from 'three';
import { addJoint, deleteJoint, nearestJoint, setParent, setRoot, SkeletonEditError, splitBone } from '../base/skeletonEdits.ts';
import type { Skeleton } from '../base/types.ts';
import { samePose, type PosePreview } from '../view/posePreview.ts';
import type { SkeletonOverlay } from '../view/skeletonOverlay.ts';
import type { Viewer } from '../view/viewer.ts';
import { capitalise } from './rigMessages.ts';
import type { StatusLine } from './statusLine.ts';

export interface EditingHost {
  /** Call before a change: undo brings back the rig state now (with `pose`, the pose before a
   * pose edit, in place of the current one). */
  remember(label: string, pose?: Float32Array | null): void;
  /** A request is running: no edits meanwhile. */
  busy(): boolean;
  /** Brings the page in line after a change. */
  refresh(): void;
}

export class SkeletonEditing {
  /** The skeleton as edited (a copy of the rig's until the first edit); null without a rig. */
  skeleton: Skeleton | null = null;
  selected: number | null = null;
  /** The next joint picked becomes the selected joint's parent. */
  pickingParent = false;

  constructor(private readonly pose: PosePreview, private readonly overlay: SkeletonOverlay, private readonly viewer: Viewer,
    private readonly status: StatusLine, private readonly host: EditingHost) {}

  /** Another model: nothing to edit. */
  clear(): void {
    this.skeleton = null;
    this.selected = null;
    this.pickingParent = false;
  }

  /** The skeleton as edited is now `skeleton` (this object, to be edited in place): a new rig's,
   * or a state's put back by undo / redo. The selection stays where the joint still exists. */
  setSkeleton(skeleton: Skeleton): void {
    this.skeleton = skeleton;
    if (this.selected !== null && this.selected >= skeleton.parents.length) this.selected = null;
    this.pickingParent = false;
  }

  select(joint: number | null): void {
    this.selected = joint;
    this.host.refresh();
    document.body.dataset.selected = joint === null || !this.skeleton ? '' : this.skeleton.names[joint]!;
  }

  /** A joint was clicked (or empty space: null). */
  pick(joint: number | null): void {
    if (this.pickingParent) {
      this.pickingParent = false;
      const child = this.selected;
      if (joint !== null && child !== null) this.setParentOf(child, joint);
      else this.host.refresh();
      return;
    }
    this.select(joint);
  }

  togglePickParent(): void {
    this.pickingParent = !this.pickingParent && this.selected !== null;
    this.host.refresh();
  }

  /** Esc: stops picking a parent, or else drops the selection. */
  escape(): void {
    if (this.pickingParent) this.pickingParent = false;
    else this.selected = null;
    this.host.refresh();
  }

  startDrag(): void {
    if (!this.skeleton) return;
    // The drag moves the joint in place; the history keeps a copy of the state before it.
    this.host.remember('move joint');
    this.pose.resetPose();
  }

  drag(j: number, to: Vector3): void {
    const s = this.skeleton;
    if (!s) return;
    s.joints.set([to.x, to.y, to.z], 3 * j);
    this.overlay.setPositions(s.joints);
    this.viewer.requestRender();
  }

  addJointAt(at: Vector3): void {
    const s = this.skeleton;
    if (!s) return;
    const parent = this.selected ?? nearestJoint(s, at);
    this.edit('add joint', (sk) => addJoint(sk, [at.x, at.y, at.z], parent));
  }

  removeSelected(): void {
    const j = this.selected;
    if (j === null) return;
    this.edit('delete joint', (s) => ({ skeleton: deleteJoint(s, j), joint: null }));
  }

  splitSelected(): void {
    this.edit('split bone', (s) => splitBone(s, this.selected!));
  }

  makeSelectedRoot(): void {
    if (this.selected !== null) this.makeRoot(this.selected);
  }

  /** `child` (and all below it) hangs from `parent`: Set parent…'s edit, also a finding's fix. */
  setParentOf(child: number, parent: number): void {
    this.pickingParent = false;
    this.edit('set parent', (s) => ({ skeleton: setParent(s, child, parent), joint: child }));
  }

  /** Make root's edit, also a finding's fix. */
  makeRoot(joint: number): void {
    this.pickingParent = false;
    this.edit('make root', (s) => ({ skeleton: setRoot(s, joint), joint }));
  }

  /** The pose was changed by the user (gizmo, slider, reset): undoable, `before` is the pose before. */
  posed(before: Float32Array | null, label: string): void {
    if (!this.skeleton || samePose(before, this.pose.rotations())) return;
    this.host.remember(label, before);
    this.host.refresh();
  }

  /** One undoable edit: `change` returns the new skeleton and the joint to select after it. */
  private edit(label: string, change: (s: Skeleton) => { skeleton: Skeleton; joint: number | null }): void {
    const s = this.skeleton;
    if (!s || this.host.busy()) return;
    try {
      const { skeleton, joint } = change(s);
      this.host.remember(label);
      this.skeleton = skeleton;
      this.selected = joint;
      this.pose.resetPose();
      this.status.show(`${capitalise(label)}: ${skeleton.parents.length} joints. Update the rig to recompute the weights.`);
    } catch (error) {
      if (!(error instanceof SkeletonEditError)) throw error;
      this.status.show(error.message, 'warning');
    }
    this.host.refresh();
  }
}
