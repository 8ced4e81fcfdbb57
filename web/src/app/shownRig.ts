/**
 * The rig on screen: its posable rigged object in the viewer in place of the plain model, the
 * weight heat map on it, its weight problems, its size (which sizes the joints), and how it is
 * drawn (shaded, the selected joint's weights, the problems). The workspace makes one for each rig
 * it shows and disposes of it when the rig is replaced or the model closed.
 */
import type { RiggedObject } from '../base/riggedObject.ts';
import type { OpenedModel } from '../pipeline/openModel.ts';
import { riggedObject } from '../pipeline/riggedObject.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';
import type { Viewer } from '../view/viewer.ts';
import { WeightHeatmap, rigVertexMaps, type HeatmapMode } from '../view/weightHeatmap.ts';
import { boundingRadius, findWeightProblems, type WeightProblems } from '../view/weightProblems.ts';

/** Where a rig came from: the networks, or the file itself (its own skeleton and weights). */
export type RigSource = 'network' | 'file';

export class ShownRig {
  readonly rigged: RiggedObject;
  readonly heatmap: WeightHeatmap;
  readonly problems: WeightProblems;
  /** Of the rig's mesh: sizes the joints. */
  readonly radius: number;

  constructor(private readonly viewer: Viewer, private readonly opened: OpenedModel,
    readonly result: WorkerRigResult, readonly source: RigSource) {
    this.rigged = riggedObject(opened, result);
    opened.model.object.visible = false;
    viewer.overlay.add(this.rigged.group);
    this.heatmap = new WeightHeatmap(this.rigged.meshes, rigVertexMaps(opened.mesh.parts, result.vertexMap));
    this.problems = findWeightProblems(result.mesh.positions, result.influences, result.skeleton);
    this.radius = boundingRadius(result.mesh.positions);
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
