/**
 * How the joint stage holds up when the character is not in its bind pose. The data set's
 * characters (and the paper's) all stand in their bind pose; users' often do not. Each val model is
 * posed once by its own reference skinning (every non-root joint turned about its rest position by
 * a random axis and an angle uniform in +-DEG, composed down the tree, seeded by the model's place
 * in the list: randomPoses.ts, forwardKinematics.ts, linearBlendSkinning.ts, as the skinning
 * metrics pose meshes), and the joints predicted on the posed mesh are matched against the posed
 * reference joints (IoU and CD-J2J of docs/EVALUATION.md, the shape diameters measured on the posed mesh).
 * The same models in the bind pose are scored beside them, so the difference is the pose's.
 *   npx tsx scripts/posed-check.ts [--limit N] [--degrees DEG]   (needs the data root: $RIGNET_DATA, default ../shared/data; default 100 models, 20 degrees)
 */
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { poseTransforms } from '../web/src/base/forwardKinematics.ts';
import { linearBlendSkinning } from '../web/src/base/linearBlendSkinning.ts';
import type { TriangleMesh } from '../web/src/base/types.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { symmetricChamfer } from '../web/src/eval/chamfer.ts';
import { randomPoses } from '../web/src/eval/randomPoses.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { fillMissingDiameters } from '../web/src/eval/shapeDiameters.ts';
import { countMatchedJoints } from '../web/src/eval/skeletonMetrics.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { RigSession } from '../web/src/rig/rig.ts';

const arg = (name: string, fallback: number) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const limit = arg('--limit', 100), degrees = arg('--degrees', 20);
installNodePolyfills();
const env = await nodeEnvironment();
const data = dataPath('rignet-v1');

const sums = { bind: { iou: 0, j2j: 0, joints: 0 }, posed: { iou: 0, j2j: 0, joints: 0 } };
let models = 0;
for (const [index, entry] of datasetEntries(data, 'val.txt', limit).entries()) {
  const ref = referenceRig(await openModelFiles([entry.path]));
  const { joints, parents } = ref.skeleton;
  const nJ = parents.length;
  const rotations = randomPoses(nJ, 1, 7000 + index, degrees)[0]!;
  parents.forEach((p, j) => { if (p < 0) rotations.anglesDegrees[j] = 0; });  // the root stays
  const t = poseTransforms(joints, parents, rotations);
  // A joint moves with its parent (a root with its own, unturned transform): skinned one-hot.
  const follow = new Float32Array(nJ * nJ);
  parents.forEach((p, j) => { follow[j * nJ + (p < 0 ? j : p)] = 1; });
  const posedJoints = linearBlendSkinning(joints, follow, t);
  const posed: TriangleMesh = { positions: linearBlendSkinning(ref.mesh.positions, ref.weights, t), faces: ref.mesh.faces };
  for (const [kind, mesh, reference] of [['bind', ref.mesh, joints], ['posed', posed, posedJoints]] as const) {
    const s = ref.scale, scale = (a: Float32Array) => a.map((x) => x * s);
    const g = scale(reference);
    const diameters = fillMissingDiameters(env.core.localShapeDiameter(scale(mesh.positions), mesh.faces, g, parents));
    let p = new Float32Array(0);
    try { p = scale(await RigSession.create(env, mesh).joints()); } catch { /* no joint: IoU 0 */ }
    const m = countMatchedJoints(p, g, diameters);
    sums[kind].iou += (2 * m) / (p.length / 3 + nJ);
    sums[kind].j2j += p.length ? symmetricChamfer(p, g) : 0;
    sums[kind].joints += p.length / 3;
  }
  models++;
  process.stderr.write('.');
}
process.stderr.write('\n');
console.log(`${models} val models, one pose each of up to ${degrees} degrees per joint, default clustering\n`);
console.log('| mesh | IoU % | CD-J2J % | joints |\n|---|---|---|---|');
for (const kind of ['bind', 'posed'] as const) {
  const r = sums[kind];
  console.log(`| ${kind} pose | ${(100 * r.iou / models).toFixed(1)} | ${(100 * r.j2j / models).toFixed(2)} | ${(r.joints / models).toFixed(1)} |`);
}
