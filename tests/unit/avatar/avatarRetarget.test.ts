// Clips on rigged characters: a CMU BVH retargeted onto a Quaternius game character must put its
// feet and hands where the clip has them (joint world positions over frames, not only "it runs");
// a geometry-labelled BVH, a Mixamo-named GLB clip and a VRMA clip go the same way; the built-in
// walk alternates its feet. The BVH and Quaternius parts skip without /work/shared.
import { readFileSync } from 'node:fs';
import { AnimationMixer, Vector3, type AnimationClip, type Object3D } from 'three';
import { describe, expect, it } from 'vitest';
import { avatarTarget, exportAvatar } from '../../../web/src/avatar/avatarExport.ts';
import { buildAvatarObject } from '../../../web/src/avatar/avatarObject.ts';
import { prepareAvatar, type AvatarRig } from '../../../web/src/avatar/avatarRig.ts';
import { bvhMotion } from '../../../web/src/avatar/bvhClip.ts';
import { nodeIndex, readGlbJson, writeGlbJson } from '../../../web/src/avatar/glbJson.ts';
import { jointsByBone, type HumanBoneName } from '../../../web/src/avatar/humanoidLabels.ts';
import { motionFromFile } from '../../../web/src/avatar/modelClip.ts';
import { builtInClip } from '../../../web/src/avatar/proceduralClips.ts';
import { retargetClip } from '../../../web/src/avatar/retargetClip.ts';
import type { SourceMotion } from '../../../web/src/avatar/sourceMotion.ts';
import type { RiggedObject } from '../../../web/src/base/riggedObject.ts';
import { BVH, correlation, haveShared, HUMANOID, loadRig, NEEDS_SHARED, QUADRUPED, QUATERNIUS } from './avatarFixtures.ts';

interface Character { avatar: AvatarRig; rigged: RiggedObject }

async function character(path: string): Promise<Character> {
  const { object, rig, extracted } = await loadRig(path);
  const avatar = prepareAvatar(rig);
  return { avatar, rigged: buildAvatarObject(object, rig, avatar, { extracted }) };
}

/** World positions of labelled bones over the clip, sampled at `fps`: bone -> [x[], y[], z[]]. */
function track(root: Object3D, bones: Object3D[], by: Partial<Record<HumanBoneName, number>>, clip: AnimationClip, wanted: HumanBoneName[], fps = 15, duration = clip.duration) {
  const mixer = new AnimationMixer(root);
  mixer.clipAction(clip).play();
  const out = Object.fromEntries(wanted.map((b) => [b, [[], [], []] as number[][]])) as Record<HumanBoneName, number[][]>;
  const p = new Vector3();
  for (let t = 0; t < duration - 1e-6; t += 1 / fps) {
    mixer.setTime(t);
    root.updateMatrixWorld(true);
    for (const b of wanted) {
      bones[by[b]!]!.getWorldPosition(p);
      out[b].forEach((axis, c) => axis.push(p.getComponent(c)));
    }
  }
  mixer.stopAllAction();
  mixer.uncacheRoot(root);
  return out;
}

const WATCHED: HumanBoneName[] = ['leftFoot', 'rightFoot', 'leftHand', 'rightHand', 'hips'];

function onCharacter(target: Character, clip: AnimationClip, duration?: number) {
  return track(target.rigged.group, target.rigged.bones, jointsByBone(target.avatar.labels), clip, WATCHED, 15, duration);
}

function onSource(source: SourceMotion, duration?: number) {
  return track(source.root, source.bones, jointsByBone(source.labels), source.clip, WATCHED, 15, duration);
}

const Y = 1, Z = 2;
const minus = (a: number[], b: number[]) => a.map((v, i) => v - b[i]!);

describe.skipIf(!haveShared)(`a CMU BVH on a Quaternius character (${NEEDS_SHARED})`, () => {
  it('Male_Casual plays 01_01.bvh with its feet and hands where the clip has them', async () => {
    const male = await character(`${QUATERNIUS}/Male_Casual.glb`);
    const source = bvhMotion(readFileSync(`${BVH}/01_01.bvh`, 'utf8'), '01_01.bvh');
    expect(source.labelledBy).toBe('names');
    const clip = retargetClip(source, avatarTarget(male.avatar, male.rigged));
    expect(clip.duration).toBeCloseTo(source.clip.duration, 6);
    const got = onCharacter(male, clip);
    const want = onSource(source);
    // Each foot's height goes up and down with the clip's same foot...
    expect(correlation(got.leftFoot[Y]!, want.leftFoot[Y]!)).toBeGreaterThan(0.9);
    expect(correlation(got.rightFoot[Y]!, want.rightFoot[Y]!)).toBeGreaterThan(0.9);
    // ...and the left foot is the clip's left foot, not its right (the difference tells them apart).
    expect(correlation(minus(got.leftFoot[Y]!, got.rightFoot[Y]!), minus(want.leftFoot[Y]!, want.rightFoot[Y]!))).toBeGreaterThan(0.8);
    // Travel and hands: forward where the clip goes forward, hands swing where the clip's do.
    expect(correlation(got.hips[Z]!, want.hips[Z]!)).toBeGreaterThan(0.95);
    expect(correlation(got.leftHand[Y]!, want.leftHand[Y]!)).toBeGreaterThan(0.8);
    expect(correlation(got.rightHand[Y]!, want.rightHand[Y]!)).toBeGreaterThan(0.8);
    // The feet reach the floor and leave it by jumps (01_01 is forward jumps): scaled to this body.
    const lowest = Math.min(...got.leftFoot[Y]!, ...got.rightFoot[Y]!);
    expect(lowest).toBeGreaterThan(-0.02);
    expect(lowest).toBeLessThan(0.12);
    expect(Math.max(...got.leftFoot[Y]!) - lowest).toBeGreaterThan(0.15);
  });

  it('labels a BVH with other names (Boxing_Toes: Collar / Shoulder / Elbow) by its shape and plays it', async () => {
    const sample = await character(HUMANOID);
    const source = bvhMotion(readFileSync(`${BVH}/Boxing_Toes.bvh`, 'utf8'), 'Boxing_Toes.bvh');
    expect(source.labelledBy).toBe('geometry');
    const byName = Object.fromEntries(source.skeleton.names.map((n, j) => [n, source.labels[j]]));
    expect(byName).toMatchObject({ LeftCollar: 'leftShoulder', LeftShoulder: 'leftUpperArm', LeftElbow: 'leftLowerArm', LeftWrist: 'leftHand', RightHip: 'rightUpperLeg' });
    const clip = retargetClip(source, avatarTarget(sample.avatar, sample.rigged));
    const [got, want] = [onCharacter(sample, clip, 15), onSource(source, 15)];
    for (const c of [0, 1, 2]) expect(correlation(got.leftHand[c]!, want.leftHand[c]!)).toBeGreaterThan(0.85);
    expect(correlation(got.rightFoot[Y]!, want.rightFoot[Y]!)).toBeGreaterThan(0.6);
  });

  it('a Mixamo-skeleton GLB clip and a VRMA clip play like the BVH they came from', async () => {
    const bvh = bvhMotion(readFileSync(`${BVH}/01_01.bvh`, 'utf8'), '01_01.bvh');
    // A Mixamo character (Quaternius' Animated_Human) with the BVH baked in, written with Mixamo names.
    const human = await loadRig(`${QUATERNIUS}/Animated_Human.glb`);
    const mixamo = await exportAvatar(human.object, human.rig, human.extracted, { profile: 'mixamo', clip: bvh });
    const fromMixamo = await motionFromFile({ name: 'walk_mixamo.glb', data: mixamo.bytes });
    expect(fromMixamo.labelledBy).toBe('names');
    expect(fromMixamo.skeleton.names).toContain('mixamorigLeftUpLeg');

    // A VRMA: the same kind of file with VRMC_vrm_animation saying which node is which bone.
    const plain = await exportAvatar(human.object, human.rig, human.extracted, { profile: 'avatar', clip: bvh });
    const json = readGlbJson(plain.bytes);
    const humanBones = Object.fromEntries(plain.avatar.labels.flatMap((b) => (b ? [[b, { node: nodeIndex(json, b) }]] : [])));
    json.extensionsUsed = [...(json.extensionsUsed ?? []), 'VRMC_vrm_animation'];
    json.extensions = { VRMC_vrm_animation: { specVersion: '1.0', humanoid: { humanBones } } };
    const fromVrma = await motionFromFile({ name: 'walk.vrma', data: writeGlbJson(plain.bytes, json) });
    expect(fromVrma.labelledBy).toBe('file');

    const male = await character(`${QUATERNIUS}/Male_Casual.glb`);
    const want = onSource(bvh, 12);
    for (const source of [fromMixamo, fromVrma]) {
      const got = onCharacter(male, retargetClip(source, avatarTarget(male.avatar, male.rigged)), 12);
      expect(correlation(got.leftFoot[Y]!, want.leftFoot[Y]!), source.name).toBeGreaterThan(0.85);
      expect(correlation(got.hips[Z]!, want.hips[Z]!), source.name).toBeGreaterThan(0.9);
      expect(correlation(minus(got.leftFoot[Y]!, got.rightFoot[Y]!), minus(want.leftFoot[Y]!, want.rightFoot[Y]!)), source.name).toBeGreaterThan(0.7);
    }
  });
});

describe('built-in clips', () => {
  it('the walk alternates the feet, swings the arms against the legs and loops', async () => {
    const sample = await character(HUMANOID);
    const clip = builtInClip('walk', avatarTarget(sample.avatar, sample.rigged));
    expect(clip.validate()).toBe(true);
    const got = track(sample.rigged.group, sample.rigged.bones, jointsByBone(sample.avatar.labels), clip, WATCHED, 60);
    expect(correlation(got.leftFoot[Z]!, got.rightFoot[Z]!)).toBeLessThan(-0.9);
    expect(correlation(got.leftHand[Z]!, got.leftFoot[Z]!)).toBeLessThan(-0.8);
    expect(Math.max(...got.leftFoot[Z]!) - Math.min(...got.leftFoot[Z]!)).toBeGreaterThan(0.2);
    // A foot lifts while it swings forward; the arms hang down by the sides.
    expect(Math.max(...got.leftFoot[Y]!) - Math.min(...got.leftFoot[Y]!)).toBeGreaterThan(0.03);
    expect(Math.max(...got.leftHand[Y]!)).toBeLessThan(1.0);
    const round = (a: ArrayLike<number>) => Array.from(a, (v) => +v.toFixed(5) + 0);
    for (const t of clip.tracks) expect(round(t.values.slice(0, t.getValueSize()))).toEqual(round(t.values.slice(-t.getValueSize())));
  });

  it('idle breathes: small chest motion, feet planted', async () => {
    const sample = await character(HUMANOID);
    const clip = builtInClip('idle', avatarTarget(sample.avatar, sample.rigged));
    const got = track(sample.rigged.group, sample.rigged.bones, jointsByBone(sample.avatar.labels), clip, ['leftFoot', 'head', 'leftHand'], 30);
    const range = (a: number[]) => Math.max(...a) - Math.min(...a);
    expect(range(got.leftFoot[Y]!)).toBeLessThan(0.02);
    expect(range(got.head[Z]!)).toBeGreaterThan(0.001);
    expect(range(got.head[Z]!)).toBeLessThan(0.05);
    expect(Math.max(...got.leftHand[Y]!)).toBeLessThan(1.0);
  });

  it('the chain swing moves any creature', async () => {
    const quadruped = await character(QUADRUPED);
    const clip = builtInClip('swing', avatarTarget(quadruped.avatar, quadruped.rigged));
    const mixer = new AnimationMixer(quadruped.rigged.group);
    mixer.clipAction(clip).play();
    mixer.setTime(0.2); // a quarter into the first chain's swing
    expect(quadruped.rigged.bones.some((b) => b.quaternion.w < 0.999)).toBe(true);
  });
});
