/**
 * Posing the rigged model to judge its weights: rotate one bone by angles or by dragging its rings
 * with a mouse, pen or finger (three's TransformControls in rotate mode, on the bone itself), or
 * play the motion test clip in a loop through an AnimationMixer. The rest pose is the identity
 * rotation on every bone (as buildSkinnedObject makes them), so "reset" and "rotation" are just
 * the bones' local rotations, and a pose is all of them (rotations(), setRotations(): what the
 * app's undo keeps). A finished gizmo drag that turned the bone is reported through `onEdit`
 * with the pose before it.
 *
 * The view renders on demand: while the clip plays, this drives frames itself; every change is
 * reported through onChange (the app moves the skeleton overlay and asks for a frame).
 */
import { AnimationMixer, Euler, MathUtils, Vector2, Vector3, type AnimationAction, type AnimationClip, type Bone } from 'three';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { Viewer } from './viewer.ts';

export type Angles = [number, number, number];

const _euler = new Euler();
const _p = new Vector3();
const _ndc = new Vector2();

export class PosePreview {
  private rigged: RiggedObject | null = null;
  private mixer: AnimationMixer | null = null;
  private action: AnimationAction | null = null;
  private frame = 0;
  private lastTime = 0;
  private readonly gizmo: TransformControls;
  private attached: number | null = null;
  private gizmoOn = false;
  /** The pose when the current gizmo drag started (null: at rest; undefined: no drag). */
  private dragStart: Float32Array | null | undefined;
  /** A gizmo drag turned a bone: `before` is the pose it started from (rotations(); null: rest). */
  onEdit: (before: Float32Array | null) => void = () => {};

  constructor(private readonly viewer: Viewer, private readonly onChange: () => void) {
    this.gizmo = new TransformControls(viewer.camera, viewer.renderer.domElement);
    this.gizmo.setMode('rotate');
    this.gizmo.setSpace('local');
    this.gizmo.size = 0.75;
    this.gizmo.addEventListener('dragging-changed', (e) => {
      viewer.controls.enabled = !(e as unknown as { value: boolean }).value;
    });
    this.gizmo.addEventListener('change', () => viewer.requestRender());
    this.gizmo.addEventListener('objectChange', () => this.onChange());
    this.gizmo.addEventListener('mouseDown', () => {
      this.dragStart = this.rotations();
    });
    this.gizmo.addEventListener('mouseUp', () => {
      const before = this.dragStart;
      this.dragStart = undefined;
      if (before !== undefined && !samePose(before, this.rotations())) this.onEdit(before);
    });
    viewer.overlay.add(this.gizmo.getHelper());
  }

  /** The rig to pose (its group is shown by the app), or null. Stops the clip, rest pose. */
  setRig(rigged: RiggedObject | null): void {
    this.stopMotion();
    this.mixer?.uncacheRoot(this.mixer.getRoot());
    this.mixer = null;
    this.rigged = rigged;
    this.attach(null);
    this.resetPose();
  }

  get playing(): boolean {
    return this.action !== null;
  }

  /**
   * True when a press at this pointer event lands on a gizmo handle (it rotates then, not
   * selects). Asked at the press: a finger has no hover to go by.
   */
  gizmoHit(e: { clientX: number; clientY: number }): boolean {
    if (!this.gizmoOn || this.attached === null || !this.gizmo.object || this.gizmo.dragging) return false;
    const rect = this.viewer.renderer.domElement.getBoundingClientRect();
    if (!(rect.width > 0 && rect.height > 0)) return false;
    _ndc.set(((e.clientX - rect.left) / rect.width) * 2 - 1, 1 - ((e.clientY - rect.top) / rect.height) * 2);
    // The handles are placed (and sized to the view) when drawn: bring them up to date first.
    this.gizmo.getHelper().updateMatrixWorld(true);
    // pointerHover takes three's own pointer record (normalised device coordinates), typed as an event.
    this.gizmo.pointerHover({ x: _ndc.x, y: _ndc.y, button: 0 } as unknown as PointerEvent);
    return this.gizmo.axis !== null;
  }

  /** Which handle (three's axis name: 'X', 'Y', 'Z', 'E', 'XYZE') a press at client (x, y) would take, or null. For tests. */
  gizmoAxisAt(clientX: number, clientY: number): string | null {
    return this.gizmoHit({ clientX, clientY }) ? this.gizmo.axis : null;
  }

  /** Shows the rotate gizmo on the selected bone (when on and a bone is selected). */
  setGizmo(on: boolean): void {
    this.gizmoOn = on;
    this.attach(this.attached);
  }

  /** Which joint's bone the gizmo and the angles act on. */
  attach(joint: number | null): void {
    this.attached = joint;
    const bone = joint !== null ? this.rigged?.bones[joint] : undefined;
    if (bone && this.gizmoOn && !this.playing) this.gizmo.attach(bone);
    else this.gizmo.detach();
    this.viewer.requestRender();
  }

  /** Local rotation of joint j's bone, degrees (XYZ order). */
  angles(joint: number): Angles {
    const bone = this.rigged?.bones[joint];
    if (!bone) return [0, 0, 0];
    _euler.setFromQuaternion(bone.quaternion, 'XYZ');
    return [MathUtils.radToDeg(_euler.x), MathUtils.radToDeg(_euler.y), MathUtils.radToDeg(_euler.z)];
  }

  setAngles(joint: number, degrees: Angles): void {
    const bone = this.rigged?.bones[joint];
    if (!bone) return;
    this.stopMotion();
    bone.quaternion.setFromEuler(_euler.set(...(degrees.map(MathUtils.degToRad) as Angles), 'XYZ'));
    this.changed();
  }

  /** Every bone back to its rest rotation. */
  resetPose(): void {
    this.stopMotion();
    for (const bone of this.rigged?.bones ?? []) bone.quaternion.identity();
    this.changed();
  }

  /** Every bone's local rotation (#J x 4 quaternions, x y z w), or null at rest. */
  rotations(): Float32Array | null {
    if (!this.posed) return null;
    const bones = this.rigged?.bones ?? [];
    const out = new Float32Array(bones.length * 4);
    bones.forEach((bone, j) => bone.quaternion.toArray(out, 4 * j));
    return out;
  }

  /** Puts a pose from rotations() back (null or one of another rig: the rest pose). */
  setRotations(rotations: Float32Array | null): void {
    const bones = this.rigged?.bones ?? [];
    this.stopMotion();
    if (!rotations || rotations.length !== bones.length * 4) for (const bone of bones) bone.quaternion.identity();
    else bones.forEach((bone, j) => bone.quaternion.fromArray(rotations, 4 * j));
    this.changed();
  }

  /** True when some bone is turned away from rest. */
  get posed(): boolean {
    return (this.rigged?.bones ?? []).some((b) => Math.abs(b.quaternion.w) < 1 - 1e-9);
  }

  /** Plays `clip` on the rig, looping, until stopMotion(). */
  playMotion(clip: AnimationClip): void {
    if (!this.rigged) return;
    this.stopMotion();
    this.gizmo.detach();
    this.mixer ??= new AnimationMixer(this.rigged.group);
    this.action = this.mixer.clipAction(clip);
    this.action.play();
    this.lastTime = performance.now();
    const tick = (time: number) => {
      if (!this.mixer || !this.action) return;
      this.mixer.update(Math.min(0.1, Math.max(0, (time - this.lastTime) / 1000)));
      this.lastTime = time;
      this.changed();
      this.viewer.renderNow();
      this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
  }

  /** Stops the clip, back in the pose before it. */
  stopMotion(): void {
    if (!this.action) return;
    cancelAnimationFrame(this.frame);
    this.action.stop();
    this.mixer?.uncacheAction(this.action.getClip());
    this.action = null;
    for (const bone of this.rigged?.bones ?? []) bone.quaternion.identity();
    this.attach(this.attached);
    this.changed();
  }

  /** World positions of the joints as posed now (#J x 3). */
  jointPositions(): Float32Array {
    const bones = this.rigged?.bones ?? [];
    const out = new Float32Array(bones.length * 3);
    this.rigged?.group.updateMatrixWorld(true);
    bones.forEach((bone: Bone, j) => out.set(bone.getWorldPosition(_p).toArray(), 3 * j));
    return out;
  }

  /** Runs fn with every bone at rest (an export must not bake a pose in), then puts the pose back. */
  async withRestPose<T>(fn: () => Promise<T>): Promise<T> {
    const bones = this.rigged?.bones ?? [];
    const saved = bones.map((b) => b.quaternion.clone());
    const wasPlaying = this.action;
    if (wasPlaying) wasPlaying.paused = true;
    for (const bone of bones) bone.quaternion.identity();
    this.rigged?.group.updateMatrixWorld(true);
    try {
      return await fn();
    } finally {
      bones.forEach((b, i) => b.quaternion.copy(saved[i]!));
      if (wasPlaying) wasPlaying.paused = false;
      this.rigged?.group.updateMatrixWorld(true);
    }
  }

  dispose(): void {
    this.setRig(null);
    this.viewer.overlay.remove(this.gizmo.getHelper());
    this.gizmo.dispose();
  }

  private changed(): void {
    this.onChange();
    this.viewer.requestRender();
  }
}

/** Two poses (rotations()) alike: both at rest, or every rotation the same. */
export function samePose(a: Float32Array | null, b: Float32Array | null): boolean {
  if (!a || !b) return a === b;
  return a.length === b.length && a.every((v, i) => v === b[i]);
}
