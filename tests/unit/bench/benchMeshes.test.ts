// Benchmark inputs: midpoint subdivision's counts, the sample at each target size within 10%,
// the native benchmark's scenes rebuilt with its exact vertex counts, and the timing proxy.
import { fileURLToPath } from 'node:url';
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { TriangleMesh } from '../../../web/src/base/types';
import { BENCH_SIZES, decodeMesh, encodeMesh, meshGlb, meshOfSize, midpointSubdivide } from '../../../web/src/bench/benchMeshes';
import { benchScenes } from '../../../web/src/bench/benchScenes';
import { timedCore } from '../../../web/src/bench/timedCore';
import { loadCore } from '../../../web/src/core/loadCore';
import type { RignetCore } from '../../../web/src/core/rignetCore';
import { extractMesh } from '../../../web/src/load/extractMesh';
import { parseModel } from '../../../web/src/load/loadModel';

let core: RignetCore;
let sample: TriangleMesh;

beforeAll(async () => {
  core = await loadCore();
  const b = readFileSync(fileURLToPath(new URL('../../../web/public/samples/humanoid.glb', import.meta.url)));
  const model = await parseModel([{ name: 'humanoid.glb', data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }]);
  const e = extractMesh(model.object, { weld: 'all' });
  sample = e;
});

describe('bench meshes', () => {
  it('midpoint subdivision adds one vertex per edge and quadruples the faces, on the same surface', () => {
    // Two triangles sharing an edge: 4 vertices, 5 edges.
    const quad = { positions: new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]), faces: new Int32Array([0, 1, 2, 0, 2, 3]) };
    const s = midpointSubdivide(quad);
    expect(s.positions.length / 3).toBe(9);
    expect(s.faces.length / 3).toBe(8);
    expect([...s.positions].filter((_, i) => i % 3 === 2).every((z) => z === 0)).toBe(true);
    const sub = midpointSubdivide(sample);
    const repaired = core.repairMesh(sub.positions, sub.faces, 0);
    expect(repaired.report.welded).toBe(0);
    expect(repaired.report.nonManifoldEdges).toBe(0);
  });

  it.each(BENCH_SIZES)('makes the sample into %i vertices, within 10 percent, the same twice', (target) => {
    const mesh = meshOfSize(core, sample, target);
    const n = mesh.positions.length / 3;
    expect(Math.abs(n - target)).toBeLessThanOrEqual(0.1 * target);
    if (target <= 5000) expect(meshOfSize(core, sample, target).positions).toEqual(mesh.positions);
  }, 60_000);

  it('hands a mesh over as bytes and back unchanged, and refuses bytes that do not fit', () => {
    const mesh = meshOfSize(core, sample, 1000);
    const bytes = encodeMesh(mesh);
    expect(bytes.byteLength).toBe(8 + 12 * (mesh.positions.length / 3 + mesh.faces.length / 3));
    const back = decodeMesh(bytes.slice().buffer);
    expect(back.positions).toEqual(mesh.positions);
    expect(back.faces).toEqual(mesh.faces);
    expect(() => decodeMesh(bytes.subarray(0, bytes.byteLength - 4))).toThrow(/do not hold/);
  });

  it('writes a mesh as a .glb the app opens to the same mesh, with unit normals', async () => {
    const mesh = meshOfSize(core, sample, 1000);
    const glb = meshGlb(mesh, 'bench-1000');
    const model = await parseModel([{ name: 'bench-1000.glb', data: glb.slice().buffer }]);
    expect(model.stats).toMatchObject({ meshes: 1, vertices: mesh.positions.length / 3, triangles: mesh.faces.length / 3 });
    expect(model.warnings).toEqual([]);
    const e = extractMesh(model.object);
    expect(e.positions).toEqual(mesh.positions);
    expect(e.faces).toEqual(mesh.faces);
    const normal = e.parts[0]!.mesh.geometry.getAttribute('normal');
    expect(normal.count).toBe(mesh.positions.length / 3);
    for (let v = 0; v < normal.count; v += 97) expect(Math.hypot(normal.getX(v), normal.getY(v), normal.getZ(v))).toBeCloseTo(1, 5);
  });

  it("rebuilds the native benchmark's scenes with its vertex counts", () => {
    expect(benchScenes().map((s) => [s.name, s.mesh.positions.length / 3, s.parents.length])).toEqual([
      ['sphere', 4902, 40], ['limbs', 5018, 40], ['sphere', 49614, 40], ['limbs', 50778, 40],
    ]);
  });

  it('times every core call under the label current when it was made, through forStage too', () => {
    const { core: timed, timings } = timedCore(core);
    timings.label = 'preprocess';
    timed.boundingBox(sample.positions);
    timings.label = 'skinning';
    timed.forStage('skinning').boundingBox(sample.positions);
    timed.forStage('skinning').oneRing(sample.faces, sample.positions.length / 3, 10);
    expect([...timings.totals.keys()].sort()).toEqual(['preprocess.boundingBox', 'skinning.boundingBox', 'skinning.oneRing']);
    expect(timings.totals.get('skinning.boundingBox')!.calls).toBe(1);
    expect(timed.boundingBox(sample.positions)).toEqual(core.boundingBox(sample.positions));
  });
});
