// Big inputs must work or be refused within bounded time and memory, with a message that says why.
// Measured here and recorded in docs/ROBUSTNESS.md: a 1M-vertex closed sphere through preprocess
// (library, no networks) and through `rignet rig` (needs the networks), the cost growth from 250K
// to 1M vertices (an O(V^2) step would show as 16x), and the refusals of the memory estimate
// (web/src/rig/memoryEstimate.ts): above MAX_INPUT_VERTICES, a 5M-triangle input, too many weights.
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession.ts';
import type { Nets } from '../../../web/src/nets/netSession.ts';
import { clusterJoints, jointCountProblem } from '../../../web/src/rig/clusterJoints.ts';
import { DEFAULT_MEMORY_BUDGET } from '../../../web/src/rig/memoryEstimate.ts';
import { MAX_INPUT_VERTICES, preprocess } from '../../../web/src/rig/preprocess.ts';
import { skin } from '../../../web/src/rig/rig.ts';
import { box, glbOf, sampleMesh, subdivide, uvSphere } from '../../fixtures/badInputs.ts';

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));
const MODELS = ['joint', 'bone', 'root', 'skin'].map((n) => fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url)));
const haveModels = MODELS.every(existsSync);

/** The rig worker's time limit (web/src/rig/rigClient.ts): the app gives up after this. */
const WORKER_LIMIT_MS = 120_000;

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

/** Bytes of wasm memory: it only grows, so after a call it is that call's peak heap. */
function wasmBytes(c: RignetCore): number {
  return (c as unknown as { m: { HEAPU8: Uint8Array } }).m.HEAPU8.buffer.byteLength;
}

function timed<T>(run: () => T): { value: T; ms: number } {
  const t = performance.now();
  const value = run();
  return { value, ms: performance.now() - t };
}

describe('large meshes through the library (no networks)', () => {
  /** A mesh of nV vertices and 2 nV triangles, never looked at: the refusal comes first. */
  const counted = (nV: number) => ({ positions: new Float32Array(nV * 3), faces: new Int32Array(nV * 6) });
  const refusal = (mesh: { positions: Float32Array; faces: Int32Array }) => timed(() => {
    try {
      preprocess(core, mesh, DEFAULT_FEATURES);
    } catch (e) {
      return e as RigError;
    }
    return undefined;
  });

  it(`refuses more than ${MAX_INPUT_VERTICES.toLocaleString('en')} vertices (the default budget's most) before any work, saying why and how far to decimate`, () => {
    const { value: error, ms } = refusal(counted(MAX_INPUT_VERTICES + 1000));
    expect(error).toBeInstanceOf(RigError);
    expect(error!.stage).toBe('preprocess');
    expect(error!.code).toBe('TOO_LARGE');
    const n = (MAX_INPUT_VERTICES + 1000).toLocaleString('en');
    expect(error!.message).toMatch(new RegExp(`^not enough memory for this mesh \\(${n} vertices, [\\d,]+ triangles\\): the \\w+ stage \\(.+\\) would need about [\\d,]+ MiB .+, more than the 3,072 MiB allowed; decimate the mesh to at most ${MAX_INPUT_VERTICES.toLocaleString('en')} vertices first`));
    expect(ms).toBeLessThan(100);
    expect(MAX_INPUT_VERTICES).toBeGreaterThan(1_000_000); // the 1M-vertex inputs below pass
  });

  it('refuses a 5M-triangle input under the default budget before any work, and not under a larger one', () => {
    const mesh = counted(2_500_000);
    const { value: error, ms } = refusal(mesh);
    expect(error).toBeInstanceOf(RigError);
    expect(error!.code).toBe('TOO_LARGE');
    expect(error!.message).toMatch(/^not enough memory for this mesh \(2,500,000 vertices, 5,000,000 triangles\): the preprocess stage \(repair and simplification of the full mesh\) would need about [\d,]+ MiB in all .*decimate the mesh to at most [\d,]+ vertices first/);
    expect(ms).toBeLessThan(500);
    // With 16 GiB for the run the estimate fits (the core's heap, 4 GiB at most, is the limit
    // then); the work then starts: the all-zero mesh is degenerate.
    let error16: unknown;
    try {
      preprocess(core, mesh, DEFAULT_FEATURES, { memoryBudget: { ...DEFAULT_MEMORY_BUDGET, totalBytes: 16 * 2 ** 30 } });
    } catch (e) {
      error16 = e;
    }
    expect((error16 as RigError).code).not.toBe('TOO_LARGE');
  });

  it('preprocesses 1M vertices within the worker limit and 1.5 GB of wasm memory, and grows linearly', () => {
    const small = uvSphere(500, 500), big = uvSphere(1000, 1000); // 250,002 and 1,000,002 vertices
    const a = timed(() => preprocess(core, small, DEFAULT_FEATURES));
    const b = timed(() => preprocess(core, big, DEFAULT_FEATURES));
    const heap = wasmBytes(core);
    console.log(`preprocess: 250K vertices ${(a.ms / 1000).toFixed(1)} s, 1M ${(b.ms / 1000).toFixed(1)} s (x${(b.ms / a.ms).toFixed(1)}); wasm memory ${(heap / 2 ** 20).toFixed(0)} MiB`);
    expect(b.value.net.positions.length / 3).toBe(DEFAULT_FEATURES.vertex_budget);
    expect(b.value.net.fullVertices).toBe(1_000_002);
    expect(b.value.transfer!.face.length).toBe(1_000_002);
    expect(b.ms).toBeLessThan(WORKER_LIMIT_MS);
    expect(heap).toBeLessThan(1.5 * 2 ** 30);
    expect(b.ms / a.ms).toBeLessThan(8); // 4x the input: linear ~4x, O(V^2) 16x
  }, 300_000);
});

describe('the skinning memory budget (no networks)', () => {
  it('refuses joints whose weights would not fit the budget, at the joints stage, naming the skinning stage', () => {
    const b = box([-0.5, 0, -0.5], [0.5, 1, 0.5]);
    // A network mesh behind a 300K-vertex input whose preprocessing (the simplification's ~480 MiB
    // of core heap) fitted a 512 MiB core budget; 190 joints' weights (8 bytes a vertex and joint:
    // ~560 MiB of heap with the rest) do not.
    const net = { positions: b.positions, faces: b.faces, oneRing: new Int32Array(0), geoNeighbors: new Int32Array(0), surface: new Float32Array(0),
      fullVertices: 300_000, fullFaces: 600_000, memoryBudget: { coreHeapBytes: 512 * 2 ** 20, totalBytes: 8 * 2 ** 30 } };
    expect(jointCountProblem(64, net)).toBeNull();
    const error = jointCountProblem(190, net)!;
    expect(error).toBeInstanceOf(RigError);
    expect(error.stage).toBe('joints');
    expect(error.code).toBe('TOO_LARGE');
    expect(error.message).toMatch(/^not enough memory for this mesh \(300,000 vertices, 600,000 triangles\): the skinning stage \(the weights of 300,000 vertices x 190 joints\) would need about [\d,]+ MiB of the geometry core's wasm memory, more than the 512 MiB allowed; decimate the mesh to at most [\d,]+ vertices first, or raise the bandwidth or the density threshold for fewer joints$/);
    // The default budget takes them (the core may grow to 4 GiB).
    expect(jointCountProblem(190, { ...net, memoryBudget: undefined })).toBeNull();
    // clusterJoints makes the same check on the joints it finds.
    const side = 5, displaced: number[] = [];
    for (let k = 0; k < 70; k++) for (let r = 0; r < 4; r++) {
      displaced.push(-0.4 + 0.2 * (k % side), 0.1 + 0.2 * (Math.floor(k / side) % side) - 0.001 * r, -0.4 + 0.2 * Math.floor(k / 25));
    }
    const field = { displaced: Float32Array.from(displaced), attention: new Float32Array(displaced.length / 3).fill(1), bandwidth: 0.02 };
    expect(clusterJoints(core, net, field, { symmetry: false })).toHaveLength(70 * 3);
    const tight = { ...net, memoryBudget: { coreHeapBytes: 4 * 2 ** 30, totalBytes: 40 * 2 ** 20 } };
    expect(() => clusterJoints(core, tight, field, { symmetry: false })).toThrow(/^not enough memory for this mesh \(300,000 vertices, 600,000 triangles\): the networks stage/);
  });

  it('skin refuses a given skeleton past the budget, before any network runs', async () => {
    const mesh = uvSphere(200, 200); // 40,002 vertices
    const nJ = 4000; // x 40,002 x 8 bytes: 1.2 GiB of core heap
    const joints = new Float32Array(3 * nJ).map((_, i) => (i % 3 === 1 ? -0.9 + (1.8 * Math.floor(i / 3)) / nJ : 0));
    const skeleton = { joints, parents: Int32Array.from({ length: nJ }, (_, j) => j - 1), names: Array.from({ length: nJ }, (_, j) => `j${j}`), root: 0 };
    // No networks: the refusal must come before any is needed (a network call would throw a TypeError).
    const env = { core, nets: { features: DEFAULT_FEATURES } as unknown as Nets, memory: { coreHeapBytes: 2 ** 30, totalBytes: 4 * 2 ** 30 } };
    const started = performance.now();
    const error = await skin(env, mesh, skeleton).catch((e: unknown) => e);
    expect(performance.now() - started).toBeLessThan(1000); // before preprocessing, too
    expect(error).toBeInstanceOf(RigError);
    expect((error as RigError).stage).toBe('preprocess');
    expect((error as RigError).code).toBe('TOO_LARGE');
    expect((error as RigError).message).toMatch(
      /^not enough memory for this mesh \(40,002 vertices, 80,000 triangles\): the skinning stage \(the weights of 40,002 vertices x 4000 joints\) would need about [\d,]+ MiB of the geometry core's wasm memory, more than the 1,024 MiB allowed; decimate the mesh to at most [\d,]+ vertices first, or use fewer joints$/);
    // Within the budget the same skeleton passes the check (and needs the networks next).
    const small = { ...skeleton, joints: joints.slice(0, 300), parents: skeleton.parents.slice(0, 100), names: skeleton.names.slice(0, 100) };
    const next = await skin(env, mesh, small).catch((e: unknown) => e);
    expect(next).not.toBeInstanceOf(RigError);
  }, 60_000);
});

// About 3 minutes on 2 cores, so only on request: RIGNET_LARGE=1 npx vitest run tests/unit/robustness
describe.skipIf(!haveModels || !process.env.RIGNET_LARGE)('a 1.27M-vertex character through `rignet rig` (needs models/onnx/*.onnx and RIGNET_LARGE=1)', () => {
  it('rigs it, or refuses with the reason, in bounded time and memory', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'rignet-large-'));
    const input = join(dir, 'humanoid-1m.glb'), out = join(dir, 'out.glb'), rss = join(dir, 'rss.txt'), summary = join(dir, 'summary.json');
    let mesh = await sampleMesh('humanoid');
    for (let level = 0; level < 4; level++) mesh = subdivide(mesh); // 4,968 -> 1,271,298 vertices, same shape
    expect(mesh.positions.length / 3).toBeGreaterThan(1_000_000);
    writeFileSync(input, new Uint8Array(await glbOf(mesh))); // 45 MB
    // The child's peak resident memory, written as it exits (kB, from getrusage).
    const probe = join(dir, 'rss.mjs');
    writeFileSync(probe, `import { writeFileSync } from 'node:fs';\nprocess.on('exit', () => writeFileSync(${JSON.stringify(rss)}, String(process.resourceUsage().maxRSS)));\n`);
    const started = performance.now();
    const r = await new Promise<{ code: number | null; stderr: string; stdout: string }>((resolve) => {
      execFile(process.execPath, ['--import', pathToFileURL(probe).href, BIN, 'rig', input, '-o', out, '--json', summary], { encoding: 'utf8', timeout: 540_000 },
        (error, stdout, stderr) => resolve({ code: error ? (typeof error.code === 'number' ? error.code : null) : 0, stdout, stderr }));
    });
    const seconds = (performance.now() - started) / 1000, peakMiB = Number(readFileSync(rss, 'utf8')) / 1024;
    console.log(`rignet rig, ${mesh.positions.length / 3} vertices: exit ${r.code} in ${seconds.toFixed(1)} s, peak RSS ${peakMiB.toFixed(0)} MiB; ${r.stdout.trim()}${r.stderr.trim()}`);
    expect(r.stderr).not.toMatch(/\n\s+at |Error:/);
    if (r.code === 2) {
      expect(r.stderr.trim()).toMatch(/^error: (not enough memory for this mesh \(1,271,298 vertices|\d+ joints found \(at most 200\))/);
    } else {
      expect(r.code, r.stderr).toBe(0);
      expect(existsSync(out)).toBe(true);
      console.log('seconds per stage:', JSON.stringify(JSON.parse(readFileSync(summary, 'utf8')).seconds));
    }
    expect(seconds).toBeLessThan(300);
    expect(peakMiB).toBeLessThan(3072);
  }, 600_000);
});
