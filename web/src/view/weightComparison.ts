/**
 * Two sets of skin weights on one skeleton, seen in the same pose: the shown rig's meshes (our
 * weights) and a second copy of the model's meshes skinned with the file's own weights, bound to
 * the shown rig's three.js skeleton, so every pose, gizmo turn and the motion test move both
 * alike. One set or the other is drawn in the same place; how far apart the two surfaces are
 * under the pose now is measured per vertex the way three skins a vertex on the CPU (the four
 * influences the GPU draws with: what the user sees), and the vertices that differ most are
 * marked with points drawn over the mesh.
 */
import {
  BufferAttribute, BufferGeometry, Group, Matrix4, Points, PointsMaterial, Vector3, type SkinnedMesh,
} from 'three';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { Viewer } from './viewer.ts';

export type ShownWeights = 'ours' | 'file';

export interface WeightDistance {
  /** The largest distance between a vertex under our weights and under the file's (world units). */
  worst: number;
  /** How many vertices are marked: those at least MARK_SHARE of the worst apart. */
  marked: number;
}

/** Vertices at least this share of the worst distance apart are marked. */
const MARK_SHARE = 0.5;
const MARK_COLOR = 0xff3df2;
const MARK_SIZE_PX = 5;

const _ours = new Vector3();
const _file = new Vector3();

export class WeightComparison {
  private readonly group = new Group();
  private readonly marks: Points;
  private readonly fileMeshes: SkinnedMesh[];
  private shown: ShownWeights = 'ours';

  /** `file`: the same model rigged with the file's weights on the same skeleton as `ours` (same bone order). */
  constructor(private readonly viewer: Viewer, private readonly ours: RiggedObject, file: RiggedObject) {
    this.group.name = "the file's weights";
    this.fileMeshes = file.meshes;
    for (const mesh of file.meshes) {
      // The meshes sit in world space already: identity bind matrix, as buildSkinnedObject binds.
      mesh.bind(ours.skeleton, new Matrix4());
      mesh.visible = false;
      this.group.add(mesh);
    }
    this.marks = new Points(new BufferGeometry(), new PointsMaterial({
      color: MARK_COLOR, size: MARK_SIZE_PX, sizeAttenuation: false, depthTest: false, depthWrite: false, transparent: true,
    }));
    this.marks.renderOrder = 1002;
    this.marks.frustumCulled = false;
    this.group.add(this.marks);
    viewer.overlay.add(this.group);
  }

  get showing(): ShownWeights {
    return this.shown;
  }

  /** Draws the model with our weights or with the file's. */
  show(which: ShownWeights): void {
    this.shown = which;
    for (const mesh of this.ours.meshes) mesh.visible = which === 'ours';
    for (const mesh of this.fileMeshes) mesh.visible = which === 'file';
    this.viewer.requestRender();
  }

  /** The distance between the two deformed surfaces under the pose now; marks the vertices that differ most (on the surface shown). */
  measure(): WeightDistance {
    this.ours.group.updateMatrixWorld(true);
    const distances = this.ours.meshes.map((mesh, m) => {
      const file = this.fileMeshes[m]!;
      const count = mesh.geometry.getAttribute('position').count;
      const d = new Float32Array(count);
      for (let v = 0; v < count; v++) d[v] = mesh.getVertexPosition(v, _ours).distanceTo(file.getVertexPosition(v, _file));
      return d;
    });
    const worst = distances.reduce((w, d) => d.reduce((a, b) => Math.max(a, b), w), 0);
    const marked: number[] = [];
    distances.forEach((d, m) => {
      if (!(worst > 0)) return;
      const mesh = this.shown === 'ours' ? this.ours.meshes[m]! : this.fileMeshes[m]!;
      for (let v = 0; v < d.length; v++) if (d[v]! >= MARK_SHARE * worst) marked.push(...mesh.getVertexPosition(v, _ours).toArray());
    });
    this.marks.geometry.setAttribute('position', new BufferAttribute(Float32Array.from(marked), 3));
    this.viewer.requestRender();
    return { worst, marked: marked.length / 3 };
  }

  /** Takes the file's meshes and the marks out of the view; our meshes are drawn again. */
  dispose(): void {
    this.show('ours');
    this.viewer.overlay.remove(this.group);
    for (const mesh of this.fileMeshes) mesh.geometry.dispose();
    this.marks.geometry.dispose();
    (this.marks.material as PointsMaterial).dispose();
  }
}
