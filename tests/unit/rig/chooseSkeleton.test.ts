// The skeleton a rig returns is chosen by the structural check (web/src/rig/chooseSkeleton.ts):
// on the humanoid sample, whose default clustering finds its legs twice, the chosen skeleton came
// from a coarser bandwidth, without that finding and with no more findings; an explicit bandwidth
// is kept as given; a default without a finding a coarser clustering mends is returned unchanged.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as ort from 'onnxruntime-web';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore';
import { extractMesh } from '../../../web/src/load/extractMesh';
import { parseModel } from '../../../web/src/load/loadModel';
import { loadNets } from '../../../web/src/nets/loadNets';
import type { OrtModule } from '../../../web/src/nets/netSession';
import { CANDIDATE_BANDWIDTH_FACTORS, COARSER_MENDS, chooseSkeleton } from '../../../web/src/rig/chooseSkeleton';
import { RigSession, rig, type RigEnvironment } from '../../../web/src/rig/rig';

const root = new URL('../../../', import.meta.url);
const haveModels = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(fileURLToPath(new URL(`models/onnx/${n}.onnx`, root))));

async function sampleMesh(name: string) {
  const bytes = readFileSync(fileURLToPath(new URL(`web/public/samples/${name}.glb`, root)));
  const model = await parseModel([{ name: `${name}.glb`, data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
  return extractMesh(model.object, { weld: 'all' });
}

describe.skipIf(!haveModels)('chooseSkeleton (needs models/onnx)', () => {
  let env: RigEnvironment;
  beforeAll(async () => {
    env = { core: await loadCore(), nets: await loadNets(ort as unknown as OrtModule) };
  });

  it.each(['humanoid', 'quadruped'])('the %s sample: never more findings than the default clustering, from one of the candidate bandwidths', async (name) => {
    const session = RigSession.create(env, await sampleMesh(name));
    const byDefault = await session.connect(await session.joints());
    const defaultFindings = session.check(byDefault);
    const learnt = session.bandwidth!;
    const chosen = await chooseSkeleton(session);
    expect(chosen.findings.length).toBeLessThanOrEqual(defaultFindings.length);
    expect(CANDIDATE_BANDWIDTH_FACTORS.map((f) => learnt * f)).toContain(chosen.bandwidth);
    if (!defaultFindings.some((f) => COARSER_MENDS.has(f.kind))) expect(chosen.skeleton.joints).toEqual(byDefault.joints);
    else if (chosen.bandwidth !== learnt) expect(chosen.findings.some((f) => COARSER_MENDS.has(f.kind))).toBe(false);
    // rig() returns the chosen skeleton and its findings.
    const r = await rig(env, await sampleMesh(name));
    expect(r.skeleton.joints).toEqual(chosen.skeleton.joints);
    expect(r.findings).toEqual(chosen.findings);
  }, 60_000);

  it('the humanoid sample: its limbs found twice by default, a coarser candidate is chosen', async () => {
    const session = RigSession.create(env, await sampleMesh('humanoid'));
    const byDefault = await session.connect(await session.joints());
    expect(session.check(byDefault).map((f) => f.kind)).toContain('parallel-chains');
    const chosen = await chooseSkeleton(session);
    expect(chosen.bandwidth).toBeGreaterThan(session.learntBandwidth!);
    expect(chosen.findings.map((f) => f.kind)).not.toContain('parallel-chains');
    expect(chosen.findings.length).toBeLessThanOrEqual(session.check(byDefault).length);
    expect(chosen.skeleton.parents.length).toBeLessThan(byDefault.parents.length);
  }, 60_000);

  it('an explicit bandwidth is used as given, whatever its findings', async () => {
    const session = RigSession.create(env, await sampleMesh('humanoid'));
    await session.joints();
    const chosen = await chooseSkeleton(session, { bandwidth: 0.9 * session.learntBandwidth! });
    expect(chosen.bandwidth).toBeCloseTo(0.9 * session.learntBandwidth!, 9);
  }, 60_000);
});
