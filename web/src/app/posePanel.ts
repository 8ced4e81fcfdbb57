/**
 * The "Pose" section of the side panel: three rotation sliders (degrees, XYZ, local to the bone's
 * rest frame) for the selected bone, the "rotate by dragging" switch (three's rotate gizmo on the
 * bone, for mouse, pen and touch), the motion test (one click plays export's motionTestClip in a
 * loop; the button then stops it) and Reset pose. It drives a PosePreview; posing needs an
 * up-to-date rig (not an edited skeleton whose bones no longer match the weights). A slider
 * gesture (from the first move to its release) and Reset pose are reported through onPoseEdit
 * with the pose before them, so the app can undo them.
 */
import type { Skeleton } from '../base/types.ts';
import { motionTestClip } from '../export/motionTest.ts';
import { samePose, type Angles, type PosePreview } from '../view/posePreview.ts';

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

export class PosePanel {
  private readonly section = byId<HTMLElement>('pose-section');
  private readonly gizmo = byId<HTMLInputElement>('pose-gizmo');
  private readonly sliders = (['x', 'y', 'z'] as const).map((axis) => ({
    input: byId<HTMLInputElement>(`pose-${axis}`),
    value: byId<HTMLOutputElement>(`pose-${axis}-value`),
  }));
  private readonly motion = byId<HTMLButtonElement>('motion-test');
  private readonly reset = byId<HTMLButtonElement>('pose-reset');
  private joint: number | null = null;
  private skeleton: Skeleton | null = null;
  private enabled = false;
  /** The pose when the slider gesture going on began (undefined: none going on). */
  private sliderStart: Float32Array | null | undefined;

  /**
   * onMouseMode: the gizmo was switched on or off (the joint editor then stops / starts dragging joints);
   * onPoseEdit: a slider gesture or Reset pose changed the pose, `before` is the pose before it.
   */
  constructor(private readonly pose: PosePreview, onMouseMode: (rotate: boolean) => void,
    private readonly onPoseEdit: (before: Float32Array | null, label: string) => void = () => {}) {
    for (const { input } of this.sliders) {
      input.addEventListener('input', () => {
        if (this.joint === null) return;
        if (this.sliderStart === undefined) this.sliderStart = this.pose.rotations();
        this.pose.setAngles(this.joint, this.sliders.map((s) => Number(s.input.value)) as Angles);
        this.refresh();
      });
      input.addEventListener('change', () => this.endSliderGesture());
    }
    this.gizmo.addEventListener('change', () => {
      this.pose.setGizmo(this.gizmo.checked);
      onMouseMode(this.gizmo.checked);
    });
    this.motion.addEventListener('click', () => {
      if (this.pose.playing) this.pose.stopMotion();
      else if (this.skeleton) this.pose.playMotion(motionTestClip(this.skeleton));
      this.refresh();
    });
    this.reset.addEventListener('click', () => {
      this.endSliderGesture();
      const before = this.pose.rotations();
      this.pose.resetPose();
      if (before) this.onPoseEdit(before, 'reset pose');
      this.refresh();
    });
  }

  private endSliderGesture(): void {
    const before = this.sliderStart;
    this.sliderStart = undefined;
    if (before !== undefined && !samePose(before, this.pose.rotations())) this.onPoseEdit(before, 'rotate bone');
  }

  hide(): void {
    this.sliderStart = undefined;
    this.pose.stopMotion();
    this.section.hidden = true;
  }

  /**
   * skeleton: the rig's (the one its bones were built from); joint: the selected one;
   * enabled: false while the skeleton is edited or a request runs (the pose is reset then).
   */
  show(skeleton: Skeleton, joint: number | null, enabled: boolean): void {
    this.section.hidden = false;
    this.skeleton = skeleton;
    this.joint = joint;
    if (!enabled && this.enabled !== enabled) this.pose.resetPose();
    this.enabled = enabled;
    this.pose.attach(enabled ? joint : null);
    this.refresh();
  }

  /** Re-reads the angles (after the gizmo turned the bone) and the buttons' states. */
  refresh(): void {
    const angles = this.joint !== null ? this.pose.angles(this.joint) : [0, 0, 0];
    const sliderOff = !this.enabled || this.joint === null || this.pose.playing;
    this.sliders.forEach(({ input, value }, i) => {
      const a = Math.round(angles[i]!);
      input.disabled = sliderOff;
      if (document.activeElement !== input) input.value = String(a);
      value.textContent = `${Math.round(Number(input.value))}°`;
    });
    this.gizmo.disabled = !this.enabled;
    this.motion.disabled = !this.enabled;
    this.motion.textContent = this.pose.playing ? 'Stop' : 'Motion test';
    this.motion.classList.toggle('is-active', this.pose.playing);
    this.reset.disabled = !this.enabled;
  }

  /** Drags in the view turn the selected bone (the gizmo is on), rather than move joints. */
  get dragRotates(): boolean {
    return this.gizmo.checked && this.enabled;
  }
}
