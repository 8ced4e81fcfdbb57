/**
 * Pointer work on the skeleton in the 3D view, for a mouse, a pen or a finger alike (Pointer
 * Events only): press a joint (or a bone) to select it, drag a joint to move it, Shift- or
 * Alt-click the surface to add a joint inside the body there. Orbiting (one finger or the plain
 * drag of empty space) and pinch or wheel zoom stay with the orbit controls.
 *
 * A dragged joint moves in the plane facing the camera through where it started, so it stays
 * under the pointer. A joint added from the surface goes halfway between where the pointer's ray
 * enters the mesh and where it leaves it again: inside the limb, where joints belong. The editor
 * changes nothing itself; it reports what the user did (the app turns it into undoable edits).
 *
 * Touch gets a wider reach for picking and a larger slop before a press counts as a drag (a
 * fingertip covers many pixels and wobbles); a second finger turns the press into a camera
 * gesture, never a click. Listens on the view's container in the capture phase, so a press on a
 * joint never reaches the orbit controls, or the rotate gizmo: `gizmoActive` tells whether a
 * press lands on one of its handles, and those presses are let through (there is no hover
 * before a touch, so this is asked at the press itself).
 */
import {
  BufferAttribute, BufferGeometry, DoubleSide, Mesh, MeshBasicMaterial, Plane, Raycaster, Vector2, Vector3,
  type PerspectiveCamera,
} from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { TriangleMesh } from '../base/types.ts';
import type { SkeletonOverlay } from './skeletonOverlay.ts';

export type EditorMode = 'edit' | 'pose';

export interface JointEditorEvents {
  /** A joint or bone was clicked (joint), or empty space was (null). */
  select(joint: number | null): void;
  /** A drag of joint j started; moves and the end follow. */
  dragStart(joint: number): void;
  dragMove(joint: number, to: Vector3): void;
  dragEnd(joint: number): void;
  /** A modifier-click on the surface: a new joint would go at `at` (inside the mesh). */
  addAt(at: Vector3): void;
}

/** Pointer travel (CSS px) below which a press counts as a click, by pointer type. */
const CLICK_SLOP_PX = 4;
const TOUCH_SLOP_PX = 10;
/** How much farther than a mouse a finger (or a pen) reaches when picking joints and bones. */
const TOUCH_REACH = 2;
const PEN_REACH = 1.25;

interface Press {
  x: number;
  y: number;
  joint: number | null;
  modifier: boolean;
  dragging: boolean;
  pointerId: number;
  slop: number;
  /** Another pointer went down meanwhile (a pinch or a two-finger pan): not a click. */
  multi: boolean;
  /** The press took a gizmo handle: the gizmo's, never a click (a still press must not deselect). */
  gizmo: boolean;
}

const _ndc = new Vector2();
const _hit = new Vector3();
const _normal = new Vector3();

export class JointEditor {
  mode: EditorMode = 'edit';
  /** False hides nothing but ignores the pointer (no rig shown, a request running). */
  enabled = false;
  /** True when a press at this event lands on a handle of the rotate gizmo: it goes to the gizmo. */
  gizmoActive: (e: PointerEvent) => boolean = () => false;

  private readonly raycaster = new Raycaster();
  private readonly plane = new Plane();
  private surface: Mesh | null = null;
  private press: Press | null = null;

  constructor(
    private readonly element: HTMLElement,
    private readonly camera: PerspectiveCamera,
    private readonly controls: OrbitControls,
    private readonly overlay: SkeletonOverlay,
    private readonly events: JointEditorEvents,
  ) {
    element.addEventListener('pointerdown', this.onDown, { capture: true });
    element.addEventListener('pointermove', this.onMove, { capture: true });
    element.addEventListener('pointerup', this.onUp, { capture: true });
    element.addEventListener('pointercancel', this.onCancel, { capture: true });
  }

  /** The rest-pose mesh that Shift/Alt-clicks add joints inside (world units). */
  setSurface(mesh: TriangleMesh | null): void {
    this.surface?.geometry.dispose();
    this.surface = null;
    if (!mesh) return;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
    // Never drawn, only ray-cast: the faces' own memory read as unsigned, not a copy.
    geometry.setIndex(new BufferAttribute(new Uint32Array(mesh.faces.buffer, mesh.faces.byteOffset, mesh.faces.length), 1));
    geometry.computeBoundingSphere();
    this.surface = new Mesh(geometry, new MeshBasicMaterial({ side: DoubleSide }));
  }

  /** Where a ray through (x, y) CSS px enters and leaves the surface, halfway between; null if it misses. */
  insidePointAt(x: number, y: number, target = new Vector3()): Vector3 | null {
    if (!this.surface) return null;
    this.setRay(x, y);
    const hits = this.raycaster.intersectObject(this.surface, false);
    if (hits.length === 0) return null;
    const entry = hits[0]!;
    // The exit: the next hit on a face turned away from the ray (a nested surface may come first).
    const exit = hits.slice(1).find((h) => h.face && _normal.copy(h.face.normal).dot(this.raycaster.ray.direction) > 0) ?? hits[1];
    return exit ? target.addVectors(entry.point, exit.point).multiplyScalar(0.5) : target.copy(entry.point);
  }

  dispose(): void {
    this.element.removeEventListener('pointerdown', this.onDown, { capture: true });
    this.element.removeEventListener('pointermove', this.onMove, { capture: true });
    this.element.removeEventListener('pointerup', this.onUp, { capture: true });
    this.element.removeEventListener('pointercancel', this.onCancel, { capture: true });
    this.setSurface(null);
  }

  private readonly onDown = (e: PointerEvent): void => {
    if (!this.enabled) return;
    const press = this.press;
    if (press) {
      // A second finger: while a joint is held it is kept from the camera; otherwise the camera
      // gesture (pinch, two-finger pan) goes on and the first press is no click any more.
      press.multi = true;
      if (this.owns(press)) {
        e.stopPropagation();
        e.preventDefault();
      }
      return;
    }
    if (e.button !== 0) return;
    const { x, y } = this.local(e);
    const modifier = e.shiftKey || e.altKey;
    const reach = e.pointerType === 'touch' ? TOUCH_REACH : e.pointerType === 'pen' ? PEN_REACH : 1;
    const gizmo = this.gizmoActive(e);
    const hit = gizmo ? null : this.overlay.pick(x, y, this.camera, this.width, this.height, reach);
    const slop = e.pointerType === 'touch' ? TOUCH_SLOP_PX : CLICK_SLOP_PX;
    this.press = { x, y, joint: hit?.joint ?? null, modifier, dragging: false, pointerId: e.pointerId, slop, multi: false, gizmo };
    // Presses on the skeleton, and modifier-clicks in edit mode, are ours; the rest orbit.
    if (this.owns(this.press)) {
      e.stopPropagation();
      e.preventDefault();
      this.element.setPointerCapture(e.pointerId);
    }
  };

  private readonly onMove = (e: PointerEvent): void => {
    const press = this.press;
    if (!press || e.pointerId !== press.pointerId || press.joint === null || this.mode !== 'edit' || press.modifier) return;
    e.stopPropagation();
    const { x, y } = this.local(e);
    if (!press.dragging) {
      if (Math.hypot(x - press.x, y - press.y) < press.slop) return;
      press.dragging = true;
      this.controls.enabled = false;
      const start = this.overlay.jointPosition(press.joint, _hit);
      this.plane.setFromNormalAndCoplanarPoint(this.camera.getWorldDirection(_normal), start);
      this.events.select(press.joint);
      this.events.dragStart(press.joint);
    }
    this.setRay(x, y);
    if (this.raycaster.ray.intersectPlane(this.plane, _hit)) this.events.dragMove(press.joint, _hit);
  };

  private readonly onUp = (e: PointerEvent): void => {
    const press = this.press;
    if (!press || e.pointerId !== press.pointerId) return;
    this.press = null;
    if (this.element.hasPointerCapture(e.pointerId)) this.element.releasePointerCapture(e.pointerId);
    const { x, y } = this.local(e);
    const click = !press.multi && !press.gizmo && Math.hypot(x - press.x, y - press.y) < press.slop;
    if (press.dragging) {
      this.controls.enabled = true;
      this.events.dragEnd(press.joint!);
      return;
    }
    if (!click) return; // an orbit or pan
    if (press.modifier && this.mode === 'edit') {
      const at = this.insidePointAt(x, y);
      if (at) this.events.addAt(at);
      return;
    }
    this.events.select(press.joint);
  };

  private readonly onCancel = (e: PointerEvent): void => {
    if (!this.press || e.pointerId !== this.press.pointerId) return;
    if (this.press.dragging) {
      this.controls.enabled = true;
      this.events.dragEnd(this.press.joint!);
    }
    this.press = null;
  };

  /** Presses on the skeleton, and modifier-clicks in edit mode, are the editor's. */
  private owns(press: Press): boolean {
    return press.joint !== null || (press.modifier && this.mode === 'edit');
  }

  private get width(): number {
    return this.element.clientWidth;
  }

  private get height(): number {
    return this.element.clientHeight;
  }

  private local(e: PointerEvent): { x: number; y: number } {
    const rect = this.element.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  }

  private setRay(x: number, y: number): void {
    _ndc.set((x / this.width) * 2 - 1, 1 - (y / this.height) * 2);
    this.raycaster.setFromCamera(_ndc, this.camera);
  }
}
