/**
 * How often the avatar path (web/src/avatar) finds a humanoid, on the CC0 game characters: for each
 * model, is its own (reference, deforming) skeleton detected as a biped with arms, and is the
 * skeleton rignet-web predicts for the bare mesh? Both go through prepareAvatar (rest-pose fixes,
 * cleanup, detection), the reference with weights predicted for its own skeleton (`skin`).
 *   npx tsx scripts/humanoid-check.ts [--data DIR]     (default ../shared/data/quaternius-cc0)
 */
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { prepareAvatar } from '../web/src/avatar/avatarRig.ts';
import { nodeEnvironment } from '../web/src/cli/nodeEnvironment.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { parseModel } from '../web/src/load/loadModel.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { rig, skin } from '../web/src/rig/rig.ts';

const dataArg = process.argv.indexOf('--data');
const data = dataArg > 0 ? process.argv[dataArg + 1]! : fileURLToPath(new URL('../../shared/data/quaternius-cc0', import.meta.url));
if (!existsSync(data)) {
  console.error(`humanoid-check: ${data} not found (needs ../shared/data)`);
  process.exit(2);
}
installNodePolyfills();
const env = await nodeEnvironment();
const counts = { models: 0, reference: 0, predicted: 0, both: 0, failed: 0 };
console.log('| model | reference joints | humanoid | predicted joints | humanoid |\n|---|---|---|---|---|');
for (const entry of datasetEntries(data)) {
  const bytes = readFileSync(entry.path);
  try {
    const model = await parseModel([{ name: entry.name + '.glb', data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
    const ref = referenceRig(model.object, 'deforming');
    const refAvatar = prepareAvatar(await skin(env, ref.mesh, ref.skeleton));
    const predicted = await rig(env, ref.mesh);
    const avatar = prepareAvatar(predicted);
    counts.models++;
    if (refAvatar.humanoid) counts.reference++;
    if (avatar.humanoid) counts.predicted++;
    if (refAvatar.humanoid && avatar.humanoid) counts.both++;
    console.log(`| ${entry.name} | ${ref.skeleton.parents.length} | ${refAvatar.humanoid ? 'yes' : 'no'} | ${predicted.skeleton.parents.length} | ${avatar.humanoid ? 'yes' : 'no'} |`);
  } catch (e) {
    counts.failed++;
    console.log(`| ${entry.name} | – | – | – | failed: ${(e as Error).message.split('\n')[0]} |`);
  }
}
console.log(`\n${counts.models} models: reference skeleton humanoid ${counts.reference}, predicted humanoid ${counts.predicted}, ` +
  `predicted humanoid where the reference is ${counts.both} / ${counts.reference}; ${counts.failed} failed`);
