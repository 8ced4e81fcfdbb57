// Every case of tests/fixtures/badInputs.ts through the library, as the app runs it:
// parseModel -> extractMesh -> preprocess (no networks needed), then, where the networks are
// committed, the whole rig. A refused input gets a LoadError or RigError whose message names the
// problem, quickly; an accepted one gives finite, validated results and the warnings it deserves.
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as ort from 'onnxruntime-web';
import { beforeAll, describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError.ts';
import type { TriangleMesh } from '../../../web/src/base/types.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { LoadError, parseModel } from '../../../web/src/load/loadModel.ts';
import { loadNets } from '../../../web/src/nets/loadNets.ts';
import { DEFAULT_FEATURES, type OrtModule } from '../../../web/src/nets/netSession.ts';
import { preprocess } from '../../../web/src/rig/preprocess.ts';
import { rig, type RigEnvironment } from '../../../web/src/rig/rig.ts';
import {
  REFUSED_CASES, RIGGABLE_CASES, box, glbOf, mapPositions, objText, sampleBytes, sampleMesh, type InputFile,
} from '../../fixtures/badInputs.ts';

const MODELS = ['joint', 'bone', 'root', 'skin'].map((n) => fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url)));
const haveModels = MODELS.every(existsSync);

async function load(file: InputFile): Promise<TriangleMesh> {
  const model = await parseModel([file]);
  const e = extractMesh(model.object, { weld: 'all' });
  return e;
}

function expectFinite(a: ArrayLike<number>, what: string) {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) throw new Error(`${what}[${i}] = ${a[i]}`);
}

/** Mean distance from each joint to the nearest joint of the other set, both ways. */
function chamfer(a: Float32Array, b: Float32Array): number {
  const one = (p: Float32Array, q: Float32Array) => {
    let sum = 0;
    for (let i = 0; i < p.length; i += 3) {
      let best = Infinity;
      for (let j = 0; j < q.length; j += 3) best = Math.min(best, Math.hypot(p[i]! - q[j]!, p[i + 1]! - q[j + 1]!, p[i + 2]! - q[j + 2]!));
      sum += best;
    }
    return sum / (p.length / 3);
  };
  return (one(a, b) + one(b, a)) / 2;
}

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

describe('refused inputs: one error that names the problem, within a second', () => {
  it.each(REFUSED_CASES)('$title', async (c) => {
    const file = await c.make();
    const started = performance.now();
    let error: unknown;
    try {
      preprocess(core, await load(file), DEFAULT_FEATURES);
    } catch (e) {
      error = e;
    }
    expect(performance.now() - started).toBeLessThan(1000);
    expect(error, 'the input was accepted').toBeDefined();
    expect(error).toBeInstanceOf(c.stage === 'load' ? LoadError : RigError);
    if (c.stage === 'preprocess') expect((error as RigError).stage).toBe('preprocess');
    expect((error as Error).message).toMatch(c.message);
  });
});

describe('accepted inputs: preprocessing gives a finite network mesh and the right warnings', () => {
  it.each(RIGGABLE_CASES)('$title', async (c) => {
    const p = preprocess(core, await load(await c.make()), DEFAULT_FEATURES);
    expectFinite(p.normalized, 'normalized');
    expectFinite(p.net.positions, 'net.positions');
    expect(p.net.faces.length).toBeGreaterThan(0);
    if (c.warns) expect(p.warnings.some((w) => c.warns!.test(w)), p.warnings.join('; ')).toBe(true);
    else expect(p.warnings.filter((w) => /symmetric|upside down|lying|pieces|non-manifold|degenerate/.test(w))).toEqual([]);
  });

  it('quads and n-gons are fanned into triangles: 6 quads + a pentagon = 15 triangles', async () => {
    const c = RIGGABLE_CASES.find((k) => k.title.includes('quads'))!;
    const mesh = await load(await c.make());
    expect(mesh.faces.length / 3).toBe(15);
    expect(mesh.positions.length / 3).toBe(13);
  });

  it('negative (relative) OBJ indices give the same mesh as the absolute ones', async () => {
    const relative = await load(await RIGGABLE_CASES.find((k) => k.title.includes('negative'))!.make());
    const absolute = await load({ name: 'absolute.obj', data: new TextEncoder().encode(objText(box())).buffer as ArrayBuffer });
    expect(relative.faces).toEqual(absolute.faces);
    expect(relative.positions).toEqual(absolute.positions);
  });

  it('1e6 and 1e-6 scales normalise to the unit-scale mesh (to 1 float ulp) and simplify to the same surface', async () => {
    const unit = preprocess(core, await sampleMesh('humanoid'), DEFAULT_FEATURES);
    for (const s of [1e6, 1e-6]) {
      const scaled = preprocess(core, mapPositions(await sampleMesh('humanoid'), (x, y, z) => [x * s, y * s, z * s]), DEFAULT_FEATURES);
      let worst = 0;
      for (let i = 0; i < unit.normalized.length; i++) worst = Math.max(worst, Math.abs(scaled.normalized[i]! - unit.normalized[i]!));
      expect(worst, `scale ${s}`).toBeLessThanOrEqual(2 ** -23);
      // The simplifier compares costs rounded relative to the mesh scale and breaks ties by vertex
      // index, so a 1-ulp change of the input picks the same collapses (it used not to: ROBUSTNESS.md).
      expect(scaled.net.faces, `scale ${s}`).toEqual(unit.net.faces);
      const { dist } = core.closestPoints(unit.net.positions, unit.net.faces, scaled.net.positions);
      expect(dist.reduce((a, b) => a + b, 0) / dist.length, `scale ${s}`).toBeLessThan(2e-3);
      expect(scaled.warnings).toEqual(unit.warnings);
    }
  });
});

describe.skipIf(!haveModels)('accepted inputs rig end to end (needs models/onnx/*.onnx)', () => {
  let env: RigEnvironment;
  beforeAll(async () => { env = { core, nets: await loadNets(ort as unknown as OrtModule) }; });

  it.each(RIGGABLE_CASES)('$title', async (c) => {
    const mesh = await load(await c.make());
    let r;
    try {
      r = await rig(env, mesh); // validateSkeleton / validateInfluences run inside
    } catch (e) {
      if (!c.mayRefuse || !(e instanceof RigError) || e.stage !== 'joints') throw e;
      expect(e.message).toMatch(c.mayRefuse);
      return;
    }
    expect(r.skeleton.parents.length).toBeGreaterThan(0);
    expectFinite(r.skeleton.joints, 'joints');
    expectFinite(r.influences.weights, 'weights');
    expect(r.influences.weights.length).toBe((r.mesh.positions.length / 3) * r.influences.k);
    if (c.warns) expect(r.warnings.some((w) => c.warns!.test(w)), r.warnings.join('; ')).toBe(true);
  }, 120_000);

  it('a rig at 1e6 or 1e-6 scale is the unit-scale rig, scaled', async () => {
    for (const name of ['humanoid', 'quadruped'] as const) {
      const unit = await rig(env, await sampleMesh(name));
      for (const s of [1e6, 1e-6]) {
        const scaled = await rig(env, mapPositions(await sampleMesh(name), (x, y, z) => [x * s, y * s, z * s]));
        const back = scaled.skeleton.joints.map((v) => v / s);
        // x1e6 acts as a x1.0000001 perturbation. The simplifier now picks the same collapses (it
        // changed the humanoid from 10 to 13 joints before its ties were made stable); what is left
        // is float rounding through the networks, which moves joints by ~2e-4 of the height and can
        // tip a mode at the density threshold (quadruped: 99 vs 97 joints). Height is 1 here.
        const nJ = unit.skeleton.parents.length;
        expect(Math.abs(scaled.skeleton.parents.length - nJ), `${name} x${s}`).toBeLessThanOrEqual(Math.max(2, Math.ceil(0.03 * nJ)));
        expect(chamfer(unit.skeleton.joints, back), `${name} x${s}`).toBeLessThan(2e-3);
      }
    }
  }, 300_000);

  it('the rig already in a file plays no part: the same joints as the bare mesh', async () => {
    const rigged = await rig(env, await load({ name: 'humanoid.glb', data: sampleBytes('humanoid') }));
    const bare = await rig(env, await load({ name: 'bare.glb', data: await glbOf(await sampleMesh('humanoid')) }));
    expect(rigged.skeleton.joints).toEqual(bare.skeleton.joints);
    expect(rigged.skeleton.names.every((n) => /^joint_\d+$/.test(n))).toBe(true);
  }, 120_000);
});
