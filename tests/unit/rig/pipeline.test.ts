// The whole pipeline in Node on the built-in samples, with the committed networks: structure of
// the result (validated tree, weights), level-of-detail behaviour, and skinning quality against
// the samples' own ground-truth weights. Skips with the reason when the networks are absent.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as ort from 'onnxruntime-web';
import { beforeAll, describe, expect, it } from 'vitest';
import type { TriangleMesh } from '../../../web/src/base/types';
import { loadCore } from '../../../web/src/core/loadCore';
import { extractMesh } from '../../../web/src/load/extractMesh';
import { parseModel } from '../../../web/src/load/loadModel';
import { readSkeleton } from '../../../web/src/load/readSkeleton';
import { loadNets } from '../../../web/src/nets/loadNets';
import type { OrtModule } from '../../../web/src/nets/netSession';
import { rig, RigSession, skin, type RigEnvironment } from '../../../web/src/rig/rig';

const root = new URL('../../../', import.meta.url);
const haveModels = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(fileURLToPath(new URL(`models/onnx/${n}.onnx`, root))));

async function sample(name: string) {
  const bytes = readFileSync(fileURLToPath(new URL(`web/public/samples/${name}.glb`, root)));
  const model = await parseModel([{ name: `${name}.glb`, data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
  const extracted = extractMesh(model.object, { weld: 'all' });
  const mesh: TriangleMesh = extracted;
  return { mesh, reference: readSkeleton(model.object, { extracted }) };
}

describe.skipIf(!haveModels)('pipeline on the samples (needs models/onnx)', () => {
  let env: RigEnvironment;
  beforeAll(async () => {
    env = { core: await loadCore(), nets: await loadNets(ort as unknown as OrtModule) };
  });

  it('rigs the humanoid: one tree, joints inside the body box, every vertex weighted', async () => {
    const { mesh } = await sample('humanoid');
    const r = await rig(env, mesh);
    const nJ = r.skeleton.parents.length;
    expect(nJ).toBeGreaterThanOrEqual(5);
    expect(r.skeleton.parents.filter((p) => p === -1)).toHaveLength(1);
    const box = env.core.boundingBox(mesh.positions);
    for (let j = 0; j < nJ; j++) for (let c = 0; c < 3; c++) {
      expect(r.skeleton.joints[3 * j + c]).toBeGreaterThanOrEqual(box[c] - 1e-3);
      expect(r.skeleton.joints[3 * j + c]).toBeLessThanOrEqual(box[3 + c] + 1e-3);
    }
    expect(r.influences.weights.length).toBe((mesh.positions.length / 3) * r.influences.k);
    // symmetric mode: the skeleton is its own mirror image across x = 0
    for (let j = 0; j < nJ; j++) {
      const [x, y, z] = r.skeleton.joints.subarray(3 * j, 3 * j + 3);
      let best = Infinity;
      for (let k = 0; k < nJ; k++) {
        const d = Math.hypot(r.skeleton.joints[3 * k] + x, r.skeleton.joints[3 * k + 1] - y, r.skeleton.joints[3 * k + 2] - z);
        best = Math.min(best, d);
      }
      expect(best).toBeLessThan(1e-4);
    }
  }, 60_000);

  it('a larger bandwidth gives fewer joints, without re-running the joint network', async () => {
    const { mesh } = await sample('quadruped');
    const session = RigSession.create(env, mesh);
    const fine = (await session.joints({ bandwidth: 0.05 })).length / 3;
    const t = performance.now();
    const coarse = (await session.joints({ bandwidth: 0.15 })).length / 3;
    expect(performance.now() - t).toBeLessThan(1500);  // clustering only: no network
    expect(coarse).toBeLessThan(fine);
    expect(coarse).toBeGreaterThanOrEqual(1);
  }, 60_000);

  it('skins the humanoid on its own skeleton close to the reference weights', async () => {
    const { mesh, reference } = await sample('humanoid');
    const r = await skin(env, mesh, reference.skeleton);
    const nV = mesh.positions.length / 3, k = r.influences.k, kr = reference.influences.k;
    let agree = 0;
    for (let v = 0; v < nV; v++) {
      const mine = r.influences.joints[r.vertexMap[v] * k];  // sorted: slot 0 is the largest
      const ref = reference.influences.joints[v * kr];
      if (mine === ref) agree++;
    }
    // The dominant joint agrees with the reference on most of the body.
    expect(agree / nV).toBeGreaterThan(0.7);  // measured 0.88 and 0.75 with the first two exports
  }, 60_000);

  it('a mesh facing sideways (+x) is turned for the networks and rigs as it does upright', async () => {
    const { mesh } = await sample('humanoid');
    const sideways = mesh.positions.slice();  // (x, y, z) -> (z, y, -x): the front moves from +z to +x
    for (let i = 0; i < sideways.length; i += 3) { sideways[i] = mesh.positions[i + 2]!; sideways[i + 2] = -mesh.positions[i]!; }
    const upright = await rig(env, mesh);
    const turned = await rig(env, { positions: sideways, faces: mesh.faces });
    expect(turned.warnings.join('\n')).toMatch(/facing sideways\): turned a quarter about y/);
    expect(upright.warnings.join('\n')).not.toMatch(/turned/);
    expect(turned.skeleton.parents).toEqual(upright.skeleton.parents);
    const a = upright.skeleton.joints, b = turned.skeleton.joints;
    for (let j = 0; j < a.length; j += 3) {
      // b is in the sideways frame: its (x, y, z) is upright's (z, y, -x).
      expect(Math.hypot(b[j]! - a[j + 2]!, b[j + 1]! - a[j + 1]!, b[j + 2]! + a[j]!)).toBeLessThan(1e-4);
    }
  }, 60_000);

  it('a mesh lying on its back rigs as it does upright when told its up axis, and the rig comes back lying', async () => {
    const { mesh } = await sample('humanoid');
    const lying = mesh.positions.slice();  // (x, y, z) -> (x, -z, y): up +y becomes +z, the front +z becomes -y
    for (let i = 0; i < lying.length; i += 3) { lying[i + 1] = -mesh.positions[i + 2]!; lying[i + 2] = mesh.positions[i + 1]!; }
    const upright = await rig(env, mesh);
    const told = await rig(env, { positions: lying, faces: mesh.faces }, { up: '+z' });
    const untold = await rig(env, { positions: lying, faces: mesh.faces });
    await expect(rig(env, mesh, { up: 'z' as never })).rejects.toThrow(/up axis must be one of \+y, -y, \+z, -z, \+x, -x, got z/);
    expect(untold.warnings.join('\n')).toMatch(/set the up axis to \+z/);
    expect(told.warnings.join('\n')).not.toMatch(/up axis/);
    expect(told.skeleton.parents).toEqual(upright.skeleton.parents);
    const a = upright.skeleton.joints, b = told.skeleton.joints;
    for (let j = 0; j < a.length; j += 3) {
      expect(Math.hypot(b[j]! - a[j]!, b[j + 1]! + a[j + 2]!, b[j + 2]! - a[j + 1]!)).toBeLessThan(1e-4);
    }
  }, 60_000);
});
