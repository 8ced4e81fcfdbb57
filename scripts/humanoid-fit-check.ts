/**
 * How close the humanoid body fit (web/src/avatar/fitHumanoid.ts) comes to each CC0 humanoid's own
 * rig, beside today's path (the predicted skeleton read as a humanoid by prepareAvatar): per model
 * the median error of the body joints the reference has (of the 22 Mixamo body joints, mapped by
 * name: tests/fixtures/mixamoReference.ts), as % of the character's height (its mesh's); beside it
 * the same for the finger joints the reference has (of the 40 Mixamo finger joints, tips included)
 * and how many separate fingers the fit found on each hand.
 *   npx tsx scripts/humanoid-fit-check.ts [--data DIR] [--md FILE] [--no-predicted] [--joints] [--only NAME,...]
 * --no-predicted skips the networks (the fit from the geometry alone, fast); --joints prints each
 * joint's error; --md writes the report section (docs/AVATAR-FIT.md).
 * A model counts as a humanoid when its reference maps to at least 16 of the 22 body joints.
 */
import { existsSync, writeFileSync } from 'node:fs';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { mixamoBodyJoints, mixamoFingerJoints } from '../tests/fixtures/mixamoReference.ts';
import { inputFrameRig, prepareAvatar } from '../web/src/avatar/avatarRig.ts';
import { fitHumanoid } from '../web/src/avatar/fitHumanoid.ts';
import { FIT_BODY_NAMES, FIT_JOINTS } from '../web/src/avatar/fitJoints.ts';
import { mixamoName, MIXAMO_PREFIX } from '../web/src/avatar/mixamoNames.ts';
import type { Skeleton } from '../web/src/base/types.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { rig } from '../web/src/rig/rig.ts';

const arg = (name: string) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1]! : null;
};
const mdFile = arg('--md');
const data = arg('--data') ?? dataPath('quaternius-cc0');
const only = arg('--only')?.split(',');
const withPredicted = !process.argv.includes('--no-predicted');
const perJoint = process.argv.includes('--joints');
if (!existsSync(data)) {
  console.error(`humanoid-fit-check: ${data} not found (set RIGNET_DATA to the data root, or --data DIR)`);
  process.exit(2);
}
installNodePolyfills();
const env = await nodeEnvironment();

type Points = Record<string, [number, number, number]>;
const at = (s: Skeleton, j: number): [number, number, number] => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
const median = (v: number[]) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
};
/** Per reference joint: the distance to the same joint of `points`, % of the height. */
const errors = (ref: Points, points: Points, height: number) =>
  Object.fromEntries(Object.keys(ref).filter((k) => points[k]).map((k) => [k, (100 * Math.hypot(...ref[k]!.map((v, i) => v - points[k]![i]!))) / height]));
const pct = (v: number) => (Number.isFinite(v) ? `${v.toFixed(1)}%` : '–');

const rows: string[] = ['| model | reference body joints | fit facing | fit median | fit worst joint | reference finger joints | fingers found (left, right) | fit finger median | fit worst finger joint | predicted read as humanoid | predicted median | predicted, sides swapped when closer | fit + predicted median |', '|---|---|---|---|---|---|---|---|---|---|---|---|---|'];
const all = { fit: [] as number[], fingers: [] as number[], fingerModels: 0, predicted: [] as number[], fitBoth: [] as number[], fitWithPredicted: [] as number[], mirrored: [] as string[], models: 0, fitted: 0, humanoid: 0 };
const perModel: { fit: number[]; fingers: number[]; predicted: number[]; mirrorBlind: number[]; combined: number[] } = { fit: [], fingers: [], predicted: [], mirrorBlind: [], combined: [] };
for (const entry of datasetEntries(data)) {
  if (only && !only.includes(entry.name)) continue;
  const ref = referenceRig(await openModelFiles([entry.path]), 'deforming');
  const map = mixamoBodyJoints(ref.skeleton);
  if (Object.keys(map).length < 16) continue;
  all.models++;
  const refPoints: Points = Object.fromEntries(Object.entries(map).map(([k, j]) => [k, at(ref.skeleton, j)]));
  const fingerMap = mixamoFingerJoints(ref.skeleton);
  const refFingers: Points = Object.fromEntries(Object.entries(fingerMap).map(([k, j]) => [k, at(ref.skeleton, j)]));
  let minY = Infinity, maxY = -Infinity;
  for (let v = 1; v < ref.mesh.positions.length; v += 3) [minY, maxY] = [Math.min(minY, ref.mesh.positions[v]!), Math.max(maxY, ref.mesh.positions[v]!)];
  const height = maxY - minY;

  let fitErr: Record<string, number> = {};
  let fingerErr: Record<string, number> = {};
  let found = '–';
  let fitNote = '';
  let facing = '–';
  try {
    const fit = fitHumanoid(env.core, ref.mesh);
    const fitted: Points = Object.fromEntries(FIT_JOINTS.map((j, i) => [j.name, at(fit.skeleton, i)]));
    fitErr = errors(refPoints, fitted, height);
    fingerErr = errors(refFingers, fitted, height);
    found = `${fit.fingersFound.left}, ${fit.fingersFound.right}`;
    all.fitted++;
    fitNote = fit.notes.join('; ');
    facing = fit.notes.some((n) => n.startsWith('the feet do not show')) ? `${fit.facing} (guessed)` : fit.facing;
  } catch (e) {
    fitNote = `failed: ${(e as Error).message}`;
  }
  let predErr: Record<string, number> = {};
  let combinedErr: Record<string, number> = {};
  let humanoid = false;
  let mirrorBlind = NaN;
  if (withPredicted) {
    const predicted = await rig(env, ref.mesh);
    const avatar = prepareAvatar(predicted);
    humanoid = avatar.humanoid;
    if (humanoid) {
      all.humanoid++;
      const back = inputFrameRig(avatar, predicted).skeleton;
      const points: Points = {};
      avatar.labels.forEach((bone, j) => {
        const name = bone ? mixamoName(bone)?.slice(MIXAMO_PREFIX.length) : undefined;
        if (name && FIT_BODY_NAMES.includes(name) && !points[name]) points[name] = at(back, j);
      });
      predErr = errors(refPoints, points, height);
      // Mirror-blind: the same joints with left and right swapped, when that is closer (a facing
      // read backwards by the rest-pose fix swaps the sides of every label).
      const swapped = Object.fromEntries(Object.entries(points).map(([k, v]) => [k.replace(/^(Left|Right)/, (s) => (s === 'Left' ? 'Right' : 'Left')), v]));
      const swappedErr = errors(refPoints, swapped, height);
      mirrorBlind = Math.min(median(Object.values(predErr)), median(Object.values(swappedErr)));
      if (median(Object.values(swappedErr)) < median(Object.values(predErr))) all.mirrored.push(entry.name);
      const combined = fitHumanoid(env.core, ref.mesh, { predicted: { skeleton: back, labels: avatar.labels } });
      combinedErr = errors(refPoints, Object.fromEntries(FIT_JOINTS.map((j, i) => [j.name, at(combined.skeleton, i)])), height);
    }
  }
  const m = { fit: median(Object.values(fitErr)), fingers: median(Object.values(fingerErr)), predicted: median(Object.values(predErr)), combined: median(Object.values(combinedErr)) };
  perModel.fit.push(m.fit);
  if (Object.keys(fingerErr).length) {
    perModel.fingers.push(m.fingers);
    all.fingerModels++;
  }
  all.fingers.push(...Object.values(fingerErr));
  if (humanoid) {
    perModel.predicted.push(m.predicted);
    perModel.combined.push(m.combined);
    perModel.mirrorBlind.push(mirrorBlind);
    all.fitBoth.push(m.fit);
  }
  all.fit.push(...Object.values(fitErr));
  all.predicted.push(...Object.values(predErr));
  all.fitWithPredicted.push(...Object.values(combinedErr));
  const worst = Object.entries(fitErr).sort((a, b) => b[1] - a[1])[0];
  const worstFinger = Object.entries(fingerErr).sort((a, b) => b[1] - a[1])[0];
  const line = `| ${entry.name} | ${Object.keys(map).length} | ${facing} | ${pct(m.fit)} | ${worst ? `${worst[0]} ${pct(worst[1])}` : '–'} | ${Object.keys(fingerMap).length} | ${found} | ${pct(m.fingers)} | ${worstFinger ? `${worstFinger[0]} ${pct(worstFinger[1])}` : '–'} | ${withPredicted ? (humanoid ? 'yes' : 'no') : 'not run'} | ${pct(m.predicted)} | ${pct(mirrorBlind)} | ${pct(m.combined)} |`;
  rows.push(line);
  console.log(line, fitNote ? `  (${fitNote})` : '');
  if (perJoint) console.log('   ', Object.entries({ ...fitErr, ...fingerErr }).map(([k, v]) => `${k} ${v.toFixed(1)}`).join(', '));
}
const summary = [
  `${all.models} CC0 humanoids, ${all.fitted} fitted`,
  `fit: median of the per-model medians ${pct(median(perModel.fit))}, median over all joints ${pct(median(all.fit))}`,
  `fit's fingers, on the ${all.fingerModels} whose rig has finger joints: median of the per-model medians ${pct(median(perModel.fingers))}, median over all ${all.fingers.length} finger joints ${pct(median(all.fingers))}`,
  withPredicted ? `predicted skeleton read as a humanoid on ${all.humanoid}: median of its per-model medians ${pct(median(perModel.predicted))} (the fit on those same models ${pct(median(all.fitBoth))}), over all joints ${pct(median(all.predicted))}; with left and right swapped where that is closer ${pct(median(perModel.mirrorBlind))} (closer swapped on ${all.mirrored.length}: ${all.mirrored.join(', ') || 'none'})` : 'predicted path not run (--no-predicted)',
  withPredicted ? `fit pulled towards the agreeing predicted joints, on those models: ${pct(median(perModel.combined))}, over all joints ${pct(median(all.fitWithPredicted))}` : '',
].filter(Boolean);
console.log(`\n${summary.join('\n')}`);
if (mdFile) {
  const info = { ...runInfo(), command: `npx tsx scripts/humanoid-fit-check.ts ${process.argv.slice(2).join(' ')}` };
  writeFileSync(mdFile, [
    ...formatRunHeader('Avatars: the humanoid body fit against the CC0 rigs', info), '',
    'For each CC0 humanoid (its own rig maps to at least 16 of the 22 Mixamo body joints by name, tests/fixtures/mixamoReference.ts): the median distance from each reference body joint to the same joint of (i) the body fit from the mesh alone (web/src/avatar/fitHumanoid.ts), (ii) today\'s path, the predicted skeleton where prepareAvatar reads it as a humanoid, and (iii) the fit with its joints pulled half way to the agreeing predicted ones; % of the character\'s height. Joints the reference lacks (Spine2 and the toes in the Quaternius rigs, their feet, which are controls at the ground) are not counted. The fit\'s facing is read from the feet (toes reach further forward than heels); "guessed" where they do not tell (glTF\'s +z, or +x when the arms lie along z): a wrong guess swaps left and right (Watermelon, whose rig faces -z). Today\'s path can swap them too (its rest-pose fix reads the facing from the predicted feet): the column with the sides swapped shows how far its joints are apart from that. The fit\'s proportions that a rig shows (knee, elbow, the three spine joints, pelvis, ankle, clavicle) are the medians of train.txt\'s humanoid reference rigs (docs/HUMAN-PROPORTIONS.md, scripts/humanoid-proportions.ts), not of these characters; the ones that need the mesh (WRIST, of the fingertip; TOE_ALONG_FOOT and ANKLE_ALONG_FOOT, of the heel and toe tip; HIP_ABOVE_CROTCH) were set while looking at these 30, so for those the figures may be optimistic.', '',
    'Fingers (web/src/avatar/fitHand.ts): each hand gets Mixamo\'s five chains (Thumb1 to Pinky4, the 4 the tip). The fingertips are found as extremities of the hand past the wrist, and separate fingers get their chains along their own centre lines; where the geometry does not tell fingers apart the chains are spread evenly across the hand, the thumb at the front. "fingers found" is how many separate parts each hand showed (5 for a hand with five free fingers, 2 for a thumb beside a block of fingers, 1 for a mitten). None of these characters\' own rigs has five fingers: the Quaternius people have a thumb and one joint for the block of four fingers at its knuckles (FingersL, measured as the middle finger\'s knuckle, Middle1), the Alien a thumb, a middle finger and a little finger, the Mixamo-named ones a thumb and an index (a block) or an index alone (a mitten); the finger columns compare the fit\'s joints of the same names with those. The finger proportions (where the knuckles and the joints along a finger stand) are a human hand\'s, not measured on a data set.', '',
    ...summary.map((s) => `- ${s}`), '',
    ...rows, '',
  ].join('\n'));
}
