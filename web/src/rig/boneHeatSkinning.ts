/**
 * Skinning weights by bone heat (Baran and Popovic 2007; the method of Blender's "automatic
 * weights"), the geometric alternative to the skin network: the core's rn_bone_heat on the
 * network-resolution mesh, then the same transfer to every vertex and the same pruning of small
 * influences as the network's weights, without the network's one-ring smoothing (heat is smooth
 * already). `rignet rig|skin --skin heat`, and a baseline row of `rignet eval`.
 */
import type { RignetCore } from '../core/rignetCore';
import type { SkinField } from './predictSkin';
import type { Prepared } from './preprocess';

/** The skinning methods a user can choose. */
export const SKIN_METHODS = ['network', 'heat'] as const;
export type SkinMethod = (typeof SKIN_METHODS)[number];

/** joints: #J x 3 in the networks' frame, parents #J. -> bone heat weights on p.net. */
export function heatField(core: RignetCore, p: Prepared, joints: Float32Array, parents: Int32Array): SkinField {
  const weights = core.forStage('skinning').boneHeat(p.net.positions, p.net.faces, joints, parents);
  return { weights, jointCount: parents.length };
}
