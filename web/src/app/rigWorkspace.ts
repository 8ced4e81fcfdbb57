/**
 * The rigging workspace: everything between an opened model and a downloaded rig. It holds the
 * model (opened as the pipeline opens it), the rig shown (ShownRig) and the skeleton as edited
 * (SkeletonEditing), sends work to the rigging worker (RigRequests), and keeps the side panel and
 * the 3D layers (skeleton overlay, heat map, pose, joint editor) in step with that state. Undo and
 * redo go through the rig state's history (rigState.ts): every entry is the whole state (rig,
 * edited skeleton, pose, detection controls), put back by the path a new rig takes (showRig).
 *
 * A rig comes from the networks ("Rig the model"), from the file itself (a skinned model's own
 * skeleton and weights: to inspect a rig, and the path the tests take before networks exist), or
 * from an update after edits. Each rig comes with what the structural check found wrong with its
 * skeleton (FindingsPanel; flagged in the view in the Problems look), and each finding's fix is
 * applied with the same edits and requests as the panels' buttons. document.body.dataset.rig is
 * 'none' | 'running' | 'ready' | 'error', and data-findings the rig's number of findings, for tests.
 */
import type { FindingFix } from '../base/finding.ts';
import { sameSkeleton } from '../base/skeletonEdits.ts';
import type { Skeleton } from '../base/types.ts';
import { fileRig } from '../pipeline/fileRig.ts';
import type { OpenedModel } from '../pipeline/openModel.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';
import { JointEditor } from '../view/jointEditor.ts';
import { PosePreview } from '../view/posePreview.ts';
import { SkeletonOverlay } from '../view/skeletonOverlay.ts';
import type { Viewer } from '../view/viewer.ts';
import { AvatarPanel } from './avatarPanel.ts';
import { installEditShortcuts } from './editShortcuts.ts';
import { ExportPanel } from './exportPanel.ts';
import { findingsOnSkeleton, flaggedParts, type ShownFinding } from './findingsOnSkeleton.ts';
import { FileWeightsComparison } from './fileWeightsComparison.ts';
import { FindingsPanel } from './findingsPanel.ts';
import { JointsOutside } from './jointsOutside.ts';
import { PosePanel } from './posePanel.ts';
import { warningText } from './rigMessages.ts';
import { RigPanel } from './rigPanel.ts';
import { RigRequests } from './rigRequests.ts';
import { RigHistory, type RigRecord, type RigSource } from './rigState.ts';
import { ShownRig } from './shownRig.ts';
import { SkeletonEditing } from './skeletonEditing.ts';
import { SkeletonPanel } from './skeletonPanel.ts';
import type { StatusLine } from './statusLine.ts';

export class RigWorkspace {
  private readonly overlay = new SkeletonOverlay();
  private readonly pose: PosePreview;
  private readonly editor: JointEditor;
  private readonly editing: SkeletonEditing;
  /** The joints the user moved out of the body, marked while they are. */
  private readonly outside = new JointsOutside(() => this.showOutside());
  private readonly requests: RigRequests;
  private readonly rigPanel: RigPanel;
  private readonly skeletonPanel: SkeletonPanel;
  private readonly findingsPanel: FindingsPanel;
  private readonly posePanel: PosePanel;
  private readonly exportPanel: ExportPanel;
  private readonly comparison: FileWeightsComparison;
  private readonly avatarPanel: AvatarPanel;
  private readonly history: RigHistory;
  /** The avatar panel is playing a clip on its own object: the rig and its overlay step aside. */
  private avatarPreview = false;

  private opened: OpenedModel | null = null;
  private rig: ShownRig | null = null;
  private drawnSkeleton: Skeleton | null = null;
  /** The rig's findings on the skeleton as edited, as last shown. */
  private findings: ShownFinding[] = [];

  constructor(private readonly viewer: Viewer, private readonly status: StatusLine, private readonly hint: HTMLElement, private readonly legend: HTMLElement) {
    this.overlay.visible = false;
    viewer.overlay.add(this.overlay);
    this.pose = new PosePreview(viewer, () => this.onPoseChange());
    const editing = new SkeletonEditing(this.pose, this.overlay, viewer, status, {
      remember: (label, pose) => this.history.remember(label, pose),
      busy: () => this.requests.busy,
      refresh: () => this.refresh(),
    });
    this.editing = editing;
    this.history = new RigHistory({
      rig: () => this.rig?.record ?? null,
      showRig: (record) => this.showRig(record),
      skeleton: () => editing.skeleton,
      setSkeleton: (skeleton) => editing.setSkeleton(skeleton),
      pose: () => this.pose.rotations(),
      setPose: (pose) => this.pose.setRotations(pose),
    });
    this.editor = new JointEditor(viewer.renderer.domElement.parentElement!, viewer.camera, viewer.controls, this.overlay, {
      select: (j) => editing.pick(j),
      dragStart: () => editing.startDrag(),
      dragMove: (j, to) => {
        editing.drag(j, to);
        if (editing.skeleton) this.outside.testSoon(editing.skeleton);
      },
      dragEnd: () => this.refresh(),
      addAt: (at) => editing.addJointAt(at),
    });
    this.editor.gizmoActive = (e) => this.pose.gizmoHit(e);
    this.pose.onEdit = (before) => editing.posed(before, 'rotate bone');
    this.rigPanel = new RigPanel({
      rig: (options) => this.requests.rigWithNetworks(options),
      cancel: () => this.requests.cancel(),
      showFileRig: () => this.showFileRig(),
      recluster: (options) => {
        if (this.rig?.source === 'network') this.requests.recluster(options);
      },
    });
    this.requests = new RigRequests(this.rigPanel, status, {
      opened: () => this.opened,
      hasRig: () => this.rig !== null,
      starting: () => {
        editing.pickingParent = false;
        this.pose.stopMotion();
      },
      show: (result, source, undoLabel) => this.show(result, source, undoLabel),
      refresh: () => this.refresh(),
    });
    this.skeletonPanel = new SkeletonPanel({
      select: (j) => editing.select(j),
      look: () => this.refresh(),
      split: () => editing.splitSelected(),
      remove: () => editing.removeSelected(),
      pickParent: () => editing.togglePickParent(),
      makeRoot: () => editing.makeSelectedRoot(),
      undo: () => this.undoOrRedo('undo'),
      redo: () => this.undoOrRedo('redo'),
      updateWeights: () => {
        if (this.rig && editing.skeleton) this.requests.updateWeights(editing.skeleton, this.rig.source);
      },
      reconnect: () => {
        if (this.rig && editing.skeleton && this.outside.allowReconnect(editing.skeleton)) this.requests.reconnect(editing.skeleton, this.rig.source);
      },
    });
    this.findingsPanel = new FindingsPanel({
      showProblems: () => {
        this.skeletonPanel.setLook('problems');
        this.refresh();
      },
      focus: () => this.showFlagged(),
      fix: (fix) => this.applyFix(fix),
    });
    this.posePanel = new PosePanel(this.pose, () => this.refresh(), (before, label) => editing.posed(before, label));
    this.comparison = new FileWeightsComparison(viewer, () => {
      if (this.rig) this.requests.updateWeights(this.rig.result.skeleton, this.rig.source);
    });
    this.exportPanel = new ExportPanel(() => this.exportSource(), (message) => this.status.show(message, 'error'));
    this.avatarPanel = new AvatarPanel(viewer, {
      source: () => (this.rig && this.opened
        ? { object: this.opened.model.object, result: this.rig.result, extracted: this.opened.mesh, baseName: this.baseName() }
        : null),
      status: (message, kind) => this.status.show(message, kind),
      previewing: (on) => {
        this.avatarPreview = on;
        if (on) this.pose.stopMotion();
        if (this.rig) this.rig.rigged.group.visible = !on;
        this.refresh();
      },
      fitHumanoid: (done) => {
        if (this.rig) this.requests.fitHumanoid(this.rig.result.skeleton, this.rig.source, done);
      },
    });
    installEditShortcuts(document, {
      active: () => this.rig !== null,
      undo: () => this.undoOrRedo('undo'),
      redo: () => this.undoOrRedo('redo'),
      remove: () => editing.selected !== null && (editing.removeSelected(), true),
      escape: () => editing.escape(),
    });
    document.body.dataset.rig = 'none';
    this.refresh();
  }

  /** Has the rigging worker load the core and the networks now, before the first rig asks for them. */
  warmUp(): void {
    this.requests.warm();
  }

  /** A new model is shown (or none): the previous rig, edits and worker session are dropped. */
  setModel(opened: OpenedModel | null): void {
    this.requests.reset();
    this.clearRig();
    this.opened = opened;
    this.editing.clear();
    this.history.clear();
    this.rigPanel.setModel(opened !== null, opened?.model.stats.skinned ?? false);
    this.rigPanel.setBusy(false);
    document.body.dataset.rig = 'none';
    this.refresh();
    if (opened) this.requests.prepare(opened);
  }

  /** For tests and tools: the rotate gizmo's handle a press at page pixel (x, y) would take ('X', 'Y', 'Z', 'E', 'XYZE'), or null. */
  gizmoAxisAt(x: number, y: number): string | null {
    return this.pose.gizmoAxisAt(x, y);
  }

  /** For tests and tools: the local rotation of joint `name`'s bone (x y z w), or null. */
  boneRotation(name: string): number[] | null {
    const j = this.rig?.result.skeleton.names.indexOf(name) ?? -1;
    const bone = j >= 0 ? this.rig?.rigged.bones[j] : undefined;
    return bone ? bone.quaternion.toArray() : null;
  }

  /** For tests and tools: joint `name`'s centre in page pixels, or null. */
  jointOnPage(name: string): { x: number; y: number } | null {
    const j = this.editing.skeleton?.names.indexOf(name) ?? -1;
    if (j < 0 || !this.overlay.visible) return null;
    const canvas = this.viewer.renderer.domElement;
    const rect = canvas.getBoundingClientRect();
    const p = this.overlay.jointOnScreen(j, this.viewer.camera, rect.width, rect.height);
    return { x: rect.left + p.x, y: rect.top + p.y };
  }

  /** For tests and tools: the skeleton as edited (names, parents, joints) and what the shown mesh is bound to (ShownRig.binding). */
  skeletons(): { edited: { names: string[]; parents: number[]; joints: number[] }; bound: ReturnType<ShownRig['binding']> } | null {
    const s = this.editing.skeleton;
    if (!s || !this.rig) return null;
    return { edited: { names: [...s.names], parents: [...s.parents], joints: [...s.joints] }, bound: this.rig.binding() };
  }

  /** For tests and tools: the name of the parent of joint `name` in the skeleton as edited (null: the root or no such joint). */
  parentOf(name: string): string | null {
    const s = this.editing.skeleton;
    const j = s?.names.indexOf(name) ?? -1;
    const p = j >= 0 ? s!.parents[j]! : -1;
    return p >= 0 ? s!.names[p]! : null;
  }

  /** The skeleton and weights stored in the file itself, shown as a rig (no network involved). */
  private showFileRig(): void {
    const opened = this.opened;
    if (!opened || this.requests.busy) return;
    const name = opened.model.fileName;
    try {
      const result = fileRig(opened);
      this.show(result, 'file', null);
      this.rigPanel.resetStages();
      this.rigPanel.showMessage(`Showing the rig stored in ${name}.`);
      this.status.show(`${name}: its own rig, ${result.skeleton.parents.length} joints.${warningText(result.warnings)}`, result.warnings.length ? 'warning' : 'info');
      document.body.dataset.rig = 'ready';
    } catch (error) {
      const message = (error as Error).message ?? String(error);
      this.rigPanel.showMessage(message, 'error');
      this.status.show(message, 'error');
      document.body.dataset.rig = 'error';
    }
  }

  /** A new rig in place of the last one, editing starting again from its skeleton; undoable under
   * `undoLabel` (the action that made it), or null: a fresh rig and a new history. */
  private show(result: WorkerRigResult, source: RigSource, undoLabel: string | null): void {
    const learnt = source === 'network' ? result.learntBandwidth : undefined;
    this.history.showNew({ result, source, controls: this.rigPanel.controlsFor(learnt, undoLabel !== null, result.bandwidth) }, undoLabel);
    if (this.rig!.rigged.warnings.length) this.status.show(this.rig!.rigged.warnings.join('; '), 'warning');
    this.refresh();
  }

  /** Puts `record` on screen in place of the rig shown: a new one, or one undo / redo brings back. */
  private showRig(record: RigRecord): void {
    this.clearRig();
    const rig = new ShownRig(this.viewer, this.opened!, record);
    this.rig = rig;
    this.pose.setRig(rig.rigged);
    this.editor.setSurface(record.result.mesh);
    this.outside.setRig(record.result.mesh, record.result.skeleton);
    this.rigPanel.setDetail(record.source === 'network' ? record.result.learntBandwidth : undefined, record.controls);
  }

  private undoOrRedo(which: 'undo' | 'redo'): void {
    if (this.requests.busy) return;
    const label = this.history.step(which);
    if (label) this.status.show(`${which === 'undo' ? 'Undid' : 'Redid'} ${label}.`);
    this.refresh();
  }

  private clearRig(): void {
    this.pose.setRig(null);
    this.editor.setSurface(null);
    this.outside.setRig(null, null);
    this.rig?.dispose();
    this.rig = null;
  }

  /** Brings every part of the page in line with the state. Cheap enough to call after any change. */
  private refresh(): void {
    const rig = this.rig;
    const { skeleton, selected, pickingParent } = this.editing;
    const busy = this.requests.busy;
    this.hint.hidden = !pickingParent;
    if (!rig || !skeleton) {
      this.overlay.visible = false;
      this.legend.hidden = true;
      this.editor.enabled = false;
      this.skeletonPanel.hide();
      this.posePanel.hide();
      this.exportPanel.hide();
      this.avatarPanel.hide();
      this.findingsPanel.hide();
      this.comparison.update({ opened: this.opened, rig: null, edited: false, busy });
      this.findings = [];
      delete document.body.dataset.joints;
      delete document.body.dataset.findings;
      this.viewer.requestRender();
      return;
    }
    const edited = !sameSkeleton(skeleton, rig.result.skeleton);
    if (this.drawnSkeleton !== skeleton) {
      this.overlay.setSkeleton(skeleton, rig.radius);
      this.drawnSkeleton = skeleton;
    }
    this.overlay.visible = !this.avatarPreview;
    this.overlay.setSelected(selected);
    this.outside.test(skeleton);
    this.showOutside();
    this.posePanel.show(rig.result.skeleton, selected, !edited && !busy);
    this.overlay.setPositions(edited ? skeleton.joints : this.pose.jointPositions());
    this.legendAndLook(rig, edited);
    this.skeletonPanel.show({
      skeleton,
      selected,
      edited,
      busy,
      undoLabel: this.history.undoLabel,
      redoLabel: this.history.redoLabel,
      pickingParent,
    });
    this.findings = findingsOnSkeleton(rig.result.findings, rig.result.skeleton, skeleton);
    this.findingsPanel.show({
      findings: rig.result.findings,
      shown: this.findings,
      skeleton,
      open: this.skeletonPanel.look === 'problems',
      edited,
      unavailable: (fix) => this.fixUnavailable(fix),
    });
    this.showFlagged();
    document.body.dataset.findings = String(rig.result.findings.length);
    this.exportPanel.show(!busy, edited);
    this.comparison.update({ opened: this.opened, rig, edited, busy });
    this.avatarPanel.show(rig.result, !busy && !edited);
    this.editor.enabled = !busy;
    this.editor.mode = this.posePanel.dragRotates ? 'pose' : 'edit';
    if (pickingParent && selected !== null) this.hint.textContent = `Click the joint to hang ${skeleton.names[selected]} from · Esc cancels`;
    document.body.dataset.joints = String(skeleton.parents.length);
    this.viewer.requestRender();
  }

  /** The joints moved out of the body in the warning colour, and the note saying which. */
  private showOutside(): void {
    const skeleton = this.editing.skeleton;
    this.overlay.setOutside(this.outside.joints);
    this.skeletonPanel.setOutsideNote(skeleton ? this.outside.note(skeleton) : null);
    this.viewer.requestRender();
  }

  /** In the Problems look, the joints and bones of the findings (or of the one hovered or picked) in their own colour. */
  private showFlagged(): void {
    const on = this.rig !== null && this.skeletonPanel.look === 'problems';
    const { joints, bones } = flaggedParts(on ? this.findings : [], this.findingsPanel.focus);
    this.overlay.setFlagged(joints, bones);
    this.viewer.requestRender();
  }

  /** A finding's fix, in the edited skeleton's indices, done as the panels' own buttons do it. */
  private applyFix(fix: FindingFix): void {
    const rig = this.rig, skeleton = this.editing.skeleton;
    if (!rig || !skeleton || this.fixUnavailable(fix) !== null) return;
    if (fix.action === 'set-parent') this.editing.setParentOf(fix.joint, fix.parent);
    else if (fix.action === 'set-root') this.editing.makeRoot(fix.joint);
    else if (fix.action === 'reconnect') {
      if (this.outside.allowReconnect(skeleton)) this.requests.reconnect(skeleton, rig.source);
    }
    else this.rigPanel.redetect(fix.detail, fix.symmetry ?? false);  // re-clusters through the panel's recluster event
  }

  /** Why a fix cannot run now, for its button's tooltip; null when it can. */
  private fixUnavailable(fix: FindingFix): string | null {
    if (this.requests.busy) return 'Wait for the running request to finish.';
    if (fix.action !== 'redetect') return null;
    if (this.rig?.source !== 'network') return 'Only a rig from the networks can have its joints found again: rig the model first.';
    return this.rigPanel.canRedetect(fix.detail) ? null : `The level of detail is already at its ${fix.detail === 'lower' ? 'lowest' : 'highest'}.`;
  }

  private legendAndLook(rig: ShownRig, edited: boolean): void {
    const note = rig.showLook(this.skeletonPanel.look, this.editing.selected, edited);
    this.legend.hidden = rig.heatmap.mode !== 'weights';
    this.skeletonPanel.setLookNote(note);
    document.body.dataset.problems = String(rig.problems.total);
  }

  private onPoseChange(): void {
    const skeleton = this.editing.skeleton;
    if (!this.rig || !skeleton || !sameSkeleton(skeleton, this.rig.result.skeleton)) return;
    this.overlay.setPositions(this.pose.jointPositions());
    this.posePanel.refresh();
    this.comparison.poseChanged();
  }

  /** Files are named after the model: "humanoid" for humanoid.glb. */
  private baseName(): string {
    return this.opened!.model.fileName.replace(/\.[^.]+$/, '') || 'model';
  }

  private exportSource() {
    const rig = this.rig;
    if (!rig || !this.opened) return null;
    return {
      rigged: rig.rigged,
      result: rig.result,
      baseName: this.baseName(),
      asIs: <T>(fn: () => Promise<T>) => rig.heatmap.withOriginalLook(() => this.pose.withRestPose(fn)),
    };
  }
}
