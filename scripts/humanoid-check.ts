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
import { FIT_BODY_NAMES, FIT_FINGER_NAMES } from '../web/src/avatar/fitJoints.ts';
import { readGlbJson } from '../web/src/avatar/glbJson.ts';
import { HUMAN_BONES, VRM_REQUIRED } from '../web/src/avatar/humanoidLabels.ts';
import { inputFrameRig } from '../web/src/avatar/avatarRig.ts';
import { extraChainKind } from '../web/src/avatar/extraChainNames.ts';
import { findExtraChains } from '../web/src/avatar/extraChains.ts';
import { fitHumanoid } from '../web/src/avatar/fitHumanoid.ts';
import { mixamoBodyJoints, mixamoFingerJoints } from '../tests/fixtures/mixamoReference.ts';

/** A chain joint lies where the reference has an extra joint when one is this near (fraction of the height). */
const NEAR_EXTRA = 0.05;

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
const counts = { models: 0, reference: 0, predicted: 0, both: 0, failed: 0, mixamo: 0, vrm: 0, vrmFingers: 0, withChains: 0, chains: 0, chainJoints: 0, nearExtra: 0, springJoints: 0 };
const lines: string[] = ['| model | reference joints | humanoid | predicted joints | humanoid | --biped: Mixamo joints (body + fingers) | --biped: VRM required bones (three-vrm) | --biped: VRM finger bones (three-vrm) | reference extra joints | --biped: extra chains (joints) | chain joints near a reference extra joint | Mixamo extra-chain bones | VRM spring joints (three-vrm) |', '|---|---|---|---|---|---|---|---|---|---|---|---|---|'];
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
    let mixamo = '–', vrm = '–', vrmFingers = '–', refExtra = '–', chainsCell = '–', nearCell = '–', mixamoExtra = '–', springCell = '–';
    if (refAvatar.humanoid) {
      // The extra chains the export keeps, found as fittedAvatar finds them, against the reference's
      // joints outside Mixamo's body and finger set.
      const back = avatar.humanoid ? inputFrameRig(avatar, predicted).skeleton : null;
      const body = fitHumanoid(env.core, predicted.mesh, back ? { predicted: { skeleton: back, labels: avatar.labels } } : {});
      const chains = findExtraChains(body, predicted.mesh.positions, predicted.skeleton);
      const mapped = new Set([...Object.values(mixamoBodyJoints(ref.skeleton)), ...Object.values(mixamoFingerJoints(ref.skeleton))]);
      const extras = ref.skeleton.names.flatMap((_, j) => (mapped.has(j) ? [] : [j]));
      const points = chains.flatMap((c) => c.points);
      const near = points.filter((p) => extras.some((j) => Math.hypot(...p.map((v, k) => v - ref.skeleton.joints[3 * j + k]!)) <= NEAR_EXTRA * body.height)).length;
      if (chains.length) counts.withChains++;
      counts.chains += chains.length;
      counts.chainJoints += points.length;
      counts.nearExtra += near;
      refExtra = `${extras.length}${extras.length ? ` (${extras.map((j) => ref.skeleton.names[j]).join(', ')})` : ''}`;
      chainsCell = chains.length ? chains.map((c) => `${c.names[0]!.replace(/1$/, '')} (${c.points.length})`).join(', ') : 'none';
      nearCell = `${near} / ${points.length}`;
      const mixamoFile = (await exportBipedAvatar(env, opened.model.object, predicted, opened.mesh, { profile: 'mixamo' })).bytes;
      const nodes = new Set((readGlbJson(mixamoFile).nodes as { name?: string }[]).map((n) => n.name));
      const bodyJoints = FIT_BODY_NAMES.filter((n) => nodes.has(`mixamorig:${n}`)).length;
      const fingers = FIT_FINGER_NAMES.filter((n) => nodes.has(`mixamorig:${n}`)).length;
      if (bodyJoints + fingers === MIXAMO_SET.length) counts.mixamo++;
      mixamo = `${bodyJoints + fingers} / ${MIXAMO_SET.length} (${bodyJoints} + ${fingers})`;
      mixamoExtra = `${[...nodes].filter((n) => n && extraChainKind(n)).length}`;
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
      const springJoints = loaded?.springBoneManager?.joints.size ?? 0;
      counts.springJoints += springJoints;
      springCell = `${springJoints}`;
    }
    say(`| ${entry.name} | ${ref.skeleton.parents.length} | ${refAvatar.humanoid ? 'yes' : 'no'} | ${predicted.skeleton.parents.length} | ${avatar.humanoid ? 'yes' : `no${why ? `: ${why}` : ''}`} | ${mixamo} | ${vrm} | ${vrmFingers} | ${refExtra} | ${chainsCell} | ${nearCell} | ${mixamoExtra} | ${springCell} |`);
  } catch (e) {
    counts.failed++;
    say(`| ${entry.name} | – | – | – | failed: ${(e as Error).message.split('\n')[0]} |`);
  }
}
const summary = `${counts.models} models: reference skeleton humanoid ${counts.reference}, predicted humanoid ${counts.predicted}, ` +
  `predicted humanoid where the reference is ${counts.both} / ${counts.reference}; declared bipeds (--biped) where the reference is a humanoid: ` +
  `Mixamo's full set (${FIT_BODY_NAMES.length} body + ${FIT_FINGER_NAMES.length} finger joints) ${counts.mixamo} / ${counts.reference}, ` +
  `a VRM three-vrm loads with every required bone ${counts.vrm} / ${counts.reference} and all ${VRM_FINGERS.length} finger bones ${counts.vrmFingers} / ${counts.reference}; ` +
  `extra chains kept on ${counts.withChains} / ${counts.reference} (${counts.chains} chains, ${counts.chainJoints} joints, ${counts.nearExtra} of them within ${NEAR_EXTRA * 100}% of the height of a joint the reference rig has outside Mixamo's set; ${counts.springJoints} VRM spring joints read by three-vrm); ${counts.failed} failed`;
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
    '## Extra chains and spring bones', '',
    'After the fit, the predicted joints that no fitted bone explains (further from every fitted bone than the body is thick there and than 5% of the height, in a group that reaches a leaf of the predicted tree and sticks out at least 8% of the height) are kept as extra chains under the fitted body (web/src/avatar/extraChains.ts): hung from Head (hair, ears), Hips (a tail, a skirt) or Spine2 (wings, a cape) by the region of the predicted joint they hang from, named by where they go (`Tail1..n`, `HairL1`, `Skirt_F1`, `Extra` under any other bone), skinned with the rest of the skeleton. The Mixamo file keeps them as extra bones (its "Mixamo extra-chain bones" column counts its nodes so named); the VRM file makes each chain a VRMC_springBone spring, colliding with a sphere on the head and capsules on the chest and the upper legs sized from the body\'s thickness (web/src/avatar/vrmSprings.ts); the last column is the spring joints three-vrm reads (one per bone of a chain). "reference extra joints" are the joints of the character\'s own (deforming) rig that tests/fixtures/mixamoReference.ts does not map to a Mixamo body or finger name: on these characters a root, foot controls, a sway joint under the hips, a palm joint, head ends, none a tail, hair or a skirt: a chain joint counts as near one within 5% of the height. None of these rigs has a part the standard body lacks, so a chain here is either a part the reference rig leaves unrigged or a predicted joint the fitted body places elsewhere (where the fit is poor, as on Watermelon, docs/AVATAR-FIT.md). The synthetic case (the built-in humanoid with a tail, tests/unit/avatar/extraChains.test.ts) gets its Tail chain under Hips and a spring that gravity bends.', '',
  ].join('\n'));
}
