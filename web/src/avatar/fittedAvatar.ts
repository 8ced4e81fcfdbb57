/**
 * fittedAvatar: the avatar path with the humanoid body fit (fitHumanoid.ts) in place of the
 * predicted skeleton. A character the detection does not read as a humanoid gets the fit when the
 * caller declares it a biped (the user's "this is a biped"); one it does read gets the fit when
 * asked (`fit: 'always'`), pulled towards the predicted joints that agree with it, and the
 * comparison of the two per body bone either way, so the app can show how far today's rig is from
 * the fitted one. The fitted skeleton is skinned by the skin network (or bone heat), its hand
 * weights shared out among the finger bones (fingerWeights.ts), its ends left without weight, and
 * goes through prepareAvatar like any rig, so the exports (Mixamo, VRM) and the clips take it as is.
 */
import type { Object3D } from 'three';
import { RigError } from '../base/rigError.ts';
import type { RigResult, SkinInfluences } from '../base/types.ts';
import type { RignetCore } from '../core/rignetCore.ts';
import { rig as rigMesh, skin, type RigEnvironment, type RigSession } from '../rig/rig.ts';
import type { ExtractedMesh } from '../load/extractMesh.ts';
import type { SkinMethod } from '../rig/boneHeatSkinning.ts';
import { avatarOptions, exportAvatar, type AvatarExport, type AvatarExportRequest } from './avatarExport.ts';
import { inputFrameRig, prepareAvatar, type AvatarOptions, type AvatarRig } from './avatarRig.ts';
import { findExtraChains, withExtraChains, type ExtraChain } from './extraChains.ts';
import { fingerWeights } from './fingerWeights.ts';
import { fitHumanoid, type HumanoidFit } from './fitHumanoid.ts';
import { FIT_JOINTS } from './fitJoints.ts';
import type { HumanBoneName } from './humanoidLabels.ts';

export interface FittedAvatarOptions extends AvatarOptions {
  /** 'biped' (default): fit when the detection does not read a humanoid and the caller declares
   * the character a biped (`biped: true`); 'always': fit every character declared a biped or read
   * as a humanoid; 'never': today's path only. */
  fit?: 'biped' | 'always' | 'never';
  /** The caller (the user) says the character is a biped, whatever the detection reads. */
  biped?: boolean;
  /** How the fitted skeleton is skinned (default: the skin network). */
  weights?: SkinMethod;
}

export interface FittedAvatar {
  /** The avatar to use: the fitted one when a fit was made, else today's. */
  avatar: AvatarRig;
  /** The rig `avatar` was prepared from, input frame: the fitted skeleton skinned, else the input. */
  rig: RigResult;
  /** Today's path: the input rig through prepareAvatar. */
  predicted: AvatarRig;
  /** The fit, input frame, its extra chains appended; null when none was made. */
  fit: HumanoidFit | null;
  /** The predicted chains the body does not have (a tail, hair), kept under the fitted body. */
  extraChains: ExtraChain[];
  /** Per body bone both have: the distance between the fitted and the predicted joint, fraction of the height. */
  comparison: Partial<Record<HumanBoneName, number>>;
  notes: string[];
}

/** `input`: a rig of the character (the pipeline's, input frame). */
export async function fittedAvatar(env: RigEnvironment, input: RigResult, options: FittedAvatarOptions = {}): Promise<FittedAvatar> {
  const predicted = prepareAvatar(input, options);
  const mode = options.fit ?? 'biped';
  const wanted = mode === 'always' ? predicted.humanoid || options.biped === true : mode === 'biped' && !predicted.humanoid && options.biped === true;
  if (!wanted) return { avatar: predicted, rig: input, predicted, fit: null, extraChains: [], comparison: {}, notes: [] };

  const back = predicted.humanoid ? inputFrameRig(predicted, input).skeleton : null;
  const body = fitHumanoid(env.core, input.mesh, back ? { predicted: { skeleton: back, labels: predicted.labels } } : {});
  const extraChains = findExtraChains(body, input.mesh.positions, input.skeleton);
  const fit = withExtraChains(body, extraChains);
  const skinned = fittedWeights(await skin(env, input.mesh, fit.skeleton, undefined, '+y', options.weights ?? 'network'));
  // skin() saw input.mesh as its input: compose its vertex map with the input's.
  const vertexMap = input.vertexMap.map((v) => (v >= 0 ? skinned.vertexMap[v]! : -1));
  const rig = { ...skinned, vertexMap, warnings: [...input.warnings, ...skinned.warnings] };
  const avatar = prepareAvatar(rig, options);
  const notes = [...fit.notes, predicted.humanoid ? 'fitted the humanoid body to the mesh' : 'declared a biped: fitted the humanoid body to the mesh'];
  if (extraChains.length) notes.push(`kept ${extraChains.length} extra chain${extraChains.length === 1 ? '' : 's'} of the predicted skeleton: ${extraChains.map((c) => `${c.names[0]!.replace(/1$/, '')} (${c.names.length} joints)`).join(', ')}`);
  return { avatar, rig, predicted, fit, extraChains, comparison: back ? compare(fit, back.joints, predicted.labels) : {}, notes };
}

/** A declared biped's avatar file (`rignet rig --profile P --biped`): the standard humanoid body
 * fitted to the mesh (pulled towards the predicted joints that agree with it) and exported. */
export async function exportBipedAvatar(env: RigEnvironment, source: Object3D, input: RigResult, extracted: ExtractedMesh,
  request: AvatarExportRequest): Promise<AvatarExport> {
  const fitted = await fittedAvatar(env, input, { biped: true, fit: 'always', ...avatarOptions(request) });
  return fitted.fit
    ? exportAvatar(source, fitted.rig, extracted, request, fitted.avatar, fitted.notes)
    : exportAvatar(source, input, extracted, request);
}

/** The networks' rig of a mesh, then fittedAvatar: the whole path for a bare mesh. */
export async function rigFittedAvatar(env: RigEnvironment, input: RigResult['mesh'], options: FittedAvatarOptions = {}): Promise<FittedAvatar> {
  return fittedAvatar(env, await rigMesh(env, input), options);
}

/**
 * The page's path (its rigging worker holds the session): the humanoid body fitted to a rig
 * session's mesh (input units, Y up) and skinned by the session, its fingers weighted and its
 * ends without weight.
 */
export async function fittedHumanoidRig(core: RignetCore, session: RigSession): Promise<RigResult> {
  if (session.prepared.up !== '+y') {
    throw new RigError('skinning', 'FIT_NEEDS_Y_UP', `the humanoid fit needs the model upright in +y; its up axis is set to ${session.prepared.up}`);
  }
  const fit = fitHumanoid(core, session.prepared.mesh);
  const influences = fingerWeights(fit.skeleton, session.prepared.mesh.positions, endsUnweightedInfluences(await session.skin(fit.skeleton)));
  const result = session.result(fit.skeleton, influences);
  result.warnings.push(...fit.notes, 'declared a biped: fitted the humanoid body to the mesh');
  return result;
}

/** The fitted skeleton's weights made the avatar's: the hand's shared out among the fingers, the ends' moved up. */
function fittedWeights(rig: RigResult): RigResult {
  return { ...rig, influences: fingerWeights(rig.skeleton, rig.mesh.positions, endsUnweightedInfluences(rig.influences)) };
}

/** The fit's ends (HeadTop_End, the toe ends, each finger's 4) are tips, not body parts: their
 * weight goes to the joint above, so prepareAvatar reads them as ends (the head is then the Head
 * joint, not its top). */
function endsUnweightedInfluences(influences: SkinInfluences): SkinInfluences {
  const { k, joints, weights } = influences;
  const out = { k, joints: joints.slice(), weights: weights.slice() };
  for (let row = 0; row < out.joints.length; row += k) {
    for (let i = row; i < row + k; i++) {
      const fitJoint = FIT_JOINTS[out.joints[i]!];
      if (!fitJoint || fitJoint.bone || out.weights[i] === 0) continue;
      const parent = fitJoint.parent;
      const same = Array.from({ length: k }, (_, s) => row + s).find((t) => t !== i && out.joints[t] === parent && out.weights[t]! > 0);
      if (same === undefined) out.joints[i] = parent;
      else {
        out.weights[same] += out.weights[i]!;
        out.joints[i] = 0;
        out.weights[i] = 0;
      }
    }
    // Keep each row largest weight first (SkinInfluences' order).
    const slots = Array.from({ length: k }, (_, s) => [out.joints[row + s]!, out.weights[row + s]!] as const).sort((a, b) => b[1] - a[1]);
    slots.forEach(([j, w], s) => { out.joints[row + s] = j; out.weights[row + s] = w; });
  }
  return out;
}

function compare(fit: HumanoidFit, joints: Float32Array, labels: (HumanBoneName | null)[]): Partial<Record<HumanBoneName, number>> {
  const out: Partial<Record<HumanBoneName, number>> = {};
  FIT_JOINTS.forEach(({ bone }, i) => {
    const j = bone ? labels.indexOf(bone) : -1;
    if (!bone || j < 0) return;
    const d = Math.hypot(...[0, 1, 2].map((k) => fit.skeleton.joints[3 * i + k]! - joints[3 * j + k]!));
    out[bone] = d / fit.height;
  });
  return out;
}
