// `rignet rig|skin --profile ...` as a user runs it: a child process. Needs the committed networks
// (skips without them); the VRM it writes must load through three-vrm.
import { VRMLoaderPlugin, type VRM, type VRM1Meta } from '@pixiv/three-vrm';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { readGlbJson } from '../../../web/src/avatar/glbJson.ts';
import { VRM_REQUIRED } from '../../../web/src/avatar/humanoidLabels.ts';
import { validateGlb } from '../../../web/src/export/validateGlb.ts';
import { FIT_JOINTS } from '../../../web/src/avatar/fitJoints.ts';
import { dataPath, haveData, needsData } from '../../fixtures/sharedData.ts';

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));
const SAMPLE = fileURLToPath(new URL('../../../web/public/samples/humanoid.glb', import.meta.url));
const haveModels = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url))));

function rignet(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function arrayBuffer(path: string): ArrayBuffer {
  const b = readFileSync(path);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
}

describe('rignet --profile: usage errors', () => {
  it.each([
    [['rig', '-o', 'x.vrm'], /\.vrm output needs --profile vrm/],
    [['rig', '-o', 'x.glb', '--profile', 'fbx'], /--profile must be glb, avatar, mixamo, vrm/],
    [['rig', '-o', 'x.glb', '--vrm-name', 'A'], /--vrm-name needs --profile/],
    [['rig', '-o', 'x.glb', '--profile', 'mixamo', '--vrm-author', 'A'], /need --profile vrm/],
    [['rig', '-o', 'x.glb', '--profile', 'avatar', '--tpose', '--keep-pose'], /contradict/],
    [['rig', '-o', 'x.glb', '--profile', 'avatar', '--clip', 'nowhere.bvh'], /--clip must be idle, walk, swing or a clip file/],
    [['rig', '-o', 'x.glb', '--biped'], /--biped needs --profile/],
    [['rig', '-o', 'x.glb', '--profile', 'mixamo', '--biped', '--up', '+z'], /--biped needs the model upright along \+y/],
  ])('%j', (args, message) => {
    const r = rignet(...args);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(message);
  }, 60_000);
});

describe.skipIf(!haveModels)('rignet --profile (needs models/onnx/*.onnx)', () => {
  const dir = mkdtempSync(join(tmpdir(), 'rignet-avatar-'));

  it('skin --profile vrm writes a VRM 1.0 that three-vrm loads with every required bone', async () => {
    const out = join(dir, 'sample.vrm'), summary = join(dir, 'sample.json');
    const r = rignet('skin', SAMPLE, '-o', out, '--profile', 'vrm', '--vrm-name', 'Sample', '--vrm-author', 'Tester',
      '--vrm-license-url', 'https://example.org/license', '--clip', 'idle', '--json', summary);
    expect(r.stderr.split('\n').filter((l) => l.startsWith('error'))).toEqual([]);
    expect(r.code).toBe(0);
    expect((await validateGlb(readFileSync(out))).errors).toBe(0);
    const loader = new GLTFLoader();
    loader.register((parser) => new VRMLoaderPlugin(parser));
    const gltf = await loader.parseAsync(arrayBuffer(out), '');
    const vrm = gltf.userData.vrm as VRM;
    expect((vrm.meta as VRM1Meta).name).toBe('Sample');
    expect((vrm.meta as VRM1Meta).authors).toEqual(['Tester']);
    for (const bone of VRM_REQUIRED) expect(vrm.humanoid.getRawBoneNode(bone), bone).toBeTruthy();
    expect(gltf.animations.length).toBe(1);
    expect(JSON.parse(readFileSync(summary, 'utf8'))).toMatchObject({ profile: 'vrm', humanoid: true });
  }, 180_000);

  it('skin --profile mixamo names the joints mixamorig:*; rig --profile avatar works on whatever the networks find', async () => {
    const out = join(dir, 'sample_mixamo.glb');
    const r = rignet('skin', SAMPLE, '-o', out, '--profile', 'mixamo', '--clip', 'walk');
    expect(r.code).toBe(0);
    const names = (readGlbJson(arrayBuffer(out)).nodes ?? []).map((n) => n.name);
    expect(names).toContain('mixamorig:LeftArm');
    expect(names).toContain('mixamorig:RightUpLeg');

    const named = join(dir, 'sample_avatar.glb');
    const rr = rignet('rig', '-o', named, '--profile', 'avatar', '--height', '1.8');
    expect(rr.code).toBe(0);
    expect((await validateGlb(readFileSync(named))).errors).toBe(0);
  }, 180_000);
});

// A CC0 humanoid in a long dress whose predicted skeleton is not read as a humanoid (no foot on
// either side): the profile is refused, saying why and offering --biped, which fits the body.
const DRESS = 'quaternius-cc0/Female_Dress.glb';
describe.skipIf(!haveModels || !haveData(DRESS))(`rignet --profile mixamo --biped (${needsData(DRESS)})`, () => {
  const dir = mkdtempSync(join(tmpdir(), 'rignet-biped-'));

  it('refuses a character not read as a humanoid, naming why and the way out', () => {
    const r = rignet('rig', dataPath(DRESS), '-o', join(dir, 'refused.glb'), '--profile', 'mixamo');
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/not read as a humanoid: .+--biped fits the humanoid body/);
  }, 120_000);

  it('fits the humanoid body when declared a biped: every Mixamo body joint and end, by Mixamo\'s names', async () => {
    const out = join(dir, 'biped.glb');
    const r = rignet('rig', dataPath(DRESS), '-o', out, '--profile', 'mixamo', '--biped');
    expect(r.code).toBe(0);
    expect(r.stderr).toMatch(/declared a biped: fitted the humanoid body/);
    expect((await validateGlb(readFileSync(out))).errors).toBe(0);
    const names = (readGlbJson(arrayBuffer(out)).nodes as { name?: string }[]).map((n) => n.name).filter((n) => n?.startsWith('mixamorig:'));
    expect(names.sort()).toEqual(FIT_JOINTS.map((j) => `mixamorig:${j.name}`).sort());
  }, 120_000);
});
