// The humanoid body fit (web/src/avatar/fitHumanoid.ts): on the built-in humanoid sample, the 22
// Mixamo body joints and the five finger chains per hand in Mixamo's hierarchy and names (the
// finger bones weighted, their tips not, and exported under Mixamo's names), in the order of height a standing body has, left at
// +x, inside the mesh and near the sample's own rig, also when the sample is turned to face +x;
// with ../shared, on a few CC0 humanoids against their own rigs; and the declared-biped path
// (fittedAvatar.ts) when the networks are present.
import { existsSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Skeleton, TriangleMesh } from '../../../web/src/base/types.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { prepareAvatar } from '../../../web/src/avatar/avatarRig.ts';
import { fingerWeights } from '../../../web/src/avatar/fingerWeights.ts';
import { facingFromLabels } from '../../../web/src/avatar/bodyFacing.ts';
import { fitHumanoid, type HumanoidFit } from '../../../web/src/avatar/fitHumanoid.ts';
import { FIT_BODY_NAMES, FIT_FINGER_NAMES, FIT_JOINTS } from '../../../web/src/avatar/fitJoints.ts';
import { fittedAvatar } from '../../../web/src/avatar/fittedAvatar.ts';
import { mixamoJointNames } from '../../../web/src/avatar/mixamoExport.ts';
import { VRM_REQUIRED } from '../../../web/src/avatar/humanoidLabels.ts';
import { MIXAMO_PREFIX } from '../../../web/src/avatar/mixamoNames.ts';
import { nodeEnvironment } from '../../../web/src/pipeline/nodeEnvironment.ts';
import { mixamoBodyJoints } from '../../fixtures/mixamoReference.ts';
import { haveData, needsData } from '../../fixtures/sharedData.ts';
import { HUMANOID, loadRig, QUATERNIUS } from './avatarFixtures.ts';

type P = [number, number, number];

let core: RignetCore;
let sample: { mesh: TriangleMesh; skeleton: Skeleton };
beforeAll(async () => {
  core = await loadCore();
  const { rig } = await loadRig(HUMANOID);
  sample = { mesh: rig.mesh, skeleton: rig.skeleton };
});

const at = (s: Skeleton, j: number): P => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
const joint = (fit: HumanoidFit, name: string): P => at(fit.skeleton, FIT_JOINTS.findIndex((j) => j.name === name));
const bodyIndices = () => FIT_JOINTS.flatMap((j, i) => (FIT_BODY_NAMES.includes(j.name) ? [i] : []));

/** Per reference body joint the fit's distance from it, fraction of the height. */
function errorsAgainst(fit: HumanoidFit, reference: Skeleton): Record<string, number> {
  const map = mixamoBodyJoints(reference);
  return Object.fromEntries(Object.entries(map).map(([name, j]) => [name, Math.hypot(...joint(fit, name).map((v, k) => v - at(reference, j)[k]!)) / fit.height]));
}
const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)]!;

/** The mesh turned a quarter about +y (x -> -z, z -> x): the sample facing +x. */
function turned(positions: Float32Array): Float32Array {
  const out = new Float32Array(positions.length);
  for (let i = 0; i < positions.length; i += 3) [out[i], out[i + 1], out[i + 2]] = [positions[i + 2]!, positions[i + 1]!, -positions[i]!];
  return out;
}

describe('fitHumanoid on the built-in humanoid sample', () => {
  it('gives the 22 body joints, the 30 finger joints and the ends in Mixamo\'s hierarchy and names', () => {
    const fit = fitHumanoid(core, sample.mesh);
    expect(fit.skeleton.parents.length).toBe(65);
    expect(FIT_BODY_NAMES.length).toBe(22);
    expect(fit.skeleton.names[0]).toBe(`${MIXAMO_PREFIX}Hips`);
    expect(fit.skeleton.names).toContain('mixamorig:LeftForeArm');
    expect(fit.skeleton.names).toContain('mixamorig:HeadTop_End');
    const name = (j: number) => fit.skeleton.names[j]!.slice(MIXAMO_PREFIX.length);
    const parentName = (n: string) => name(fit.skeleton.parents[fit.skeleton.names.indexOf(MIXAMO_PREFIX + n)]!);
    expect(parentName('LeftShoulder')).toBe('Spine2');
    expect(parentName('LeftUpLeg')).toBe('Hips');
    expect(parentName('RightHand')).toBe('RightForeArm');
    expect(parentName('Head')).toBe('Neck');
    for (const bone of VRM_REQUIRED) expect(fit.labels, bone).toContain(bone);
    expect(fit.facing).toBe('+z');
  });

  it('stands in the order of height a body has, left at +x, every body joint inside the mesh', () => {
    const fit = fitHumanoid(core, sample.mesh);
    const y = (n: string) => joint(fit, n)[1];
    const up = ['LeftToeBase', 'LeftFoot', 'LeftLeg', 'LeftUpLeg', 'Hips', 'Spine', 'Spine1', 'Spine2', 'Neck', 'Head', 'HeadTop_End'];
    for (let i = 1; i < up.length; i++) expect(y(up[i]!), `${up[i]} above ${up[i - 1]}`).toBeGreaterThan(y(up[i - 1]!));
    expect(y('LeftUpLeg')).toBeLessThan(y('Hips'));
    for (const part of ['Shoulder', 'Arm', 'ForeArm', 'Hand', 'UpLeg', 'Leg', 'Foot', 'ToeBase']) {
      expect(joint(fit, `Left${part}`)[0], part).toBeGreaterThan(0);
      expect(joint(fit, `Right${part}`)[0], part).toBeLessThan(0);
    }
    // Out along the arm in order.
    const x = ['LeftShoulder', 'LeftArm', 'LeftForeArm', 'LeftHand'].map((n) => joint(fit, n)[0]);
    for (let i = 1; i < x.length; i++) expect(x[i]).toBeGreaterThan(x[i - 1]!);
    const points = bodyIndices().flatMap((i) => at(fit.skeleton, i));
    const inside = core.inside(sample.mesh.positions, sample.mesh.faces, points);
    bodyIndices().forEach((i, k) => expect(inside[k], fit.skeleton.names[i]).toBe(1));
  });

  it('lies near the sample\'s own rig (median under 3% of the height, every joint under 8%)', () => {
    const errors = errorsAgainst(fitHumanoid(core, sample.mesh), sample.skeleton);
    expect(Object.keys(errors).length).toBeGreaterThanOrEqual(18);
    expect(median(Object.values(errors))).toBeLessThan(0.03);
    for (const [name, e] of Object.entries(errors)) expect(e, name).toBeLessThan(0.08);
  });

  it('finds the facing from the feet: the sample turned to face +x fits the same, turned', () => {
    const straight = fitHumanoid(core, sample.mesh);
    const mesh = { positions: turned(sample.mesh.positions), faces: sample.mesh.faces };
    const fit = fitHumanoid(core, mesh);
    expect(fit.facing).toBe('+x');
    const back = turned(turned(turned(fit.skeleton.joints)));
    for (let i = 0; i < back.length; i++) expect(Math.abs(back[i]! - straight.skeleton.joints[i]!)).toBeLessThan(0.01 * straight.height);
  });

  it('gives each hand five finger chains by Mixamo\'s names (1 to 3 VRM finger bones, 4 an end), and toes', () => {
    const fit = fitHumanoid(core, sample.mesh);
    const names = (['Left', 'Right'] as const).flatMap((side) => ['Thumb', 'Index', 'Middle', 'Ring', 'Pinky'].flatMap((f) => [1, 2, 3, 4].map((n) => `${side}Hand${f}${n}`)));
    expect(FIT_FINGER_NAMES).toEqual(names);
    expect(fit.skeleton.names.slice(25)).toEqual(names.map((n) => MIXAMO_PREFIX + n));
    const index = (n: string) => fit.skeleton.names.indexOf(MIXAMO_PREFIX + n);
    expect(fit.skeleton.parents[index('LeftHandThumb1')]).toBe(index('LeftHand'));
    expect(fit.skeleton.parents[index('RightHandPinky1')]).toBe(index('RightHand'));
    expect(fit.skeleton.parents[index('LeftHandIndex4')]).toBe(index('LeftHandIndex3'));
    expect(fit.skeleton.parents[index('RightHandMiddle2')]).toBe(index('RightHandMiddle1'));
    const label = (n: string) => fit.labels[index(n)];
    expect(label('LeftHandThumb1')).toBe('leftThumbMetacarpal');
    expect(label('LeftHandThumb2')).toBe('leftThumbProximal');
    expect(label('LeftHandIndex2')).toBe('leftIndexIntermediate');
    expect(label('RightHandPinky3')).toBe('rightLittleDistal');
    expect(label('LeftHandRing4')).toBeNull();
    // The sample's hands are mittens: one part each, the five chains spread across it.
    expect(fit.fingersFound).toEqual({ left: 1, right: 1 });
    expect(fit.notes.join('; ')).toMatch(/the left hand shows 1 separate finger/);
    // Every finger bone (1 to 3) inside the hand, beyond the wrist; the thumb at the front (+z).
    const bones = FIT_FINGER_NAMES.filter((n) => !n.endsWith('4'));
    const inside = core.inside(sample.mesh.positions, sample.mesh.faces, bones.flatMap((n) => joint(fit, n)));
    bones.forEach((n, k) => expect(inside[k], n).toBe(1));
    for (const n of bones) expect(Math.abs(joint(fit, n)[0]), n).toBeGreaterThan(Math.abs(joint(fit, n.startsWith('Left') ? 'LeftHand' : 'RightHand')[0]));
    expect(joint(fit, 'LeftHandThumb2')[2]).toBeGreaterThan(joint(fit, 'LeftHandPinky2')[2]);
    // Toes: the toe base on the foot's front, its end at the toe tip on the ground.
    expect(fit.skeleton.parents[index('LeftToeBase')]).toBe(index('LeftFoot'));
    expect(fit.skeleton.parents[index('RightToe_End')]).toBe(index('RightToeBase'));
    expect(joint(fit, 'LeftToe_End')[2]).toBeGreaterThan(joint(fit, 'LeftToeBase')[2]);
    expect(joint(fit, 'LeftToe_End')[1]).toBeLessThan(joint(fit, 'LeftToeBase')[1]);
  });

  it('fingerWeights shares a hand\'s weight out among its finger bones, none on the tips; the export names them as Mixamo does', () => {
    const fit = fitHumanoid(core, sample.mesh);
    const positions = sample.mesh.positions;
    const n = positions.length / 3;
    const [hand, hips] = [FIT_JOINTS.findIndex((j) => j.name === 'LeftHand'), 0];
    const wristX = joint(fit, 'LeftHand')[0];
    // Every vertex past the left wrist on the left hand, the rest on the hips (one slot each, k = 4).
    const k = 4;
    const joints = new Uint16Array(n * k), weights = new Float32Array(n * k);
    for (let v = 0; v < n; v++) [joints[v * k], weights[v * k]] = [positions[3 * v]! > wristX ? hand : hips, 1];
    const out = fingerWeights(fit.skeleton, positions, { k, joints, weights });
    const vertices = new Int32Array(FIT_JOINTS.length);
    for (let v = 0; v < n; v++) {
      let sum = 0;
      for (let s = 0; s < k; s++) {
        const w = out.weights[v * k + s]!;
        sum += w;
        if (w > 0) vertices[out.joints[v * k + s]!]++;
        if (s > 0) expect(w).toBeLessThanOrEqual(out.weights[v * k + s - 1]!);
      }
      expect(sum).toBeCloseTo(1, 5);
      if (positions[3 * v]! <= wristX) expect([out.joints[v * k], out.weights[v * k]]).toEqual([hips, 1]);
    }
    FIT_JOINTS.forEach((j, i) => {
      if (!j.name.startsWith('LeftHand') || j.name === 'LeftHand') return;
      if (j.bone) expect(vertices[i], j.name).toBeGreaterThan(0);
      else expect(vertices[i], j.name).toBe(0);
    });
    expect(vertices[hand]).toBeGreaterThan(0);
    expect(vertices[FIT_JOINTS.findIndex((j) => j.name === 'RightHandIndex1')]).toBe(0);

    const rig = { mesh: sample.mesh, vertexMap: Int32Array.from({ length: n }, (_, v) => v), skeleton: fit.skeleton, influences: out,
      seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 }, warnings: [], findings: [] };
    const avatar = prepareAvatar(rig);
    expect(avatar.humanoid).toBe(true);
    expect(avatar.labels).toContain('leftIndexProximal');
    expect(new Set(mixamoJointNames(avatar))).toEqual(new Set(FIT_JOINTS.map((j) => MIXAMO_PREFIX + j.name)));
  });

  it('facingFromLabels reads the left side of a labelled skeleton', () => {
    const s: Skeleton = { joints: new Float32Array([0.2, 1, 0, -0.2, 1, 0]), parents: new Int32Array([-1, 0]), names: ['a', 'b'], root: 0 };
    expect(facingFromLabels(s, ['leftUpperArm', 'rightUpperArm'])).toBe('+z');
    expect(facingFromLabels(s, ['rightUpperArm', 'leftUpperArm'])).toBe('-z');
    const z: Skeleton = { ...s, joints: new Float32Array([0, 1, -0.2, 0, 1, 0.2]) };
    expect(facingFromLabels(z, ['leftHand', 'rightHand'])).toBe('+x');
    expect(facingFromLabels(s, ['hips', null])).toBeNull();
  });
});

const CC0 = ['Male_Casual', 'Animated_Human', 'Female_Dress', 'Peach'];

describe.skipIf(!haveData(...CC0.map((m) => `quaternius-cc0/${m}.glb`)))(`fitHumanoid on CC0 humanoids against their own rigs (${needsData('quaternius-cc0')})`, () => {
  // Female_Dress and Peach are two of the nine whose predicted skeleton is not read as a humanoid.
  it.each(CC0)('%s: median body joint error under 4% of the height', async (model) => {
    const { rig } = await loadRig(`${QUATERNIUS}/${model}.glb`);
    const fit = fitHumanoid(core, rig.mesh);
    const errors = errorsAgainst(fit, rig.skeleton);
    expect(Object.keys(errors).length).toBeGreaterThanOrEqual(16);
    expect(median(Object.values(errors)), JSON.stringify(errors)).toBeLessThan(0.04);
    // Left and right never swapped: each hand nearer its own reference than the other's.
    expect(errors.LeftHand!).toBeLessThan(0.1);
  }, 30_000);
});

const haveModels = existsSync(new URL('../../../models/onnx/skin.onnx', import.meta.url)) || existsSync(new URL('../../../models/onnx/joint.onnx', import.meta.url));

describe.skipIf(!haveModels)('fittedAvatar: a declared biped gets the fitted body (needs models/onnx)', () => {
  it('a rig not read as a humanoid (the sample\'s legs only) becomes one when declared a biped', async () => {
    const env = await nodeEnvironment();
    const { rig } = await loadRig(HUMANOID);
    // The sample's own rig with the arms cut off (every arm joint's weight on the chest): not a biped with arms.
    const s = rig.skeleton;
    const keep = s.names.map((n) => !/shoulder|arm|hand/.test(n));
    const newIndex = new Map<number, number>();
    keep.forEach((k, j) => k && newIndex.set(j, newIndex.size));
    const chest = s.names.indexOf('chest');
    const parents = Int32Array.from(s.names.flatMap((_, j) => (keep[j] ? [s.parents[j]! < 0 ? -1 : newIndex.get(s.parents[j]!)!] : [])));
    const joints = Float32Array.from(s.names.flatMap((_, j) => (keep[j] ? [...at(s, j)] : [])));
    const joint = Uint16Array.from(rig.influences.joints, (j) => newIndex.get(keep[j] ? j : chest)!);
    const cut = { ...rig, skeleton: { joints, parents, names: s.names.filter((_, j) => keep[j]), root: newIndex.get(s.root)! }, influences: { ...rig.influences, joints: joint } };
    const plain = await fittedAvatar(env, cut);
    expect(plain.avatar.humanoid).toBe(false);
    expect(plain.fit).toBeNull();
    const declared = await fittedAvatar(env, cut, { biped: true });
    expect(declared.fit).not.toBeNull();
    expect(declared.avatar.humanoid, declared.avatar.notes.join('; ')).toBe(true);
    expect(declared.notes.join('; ')).toMatch(/declared a biped/);
  }, 120_000);
});
