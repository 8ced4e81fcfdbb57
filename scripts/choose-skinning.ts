/**
 * Choose the skinning post-processing on val.txt, on the reference skeletons as Table 2 is scored:
 * the one-ring smoothing passes and the threshold (influences below that fraction of a vertex's
 * largest weight are dropped). Per model the skin network runs once (TuningSession.skinPostprocessed),
 * every setting of the grid is scored with the skinning figures of docs/EVALUATION.md, and every row is printed.
 * The setting with the best min(precision, recall), where the two meet, is written to
 * web/src/rig/skinningDefaults.ts, which the pipeline uses by default.
 *   npx tsx scripts/choose-skinning.ts [--limit N]     (needs the data root: $RIGNET_DATA, default ../shared/data)
 */
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { denseWeights } from '../web/src/eval/denseWeights.ts';
import { skinningScorer } from '../web/src/eval/evaluateModel.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { TuningSession } from './tuning/tuningSession.ts';

const SMOOTHING = [0, 1, 2, 3, 4];
const THRESHOLDS = [0.35, 0.5, 0.6, 0.7, 0.8];
const GRID = SMOOTHING.flatMap((smoothingIterations) => THRESHOLDS.map((relativeThreshold) => ({ smoothingIterations, relativeThreshold })));
const limitArg = process.argv.indexOf('--limit');
const limit = limitArg > 0 ? Number(process.argv[limitArg + 1]) : 80;

installNodePolyfills();
const env = await nodeEnvironment();
const data = dataPath('rignet-v1');
const entries = datasetEntries(data, 'val.txt', limit);
const sums = GRID.map(() => ({ precision: 0, recall: 0, avgL1: 0, avgDistance: 0, maxDistance: 0 }));
for (const entry of entries) {
  const ref = referenceRig(await openModelFiles([entry.path]));
  const { score } = skinningScorer(env.core, ref);
  const session = TuningSession.create(env, ref.mesh);
  const nV = ref.mesh.positions.length / 3, nJ = ref.skeleton.parents.length;
  const influences = await session.skinPostprocessed(ref.skeleton, GRID);
  influences.forEach((inf, g) => {
    const m = score(denseWeights(inf, nV, nJ, { vertexMap: session.prepared.vertexMap }));
    const acc = sums[g]!;
    for (const key of Object.keys(acc) as (keyof typeof acc)[]) acc[key] += m[key];
  });
  process.stderr.write('.');
}
process.stderr.write('\n');
const n = entries.length;
const mean = (g: number) => {
  const a = sums[g]!;
  return { precision: a.precision / n, recall: a.recall / n, avgL1: a.avgL1 / n, avgDistance: a.avgDistance / n, maxDistance: a.maxDistance / n };
};
const meet = (g: number) => Math.min(mean(g).precision, mean(g).recall);
console.log('| smoothing passes | threshold | Prec % | Rec % | avg L1 | avg dist | max dist |\n|---|---|---|---|---|---|---|');
let best = 0;
GRID.forEach((o, g) => {
  const m = mean(g);
  console.log(`| ${o.smoothingIterations} | ${o.relativeThreshold} | ${(100 * m.precision).toFixed(1)} | ${(100 * m.recall).toFixed(1)} | ${m.avgL1.toFixed(3)} | ${m.avgDistance.toFixed(4)} | ${m.maxDistance.toFixed(3)} |`);
  if (meet(g) > meet(best)) best = g;
});
const chosen = GRID[best]!, m = mean(best);
const figures = `precision ${(100 * m.precision).toFixed(1)}%, recall ${(100 * m.recall).toFixed(1)}%, avg L1 ${m.avgL1.toFixed(3)}`;
console.log(`chosen: ${chosen.smoothingIterations} passes, threshold ${chosen.relativeThreshold} (${figures}) on ${n} val models`);
writeFileSync(fileURLToPath(new URL('../web/src/rig/skinningDefaults.ts', import.meta.url)), `/**
 * Skinning post-processing, chosen on val.txt by scripts/choose-skinning.ts: the best
 * min(precision, recall) over ${n} models, on the reference skeletons
 * (${figures}). The paper: one pass, 0.35. Do not edit by hand: re-run it after retraining the skin network.
 */
/** One-ring averaging passes on the network's mesh. */
export const SKIN_SMOOTHING_ITERATIONS = ${chosen.smoothingIterations};
/** Influences below this fraction of a vertex's largest weight are dropped. */
export const SKIN_RELATIVE_THRESHOLD = ${chosen.relativeThreshold};
/** Val models the choice was made on. */
export const SKIN_CHOSEN_ON_MODELS = ${n};
`);
