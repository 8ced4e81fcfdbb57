/**
 * Which reference joints the pipeline misses: recall of the Hungarian matching of docs/EVALUATION.md (the
 * predicted joints at the default clustering against the reference joints, matched within the
 * local shape diameter), broken down by the joint's place in the tree (root / branch / chain /
 * leaf), by its local shape diameter and by a word of its name (finger, toe, head, ...). Tells where
 * the joint network loses recall, which the data set's IoU alone does not.
 *   npx tsx scripts/missed-joints.ts [--limit N]     (needs the data root: $RIGNET_DATA, default ../shared/data; default: all of val.txt)
 */
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { fillMissingDiameters } from '../web/src/eval/shapeDiameters.ts';
import { matchedReferenceJoints } from '../web/src/eval/skeletonMetrics.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { RigSession } from '../web/src/rig/rig.ts';

const NAME_WORDS = ['finger', 'thumb', 'hand', 'arm', 'shoulder', 'spine', 'neck', 'head', 'eye', 'jaw', 'hair', 'hip', 'leg', 'foot', 'toe', 'tail'];
const DIAMETER_BINS = [0, 0.01, 0.02, 0.04, 0.08, Infinity];

const limitArg = process.argv.indexOf('--limit');
const limit = limitArg > 0 ? Number(process.argv[limitArg + 1]) : 0;
installNodePolyfills();
const env = await nodeEnvironment();
const data = dataPath('rignet-v1');
const entries = datasetEntries(data, 'val.txt', limit || undefined);

type Tally = Map<string, { matched: number; n: number }>;
const byKind: Tally = new Map(), byDiameter: Tally = new Map(), byName: Tally = new Map();
const count = (t: Tally, key: string, matched: boolean) => {
  const c = t.get(key) ?? { matched: 0, n: 0 };
  c.n++;
  if (matched) c.matched++;
  t.set(key, c);
};
let models = 0;
for (const entry of entries) {
  const ref = referenceRig(await openModelFiles([entry.path]));
  const s = ref.scale, scale = (a: Float32Array) => a.map((x) => x * s);
  const reference = scale(ref.skeleton.joints), parents = ref.skeleton.parents;
  const diameters = fillMissingDiameters(env.core.localShapeDiameter(scale(ref.mesh.positions), ref.mesh.faces, reference, parents));
  let predicted: Float32Array;
  try {
    predicted = scale(await RigSession.create(env, ref.mesh).joints());
  } catch {
    predicted = new Float32Array(0);  // no joint: every reference joint is missed
  }
  const g = parents.length;
  const matched = matchedReferenceJoints(predicted, reference, diameters);
  const children = new Array<number>(g).fill(0);
  parents.forEach((q) => { if (q >= 0) children[q]++; });
  for (let j = 0; j < g; j++) {
    count(byKind, parents[j] < 0 ? 'root' : children[j] === 0 ? 'leaf' : children[j] === 1 ? 'chain' : 'branch', matched[j]);
    const bin = DIAMETER_BINS.findIndex((b, k) => diameters[j] >= b && diameters[j] < DIAMETER_BINS[k + 1]);
    count(byDiameter, `${DIAMETER_BINS[bin]}-${DIAMETER_BINS[bin + 1]}`, matched[j]);
    const name = ref.skeleton.names[j]?.toLowerCase() ?? '';
    for (const w of NAME_WORDS) if (name.includes(w)) count(byName, w, matched[j]);
  }
  models++;
  process.stderr.write('.');
}
process.stderr.write('\n');
const table = (title: string, t: Tally) => {
  console.log(`\n| ${title} | reference joints | recall % |\n|---|---|---|`);
  for (const [k, c] of t) console.log(`| ${k} | ${c.n} | ${(100 * c.matched / c.n).toFixed(1)} |`);
};
console.log(`${models} val models, default clustering`);
table('place in the tree', byKind);
table('local shape diameter', byDiameter);
table('name contains', byName);
