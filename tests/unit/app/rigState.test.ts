// RigHistory on a stand-in page (what the workspace gives it: the rig shown, the skeleton as
// edited, the pose, and showRig, which binds the mesh, sets the controls and decides what Download
// writes): each action as the workspace does it (an edit, a pose, a re-detect, a re-connect, an
// update of the weights, a finding's fixes), then undo and redo, comparing the whole page each time.
import { describe, expect, it } from 'vitest';
import { cloneSkeleton, deleteJoint, setParent } from '../../../web/src/base/skeletonEdits.ts';
import type { Skeleton } from '../../../web/src/base/types.ts';
import type { WorkerRigResult } from '../../../web/src/rig/workerProtocol.ts';
import { RigHistory, type RigControls, type RigRecord, type RigStateView } from '../../../web/src/app/rigState.ts';

function chain(count: number): Skeleton {
  return {
    joints: Float32Array.from({ length: 3 * count }, (_, i) => (i % 3 === 1 ? Math.floor(i / 3) / count : 0)),
    parents: Int32Array.from({ length: count }, (_, j) => j - 1),
    names: Array.from({ length: count }, (_, j) => `joint_${j}`),
    root: 0,
  };
}

const CONTROLS: RigControls = { bandwidth: 0.05, thresholdLog10: -4.5, symmetry: true, up: '+y' };

function record(skeleton: Skeleton, controls: Partial<RigControls> = {}, findings = 0): RigRecord {
  const result = {
    skeleton, findings: Array.from({ length: findings }, () => ({ kind: 'joint-off-centre', joints: [0], bones: [], message: 'off' })),
    learntBandwidth: 0.05, bandwidth: controls.bandwidth ?? 0.05,
  } as unknown as WorkerRigResult;
  return { result, source: 'network', controls: { ...CONTROLS, ...controls } };
}

/** The page as the workspace makes it: showRig rebuilds the rigged object (bound to the record's
 * skeleton, at rest) and sets the rig panel's controls; Download writes the shown rig's result. */
class Page implements RigStateView {
  shown: RigRecord | null = null;
  edited: Skeleton | null = null;
  posed: Float32Array | null = null;
  controls: RigControls | null = null;
  bound: Skeleton | null = null;
  rebuilt = 0;

  rig() { return this.shown; }
  showRig(rig: RigRecord) {
    this.shown = rig;
    this.bound = rig.result.skeleton;
    this.controls = { ...rig.controls };
    this.posed = null;
    this.rebuilt++;
  }
  skeleton() { return this.edited; }
  setSkeleton(s: Skeleton) { this.edited = s; }
  pose() { return this.posed; }
  setPose(p: Float32Array | null) { this.posed = p && p.slice(); }

  /** All of it, as plain data. */
  state() {
    return {
      skeleton: this.edited && { joints: [...this.edited.joints], parents: [...this.edited.parents], names: [...this.edited.names] },
      bound: this.bound && [...this.bound.parents].length,
      boundNames: this.bound?.names,
      controls: this.controls,
      findings: this.shown?.result.findings.length,
      download: this.shown && { joints: [...this.shown.result.skeleton.joints], parents: [...this.shown.result.skeleton.parents] },
      pose: this.posed && [...this.posed],
    };
  }
}

/** A page with a fresh rig of 4 joints, and its history. */
function rigged(): { page: Page; history: RigHistory } {
  const page = new Page();
  const history = new RigHistory(page);
  history.showNew(record(chain(4), {}, 3), null);
  return { page, history };
}

/** The workspace's edit: remember, then change the skeleton as edited. */
function edit(page: Page, history: RigHistory, label: string, change: (s: Skeleton) => Skeleton): void {
  const next = change(page.edited!);
  history.remember(label);
  page.edited = next;
  page.posed = null;  // an edit puts the pose at rest
}

/** undo then redo around `after`: each lands on the state it should, whole. */
function expectUndoRedo(page: Page, history: RigHistory, before: ReturnType<Page['state']>, label: string): void {
  const after = page.state();
  expect(history.undoLabel).toBe(label);
  expect(history.step('undo')).toBe(label);
  expect(page.state()).toEqual(before);
  expect(history.redoLabel).toBe(label);
  expect(history.step('redo')).toBe(label);
  expect(page.state()).toEqual(after);
}

describe('RigHistory', () => {
  it('a fresh rig is shown with its own skeleton, at rest, and starts a new history', () => {
    const { page, history } = rigged();
    expect(page.rebuilt).toBe(1);
    expect(page.edited).not.toBe(page.shown!.result.skeleton);  // the editor's own copy
    expect(page.state()).toMatchObject({ bound: 4, controls: CONTROLS, findings: 3, pose: null });
    expect(history.undoLabel).toBeNull();
    history.showNew(record(chain(3), {}, 0), 'update weights');
    history.showNew(record(chain(6), { up: '+z' }), null);  // a new up axis: a fresh rig
    expect(history.undoLabel).toBeNull();
    expect(history.step('undo')).toBeNull();
    expect(page.state()).toMatchObject({ bound: 6, controls: { up: '+z' } });
  });

  it('the reported sequence: undo of a re-detect brings back the rig, binding, slider, findings and download before it', () => {
    const { page, history } = rigged();
    const before = page.state();
    history.showNew(record(chain(2), { bandwidth: 0.1 }, 1), 're-detect joints');
    expect(page.state()).toMatchObject({ bound: 2, controls: { bandwidth: 0.1 }, findings: 1 });
    expectUndoRedo(page, history, before, 're-detect joints');
    history.step('undo');
    expect(page.state()).toMatchObject({ bound: 4, boundNames: page.edited!.names, controls: { bandwidth: 0.05 }, findings: 3 });
  });

  it('an edit changes only the skeleton as edited: undo and redo never rebuild the rig', () => {
    const { page, history } = rigged();
    const before = page.state();
    edit(page, history, 'set parent', (s) => setParent(s, 3, 1));
    expect(page.state()).toEqual({ ...before, skeleton: { ...before.skeleton!, parents: [-1, 0, 1, 1] } });
    expectUndoRedo(page, history, before, 'set parent');
    expect(page.rebuilt).toBe(1);
  });

  it('a joint dragged in place: the history holds a copy, so undo brings back where it was', () => {
    const { page, history } = rigged();
    const before = page.state();
    history.remember('move joint');
    page.edited!.joints[10] = 0.9;  // the drag moves the joint in the editor's skeleton itself
    expectUndoRedo(page, history, before, 'move joint');
    expect(page.edited!.joints[10]).toBeCloseTo(0.9);
  });

  it('a pose is undone with the rig it was on, and dropped on an edited skeleton', () => {
    const { page, history } = rigged();
    const before = page.state();
    page.posed = new Float32Array(16).fill(0.5);
    history.remember('rotate bone', null);  // reported after the bones turned, with the pose before
    expectUndoRedo(page, history, before, 'rotate bone');
    expect(page.posed).toEqual(new Float32Array(16).fill(0.5));
    const posed = page.state();
    edit(page, history, 'delete joint', (s) => deleteJoint(s, 3));
    expect(history.step('undo')).toBe('delete joint');
    expect(page.state()).toEqual(posed);  // the pose comes back with the skeleton it fits
  });

  it('update weights: undo brings back the old weights and binding with the edit still pending; redo the new ones', () => {
    const { page, history } = rigged();
    edit(page, history, 'delete joint', (s) => deleteJoint(s, 3));
    const edited = page.state();
    expect(edited).toMatchObject({ bound: 4, skeleton: { names: ['joint_0', 'joint_1', 'joint_2'] } });
    history.showNew(record(cloneSkeleton(page.edited!), {}, 1), 'update weights');
    expect(page.state()).toMatchObject({ bound: 3, findings: 1 });
    expectUndoRedo(page, history, edited, 'update weights');
    expect(page.rebuilt).toBe(4);  // the rig, its update, the old one back, the update again
    history.step('undo');
    expect(history.step('undo')).toBe('delete joint');
    expect(page.state().skeleton!.names).toHaveLength(4);
  });

  it('an update that leaves the skeleton as it was is undoable too (its weights are new)', () => {
    const { page, history } = rigged();
    const before = page.state();
    const again = record(cloneSkeleton(page.edited!), {}, 3);
    history.showNew(again, 'update weights');
    expect(page.shown).toBe(again);
    expectUndoRedo(page, history, before, 'update weights');
    history.step('undo');
    expect(page.shown).not.toBe(again);
  });

  it('re-connect: undo brings back the edited skeleton on the rig it was edited from', () => {
    const { page, history } = rigged();
    edit(page, history, 'set parent', (s) => setParent(s, 3, 1));
    const edited = page.state();
    history.showNew(record(chain(4), { symmetry: false }, 3), 're-connect');
    expect(page.state()).toMatchObject({ skeleton: { parents: [-1, 0, 1, 2] }, controls: { symmetry: false } });
    expectUndoRedo(page, history, edited, 're-connect');
    expect(page.state()).toMatchObject({ skeleton: { parents: [-1, 0, 1, 2] } });
  });

  it("a finding's fixes: set parent and make root are edits, re-connect and re-detect replace the rig", () => {
    const { page, history } = rigged();
    const steps: ReturnType<Page['state']>[] = [page.state()];
    edit(page, history, 'set parent', (s) => setParent(s, 3, 1));
    steps.push(page.state());
    history.showNew(record(chain(4), {}, 2), 're-connect');
    steps.push(page.state());
    history.showNew(record(chain(3), { bandwidth: 0.063, symmetry: true }, 1), 're-detect joints');
    steps.push(page.state());
    for (let i = steps.length - 2; i >= 0; i--) {
      history.step('undo');
      expect(page.state()).toEqual(steps[i]);
    }
    for (let i = 1; i < steps.length; i++) {
      history.step('redo');
      expect(page.state()).toEqual(steps[i]);
    }
  });

  it('a new action after undo drops the redo branch; without a rig there is nothing to remember', () => {
    const { page, history } = rigged();
    history.showNew(record(chain(2), { bandwidth: 0.1 }), 're-detect joints');
    history.step('undo');
    edit(page, history, 'delete joint', (s) => deleteJoint(s, 3));
    expect(history.redoLabel).toBeNull();
    expect(history.step('redo')).toBeNull();
    const empty = new RigHistory(new Page());
    empty.remember('move joint');
    expect(empty.undoLabel).toBeNull();
    expect(empty.step('undo')).toBeNull();
  });
});
