/**
 * "Compare with the file's weights": for a model that comes with its own skeleton and weights.
 * With the file's rig shown, the section offers to compute our weights for that same skeleton
 * (the Update weights request); once they are shown, it toggles the mesh between our weights and
 * the file's in the same pose (view/weightComparison.ts) and says how far apart the two surfaces
 * are at the worst vertex under the pose now, as a share of the model's height, with the vertices
 * that differ most marked. At rest both are the rest mesh, so the figure means something once
 * the model is posed or the motion test plays; it follows the pose at most every MEASURE_MS.
 */
import { RigError } from '../base/rigError.ts';
import { sameSkeleton } from '../base/skeletonEdits.ts';
import type { RigResult } from '../base/types.ts';
import { fileRig } from '../pipeline/fileRig.ts';
import type { OpenedModel } from '../pipeline/openModel.ts';
import { riggedObject } from '../pipeline/riggedObject.ts';
import { WeightComparison, type ShownWeights } from '../view/weightComparison.ts';
import type { Viewer } from '../view/viewer.ts';
import type { ShownRig } from './shownRig.ts';

const MEASURE_MS = 200;

export interface ComparisonState {
  opened: OpenedModel | null;
  rig: ShownRig | null;
  /** The skeleton was edited since the rig shown. */
  edited: boolean;
  busy: boolean;
}

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

export class FileWeightsComparison {
  private readonly section = byId<HTMLElement>('compare-section');
  private readonly note = byId<HTMLParagraphElement>('compare-note');
  private readonly reskin = byId<HTMLButtonElement>('compare-reskin');
  private readonly choice = byId<HTMLElement>('compare-choice');
  private readonly distance = byId<HTMLParagraphElement>('compare-distance');
  private readonly inputs = [...document.querySelectorAll<HTMLInputElement>('input[name="compare-shown"]')];
  /** The file's own rig of the opened model, read once per model. */
  private file: { opened: OpenedModel; rig: RigResult | null } | null = null;
  private comparison: { rig: ShownRig; view: WeightComparison; height: number } | null = null;
  private lastMeasure = -Infinity;
  private timer: ReturnType<typeof setTimeout> | null = null;

  /** `computeOurs`: skin the file's skeleton with our network (the shown rig's skeleton). */
  constructor(private readonly viewer: Viewer, computeOurs: () => void) {
    this.reskin.addEventListener('click', () => computeOurs());
    for (const input of this.inputs) input.addEventListener('change', () => input.checked && this.showWeights(input.value as ShownWeights));
  }

  /** Brings the section and the comparison in line with the rig shown. */
  update({ opened, rig, edited, busy }: ComparisonState): void {
    const file = opened && rig && !edited && rig.source === 'file' ? this.fileRigOf(opened) : null;
    const comparable = file !== null && sameSkeleton(file.skeleton, rig!.result.skeleton);
    // The file's rig itself is shown on the opened mesh; weights from the worker come on their own copy of it.
    const ours = comparable && rig!.result.mesh !== opened!.mesh;
    if (!ours || this.comparison?.rig !== rig) this.stop();
    this.section.hidden = !comparable;
    if (!comparable) return;
    this.reskin.hidden = ours;
    this.reskin.disabled = busy;
    this.choice.hidden = !ours;
    this.distance.hidden = !ours;
    this.note.textContent = ours
      ? "Our weights on the file's skeleton. Pose the model or play the motion test to see where they part from the file's (marked in magenta)."
      : "Compute our network's weights for this file's skeleton, then compare them with the file's own in any pose.";
    if (ours && !this.comparison) {
      const view = new WeightComparison(this.viewer, rig!.rigged, riggedObject(opened!, file!));
      this.comparison = { rig: rig!, view, height: heightOf(opened!.mesh.positions) };
      this.setChoice('ours');
      this.measure();
    }
  }

  /** The pose changed: measure again soon (at most every MEASURE_MS, the last pose measured). */
  poseChanged(): void {
    if (!this.comparison || this.timer !== null) return;
    const wait = this.lastMeasure + MEASURE_MS - performance.now();
    if (wait <= 0) this.measure();
    else this.timer = setTimeout(() => this.measure(), wait);
  }

  private showWeights(which: ShownWeights): void {
    if (!this.comparison) return;
    this.comparison.view.show(which);
    document.body.dataset.compare = which;
    this.measure();
  }

  private setChoice(which: ShownWeights): void {
    for (const input of this.inputs) input.checked = input.value === which;
    this.showWeights(which);
  }

  private measure(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    const c = this.comparison;
    if (!c) return;
    this.lastMeasure = performance.now();
    const { worst, marked } = c.view.measure();
    const share = (100 * worst) / c.height;
    this.distance.textContent = `Worst vertex apart in this pose: ${share.toFixed(2)}% of the model's height` +
      (marked ? ` (${marked.toLocaleString('en-US')} vertices within half of that marked).` : '.');
    document.body.dataset.compareWorst = String(share);
  }

  private stop(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    if (!this.comparison) return;
    this.comparison.view.dispose();
    this.comparison = null;
    delete document.body.dataset.compare;
    delete document.body.dataset.compareWorst;
  }

  private fileRigOf(opened: OpenedModel): RigResult | null {
    if (this.file?.opened !== opened) {
      let rig: RigResult | null = null;
      try {
        rig = opened.model.stats.skinned ? fileRig(opened) : null;
      } catch (error) {
        if (!(error instanceof RigError)) throw error;
        rig = null;  // a skin the reader cannot use: nothing to compare with
      }
      this.file = { opened, rig };
    }
    return this.file.rig;
  }
}

/** The model's extent along the view's up axis (y), at rest. */
function heightOf(positions: Float32Array): number {
  let lo = Infinity, hi = -Infinity;
  for (let i = 1; i < positions.length; i += 3) {
    lo = Math.min(lo, positions[i]!);
    hi = Math.max(hi, positions[i]!);
  }
  return hi > lo ? hi - lo : 1;
}
