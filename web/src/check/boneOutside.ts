/**
 * A bone that leaves the body: some of its length outside the surface, farther from it than the
 * limb is thick. A bone through the narrow gap between two pieces of a model (a head modelled
 * apart from the neck) is outside too, but close to the surface: not a finding.
 */
import { boneList, boneName, percent, type StructureCheckKind } from './structureCheckKind.ts';

export const boneOutside: StructureCheckKind = {
  kind: 'bone-outside',
  floor: 1,
  severity: "a bone's greatest distance outside the surface / its radius",
  candidates: (inputs) => boneList(inputs).filter((j) => inputs.boneOutsideDepth[j]! > 0).map((j) => ({
    kind: 'bone-outside' as const, severity: inputs.boneOutsideDepth[j]!, joints: [inputs.skeleton.parents[j]!, j], bones: [j],
    message: `the bone ${boneName(inputs, j)} leaves the body (${percent(inputs.boneOutside[j]!)} of its length outside the mesh)`,
    fix: { action: 'reconnect' as const },
  })),
};
