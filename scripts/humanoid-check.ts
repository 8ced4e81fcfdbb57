/**
 * How often the avatar path (web/src/avatar) finds a humanoid, on the CC0 game characters: for each
 * model, is its own (reference, deforming) skeleton detected as a biped with arms, and is the
 * skeleton rignet-web predicts for the bare mesh? Both go through prepareAvatar (rest-pose fixes,
 * cleanup, detection), the reference with weights predicted for its own skeleton (`skin`).
 * Each predicted skeleton that is not read as a humanoid gets the detection's reason. Every
 * character whose own skeleton is a humanoid is then exported as the CLI's `--profile mixamo
 * --biped` and `--profile vrm --biped` do (the humanoid body fitted to the mesh, pulled towards the
 * predicted joints that agree where the predicted skeleton is read as a humanoid): the Mixamo file's
 * joints counted by name against Mixamo's full set (the 22 body joints and the 40 finger joints,
 * the fingers' tips included), the VRM loaded with three-vrm and its required humanoid bones and
 * its finger bones counted.
 *   npx tsx scripts/humanoid-check.ts [--data DIR] [--md FILE]   (default $RIGNET_DATA/quaternius-cc0; the data root defaults to ../shared/data)
 * --md writes the report with its header (command, machine, commit): docs/AVATAR.md.
 */
import { existsSync, writeFileSync } from 'node:fs';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { prepareAvatar } from '../web/src/avatar/avatarRig.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { rig, skin } from '../web/src/rig/rig.ts';
import { VRMLoaderPlugin, type VRM } from '@pixiv/three-vrm';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { exportBipedAvatar } from '../web/src/avatar/fittedAvatar.ts';
import { FIT_BODY_NAMES, FIT_FINGER_NAMES } from '../web/src/avatar/fitHumanoid.ts';
import { readGlbJson } from '../web/src/avatar/glbJson.ts';
import { HUMAN_BONES, VRM_REQUIRED } from '../web/src/avatar/humanoidLabels.ts';

const mdArg = process.argv.indexOf('--md');
const mdFile = mdArg > 0 ? process.argv[mdArg + 1]! : null;
const dataArg = process.argv.indexOf('--data');
const data = dataArg > 0 ? process.argv[dataArg + 1]! : dataPath('quaternius-cc0');
if (!existsSync(data)) {
  console.error(`humanoid-check: ${data} not found (set RIGNET_DATA to the data root, or --data DIR)`);
  process.exit(2);
}
installNodePolyfills();
const env = await nodeEnvironment();
const MIXAMO_SET = [...FIT_BODY_NAMES, ...FIT_FINGER_NAMES];
const VRM_FINGERS = HUMAN_BONES.filter((b) => /Thumb|Index|Middle|Ring|Little/.test(b));
const counts = { models: 0, reference: 0, predicted: 0, both: 0, failed: 0, mixamo: 0, vrm: 0, vrmFingers: 0 };
const lines: string[] = ['| model | reference joints | humanoid | predicted joints | humanoid | --biped: Mixamo joints (body + fingers) | --biped: VRM required bones (three-vrm) | --biped: VRM finger bones (three-vrm) |', '|---|---|---|---|---|---|---|---|'];
const say = (line: string) => {
  lines.push(line);
  console.log(line);
};
for (const entry of datasetEntries(data)) {
  try {
    const opened = await openModelFiles([entry.path]);
    const ref = referenceRig(opened, 'deforming');
    const refAvatar = prepareAvatar(await skin(env, ref.mesh, ref.skeleton));
    const predicted = await rig(env, ref.mesh);
    const avatar = prepareAvatar(predicted);
    counts.models++;
    if (refAvatar.humanoid) counts.reference++;
    if (avatar.humanoid) counts.predicted++;
    if (refAvatar.humanoid && avatar.humanoid) counts.both++;
    const why = avatar.humanoid ? '' : avatar.notes.find((n) => n.startsWith('not read as a humanoid: '))?.slice(24) ?? '';
    let mixamo = '–', vrm = '–', vrmFingers = '–';
    if (refAvatar.humanoid) {
      const mixamoFile = (await exportBipedAvatar(env, opened.model.object, predicted, opened.mesh, { profile: 'mixamo' })).bytes;
      const nodes = new Set((readGlbJson(mixamoFile).nodes as { name?: string }[]).map((n) => n.name));
      const body = FIT_BODY_NAMES.filter((n) => nodes.has(`mixamorig:${n}`)).length;
      const fingers = FIT_FINGER_NAMES.filter((n) => nodes.has(`mixamorig:${n}`)).length;
      if (body + fingers === MIXAMO_SET.length) counts.mixamo++;
      mixamo = `${body + fingers} / ${MIXAMO_SET.length} (${body} + ${fingers})`;
      const vrmFile = (await exportBipedAvatar(env, opened.model.object, predicted, opened.mesh, { profile: 'vrm', meta: { name: entry.name, authors: ['humanoid-check'] } })).bytes;
      const loader = new GLTFLoader();
      loader.register((parser) => new VRMLoaderPlugin(parser));
      const loaded = (await loader.parseAsync(vrmFile, '')).userData.vrm as VRM | undefined;
      const bones = loaded ? VRM_REQUIRED.filter((b) => loaded.humanoid.getRawBoneNode(b)).length : 0;
      if (bones === VRM_REQUIRED.length) counts.vrm++;
      vrm = `${bones} / ${VRM_REQUIRED.length}`;
      const fingerBones = loaded ? VRM_FINGERS.filter((b) => loaded.humanoid.getRawBoneNode(b)).length : 0;
      if (fingerBones === VRM_FINGERS.length) counts.vrmFingers++;
      vrmFingers = `${fingerBones} / ${VRM_FINGERS.length}`;
    }
    say(`| ${entry.name} | ${ref.skeleton.parents.length} | ${refAvatar.humanoid ? 'yes' : 'no'} | ${predicted.skeleton.parents.length} | ${avatar.humanoid ? 'yes' : `no${why ? `: ${why}` : ''}`} | ${mixamo} | ${vrm} | ${vrmFingers} |`);
  } catch (e) {
    counts.failed++;
    say(`| ${entry.name} | – | – | – | failed: ${(e as Error).message.split('\n')[0]} |`);
  }
}
const summary = `${counts.models} models: reference skeleton humanoid ${counts.reference}, predicted humanoid ${counts.predicted}, ` +
  `predicted humanoid where the reference is ${counts.both} / ${counts.reference}; declared bipeds (--biped) where the reference is a humanoid: ` +
  `Mixamo's full set (${FIT_BODY_NAMES.length} body + ${FIT_FINGER_NAMES.length} finger joints) ${counts.mixamo} / ${counts.reference}, ` +
  `a VRM three-vrm loads with every required bone ${counts.vrm} / ${counts.reference} and all ${VRM_FINGERS.length} finger bones ${counts.vrmFingers} / ${counts.reference}; ${counts.failed} failed`;
console.log(`\n${summary}`);
if (mdFile) {
  const info = { ...runInfo(), command: `npx tsx scripts/humanoid-check.ts ${process.argv.slice(2).join(' ')}` };
  writeFileSync(mdFile, [
    ...formatRunHeader('Avatars: which characters read as humanoids', info), '',
    'For each CC0 game character: is its own skeleton (the deforming joints, weights predicted for it by the skin network) read as a biped with arms by the avatar path (web/src/avatar: rest-pose fixes, cleanup, detectHumanoid), and is the skeleton the networks predict for the bare mesh? A humanoid gets VRM and Mixamo bone names, the Mixamo and VRM exports and the humanoid clips; the others get descriptive names (`tail_1`, `wing_L_2`). The reason given for a predicted skeleton that is not read as a humanoid is the detection\'s own (the app shows it too).', '',
    `**${summary}.**`, '',
    ...lines, '',
    '## The humanoid body fit', '',
    'The humanoids whose predicted skeleton is not read as one (and any character the user declares a biped: `--biped`, the app\'s "It is a biped") get the humanoid body fitted to the mesh instead (web/src/avatar/fitHumanoid.ts, fittedAvatar.ts; where the predicted skeleton is read as a humanoid, the fit is pulled towards its agreeing joints): the three last columns above, for every character whose own rig is a humanoid. Each hand gets Mixamo\'s five finger chains (Thumb1 to Pinky4, the 4 an unweighted tip) and VRM\'s finger bones, placed from the hand\'s geometry (web/src/avatar/fitHand.ts): separate fingers along their own centre lines, fingers the geometry does not tell apart (a mitten, a block of fingers beside a thumb) spread evenly across the hand, the thumb at the front; the skin weights on a hand are shared out among its finger bones by distance (fingerWeights.ts). Its joint errors against each CC0 humanoid\'s own rig, beside the predicted path\'s, (and the finger joints\', with how many fingers each hand showed) are in docs/AVATAR-FIT.md: `npx tsx scripts/humanoid-fit-check.ts --md docs/AVATAR-FIT.md`; how a clip moves it against the character\'s own rig in docs/AVATAR-MOTION.md (`scripts/humanoid-motion-check.ts`).', '',
  ].join('\n'));
}
