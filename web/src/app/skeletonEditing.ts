/**
 * The skeleton as the user edits it, apart from the rig shown: the selected joint, picking a new
 * parent, dragging a joint, the corrections of base/skeletonEdits.ts, and undo / redo. Edits change
 * only this skeleton; the rig shown (its weights, the posable mesh, the exports) changes when an
 * update comes back and the workspace hands its skeleton over (adopt). Every edit and update is
 * undoable, and so is posing (a gizmo drag, a slider gesture, Reset pose): the undo stack keeps the
 * skeleton and the pose together.
 */
import type { Vector3 } from 'three';
import {
  addJoint, cloneSkeleton, deleteJoint, nearestJoint, sameSkeleton, setParent, setRoot, SkeletonEditError, splitBone,
} from '../base/skeletonEdits.ts';
import type { Skeleton } from '../base/types.ts';
import { samePose, type PosePreview } from '../view/posePreview.ts';
import type { SkeletonOverlay } from '../view/skeletonOverlay.ts';
import type { Viewer } from '../view/viewer.ts';
import { capitalise } from './rigMessages.ts';
import type { StatusLine } from './statusLine.ts';
import { UndoStack } from './undoStack.ts';

/** What undo brings back: the skeleton as edited and the pose of the shown rig (null: at rest). */
interface Snapshot {
  skeleton: Skeleton;
  pose: Float32Array | null;
}

export interface EditingHost {
  /** The skeleton of the rig shown (the one its weights and pose belong to), or null. */
  rigSkeleton(): Skeleton | null;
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
  private readonly undo = new UndoStack<Snapshot>();

  constructor(private readonly pose: PosePreview, private readonly overlay: SkeletonOverlay, private readonly viewer: Viewer,
    private readonly status: StatusLine, private readonly host: EditingHost) {}

  get undoLabel(): string | null {
    return this.undo.undoLabel;
  }

  get redoLabel(): string | null {
    return this.undo.redoLabel;
  }

  /** Another model: nothing to edit, no history. */
  clear(): void {
    this.skeleton = null;
    this.selected = null;
    this.pickingParent = false;
    this.undo.clear();
  }

  /**
   * A rig is shown: editing starts again from its skeleton. `undoLabel` null starts a new history
   * (a new rig); otherwise the skeleton before is kept on the undo stack under that name, so an
   * update can be undone like an edit.
   */
  adopt(skeleton: Skeleton, undoLabel: string | null): void {
    const before = this.skeleton;
    if (undoLabel === null) this.undo.clear();
    // The pose belonged to the bones replaced here: undo brings the skeleton back at rest.
    else if (before && !sameSkeleton(before, skeleton)) this.undo.push({ skeleton: before, pose: null }, undoLabel);
    this.skeleton = cloneSkeleton(skeleton);
    if (this.selected !== null && this.selected >= this.skeleton.parents.length) this.selected = null;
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
    // The drag moves the joint in place; the stack keeps the skeleton as it was before.
    this.undo.push({ skeleton: cloneSkeleton(this.skeleton), pose: this.pose.rotations() }, 'move joint');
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
    this.undo.push({ skeleton: cloneSkeleton(this.skeleton), pose: before }, label);
    this.host.refresh();
  }

  undoOrRedo(which: 'undo' | 'redo'): void {
    if (!this.skeleton || this.host.busy()) return;
    const current: Snapshot = { skeleton: this.skeleton, pose: this.pose.rotations() };
    const entry = which === 'undo' ? this.undo.undo(current) : this.undo.redo(current);
    if (!entry) return;
    this.skeleton = entry.value.skeleton;
    // A pose fits only the bones of the rig shown, which an edited skeleton no longer matches.
    const shown = this.host.rigSkeleton();
    const posable = shown !== null && sameSkeleton(this.skeleton, shown);
    this.pose.setRotations(posable ? entry.value.pose : null);
    if (this.selected !== null && this.selected >= this.skeleton.parents.length) this.selected = null;
    this.pickingParent = false;
    this.status.show(`${which === 'undo' ? 'Undid' : 'Redid'} ${entry.label}.`);
    this.host.refresh();
  }

  /** One undoable edit: `change` returns the new skeleton and the joint to select after it. */
  private edit(label: string, change: (s: Skeleton) => { skeleton: Skeleton; joint: number | null }): void {
    const s = this.skeleton;
    if (!s || this.host.busy()) return;
    try {
      const { skeleton, joint } = change(s);
      this.undo.push({ skeleton: s, pose: this.pose.rotations() }, label);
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
