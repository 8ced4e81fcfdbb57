/**
 * The rig on screen: its posable rigged object in the viewer in place of the plain model, the
 * weight heat map on it, its weight problems, its size (which sizes the joints), and how it is
 * drawn (shaded, the selected joint's weights, the problems). The workspace makes one for each rig
 * it shows (a RigRecord: a new rig, or one undo / redo puts back) and disposes of it when the rig
 * is replaced or the model closed.
 */
import type { Bone } from 'three';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { OpenedModel } from '../pipeline/openModel.ts';
import { riggedObject } from '../pipeline/riggedObject.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';
import type { Viewer } from '../view/viewer.ts';
import { WeightHeatmap, rigVertexMaps, type HeatmapMode } from '../view/weightHeatmap.ts';
import { boundingRadius, findWeightProblems, type WeightProblems } from '../view/weightProblems.ts';
import type { RigRecord, RigSource } from './rigState.ts';

export class ShownRig {
  readonly rigged: RiggedObject;
  readonly heatmap: WeightHeatmap;
  readonly problems: WeightProblems;
  /** Of the rig's mesh: sizes the joints. */
  readonly radius: number;

  readonly result: WorkerRigResult;
  readonly source: RigSource;

  constructor(private readonly viewer: Viewer, private readonly opened: OpenedModel, readonly record: RigRecord) {
    const { result } = record;
    this.result = result;
    this.source = record.source;
    this.rigged = riggedObject(opened, result);
    opened.model.object.visible = false;
    viewer.overlay.add(this.rigged.group);
    this.heatmap = new WeightHeatmap(this.rigged.meshes, rigVertexMaps(opened.mesh.parts, result.vertexMap));
    this.problems = findWeightProblems(result.mesh.positions, result.influences, result.skeleton);
    this.radius = boundingRadius(result.mesh.positions);
  }

  /** For tests: what the meshes are bound to, in rig joint order: each bone's name and bind
   * position (from the skeleton's inverse bind matrices), its parent bone's name, and how many bones each mesh's skeleton has. */
  binding(): { names: string[]; parents: (string | null)[]; joints: number[]; bones: number[] } {
    const { bones, meshes } = this.rigged;
    const skeleton = meshes[0]?.skeleton;
    const joints = bones.flatMap((bone) => {
      const i = skeleton ? skeleton.bones.indexOf(bone) : -1;
      if (i < 0) return [NaN, NaN, NaN];
      const e = skeleton!.boneInverses[i]!.clone().invert().elements;
      return [e[12]!, e[13]!, e[14]!];
    });
    const parents = bones.map((b) => ((b.parent as Bone | null)?.isBone ? b.parent!.name : null));
    return { names: bones.map((b) => b.name), parents, joints, bones: meshes.map((m) => m.skeleton.bones.length) };
  }

  /** Takes the rig out of the viewer and shows the plain model again. */
  dispose(): void {
    this.viewer.overlay.remove(this.rigged.group);
    this.heatmap.dispose();
    for (const mesh of this.rigged.meshes) mesh.geometry.dispose();
    this.opened.model.object.visible = true;
  }

  /** Draws the rig the way `look` asks; returns the note to show beside the choice, if any.
   * edited: the skeleton was edited since this rig, so its weights no longer belong to it. */
  showLook(look: HeatmapMode, selected: number | null, edited: boolean): string | null {
    if (look !== 'shaded' && edited) {
      this.heatmap.showShaded();
      return 'The skeleton was edited: update the rig to see its weights.';
    }
    if (look === 'weights') {
      this.heatmap.showWeights(this.result.influences, selected ?? -1);
      return selected === null ? 'Select a joint to see how strongly each vertex follows it.' : null;
    }
    if (look === 'problems') {
      this.heatmap.showProblems(this.problems.flags);
      const p = this.problems;
      return p.total === 0
        ? 'No weight problems found.'
        : `${p.total.toLocaleString('en-US')} vertices look wrong: ${p.unweighted} without weight (magenta), ${p.far} following a far joint (red), ${p.spread} spread over more than 4 joints (orange).`;
    }
    this.heatmap.showShaded();
    return null;
  }
}
