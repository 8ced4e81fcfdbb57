/**
 * Choose the mean-shift density threshold (and, with --grid-h, the bandwidth) on val.txt, as RigNet
 * tunes its threshold on its validation set: for each model the joint network runs once
 * (TuningSession), then every (h, threshold) of a grid is clustered and scored by IoU and CD-J2J
 * against the reference joints (docs/EVALUATION.md). Every row is printed; the best mean IoU (ties: lower
 * CD-J2J) among the candidates with at least 1.05 x the references' joints per model (see below) is
 * written to web/src/rig/clusteringDefaults.ts, which the pipeline uses by default. The candidates
 * are the thresholds at the network's learnt h, as in the paper (the mean-shift fine-tune learns
 * h); --grid-h lets a fixed h win too. Why that is the default, as measured with an earlier joint
 * network: on all 270 val models h 0.05 beat the learnt 0.0418 by 1.1 IoU points (55.1 against
 * 54.0) with 18.6 joints per model against the references' 23.9 (the learnt h: 24.6); too few
 * joints is what a user cannot fix by hand (on the CC0 characters: 5 of 30 humanoids readable as
 * bipeds at h 0.05, 6 at the learnt h, with the same networks and detection).
 *   npx tsx scripts/choose-clustering.ts [--limit N] [--grid-h]     (needs the data root: $RIGNET_DATA, default ../shared/data)
 */
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { skeletonMetrics } from '../web/src/eval/skeletonMetrics.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { TuningSession } from './tuning/tuningSession.ts';

// 0: the network's learnt h; last, so the network has run (session.networkBandwidth is known).
const BANDWIDTHS = [0.035, 0.04, 0.045, 0.05, 0.06, 0.08, 0];
const THRESHOLDS = [1e-6, 3e-6, 1e-5, 1.5e-5, 2e-5, 3e-5, 5e-5, 7e-5, 1e-4, 3e-4, 1e-3];
const limitArg = process.argv.indexOf('--limit');
const limit = limitArg > 0 ? Number(process.argv[limitArg + 1]) : 40;
const gridH = process.argv.includes('--grid-h');

installNodePolyfills();
const env = await nodeEnvironment();
const data = dataPath('rignet-v1');
const entries = datasetEntries(data, 'val.txt', limit);
const sums = new Map<string, { iou: number; j2j: number; joints: number; n: number }>();
let referenceJoints = 0;
let learnt = 0;
for (const entry of entries) {
  const ref = referenceRig(await openModelFiles([entry.path]));
  const s = ref.scale, scale = (a: Float32Array) => a.map((x) => x * s);
  const refJoints = scale(ref.skeleton.joints);
  const diameters = env.core.localShapeDiameter(scale(ref.mesh.positions), ref.mesh.faces, refJoints, ref.skeleton.parents);
  referenceJoints += refJoints.length / 3;
  const session = TuningSession.create(env, ref.mesh);
  for (const h of BANDWIDTHS) {
    // Explicit, so a default already in clusteringDefaults.ts cannot stand in for the learnt h
    // (0 comes last: by then the network has run and its h is known).
    const bandwidth = h || session.networkBandwidth!;
    const results = await session.jointsAtThresholds({ bandwidth }, THRESHOLDS);
    learnt = session.networkBandwidth ?? learnt;
    THRESHOLDS.forEach((threshold, t) => {
      const key = `${h} ${threshold}`;
      const acc = sums.get(key) ?? { iou: 0, j2j: 0, joints: 0, n: 0 };
      const joints = results[t]!;
      acc.n++;
      sums.set(key, acc);
      if (!(joints instanceof Float32Array)) return;  // no joint / too many joints: IoU 0, counted
      const nJ = joints.length / 3;
      const star = Int32Array.from({ length: nJ }, (_, j) => (j === 0 ? -1 : 0));  // bones unused here
      const m = skeletonMetrics({ joints: scale(joints), parents: star }, { joints: refJoints, parents: ref.skeleton.parents }, diameters);
      if (m.valid) { acc.iou += m.iou; acc.j2j += m.cdJ2J; acc.joints += nJ; }
    });
  }
  process.stderr.write('.');
}
process.stderr.write('\n');
// Best mean IoU (ties: lower CD-J2J) among the candidates that predict at least as many joints per
// model as the references have: a user deletes a joint in one click, but a missing one must be
// placed by hand and the mesh re-skinned. As measured with an earlier joint network: on
// 270 val models the threshold with the best IoU (5e-5 with the point-count scaling, 55.5%) gave
// 21.0 joints against 23.9 and CD-J2J 4.34%, and read 8 of the 30 CC0 humanoids as bipeds; 3e-5
// gave 54.8%, 24.3 joints, 4.13% and 11 of 30. When no candidate has enough joints, the best IoU
// of all. "Enough" carries a 5% margin (JOINT_MARGIN): a coverage-trained net chose 3e-5
// without it, 24.0 joints against 23.9 on val, and read 16 of the 30 CC0 humanoids (23 before);
// with it, 2e-5 (26.1 joints) and 22 of 30.
type Best = [string, number, number];
let best: Best | undefined, bestEnough: Best | undefined;
const better = (b: Best | undefined, iou: number, j2j: number) => !b || iou > b[1] + 1e-9 || (Math.abs(iou - b[1]) <= 1e-9 && j2j < b[2]);
const JOINT_MARGIN = 1.05;
const refPerModel = referenceJoints / entries.length;
console.log(`| h | threshold | IoU % | CD-J2J % | joints |\n|---|---|---|---|---|`);
for (const [key, a] of sums) {
  const [h, t] = key.split(' ').map(Number);
  const iou = a.iou / a.n, j2j = a.j2j / a.n, joints = a.joints / a.n;
  console.log(`| ${h || `learnt ${learnt.toFixed(4)}`} | ${t} | ${(100 * iou).toFixed(1)} | ${(100 * j2j).toFixed(2)} | ${joints.toFixed(1)} |`);
  if (!gridH && h !== 0) continue;
  if (better(best, iou, j2j)) best = [key, iou, j2j];
  if (joints >= JOINT_MARGIN * refPerModel && better(bestEnough, iou, j2j)) bestEnough = [key, iou, j2j];
}
console.log(`references: ${refPerModel.toFixed(1)} joints per model (candidates need ${(JOINT_MARGIN * refPerModel).toFixed(1)})`);
best = bestEnough ?? best;
const [h, threshold] = best![0].split(' ').map(Number);
console.log(`chosen: h ${h || 'learnt'} threshold ${threshold} (IoU ${(100 * best![1]).toFixed(1)}%, CD-J2J ${(100 * best![2]).toFixed(2)}%) on ${entries.length} val models`);
writeFileSync(fileURLToPath(new URL('../web/src/rig/clusteringDefaults.ts', import.meta.url)), `/**
 * Default mean-shift settings, chosen on val.txt by scripts/choose-clustering.ts${gridH ? ' --grid-h' : ''} (best mean IoU over
 * ${entries.length} models${gridH ? '' : ' at the learnt h'}${bestEnough ? ` among those with at least ${JOINT_MARGIN} x the references' joints per model` : ''}; do not edit by hand: re-run it after retraining the joint network).
 * bandwidth null: the joint network's learnt h (${learnt.toFixed(4)} when chosen).
 */
export const DEFAULT_BANDWIDTH: number | null = ${h || null};
export const DEFAULT_THRESHOLD = ${threshold};
/** The joint network's learnt h when these were chosen (reports quote it). */
export const LEARNT_BANDWIDTH_WHEN_CHOSEN = ${Number(learnt.toFixed(4))};
/** Val models the choice was made on. */
export const CHOSEN_ON_MODELS = ${entries.length};
`);
