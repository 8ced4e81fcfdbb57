// Export profiles: VRM 1.0 round-trips through three-vrm's VRMLoaderPlugin with every required
// humanoid bone on the right node; Mixamo names survive into the file; every file passes the
// Khronos validator; a baked clip plays back; non-humanoids are refused where a humanoid is needed.
import { VRMLoaderPlugin, VRMRequiredHumanBoneName, type VRM, type VRM1Meta } from '@pixiv/three-vrm';
import { Vector3, type Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { exportAvatar } from '../../../web/src/avatar/avatarExport.ts';
import { readGlbJson } from '../../../web/src/avatar/glbJson.ts';
import { VRM_REQUIRED } from '../../../web/src/avatar/humanoidLabels.ts';
import { VRM_PUBLIC_LICENSE_URL } from '../../../web/src/avatar/vrmExport.ts';
import { validateGlb } from '../../../web/src/export/validateGlb.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { readSkeleton } from '../../../web/src/load/readSkeleton.ts';
import { HUMANOID, loadRig, QUADRUPED } from './avatarFixtures.ts';

async function loadVrm(bytes: ArrayBuffer): Promise<{ vrm: VRM; scene: Object3D }> {
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMLoaderPlugin(parser));
  const gltf = await loader.parseAsync(bytes, '');
  return { vrm: gltf.userData.vrm as VRM, scene: gltf.scene };
}

const META = { name: 'Sample', authors: ['RigNet Web tests'], licenseUrl: 'https://creativecommons.org/licenses/by/4.0/' };

describe('VRM 1.0 profile', () => {
  it('loads back through three-vrm with every required humanoid bone, the meta, and 0 validator errors', async () => {
    const { object, rig, extracted } = await loadRig(HUMANOID);
    const made = await exportAvatar(object, rig, extracted, { profile: 'vrm', meta: META });
    expect(made.validation.errors).toBe(0);
    const verdict = await validateGlb(made.bytes);
    expect(verdict.errors).toBe(0);

    const json = readGlbJson(made.bytes);
    expect(json.extensionsUsed).toContain('VRMC_vrm');
    const ext = json.extensions!.VRMC_vrm as { specVersion: string; meta: Record<string, unknown> };
    expect(ext.specVersion).toBe('1.0');
    expect(ext.meta).toMatchObject({ name: 'Sample', authors: ['RigNet Web tests'], licenseUrl: VRM_PUBLIC_LICENSE_URL, otherLicenseUrl: META.licenseUrl });

    const { vrm } = await loadVrm(made.bytes);
    expect(vrm).toBeTruthy();
    expect(vrm.meta.metaVersion).toBe('1');
    expect((vrm.meta as VRM1Meta).name).toBe('Sample');
    expect(Object.values(VRMRequiredHumanBoneName).sort()).toEqual([...VRM_REQUIRED].sort());
    for (const bone of VRM_REQUIRED) {
      const node = vrm.humanoid.getRawBoneNode(bone);
      expect(node, bone).toBeTruthy();
      expect(node!.name).toBe(bone); // the avatar names labelled joints by their label
    }
    expect(vrm.humanoid.getRawBoneNode('chest')!.name).toBe('chest');
    expect(vrm.humanoid.getRawBoneNode('neck')!.name).toBe('neck');
    // VRM 1.0's frame: Y up, the model faces +Z, its left hand at +X, metres.
    vrm.scene.updateMatrixWorld(true);
    const at = (b: Parameters<VRM['humanoid']['getRawBoneNode']>[0]) => vrm.humanoid.getRawBoneNode(b)!.getWorldPosition(new Vector3());
    expect(at('leftHand').x).toBeGreaterThan(0.3);
    expect(at('rightHand').x).toBeLessThan(-0.3);
    expect(at('head').y).toBeGreaterThan(1.3);
  });

  it('refuses a character that is not a humanoid, and a VRM without an author', async () => {
    const quadruped = await loadRig(QUADRUPED);
    await expect(exportAvatar(quadruped.object, quadruped.rig, quadruped.extracted, { profile: 'vrm', meta: META })).rejects.toThrow(/needs a humanoid/);
    const human = await loadRig(HUMANOID);
    await expect(exportAvatar(human.object, human.rig, human.extracted, { profile: 'vrm', meta: { name: 'x', authors: [' '] } })).rejects.toThrow(/author/);
  });
});

describe('Mixamo profile', () => {
  it('names the joints mixamorig:*, passes the validator and carries a baked clip', async () => {
    const { object, rig, extracted } = await loadRig(HUMANOID);
    const made = await exportAvatar(object, rig, extracted, { profile: 'mixamo', clip: 'walk' });
    expect((await validateGlb(made.bytes)).errors).toBe(0);
    const json = readGlbJson(made.bytes);
    const names = (json.nodes ?? []).map((n) => n.name);
    for (const name of ['Hips', 'Spine', 'Spine1', 'Neck', 'Head', 'LeftShoulder', 'LeftArm', 'LeftForeArm', 'LeftHand',
      'RightArm', 'LeftUpLeg', 'LeftLeg', 'LeftFoot', 'RightUpLeg', 'RightFoot', 'HeadTop_End']) {
      expect(names).toContain(`mixamorig:${name}`);
    }
    expect((json.animations as unknown[]).length).toBe(1);
    // three reads it back with the colon dropped (its own rule), and readSkeleton finds the same joints.
    const model = await parseModel([{ name: 'mixamo.glb', data: made.bytes }]);
    const reading = readSkeleton(model.object);
    expect(reading.skeleton.names).toContain('mixamorigLeftArm');
    expect(reading.skeleton.parents.length).toBe(made.avatar.result.skeleton.parents.length);
    expect((model.object as Object3D & { animations: unknown[] }).animations.length).toBe(1);
  });

  it('refuses a quadruped; the avatar profile names its joints descriptively instead', async () => {
    const { object, rig, extracted } = await loadRig(QUADRUPED);
    await expect(exportAvatar(object, rig, extracted, { profile: 'mixamo' })).rejects.toThrow(/needs a humanoid/);
    const made = await exportAvatar(object, rig, extracted, { profile: 'avatar', clip: 'swing' });
    expect((await validateGlb(made.bytes)).errors).toBe(0);
    const names = (readGlbJson(made.bytes).nodes ?? []).map((n) => n.name);
    for (const name of ['spine_1', 'tail_3', 'neck_1', 'head', 'leg_front_L_1', 'leg_back_R_4']) expect(names).toContain(name);
    await expect(exportAvatar(object, rig, extracted, { profile: 'avatar', clip: 'walk' })).rejects.toThrow(/needs a humanoid/);
  });
});
