/**
 * The rig a skinned file already holds, as a RigResult on the opened model's mesh: its own
 * skeleton and weights, no network, no repair (every vertex kept as it is). The app shows it to
 * inspect a file's rig; readSkeleton throws RigError NO_SKELETON when the file has no skin.
 */
import type { RigResult } from '../base/types.ts';
import { readSkeleton } from '../load/readSkeleton.ts';
import type { OpenedModel } from './openModel.ts';

export function fileRig({ model, mesh }: OpenedModel): RigResult {
  const reading = readSkeleton(model.object, { extracted: mesh });
  return {
    mesh,
    vertexMap: Int32Array.from({ length: mesh.positions.length / 3 }, (_, v) => v),
    skeleton: reading.skeleton,
    influences: reading.influences,
    seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 },
    warnings: reading.warnings,
    findings: [],  // the artist's own rig, shown as it is: not judged
  };
}
