/**
 * The skeleton drawn over the model: a sphere per joint, a slim octahedral bone (as in Blender)
 * from each parent to its child, the root larger and in its own colour, the selected joint and its
 * bones highlighted. Drawn on top of the mesh (no depth test, late render order), so joints inside
 * the body stay visible and pickable. Joints and bones a structural finding is about can be flagged
 * in a colour of their own (the Problems look), which the selection still overrides. A joint moved
 * out of the body is drawn, with its bones, in a warning colour that overrides even the selection
 * (it is the dragged joint, and so the selected one, while the warning matters most).
 *
 * Picking is done in screen space, with a tolerance in pixels, rather than by ray-casting the
 * small spheres: a joint is easy to hit whatever the zoom, and a bone (parent -> child) picks its
 * parent, the joint whose rotation swings it (the weights shown for a joint are those of its bones).
 * Sizes follow the model's bounding radius. Positions come from a Skeleton (rest) or from posed
 * bones (setPositions), in world units.
 */
import {
  BufferGeometry, Color, Float32BufferAttribute, Group, Mesh, MeshBasicMaterial, Quaternion, SphereGeometry, Vector2, Vector3,
  type Camera,
} from 'three';
import type { Skeleton } from '../base/types.ts';

export const JOINT_COLOR = 0xffb03a;
export const ROOT_COLOR = 0xff5c8a;
export const SELECTED_COLOR = 0x6dffa8;
/** Cyan: apart from the joints' orange, the root's pink, the selection's green and the problem heat map's reds. */
export const FLAGGED_COLOR = 0x2ee6ff;
/** Red: a joint outside the body, apart from the joints' orange, the root's pink, the selection's green and the flag's cyan. */
export const OUTSIDE_COLOR = 0xff2a2a;
const BONE_COLOR = 0xf0c27a;
/** The darker faces of a bone, as a share of its colour. */
const BONE_SHADE = 0.55;
/** Joint sphere radius as a share of the model's bounding radius; the root is 1.6x that. */
const JOINT_SIZE = 0.017;
const ROOT_SCALE = 1.6;
/** Screen distance within which a click hits a joint / a bone, in CSS pixels. */
const JOINT_PICK_PX = 12;
const BONE_PICK_PX = 6;
const RENDER_ORDER = 1000;

export interface OverlayPick {
  joint: number;
  /** 'joint': the sphere was hit; 'bone': a bone below `joint` was. */
  kind: 'joint' | 'bone';
}

const _a = new Vector3();
const _b = new Vector3();
const _direction = new Vector3();
const _up = new Vector3(0, 1, 0);
const _q = new Quaternion();
const _screenA = new Vector2();
const _screenB = new Vector2();
const _pointer = new Vector2();
const _ndc = new Vector3();

export class SkeletonOverlay extends Group {
  private readonly sphere = new SphereGeometry(1, 20, 14);
  private readonly boneShape = octahedralBone();
  private readonly materials = {
    joint: overlayMaterial(JOINT_COLOR),
    root: overlayMaterial(ROOT_COLOR),
    selected: overlayMaterial(SELECTED_COLOR),
    bone: overlayMaterial(BONE_COLOR, 0.85, true),
    selectedBone: overlayMaterial(SELECTED_COLOR, 0.9, true),
    flagged: overlayMaterial(FLAGGED_COLOR),
    flaggedBone: overlayMaterial(FLAGGED_COLOR, 0.95, true),
    outside: overlayMaterial(OUTSIDE_COLOR),
    outsideBone: overlayMaterial(OUTSIDE_COLOR, 0.95, true),
  };
  private jointMeshes: Mesh[] = [];
  /** boneMeshes[j]: the bone from parents[j] to j, or null at the root. */
  private boneMeshes: (Mesh | null)[] = [];
  private parents = new Int32Array(0);
  private root = -1;
  private positions = new Float32Array(0);
  private jointRadius = 0.01;
  private selected: number | null = null;
  private flaggedJoints: ReadonlySet<number> = new Set();
  /** By child joint, as bones are named. */
  private flaggedBones: ReadonlySet<number> = new Set();
  private outsideJoints: ReadonlySet<number> = new Set();

  constructor() {
    super();
    this.name = 'skeleton overlay';
  }

  get jointCount(): number {
    return this.parents.length;
  }

  /** Rebuilds the drawing for a skeleton; `modelRadius` sizes joints and bones. */
  setSkeleton(skeleton: Skeleton, modelRadius: number): void {
    this.clearMeshes();
    this.parents = skeleton.parents.slice();
    this.root = skeleton.root;
    this.jointRadius = Math.max(modelRadius, 1e-6) * JOINT_SIZE;
    for (let j = 0; j < this.parents.length; j++) {
      const joint = new Mesh(this.sphere, this.materials.joint);
      joint.renderOrder = RENDER_ORDER + 1;
      joint.name = `joint ${skeleton.names[j]}`;
      this.jointMeshes.push(joint);
      this.add(joint);
      const bone = this.parents[j]! >= 0 ? new Mesh(this.boneShape, this.materials.bone) : null;
      if (bone) {
        bone.renderOrder = RENDER_ORDER;
        this.add(bone);
      }
      this.boneMeshes.push(bone);
    }
    if (this.selected !== null && this.selected >= this.parents.length) this.selected = null;
    this.setPositions(skeleton.joints);
    this.restyle();
  }

  /** Moves joints and bones to new positions (#J x 3, world), e.g. of posed bones. */
  setPositions(positions: ArrayLike<number>): void {
    this.positions = Float32Array.from(positions);
    for (let j = 0; j < this.jointMeshes.length; j++) {
      const mesh = this.jointMeshes[j]!;
      mesh.position.fromArray(this.positions, 3 * j);
      mesh.scale.setScalar(this.jointRadius * (j === this.root ? ROOT_SCALE : 1));
      const bone = this.boneMeshes[j];
      if (!bone) continue;
      _a.fromArray(this.positions, 3 * this.parents[j]!);
      _b.fromArray(this.positions, 3 * j);
      _direction.subVectors(_b, _a);
      const length = _direction.length();
      bone.visible = length > 1e-9;
      if (!bone.visible) continue;
      // Width grows with length but stays slimmer than the joints at either end.
      const width = Math.min(0.09 * length, this.jointRadius * 0.9);
      bone.position.copy(_a);
      bone.quaternion.copy(_q.setFromUnitVectors(_up, _direction.divideScalar(length)));
      bone.scale.set(width, length, width);
    }
    this.updateMatrixWorld(true);
  }

  /** World position of joint j as drawn now. */
  jointPosition(j: number, target = new Vector3()): Vector3 {
    return target.fromArray(this.positions, 3 * j);
  }

  setSelected(joint: number | null): void {
    this.selected = joint !== null && joint >= 0 && joint < this.jointCount ? joint : null;
    this.restyle();
  }

  /** Joints and bones (a bone by its child joint) to draw flagged; empty sets for none. */
  setFlagged(joints: ReadonlySet<number>, bones: ReadonlySet<number>): void {
    this.flaggedJoints = joints;
    this.flaggedBones = bones;
    this.restyle();
  }

  /** Joints outside the body: drawn, with the bones to and from them, in the warning colour. */
  setOutside(joints: ReadonlySet<number>): void {
    this.outsideJoints = joints;
    this.restyle();
  }

  /** Joint j's centre in CSS pixels from the top-left of a canvas of `width` x `height`. */
  jointOnScreen(j: number, camera: Camera, width: number, height: number, target = new Vector2()): Vector2 {
    return toScreen(this.jointPosition(j, _a), camera, width, height, target);
  }

  /**
   * The joint or bone under a pointer at (x, y) CSS pixels in a canvas of width x height.
   * `reach` scales the pixel tolerances (a fingertip is less precise than a mouse).
   */
  pick(x: number, y: number, camera: Camera, width: number, height: number, reach = 1): OverlayPick | null {
    _pointer.set(x, y);
    let best: OverlayPick | null = null;
    let bestDistance = Infinity;
    for (let j = 0; j < this.jointCount; j++) {
      this.jointPosition(j, _a);
      if (behindCamera(_a, camera)) continue;
      const within = JOINT_PICK_PX * reach * (j === this.root ? 1.3 : 1);
      const d = toScreen(_a, camera, width, height, _screenA).distanceTo(_pointer);
      if (d < within && d < bestDistance) [best, bestDistance] = [{ joint: j, kind: 'joint' }, d];
    }
    if (best) return best;
    for (let j = 0; j < this.jointCount; j++) {
      const p = this.parents[j]!;
      if (p < 0) continue;
      if (behindCamera(this.jointPosition(p, _a), camera) || behindCamera(this.jointPosition(j, _b), camera)) continue;
      toScreen(_a, camera, width, height, _screenA);
      toScreen(_b, camera, width, height, _screenB);
      const d = distanceToScreenSegment(_pointer, _screenA, _screenB);
      if (d < BONE_PICK_PX * reach && d < bestDistance) [best, bestDistance] = [{ joint: p, kind: 'bone' }, d];
    }
    return best;
  }

  /** Frees the shared geometries and materials too (Object3D's own dispose only announces it). */
  override dispose(): void {
    this.clearMeshes();
    this.sphere.dispose();
    this.boneShape.dispose();
    for (const material of Object.values(this.materials)) material.dispose();
    super.dispose();
  }

  private restyle(): void {
    const s = this.selected;
    const m = this.materials;
    this.jointMeshes.forEach((mesh, j) => {
      mesh.material = this.outsideJoints.has(j) ? m.outside : j === s ? m.selected : this.flaggedJoints.has(j) ? m.flagged : j === this.root ? m.root : m.joint;
    });
    this.boneMeshes.forEach((mesh, j) => {
      const outside = this.outsideJoints.has(j) || this.outsideJoints.has(this.parents[j]!);
      if (mesh) mesh.material = outside ? m.outsideBone : s !== null && this.parents[j] === s ? m.selectedBone : this.flaggedBones.has(j) ? m.flaggedBone : m.bone;
    });
  }

  private clearMeshes(): void {
    for (const mesh of [...this.jointMeshes, ...this.boneMeshes]) if (mesh) this.remove(mesh);
    this.jointMeshes = [];
    this.boneMeshes = [];
  }
}

function overlayMaterial(color: number, opacity = 1, vertexShade = false): MeshBasicMaterial {
  return new MeshBasicMaterial({
    color,
    transparent: true,
    opacity,
    depthTest: false,
    depthWrite: false,
    vertexColors: vertexShade,
  });
}

/**
 * A unit bone along +y: head at the origin, tail at (0, 1, 0), widest (radius 1) a tenth of the way
 * up, four-sided. Faces get two tones by vertex colour so the shape reads without lights.
 */
function octahedralBone(): BufferGeometry {
  const head = [0, 0, 0];
  const tail = [0, 1, 0];
  const ring = [[1, 0.1, 0], [0, 0.1, 1], [-1, 0.1, 0], [0, 0.1, -1]];
  const light = new Color(1, 1, 1);
  const dark = new Color(BONE_SHADE, BONE_SHADE, BONE_SHADE);
  const positions: number[] = [];
  const colors: number[] = [];
  for (let i = 0; i < 4; i++) {
    const a = ring[i]!;
    const b = ring[(i + 1) % 4]!;
    const tone = i % 2 === 0 ? light : dark;
    for (const [p, q, r] of [[head, b, a], [a, b, tail]] as const) {
      positions.push(...p, ...q, ...r);
      for (let c = 0; c < 3; c++) colors.push(tone.r, tone.g, tone.b);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new Float32BufferAttribute(colors, 3));
  return geometry;
}

function toScreen(p: Vector3, camera: Camera, width: number, height: number, target: Vector2): Vector2 {
  _ndc.copy(p).project(camera);
  return target.set(((_ndc.x + 1) / 2) * width, ((1 - _ndc.y) / 2) * height);
}

function behindCamera(p: Vector3, camera: Camera): boolean {
  return _ndc.copy(p).applyMatrix4(camera.matrixWorldInverse).z > 0;
}

function distanceToScreenSegment(p: Vector2, a: Vector2, b: Vector2): number {
  const dx = b.x - a.x, dy = b.y - a.y;
  const length2 = dx * dx + dy * dy;
  const t = length2 > 0 ? Math.min(1, Math.max(0, ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2)) : 0;
  return Math.hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}
