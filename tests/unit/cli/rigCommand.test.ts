// `rignet rig` / `rignet skin` as a user runs them: a child process on the built-in sample and on
// bad input. Needs the committed networks; skips with the reason when they are absent.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { nodeEnvironment } from '../../../web/src/pipeline/nodeEnvironment';
import { SAMPLE_PATH } from '../../../web/src/cli/rigCommand';
import { buildSkinnedObject } from '../../../web/src/export/buildSkinnedObject';
import { exportGlb } from '../../../web/src/export/exportGlb';
import { validateGlb } from '../../../web/src/export/validateGlb';
import { extractMesh } from '../../../web/src/load/extractMesh';
import { parseModel } from '../../../web/src/load/loadModel';
import { readSkeleton } from '../../../web/src/load/readSkeleton';
import { rig } from '../../../web/src/rig/rig';
import { box, meshObject, stlBinary, uvSphere } from '../../fixtures/badInputs';

/** A sphere of `rings` x `segments` + 2 vertices rigged to nJ joints, all children of the root
 * (a chain that deep overflows GLTFLoader's recursion), all weight on the root. */
async function chainRiggedGlb(rings: number, segments: number, nJ: number): Promise<ArrayBuffer> {
  const source = meshObject(uvSphere(rings, segments));
  const e = extractMesh(source);
  const nV = e.positions.length / 3;
  const joints = new Float32Array(3 * nJ).map((_, i) => (i % 3 === 1 ? -0.9 + (1.8 * Math.floor(i / 3)) / nJ : 0));
  const built = buildSkinnedObject(source, {
    mesh: e,
    vertexMap: Int32Array.from({ length: nV }, (_, v) => v),
    skeleton: { joints, parents: Int32Array.from({ length: nJ }, (_, j) => (j === 0 ? -1 : 0)), names: Array.from({ length: nJ }, (_, j) => `j${j}`), root: 0 },
    influences: { k: 1, joints: new Uint16Array(nV), weights: new Float32Array(nV).fill(1) },
    seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 },
    warnings: [], findings: [],
  }, { extracted: e });
  return exportGlb(built.group);
}

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));
const MODELS = ['joint', 'bone', 'root', 'skin'].map((n) => fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url)));
const haveModels = MODELS.every(existsSync);

function rignet(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 120_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe.skipIf(!haveModels)('rignet rig / skin (needs models/onnx/*.onnx)', () => {
  const dir = mkdtempSync(join(tmpdir(), 'rignet-cli-'));

  it('rigs the built-in sample when no input is given: a valid rigged GLB and a JSON summary', async () => {
    const out = join(dir, 'sample.glb'), summary = join(dir, 'sample.json');
    const r = rignet('rig', '-o', out, '--json', summary);
    expect(r.code, r.stderr).toBe(0);
    // The upright sample: no warning and nothing from the libraries; the skeleton's structural
    // findings, one line each, and the same in the summary.
    const s = JSON.parse(readFileSync(summary, 'utf8'));
    expect(r.stderr).toBe(s.problems.map((p: { message: string }) => `problem: ${p.message}\n`).join(''));
    for (const p of s.problems) {
      expect(p.kind).toMatch(/^[a-z-]+$/);
      expect(p.jointNames).toEqual(p.joints.map((j: number) => `joint_${j}`));
    }
    const bytes = readFileSync(out);
    const validation = await validateGlb(bytes);
    expect(validation.errors).toBe(0);
    expect(s.vertices).toBeGreaterThan(3000);
    expect(s.joints).toBeGreaterThanOrEqual(2);
    for (const stage of ['preprocess', 'joints', 'connectivity', 'skinning']) expect(s.seconds[stage]).toBeGreaterThan(0);
    const model = await parseModel([{ name: 'sample.glb', data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
    const { skeleton, influences } = readSkeleton(model.object);
    expect(skeleton.parents.length).toBe(s.joints);
    expect(skeleton.parents.filter((p) => p === -1).length).toBe(1);
    for (let v = 0; v < influences.weights.length / influences.k; v++) {
      let sum = 0;
      for (let i = 0; i < influences.k; i++) sum += influences.weights[v * influences.k + i];
      expect(Math.abs(sum - 1)).toBeLessThan(1e-3);
    }
  }, 180_000);

  it('leaves unset clustering options to the library: the same skeleton as rig() with no options', async () => {
    const summary = join(dir, 'defaults.json');
    expect(rignet('rig', '-o', join(dir, 'defaults.glb'), '--json', summary).code).toBe(0);
    const bytes = readFileSync(SAMPLE_PATH);
    const model = await parseModel([{ name: 'humanoid.glb', data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
    const e = extractMesh(model.object, { weld: 'all' });
    const r = await rig(await nodeEnvironment(), e);
    expect(JSON.parse(readFileSync(summary, 'utf8')).joints).toBe(r.skeleton.parents.length);
  }, 180_000);

  it('skin keeps the input skeleton and writes new weights', async () => {
    const sample = fileURLToPath(new URL('../../../web/public/samples/quadruped.glb', import.meta.url));
    const out = join(dir, 'skinned.glb');
    const r = rignet('skin', sample, '-o', out);
    expect(r.code).toBe(0);
    const bytes = readFileSync(out), ref = readFileSync(sample);
    const read = async (b: Buffer, name: string) => readSkeleton((await parseModel([{ name, data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }])).object);
    const a = await read(bytes, 'skinned.glb'), b = await read(ref, 'quadruped.glb');
    expect(a.skeleton.names).toEqual(b.skeleton.names);
    for (let i = 0; i < a.skeleton.joints.length; i++) expect(a.skeleton.joints[i]).toBeCloseTo(b.skeleton.joints[i], 4);
  }, 180_000);

  it('skin --skin heat weights the kept skeleton by bone heat; another method name is refused', async () => {
    const sample = fileURLToPath(new URL('../../../web/public/samples/quadruped.glb', import.meta.url));
    const heat = join(dir, 'heat.glb'), network = join(dir, 'network.glb');
    expect(rignet('skin', sample, '-o', heat, '--skin', 'heat').code).toBe(0);
    expect(rignet('skin', sample, '-o', network).code).toBe(0);
    const read = async (path: string) => {
      const b = readFileSync(path);
      const model = await parseModel([{ name: 'x.glb', data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }]);
      return readSkeleton(model.object, { extracted: extractMesh(model.object) });
    };
    const [h, n, ref] = [await read(heat), await read(network), await read(sample)];
    expect(h.skeleton.names).toEqual(ref.skeleton.names);
    // Each vertex's largest influence: bone heat and the network mostly agree, and are not the same weights.
    const top = (r: typeof h) => Array.from({ length: r.influences.joints.length / r.influences.k }, (_, v) => r.influences.joints[v * r.influences.k]);
    const th = top(h), tn = top(n);
    const agree = th.filter((j, v) => j === tn[v]).length / th.length;
    expect(agree).toBeGreaterThan(0.6);
    expect(Array.from(h.influences.weights)).not.toEqual(Array.from(n.influences.weights));
    const bad = rignet('skin', sample, '-o', join(dir, 'x.glb'), '--skin', 'hot');
    expect(bad.code).toBe(2);
    expect(bad.stderr.trim()).toMatch(/^error: skin: --skin must be one of network, heat/);
  }, 240_000);

  it('skin reports the load warnings too (a texture that is not there), as rig does', () => {
    // The quadruped sample as .gltf + .bin whose material names an image that was not given.
    const glb = readFileSync(fileURLToPath(new URL('../../../web/public/samples/quadruped.glb', import.meta.url)));
    const jsonLength = glb.readUInt32LE(12);
    const json = JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8'));
    const bin = glb.subarray(20 + jsonLength + 8);
    json.buffers = [{ uri: 'quadruped.bin', byteLength: json.buffers[0].byteLength }];
    json.images = [{ uri: 'missing.png' }];
    json.textures = [{ source: 0 }];
    json.materials = json.materials ?? [{}];
    json.materials[0].pbrMetallicRoughness = { ...json.materials[0].pbrMetallicRoughness, baseColorTexture: { index: 0 } };
    for (const m of json.meshes) for (const prim of m.primitives) prim.material ??= 0;
    const gltf = join(dir, 'quadruped.gltf');
    writeFileSync(gltf, JSON.stringify(json));
    writeFileSync(join(dir, 'quadruped.bin'), bin);
    const r = rignet('skin', gltf, join(dir, 'quadruped.bin'), '-o', join(dir, 'textured.glb'));
    expect(r.code).toBe(0);
    expect(r.stderr).toContain('texture missing.png not found');
  }, 120_000);

  it("writes only warning and problem lines on stderr: no GLTFExporter note for an STL's zero facet normals", () => {
    const input = join(dir, 'box.stl'), out = join(dir, 'box.glb');
    writeFileSync(input, new Uint8Array(stlBinary(box())));
    const r = rignet('rig', input, '-o', out);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).not.toMatch(/GLTFExporter|normalized normal/);
    for (const line of r.stderr.split('\n').filter((l) => l !== '')) expect(line).toMatch(/^(warning|problem): /);
    expect(existsSync(out)).toBe(true);
  }, 120_000);

  it('skin refuses a skeleton whose weights would pass the memory budget, with one error line saying why', async () => {
    const input = join(dir, 'many-joints.glb'), out = join(dir, 'many-joints-out.glb');
    // 160,002 vertices x 4,000 joints: 8 bytes of core heap per weight entry pass the core's 4 GiB.
    writeFileSync(input, new Uint8Array(await chainRiggedGlb(400, 400, 4000)));
    const r = rignet('skin', input, '-o', out);
    expect(r.stderr).toMatch(/^error: not enough memory for this mesh \(160,002 vertices, 320,000 triangles\): the skinning stage \(the weights of 160,002 vertices x 4000 joints\) would need about [\d,]+ MiB of the geometry core's wasm memory, more than the 4,096 MiB allowed; decimate the mesh to at most [\d,]+ vertices first, or use fewer joints\n$/);
    expect(r.code).toBe(2);
    expect(existsSync(out)).toBe(false);
  }, 120_000);

  it.each([
    ['empty.obj', ''],
    ['noise.glb', 'not a glb at all'],
    ['points.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\n'],
    ['nan.obj', 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n'],
  ])('refuses %s with exit 2 and one error line', (name, text) => {
    const file = join(dir, name);
    writeFileSync(file, text);
    const r = rignet('rig', file, '-o', join(dir, 'x.glb'));
    expect(r.code).toBe(2);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toMatch(/^error: /);
  }, 60_000);

  it('requires --out', () => {
    const r = rignet('rig');
    expect(r.code).toBe(2);
    expect(r.stderr).toBe('error: rig: --out FILE is required\n');
  });
});
