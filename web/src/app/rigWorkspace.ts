/**
 * The rigging workspace: everything between a loaded model and a downloaded rig. It owns the
 * state (the model's merged mesh, the rig shown, the edited skeleton, the selection, the undo
 * stack), sends work to the rigging worker through RigClient, and keeps the side panel and the
 * 3D layers (skeleton overlay, heat map, pose, joint editor) in step with that state.
 *
 * A rig comes from the networks ("Rig the model"), from the file itself (a skinned model's own
 * skeleton and weights: to inspect a rig, and the path the tests take before networks exist), or
 * from an update after edits. Edits change only the edited skeleton; the shown rig (its weights,
 * the posable mesh, the exports) changes when an update comes back. Every edit and update is
 * undoable, and so is posing (a gizmo drag, a slider gesture, Reset pose): the undo stack keeps
 * the skeleton and the pose together. document.body.dataset.rig is 'none' | 'running' | 'ready' |
 * 'error' for tests.
 */
import type { Vector3 } from 'three';
import { RigError } from '../core/rigError.ts';
import { buildSkinnedObject, type RiggedObject } from '../export/buildSkinnedObject.ts';
import { extractMesh, type ExtractedMesh } from '../load/extractMesh.ts';
import type { LoadedModel } from '../load/loadModel.ts';
import { readSkeleton } from '../load/readSkeleton.ts';
import type { ClusterOptions } from '../rig/clusterJoints.ts';
import type { RigOptions } from '../rig/rig.ts';
import type { RigResult, Skeleton, StageName, TriangleMesh } from '../rig/types.ts';
import { JointEditor } from '../view/jointEditor.ts';
import { PosePreview, samePose } from '../view/posePreview.ts';
import { SkeletonOverlay } from '../view/skeletonOverlay.ts';
import type { Viewer } from '../view/viewer.ts';
import { WeightHeatmap, rigVertexMaps, type HeatmapMode } from '../view/weightHeatmap.ts';
import { boundingRadius, findWeightProblems, type WeightProblems } from '../view/weightProblems.ts';
import { RigClient } from '../worker/rigClient.ts';
import { AvatarPanel } from './avatarPanel.ts';
import { installEditShortcuts } from './editShortcuts.ts';
import { ExportPanel } from './exportPanel.ts';
import { PosePanel } from './posePanel.ts';
import { RigPanel } from './rigPanel.ts';
import {
  addJoint, cloneSkeleton, deleteJoint, nearestJoint, sameSkeleton, setParent, setRoot, SkeletonEditError, splitBone,
} from './skeletonEdits.ts';
import { capitalise, totalSeconds, userMessage, warningText } from './rigMessages.ts';
import { SkeletonPanel } from './skeletonPanel.ts';
import type { StatusLine } from './statusLine.ts';
import { UndoStack } from './undoStack.ts';

type WorkerResult = RigResult & { learntBandwidth?: number };
/** What undo brings back: the skeleton as edited and the pose of the shown rig (null: at rest). */
interface Snapshot {
  skeleton: Skeleton;
  pose: Float32Array | null;
}
type Progress = (stage: StageName, fraction: number) => void;

interface ShownRig {
  result: RigResult;
  /** Set for network rigs: the detection controls start from it. */
  learntBandwidth?: number;
  source: 'network' | 'file';
  rigged: RiggedObject;
  heatmap: WeightHeatmap;
  problems: WeightProblems;
  /** Of the rig's mesh: sizes the joints. */
  radius: number;
}

/** Longest a request may run before the worker is stopped (large meshes on slow machines). */
const TIME_LIMIT_MS = 300_000;

export class RigWorkspace {
  private readonly overlay = new SkeletonOverlay();
  private readonly pose: PosePreview;
  private readonly editor: JointEditor;
  private readonly rigPanel: RigPanel;
  private readonly skeletonPanel: SkeletonPanel;
  private readonly posePanel: PosePanel;
  private readonly exportPanel: ExportPanel;
  private readonly avatarPanel: AvatarPanel;
  /** The avatar panel is playing a clip on its own object: the rig and its overlay step aside. */
  private avatarPreview = false;
  private readonly undo = new UndoStack<Snapshot>();
  private client: RigClient | null = null;

  private model: LoadedModel | null = null;
  private extracted: ExtractedMesh | null = null;
  /** The merged, fully welded mesh the worker rigs. */
  private mesh: TriangleMesh | null = null;
  private rig: ShownRig | null = null;
  /** The skeleton as edited (a copy of the rig's until the first edit). */
  private skeleton: Skeleton | null = null;
  private drawnSkeleton: Skeleton | null = null;
  private selected: number | null = null;
  private pickingParent = false;
  private busy = false;
  /** What the worker holds for the current model: nothing, a skin-only session, or the joint field too. */
  private session: 'none' | 'skin' | 'network' = 'none';

  constructor(private readonly viewer: Viewer, private readonly status: StatusLine, private readonly hint: HTMLElement, private readonly legend: HTMLElement) {
    this.overlay.visible = false;
    viewer.overlay.add(this.overlay);
    this.pose = new PosePreview(viewer, () => this.onPoseChange());
    this.editor = new JointEditor(viewer.renderer.domElement.parentElement!, viewer.camera, viewer.controls, this.overlay, {
      select: (j) => this.onPick(j),
      dragStart: () => this.startDrag(),
      dragMove: (j, to) => this.onDrag(j, to),
      dragEnd: () => this.refresh(),
      addAt: (at) => this.addJointAt(at),
    });
    this.editor.gizmoActive = (e) => this.pose.gizmoHit(e);
    this.pose.onEdit = (before) => this.posed(before, 'rotate bone');
    this.rigPanel = new RigPanel({
      rig: (options) => this.rigWithNetworks(options),
      cancel: () => this.client?.cancel(),
      showFileRig: () => this.showFileRig(),
      recluster: (options) => this.recluster(options),
    });
    this.skeletonPanel = new SkeletonPanel({
      select: (j) => this.select(j),
      look: () => this.refresh(),
      split: () => this.edit('split bone', (s) => splitBone(s, this.selected!)),
      remove: () => this.removeSelected(),
      pickParent: () => this.togglePickParent(),
      makeRoot: () => this.edit('make root', (s) => ({ skeleton: setRoot(s, this.selected!), joint: this.selected })),
      undo: () => this.undoOrRedo('undo'),
      redo: () => this.undoOrRedo('redo'),
      updateWeights: () => this.updateWeights(),
      reconnect: () => this.reconnect(),
    });
    this.posePanel = new PosePanel(this.pose, () => this.refresh(), (before, label) => this.posed(before, label));
    this.exportPanel = new ExportPanel(() => this.exportSource(), (message) => this.status.show(message, 'error'));
    this.avatarPanel = new AvatarPanel(viewer, {
      source: () => (this.rig && this.model && this.extracted
        ? { object: this.model.object, result: this.rig.result, extracted: this.extracted, baseName: this.model.fileName.replace(/\.[^.]+$/, '') || 'model' }
        : null),
      status: (message, kind) => this.status.show(message, kind),
      previewing: (on) => {
        this.avatarPreview = on;
        if (on) this.pose.stopMotion();
        if (this.rig) this.rig.rigged.group.visible = !on;
        this.refresh();
      },
    });
    installEditShortcuts(document, {
      active: () => this.rig !== null,
      undo: () => this.undoOrRedo('undo'),
      redo: () => this.undoOrRedo('redo'),
      remove: () => this.selected !== null && (this.removeSelected(), true),
      escape: () => {
        if (this.pickingParent) this.pickingParent = false;
        else this.selected = null;
        this.refresh();
      },
    });
    document.body.dataset.rig = 'none';
    this.refresh();
  }

  /** A new model is shown (or none): the previous rig, edits and worker session are dropped. */
  setModel(model: LoadedModel | null): void {
    if (this.busy) this.client?.cancel('a new model was opened');
    this.busy = false;
    this.clearRig();
    this.model = model;
    this.extracted = model ? extractMesh(model.object, { weld: 'all' }) : null;
    // The faces as Int32: the same memory as the merge's indices (all far below 2^31), not a copy.
    const indices = this.extracted?.indices;
    this.mesh = this.extracted && indices ? { positions: this.extracted.positions, faces: new Int32Array(indices.buffer, indices.byteOffset, indices.length) } : null;
    this.skeleton = null;
    this.selected = null;
    this.pickingParent = false;
    this.session = 'none';
    this.undo.clear();
    this.rigPanel.setModel(model !== null, model?.stats.skinned ?? false);
    this.rigPanel.setBusy(false);
    document.body.dataset.rig = 'none';
    this.refresh();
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
    const j = this.skeleton?.names.indexOf(name) ?? -1;
    if (j < 0 || !this.overlay.visible) return null;
    const canvas = this.viewer.renderer.domElement;
    const rect = canvas.getBoundingClientRect();
    const p = this.overlay.jointOnScreen(j, this.viewer.camera, rect.width, rect.height);
    return { x: rect.left + p.x, y: rect.top + p.y };
  }

  // ---------------------------------------------------------------- requests to the worker

  private rigWithNetworks(options: RigOptions): void {
    const mesh = this.mesh;
    if (!mesh) return;
    void this.request('Rigging', ['preprocess', 'joints', 'connectivity', 'skinning'], (c, p) => c.rig(mesh, options, p), (r) => {
      this.session = 'network';
      this.show(r, 'network', null);
      this.status.show(`Rigged: ${r.skeleton.parents.length} joints in ${totalSeconds(r)}.${warningText(r.warnings)}`, r.warnings.length ? 'warning' : 'info');
    });
  }

  private recluster(options: ClusterOptions): void {
    if (this.rig?.source !== 'network' || this.session !== 'network') return;
    void this.request('Finding joints', ['joints', 'connectivity', 'skinning'], (c, p) => c.recluster(options, p), (r) => {
      this.show(r, 'network', 're-detect joints');
      this.status.show(`Joints found again: ${r.skeleton.parents.length} joints.`);
    });
  }

  /** Keeps the edited bones as they are; new weights for them. */
  private updateWeights(): void {
    const skeleton = this.skeleton && cloneSkeleton(this.skeleton);
    const mesh = this.mesh;
    if (!skeleton || !mesh || !this.rig) return;
    const source = this.rig.source;
    const fresh = this.session === 'none';
    void this.request('Computing weights', fresh ? ['preprocess', 'skinning'] : ['skinning'],
      (c, p) => (fresh ? c.skin(mesh, skeleton, p) : c.reskin(skeleton, p)), (r) => {
        if (this.session === 'none') this.session = 'skin';
        this.show(r, source, 'update weights');
        this.status.show(`Weights updated for ${r.skeleton.parents.length} joints.`);
      });
  }

  /** Connects the edited joints into bones anew (BoneNet, RootNet unless a root is kept), then skins. */
  private reconnect(): void {
    const skeleton = this.skeleton && cloneSkeleton(this.skeleton);
    const mesh = this.mesh;
    if (!skeleton || !mesh || !this.rig) return;
    const source = this.rig.source;
    const fresh = this.session === 'none';
    const symmetry = (document.getElementById('symmetry') as HTMLInputElement | null)?.checked ?? true;
    void this.request('Connecting bones', fresh ? ['preprocess', 'connectivity', 'skinning'] : ['connectivity', 'skinning'], async (c, p) => {
      // A reconnect needs a worker session on this mesh; a skin request makes one.
      if (fresh) await c.skin(mesh, skeleton, p);
      return c.reconnect(skeleton.joints.slice(), { symmetry, root: skeleton.root }, p);
    }, (r) => {
      if (this.session === 'none') this.session = 'skin';
      // The joints went in in this order: they keep their names.
      if (r.skeleton.names.length === skeleton.names.length) r.skeleton.names = [...skeleton.names];
      this.show(r, source, 're-connect');
      this.status.show(`Bones re-connected: ${r.skeleton.parents.length} joints, root ${r.skeleton.names[r.skeleton.root]}.`);
    });
  }

  private async request(label: string, stages: StageName[], call: (client: RigClient, progress: Progress) => Promise<WorkerResult>, done: (r: WorkerResult) => void): Promise<void> {
    if (this.busy || !this.model) return;
    const model = this.model;
    this.client ??= new RigClient(() => new Worker(new URL('../worker/rigWorker.ts', import.meta.url), { type: 'module' }), TIME_LIMIT_MS);
    this.busy = true;
    this.pickingParent = false;
    this.pose.stopMotion();
    this.rigPanel.setBusy(true);
    this.rigPanel.startStages(stages);
    this.rigPanel.progress(stages[0]!);
    this.rigPanel.showMessage(`${label}…`);
    this.status.show(`${label} ${model.fileName}…`);
    document.body.dataset.rig = 'running';
    this.refresh();
    try {
      const result = await call(this.client, (stage) => this.rigPanel.progress(stage));
      if (model !== this.model) return;
      this.rigPanel.finishStages(Object.fromEntries(stages.map((s) => [s, result.seconds[s]])));
      this.rigPanel.showMessage(null);
      this.busy = false;
      done(result);
      document.body.dataset.rig = 'ready';
    } catch (error) {
      if (model !== this.model) return;
      this.rigPanel.stopStages();
      const e = error instanceof RigError ? error : new RigError('core', 'INTERNAL', (error as Error)?.message ?? String(error));
      if (e.code === 'CANCELLED' || e.code === 'TIMEOUT' || e.code === 'WORKER_CRASHED') this.session = 'none';
      if (e.code === 'CANCELLED') {
        this.rigPanel.showMessage('Cancelled. Nothing was changed.');
        this.status.show('Cancelled.');
        document.body.dataset.rig = this.rig ? 'ready' : 'none';
      } else {
        const message = userMessage(e);
        this.rigPanel.showMessage(message, 'error');
        this.status.show(message, 'error');
        document.body.dataset.rig = 'error';
        console.error(error);
      }
    } finally {
      if (model === this.model) {
        this.busy = false;
        this.rigPanel.setBusy(false);
        this.refresh();
      }
    }
  }

  /** The skeleton and weights stored in the file itself, shown as a rig (no network involved). */
  private showFileRig(): void {
    if (!this.model || !this.extracted || !this.mesh || this.busy) return;
    try {
      const reading = readSkeleton(this.model.object, { extracted: this.extracted });
      const result: RigResult = {
        mesh: this.mesh,
        vertexMap: Int32Array.from({ length: this.mesh.positions.length / 3 }, (_, v) => v),
        skeleton: reading.skeleton,
        influences: reading.influences,
        seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 },
        warnings: reading.warnings,
      };
      this.show(result, 'file', null);
      this.rigPanel.resetStages();
      this.rigPanel.showMessage(`Showing the rig stored in ${this.model.fileName}.`);
      this.status.show(`${this.model.fileName}: its own rig, ${reading.skeleton.parents.length} joints.${warningText(reading.warnings)}`, reading.warnings.length ? 'warning' : 'info');
      document.body.dataset.rig = 'ready';
    } catch (error) {
      const message = (error as Error).message ?? String(error);
      this.rigPanel.showMessage(message, 'error');
      this.status.show(message, 'error');
      document.body.dataset.rig = 'error';
    }
  }

  // ---------------------------------------------------------------- showing a rig

  /**
   * Shows a rig: builds the posable model, hides the plain one, resets the edited skeleton to the
   * rig's. `undoLabel` null starts a new history (a new rig); otherwise the skeleton before is
   * kept on the undo stack under that name, so an update can be undone like an edit.
   */
  private show(result: WorkerResult, source: ShownRig['source'], undoLabel: string | null): void {
    const model = this.model!;
    const before = this.skeleton;
    this.clearRig();
    const rigged = buildSkinnedObject(model.object, result, { extracted: this.extracted! });
    model.object.visible = false;
    this.viewer.overlay.add(rigged.group);
    this.rig = {
      result,
      learntBandwidth: result.learntBandwidth,
      source,
      rigged,
      heatmap: new WeightHeatmap(rigged.meshes, rigVertexMaps(this.extracted!.parts, result.vertexMap)),
      problems: findWeightProblems(result.mesh.positions, result.influences, result.skeleton),
      radius: boundingRadius(result.mesh.positions),
    };
    if (undoLabel === null) this.undo.clear();
    // The pose belonged to the bones replaced here: undo brings the skeleton back at rest.
    else if (before && !sameSkeleton(before, result.skeleton)) this.undo.push({ skeleton: before, pose: null }, undoLabel);
    this.skeleton = cloneSkeleton(result.skeleton);
    if (this.selected !== null && this.selected >= this.skeleton.parents.length) this.selected = null;
    this.pose.setRig(rigged);
    this.editor.setSurface(result.mesh);
    this.rigPanel.setDetail(source === 'network' ? result.learntBandwidth : undefined, undoLabel !== null);
    if (rigged.warnings.length) this.status.show(rigged.warnings.join('; '), 'warning');
    this.refresh();
  }

  private clearRig(): void {
    this.pose.setRig(null);
    this.editor.setSurface(null);
    if (!this.rig) return;
    this.viewer.overlay.remove(this.rig.rigged.group);
    this.rig.heatmap.dispose();
    for (const mesh of this.rig.rigged.meshes) mesh.geometry.dispose();
    if (this.model) this.model.object.visible = true;
    this.rig = null;
  }

  /** Brings every part of the page in line with the state. Cheap enough to call after any change. */
  private refresh(): void {
    const rig = this.rig;
    const skeleton = this.skeleton;
    this.hint.hidden = !this.pickingParent;
    if (!rig || !skeleton) {
      this.overlay.visible = false;
      this.legend.hidden = true;
      this.editor.enabled = false;
      this.skeletonPanel.hide();
      this.posePanel.hide();
      this.exportPanel.hide();
      this.avatarPanel.hide();
      delete document.body.dataset.joints;
      this.viewer.requestRender();
      return;
    }
    const edited = !sameSkeleton(skeleton, rig.result.skeleton);
    if (this.drawnSkeleton !== skeleton) {
      this.overlay.setSkeleton(skeleton, rig.radius);
      this.drawnSkeleton = skeleton;
    }
    this.overlay.visible = !this.avatarPreview;
    this.overlay.setSelected(this.selected);
    this.posePanel.show(rig.result.skeleton, this.selected, !edited && !this.busy);
    this.overlay.setPositions(edited ? skeleton.joints : this.pose.jointPositions());
    this.showLook(rig, edited);
    this.skeletonPanel.show({
      skeleton,
      selected: this.selected,
      edited,
      busy: this.busy,
      undoLabel: this.undo.undoLabel,
      redoLabel: this.undo.redoLabel,
      pickingParent: this.pickingParent,
    });
    this.exportPanel.show(!this.busy, edited);
    this.avatarPanel.show(rig.result, !this.busy && !edited);
    this.editor.enabled = !this.busy;
    this.editor.mode = this.posePanel.dragRotates ? 'pose' : 'edit';
    if (this.pickingParent && this.selected !== null) this.hint.textContent = `Click the joint to hang ${skeleton.names[this.selected]} from · Esc cancels`;
    document.body.dataset.joints = String(skeleton.parents.length);
    this.viewer.requestRender();
  }

  private showLook(rig: ShownRig, edited: boolean): void {
    const look: HeatmapMode = this.skeletonPanel.look;
    let note: string | null = null;
    if (look !== 'shaded' && edited) {
      rig.heatmap.showShaded();
      note = 'The skeleton was edited: update the rig to see its weights.';
    } else if (look === 'weights') {
      rig.heatmap.showWeights(rig.result.influences, this.selected ?? -1);
      if (this.selected === null) note = 'Select a joint to see how strongly each vertex follows it.';
    } else if (look === 'problems') {
      rig.heatmap.showProblems(rig.problems.flags);
      const p = rig.problems;
      note = p.total === 0
        ? 'No weight problems found.'
        : `${p.total.toLocaleString('en-US')} vertices look wrong: ${p.unweighted} without weight (magenta), ${p.far} following a far joint (red), ${p.spread} spread over more than 4 joints (orange).`;
    } else rig.heatmap.showShaded();
    this.legend.hidden = rig.heatmap.mode !== 'weights';
    this.skeletonPanel.setLookNote(note);
    document.body.dataset.problems = String(rig.problems.total);
  }

  private onPoseChange(): void {
    if (!this.rig || !this.skeleton || !sameSkeleton(this.skeleton, this.rig.result.skeleton)) return;
    this.overlay.setPositions(this.pose.jointPositions());
    this.posePanel.refresh();
  }

  // ---------------------------------------------------------------- selection and edits

  private select(joint: number | null): void {
    this.selected = joint;
    this.refresh();
    document.body.dataset.selected = joint === null || !this.skeleton ? '' : this.skeleton.names[joint]!;
  }

  private onPick(joint: number | null): void {
    if (this.pickingParent) {
      this.pickingParent = false;
      const child = this.selected;
      if (joint !== null && child !== null) this.edit('set parent', (s) => ({ skeleton: setParent(s, child, joint), joint: child }));
      else this.refresh();
      return;
    }
    this.select(joint);
  }

  private startDrag(): void {
    if (!this.skeleton) return;
    // The drag moves the joint in place; the stack keeps the skeleton as it was before.
    this.undo.push({ skeleton: cloneSkeleton(this.skeleton), pose: this.pose.rotations() }, 'move joint');
    this.pose.resetPose();
  }

  private onDrag(j: number, to: Vector3): void {
    const s = this.skeleton;
    if (!s) return;
    s.joints.set([to.x, to.y, to.z], 3 * j);
    this.overlay.setPositions(s.joints);
    this.viewer.requestRender();
  }

  private addJointAt(at: Vector3): void {
    const s = this.skeleton;
    if (!s) return;
    const parent = this.selected ?? nearestJoint(s, at);
    this.edit('add joint', (sk) => addJoint(sk, [at.x, at.y, at.z], parent));
  }

  private removeSelected(): void {
    const j = this.selected;
    if (j === null) return;
    this.edit('delete joint', (s) => ({ skeleton: deleteJoint(s, j), joint: null }));
  }

  private togglePickParent(): void {
    this.pickingParent = !this.pickingParent && this.selected !== null;
    this.refresh();
  }

  /** One undoable edit: `change` returns the new skeleton and the joint to select after it. */
  private edit(label: string, change: (s: Skeleton) => { skeleton: Skeleton; joint: number | null }): void {
    const s = this.skeleton;
    if (!s || this.busy) return;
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
    this.refresh();
  }

  /** The pose was changed by the user (gizmo, slider, reset): undoable, `before` is the pose before. */
  private posed(before: Float32Array | null, label: string): void {
    if (!this.skeleton || samePose(before, this.pose.rotations())) return;
    this.undo.push({ skeleton: cloneSkeleton(this.skeleton), pose: before }, label);
    this.refresh();
  }

  private undoOrRedo(which: 'undo' | 'redo'): void {
    if (!this.skeleton || this.busy) return;
    const current: Snapshot = { skeleton: this.skeleton, pose: this.pose.rotations() };
    const entry = which === 'undo' ? this.undo.undo(current) : this.undo.redo(current);
    if (!entry) return;
    this.skeleton = entry.value.skeleton;
    // A pose fits only the bones of the rig shown, which an edited skeleton no longer matches.
    const posable = this.rig !== null && sameSkeleton(this.skeleton, this.rig.result.skeleton);
    this.pose.setRotations(posable ? entry.value.pose : null);
    if (this.selected !== null && this.selected >= this.skeleton.parents.length) this.selected = null;
    this.pickingParent = false;
    this.status.show(`${which === 'undo' ? 'Undid' : 'Redid'} ${entry.label}.`);
    this.refresh();
  }

  private exportSource() {
    const rig = this.rig;
    const model = this.model;
    if (!rig || !model) return null;
    return {
      rigged: rig.rigged,
      result: rig.result,
      baseName: model.fileName.replace(/\.[^.]+$/, '') || 'model',
      asIs: <T>(fn: () => Promise<T>) => rig.heatmap.withOriginalLook(() => this.pose.withRestPose(fn)),
    };
  }
}
