/**
 * exportVrm: an avatar object (buildAvatarObject) -> a VRM 1.0 file: the GLB exportGlb writes, with
 * the VRMC_vrm extension added to its JSON: specVersion "1.0", the humanoid bones as node indices,
 * and the meta block (name, authors, license and the usage permissions, most restrictive by
 * default: the author decides, not the tool).
 *
 * VRM 1.0 fixes meta.licenseUrl to the VRM Public License document (https://vrm.dev/licenses/1.0/;
 * readers refuse any other), so a licence the user names goes in meta.otherLicenseUrl, which the
 * VPL points to for anything it does not settle. The avatar frame is VRM 1.0's own: Y up, facing
 * +Z, metres, and VRM asks for a T-pose rest (prepareAvatar's tPose option). An avatar with extra
 * chains (a tail, hair: extraChains.ts) also gets VRMC_springBone, so they swing (vrmSprings.ts).
 */
import type { AnimationClip } from 'three';
import { RigError } from '../base/rigError.ts';
import type { RiggedObject } from '../base/riggedObject.ts';
import { exportGlb } from '../export/exportGlb.ts';
import type { InfluenceSlots } from '../export/skinAttributes.ts';
import type { AvatarRig } from './avatarRig.ts';
import { nodeIndex, readGlbJson, writeGlbJson, type GltfJson } from './glbJson.ts';
import { missingBones, type HumanBoneName } from './humanoidLabels.ts';
import { springBoneExtension } from './vrmSprings.ts';

export const VRM_PUBLIC_LICENSE_URL = 'https://vrm.dev/licenses/1.0/';

export interface VrmMeta {
  name: string;
  authors: string[];
  /** The licence of the model, if other than the VPL alone: written as otherLicenseUrl. */
  licenseUrl?: string;
  version?: string;
  copyrightInformation?: string;
  contactInformation?: string;
  /** Usage permissions; each defaults to VRM's most restrictive value. */
  avatarPermission?: 'onlyAuthor' | 'onlySeparatelyLicensedPerson' | 'everyone';
  commercialUsage?: 'personalNonProfit' | 'personalProfit' | 'corporation';
  creditNotation?: 'required' | 'unnecessary';
  allowRedistribution?: boolean;
  modification?: 'prohibited' | 'allowModification' | 'allowModificationRedistribution';
}

export interface VrmExportOptions {
  influences?: InfluenceSlots;
  animation?: AnimationClip;
  warnings?: string[];
}

/** The VRMC_vrm object for a GLB whose humanoid joints are the given nodes. */
export function vrmExtension(humanBones: Partial<Record<HumanBoneName, number>>, meta: VrmMeta): Record<string, unknown> {
  const name = meta.name.trim();
  const authors = meta.authors.map((a) => a.trim()).filter(Boolean);
  if (!name) throw new RigError('export', 'VRM_META', 'A VRM needs a model name.');
  if (authors.length === 0) throw new RigError('export', 'VRM_META', 'A VRM needs at least one author.');
  const other = meta.licenseUrl?.trim();
  return {
    specVersion: '1.0',
    meta: {
      name,
      ...(meta.version ? { version: meta.version } : {}),
      authors,
      ...(meta.copyrightInformation ? { copyrightInformation: meta.copyrightInformation } : {}),
      ...(meta.contactInformation ? { contactInformation: meta.contactInformation } : {}),
      licenseUrl: VRM_PUBLIC_LICENSE_URL,
      ...(other && other !== VRM_PUBLIC_LICENSE_URL ? { otherLicenseUrl: other } : {}),
      avatarPermission: meta.avatarPermission ?? 'onlyAuthor',
      allowExcessivelyViolentUsage: false,
      allowExcessivelySexualUsage: false,
      commercialUsage: meta.commercialUsage ?? 'personalNonProfit',
      allowPoliticalOrReligiousUsage: false,
      allowAntisocialOrHateUsage: false,
      creditNotation: meta.creditNotation ?? 'required',
      allowRedistribution: meta.allowRedistribution ?? false,
      modification: meta.modification ?? 'prohibited',
    },
    humanoid: {
      humanBones: Object.fromEntries(Object.entries(humanBones).map(([bone, node]) => [bone, { node }])),
    },
  };
}

/** Adds VRMC_vrm to a GLB; `boneNodes` names the node of each humanoid bone. */
export function addVrmExtension(glb: ArrayBuffer, boneNodes: Partial<Record<HumanBoneName, string>>, meta: VrmMeta): ArrayBuffer {
  const json: GltfJson = readGlbJson(glb);
  const humanBones: Partial<Record<HumanBoneName, number>> = {};
  for (const [bone, nodeName] of Object.entries(boneNodes) as [HumanBoneName, string][]) {
    const index = nodeIndex(json, nodeName);
    if (index < 0) throw new RigError('export', 'VRM_NODES', `The VRM has no node named ${nodeName} for its ${bone} bone.`);
    humanBones[bone] = index;
  }
  json.extensionsUsed = [...new Set([...(json.extensionsUsed ?? []), 'VRMC_vrm'])];
  json.extensions = { ...(json.extensions ?? {}), VRMC_vrm: vrmExtension(humanBones, meta) };
  return writeGlbJson(glb, json);
}

export async function exportVrm(rigged: RiggedObject, avatar: AvatarRig, meta: VrmMeta, options: VrmExportOptions = {}): Promise<ArrayBuffer> {
  const missing = missingBones(avatar.labels);
  if (missing.length) {
    throw new RigError('export', 'NOT_HUMANOID', `A VRM needs every required humanoid bone; this rig has no ${missing.join(', ')}. Label them first.`);
  }
  const boneNodes: Partial<Record<HumanBoneName, string>> = {};
  avatar.labels.forEach((bone, j) => {
    if (bone) boneNodes[bone] = rigged.bones[j]!.name;
  });
  const glb = await exportGlb(rigged.group, { influences: options.influences ?? 4, animation: options.animation, warnings: options.warnings });
  const vrm = addVrmExtension(glb, boneNodes, meta);
  const json = readGlbJson(vrm);
  const springs = springBoneExtension(avatar, (j) => nodeIndex(json, rigged.bones[j]!.name));
  if (!springs) return vrm;
  json.extensionsUsed = [...new Set([...(json.extensionsUsed ?? []), 'VRMC_springBone'])];
  json.extensions = { ...(json.extensions ?? {}), VRMC_springBone: springs };
  return writeGlbJson(vrm, json);
}
