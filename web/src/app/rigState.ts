/**
 * The rig state of the page, as undo and redo see it: the rig shown (the worker's result with its
 * bandwidths and findings, where it came from, and the detection controls it came from), the
 * skeleton as edited from it, and the pose. Each undo entry is one whole state, and a state reaches
 * the page by one path (RigHistory's apply, through a RigStateView), the path a new rig takes too:
 * the skeleton drawn, the mesh's binding, the sliders, the findings and what Download writes always
 * come back together.
 *
 * Edits and poses keep the rig (the same RigRecord: nothing is rebuilt); a re-detect, re-connect or
 * update of the weights replaces it, and its undo puts the record before it back. A fresh rig (Rig,
 * a new up axis, the file's own rig) starts a new history: the worker's session then holds another
 * joint field, which the rigs before it no longer belong to.
 */
import { cloneSkeleton, sameSkeleton } from '../base/skeletonEdits.ts';
import type { Skeleton } from '../base/types.ts';
import type { UpAxis } from '../rig/orientation.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';
import { UndoStack } from './undoStack.ts';

/** Where a rig came from: the networks, or the file itself (its own skeleton and weights). */
export type RigSource = 'network' | 'file';

/** The rig panel's detection controls, as they stood for a rig. */
export interface RigControls {
  /** The level of detail: mean-shift bandwidth h (the slider's value). */
  bandwidth: number;
  /** The density threshold slider: log10 of the threshold. */
  thresholdLog10: number;
  symmetry: boolean;
  up: UpAxis;
}

/** A rig as shown: made once per rig from a request or the file, never changed after. */
export interface RigRecord {
  readonly result: WorkerRigResult;
  readonly source: RigSource;
  readonly controls: RigControls;
}

/** Everything undo brings back, together. */
export interface RigState {
  rig: RigRecord;
  /** The skeleton as edited from the rig's (its own while unedited). */
  skeleton: Skeleton;
  /** The shown rig's bone rotations (PosePreview.rotations()); null: at rest. */
  pose: Float32Array | null;
}

/** The page's parts a state is read from and put back into. */
export interface RigStateView {
  /** The rig shown now, or null. */
  rig(): RigRecord | null;
  /** Shows `rig` in place of the one shown, as for a new rig: its posable, skinned object, its
   * surface for the joint editor, its findings, and the rig panel's controls set to rig.controls. */
  showRig(rig: RigRecord): void;
  /** The skeleton as edited now, or null. */
  skeleton(): Skeleton | null;
  /** The skeleton as edited becomes `skeleton` (a copy of the state's, the view's to change). */
  setSkeleton(skeleton: Skeleton): void;
  pose(): Float32Array | null;
  /** Puts a pose back on the rig shown (null: at rest). */
  setPose(pose: Float32Array | null): void;
}

export class RigHistory {
  private readonly stack: UndoStack<RigState>;

  constructor(private readonly view: RigStateView, limit?: number) {
    this.stack = new UndoStack<RigState>(limit);
  }

  get undoLabel(): string | null {
    return this.stack.undoLabel;
  }

  get redoLabel(): string | null {
    return this.stack.redoLabel;
  }

  /** Another model, or none: no history. */
  clear(): void {
    this.stack.clear();
  }

  /** The state now, as a copy nothing else holds; null without a rig. `pose` in place of the view's. */
  current(pose: Float32Array | null = this.view.pose()): RigState | null {
    const rig = this.view.rig(), skeleton = this.view.skeleton();
    return rig && skeleton ? { rig, skeleton: cloneSkeleton(skeleton), pose: pose?.slice() ?? null } : null;
  }

  /** Call before a change: undo brings back the state now, under `label`. A pose edit, reported
   * after the bones turned, passes the pose before it. */
  remember(label: string, pose?: Float32Array | null): void {
    const now = this.current(pose === undefined ? this.view.pose() : pose);
    if (now) this.stack.push(now, label);
  }

  /** A new rig is shown with its own skeleton, at rest. `label`: the action that made it, undoable
   * under that name; null: a fresh rig, which starts a new history. */
  showNew(rig: RigRecord, label: string | null): void {
    if (label === null) this.stack.clear();
    else this.remember(label);
    this.apply({ rig, skeleton: rig.result.skeleton, pose: null });
  }

  /** Steps back or forward; returns the label of the action undone or redone, null if none. */
  step(which: 'undo' | 'redo'): string | null {
    const now = this.current();
    if (!now) return null;
    const entry = which === 'undo' ? this.stack.undo(now) : this.stack.redo(now);
    if (!entry) return null;
    this.apply(entry.value);
    return entry.label;
  }

  /** The one way a state reaches the page: its rig (shown anew unless it is the one shown), its
   * skeleton, then its pose, which fits only the rig's own bones (none while the skeleton is edited). */
  private apply(state: RigState): void {
    if (this.view.rig() !== state.rig) this.view.showRig(state.rig);
    this.view.setSkeleton(cloneSkeleton(state.skeleton));
    this.view.setPose(sameSkeleton(state.skeleton, state.rig.result.skeleton) ? state.pose : null);
  }
}
