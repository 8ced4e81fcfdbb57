/**
 * A rig of an opened model back on the model itself: the rigged three.js object, its weights
 * reaching every source vertex through the same merge the rig was computed on.
 */
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult } from '../base/types.ts';
import { buildSkinnedObject } from '../export/buildSkinnedObject.ts';
import type { OpenedModel } from './openModel.ts';

export function riggedObject(opened: OpenedModel, result: RigResult): RiggedObject {
  return buildSkinnedObject(opened.model.object, result, { extracted: opened.mesh });
}
