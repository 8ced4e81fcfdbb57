// The settings grid of scripts/choose-*.ts from one network run: the default setting gives what
// the product's pipeline gives. Skips with the reason when the networks are absent.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as ort from 'onnxruntime-web';
import { beforeAll, describe, expect, it } from 'vitest';
import { TuningSession } from '../../../scripts/tuning/tuningSession.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { readSkeleton } from '../../../web/src/load/readSkeleton.ts';
import { loadNets } from '../../../web/src/nets/loadNets.ts';
import type { OrtModule } from '../../../web/src/nets/netSession.ts';
import { DEFAULT_BANDWIDTH, DEFAULT_THRESHOLD } from '../../../web/src/rig/clusteringDefaults.ts';
import { rig, skin, type RigEnvironment } from '../../../web/src/rig/rig.ts';

const root = new URL('../../../', import.meta.url);
const haveModels = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(fileURLToPath(new URL(`models/onnx/${n}.onnx`, root))));

async function humanoid() {
  const bytes = readFileSync(fileURLToPath(new URL('web/public/samples/humanoid.glb', root)));
  const model = await parseModel([{ name: 'humanoid.glb', data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
  const extracted = extractMesh(model.object, { weld: 'all' });
  return { mesh: extracted, reference: readSkeleton(model.object, { extracted }) };
}

describe.skipIf(!haveModels)('TuningSession (needs models/onnx)', () => {
  let env: RigEnvironment;
  beforeAll(async () => {
    env = { core: await loadCore(), nets: await loadNets(ort as unknown as OrtModule) };
  });

  it('post-processings from one network run: the default is skin()\'s, a higher threshold keeps fewer influences', async () => {
    const { mesh, reference } = await humanoid();
    const session = TuningSession.create(env, mesh);
    const [byDefault, loose, strict] = await session.skinPostprocessed(reference.skeleton,
      [{}, { relativeThreshold: 0.2, smoothingIterations: 1 }, { relativeThreshold: 0.9, smoothingIterations: 1 }]);
    expect(byDefault!.weights).toEqual((await skin(env, mesh, reference.skeleton)).influences.weights);
    const influences = (w: Float32Array) => w.filter((x) => x > 0).length;
    expect(influences(strict!.weights)).toBeLessThan(influences(loose!.weights));
    expect(influences(strict!.weights)).toBeGreaterThanOrEqual(mesh.positions.length / 3);  // one per vertex at least
  }, 60_000);

  it('joints at the default threshold are rig()\'s; the learnt h is known once the network ran', async () => {
    const { mesh } = await humanoid();
    const session = TuningSession.create(env, mesh);
    expect(session.networkBandwidth).toBeUndefined();
    const [joints] = await session.jointsAtThresholds({}, [DEFAULT_THRESHOLD]);
    expect(session.networkBandwidth).toBeGreaterThan(0);
    expect(joints).toBeInstanceOf(Float32Array);
    const r = await rig(env, mesh, { bandwidth: DEFAULT_BANDWIDTH ?? session.networkBandwidth, threshold: DEFAULT_THRESHOLD });
    expect(joints).toEqual(r.skeleton.joints);
  }, 60_000);
});
