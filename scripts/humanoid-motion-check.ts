/**
 * Does a clip move our fitted humanoid as it moves the character's own rig? For each CC0 humanoid
 * (its own rig read as one): the avatar `rignet rig --profile avatar --biped` makes (the humanoid
 * body fitted to the mesh and skinned by the network, fittedAvatar.ts) and the avatar of the file's
 * own rig with its own weights, both 1.7 m tall; the built-in walk and idle clips retargeted onto
 * each (by their humanoid labels); at 12 times across each clip, the distance between the two
 * surfaces' motions, vertex by vertex (the same source meshes; each vertex's displacement from its
 * own avatar's rest pose, relative to the hips, since the two avatars place the character a little apart at rest: that
 * offset is reported beside). Clips: walk and idle, and a CMU motion capture (the data root's
 * bvh/01_01.bvh) when it is there. Per model the mean over the clip and the worst frame's mean, % of the height.
 *   npx tsx scripts/humanoid-motion-check.ts [--data DIR] [--md FILE]
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { AnimationClip, AnimationMixer, Vector3 } from 'three';
import { avatarClip } from '../web/src/avatar/avatarExport.ts';
import { buildAvatarObject } from '../web/src/avatar/avatarObject.ts';
import { prepareAvatar, type AvatarRig } from '../web/src/avatar/avatarRig.ts';
import { fittedAvatar } from '../web/src/avatar/fittedAvatar.ts';
import { motionFromFile } from '../web/src/avatar/modelClip.ts';
import type { BuiltInClip } from '../web/src/avatar/proceduralClips.ts';
import type { SourceMotion } from '../web/src/avatar/sourceMotion.ts';
import type { RiggedObject } from '../web/src/base/riggedObject.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import { referenceAsRigResult, referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { rig } from '../web/src/rig/rig.ts';
import { dataPath } from '../tests/fixtures/sharedData.ts';

const arg = (name: string) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1]! : undefined;
};
const data = arg('--data') ?? dataPath('quaternius-cc0');
const md = arg('--md');
if (!existsSync(data)) {
  console.error(`humanoid-motion-check: ${data} not found (set RIGNET_DATA to the data root, or --data DIR)`);
  process.exit(2);
}
installNodePolyfills();
const env = await nodeEnvironment();
const HEIGHT = 1.7;
const FRAMES = 12;
// The built-in clips, and a CMU motion capture (subject 1, trial 1) as a BVH file from the data root.
const CMU = dataPath('bvh', '01_01.bvh');
const CLIPS: { name: string; clip: BuiltInClip | SourceMotion }[] = [
  { name: 'walk', clip: 'walk' },
  { name: 'idle', clip: 'idle' },
  ...(existsSync(CMU) ? [{ name: 'CMU 01_01', clip: await motionFromFile({ name: '01_01.bvh', data: readFileSync(CMU).buffer as ArrayBuffer }) }] : []),
];

/** Every skinned vertex of `rigged` at time t of `clip`, world space, in mesh order, less the
 * root's (the hips') world position: the clip's travel, which each avatar scales by its own hips
 * height, is not the deformation. */
function posed(rigged: RiggedObject, root: number, clip: AnimationClip, t: number): Float32Array {
  const mixer = new AnimationMixer(rigged.group);
  mixer.clipAction(clip).play();
  mixer.setTime(t);
  rigged.group.updateMatrixWorld(true);
  const count = rigged.meshes.reduce((n, m) => n + m.geometry.getAttribute('position').count, 0);
  const out = new Float32Array(3 * count);
  const p = new Vector3();
  const hips = rigged.bones[root]!.getWorldPosition(new Vector3());
  let i = 0;
  for (const mesh of rigged.meshes) {
    mesh.skeleton.update();
    const n = mesh.geometry.getAttribute('position').count;
    for (let v = 0; v < n; v++, i++) {
      mesh.getVertexPosition(v, p);
      p.applyMatrix4(mesh.matrixWorld).sub(hips);
      out[3 * i] = p.x; out[3 * i + 1] = p.y; out[3 * i + 2] = p.z;
    }
  }
  mixer.stopAllAction();
  return out;
}

/** Mean over the vertices of the distance between the two motions: each surface's displacement
 * from its own rest pose (the two avatars may place the character slightly apart at rest, their
 * hips joints being in different places), compared. */
const motionDistance = (a: Float32Array, restA: Float32Array, b: Float32Array, restB: Float32Array) => {
  let sum = 0;
  for (let i = 0; i < a.length; i += 3) {
    sum += Math.hypot(a[i]! - restA[i]! - (b[i]! - restB[i]!), a[i + 1]! - restA[i + 1]! - (b[i + 1]! - restB[i + 1]!), a[i + 2]! - restA[i + 2]! - (b[i + 2]! - restB[i + 2]!));
  }
  return sum / (a.length / 3);
};
const pct = (x: number) => `${((100 * x) / HEIGHT).toFixed(1)}%`;

const rows = [`| model | hips apart (rest) | ${CLIPS.map(({ name }) => `${name}: mean | ${name}: worst frame`).join(' | ')} |`, `|---|---|${CLIPS.map(() => '---|---|').join('')}`];
const all: Record<string, number[]> = Object.fromEntries(CLIPS.map(({ name }) => [name, []]));
let models = 0;
for (const entry of datasetEntries(data)) {
  const opened = await openModelFiles([entry.path]);
  const ownRig = referenceAsRigResult(referenceRig(opened, 'deforming'));
  let own: AvatarRig;
  try {
    own = prepareAvatar(ownRig, { height: HEIGHT });
  } catch {
    continue;
  }
  if (!own.humanoid) continue;
  models++;
  const fitted = await fittedAvatar(env, await rig(env, opened.mesh), { biped: true, fit: 'always', height: HEIGHT });
  const pair = [
    { avatar: own, rigged: buildAvatarObject(opened.model.object, ownRig, own, { extracted: opened.mesh }) },
    { avatar: fitted.avatar, rigged: buildAvatarObject(opened.model.object, fitted.rig, fitted.avatar, { extracted: opened.mesh }) },
  ];
  const rest = pair.map(({ avatar, rigged }) => posed(rigged, avatar.result.skeleton.root, new AnimationClip('rest', 1, []), 0));
  const cells: string[] = [`${pct(motionDistance(rest[0]!, new Float32Array(rest[0]!.length), rest[1]!, new Float32Array(rest[1]!.length)))}`];
  for (const { name, clip } of CLIPS) {
    const clips = pair.map(({ avatar, rigged }) => avatarClip(clip, avatar, rigged));
    const duration = Math.min(...clips.map((c) => c.duration));
    const frames = Array.from({ length: FRAMES }, (_, f) => {
      const t = (duration * f) / FRAMES;
      const at = (k: number) => posed(pair[k]!.rigged, pair[k]!.avatar.result.skeleton.root, clips[k]!, t);
      return motionDistance(at(0), rest[0]!, at(1), rest[1]!);
    });
    const mean = frames.reduce((s, x) => s + x, 0) / frames.length;
    all[name]!.push(mean);
    cells.push(pct(mean), pct(Math.max(...frames)));
  }
  const row = `| ${entry.name} | ${cells.join(' | ')} |`;
  rows.push(row);
  console.log(row);
}

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
};
const summary = `${models} CC0 humanoids (their own rigs read as humanoids); the median over them of the mean distance between the two surfaces over a clip: ${CLIPS.map(({ name }) => `${name} ${pct(median(all[name]!))}, under 2% on ${all[name]!.filter((x) => (100 * x) / HEIGHT <= 2).length}`).join('; ')}`;
console.log(`\n${summary}`);
if (md) {
  writeFileSync(md, [
    ...formatRunHeader('Avatars: a clip on the fitted body and on the character\'s own rig', { ...runInfo(), command: `npx tsx scripts/humanoid-motion-check.ts ${process.argv.slice(2).join(' ')}` }), '',
    'For each CC0 humanoid: the avatar `rignet rig --profile avatar --biped` makes (the standard humanoid body fitted to the mesh, skinned by the network) and the avatar of the file\'s own rig with its own weights, both 1.7 m tall; the built-in walk and idle clips and the CMU capture 01_01 (BVH) retargeted onto each by their humanoid labels; at 12 times across each clip, the mean distance between the two surfaces\' motions, vertex by vertex (each vertex\'s displacement from its own avatar\'s rest pose, relative to the hips, since each avatar scales a clip\'s travel by its own hips height: the two avatars, whose hips joints differ, place their hips joints apart, shown as "hips apart (rest)": the rest surfaces relative to each hips); per model the mean over the clip and the worst frame, % of the height.', '',
    `**${summary}.**`, '',
    ...rows, '',
  ].join('\n'));
}
