// The memory budget before the work (web/src/rig/memoryEstimate.ts): the estimate grows with the
// counts as its terms say, a mesh whose estimate passes a (small) budget is refused before any core
// call with a message naming the stage, the estimate, the budget and how far to decimate, and the
// default budget refuses none of the built-in samples.
import { beforeAll, describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError.ts';
import { nodeMemoryBudget } from '../../../web/src/pipeline/nodeEnvironment.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { DEFAULT_FEATURES, type Nets } from '../../../web/src/nets/netSession.ts';
import { MAX_JOINTS } from '../../../web/src/rig/clusterJoints.ts';
import {
  CORE_HEAP_MAXIMUM, DEFAULT_MEMORY_BUDGET, estimateMemory, MEMORY_STAGES, memoryProblem, memoryRefusal, PLANNED_JOINTS, verticesWithin,
  type MemoryBudget, type MemoryStage,
} from '../../../web/src/rig/memoryEstimate.ts';
import { preprocess } from '../../../web/src/rig/preprocess.ts';
import { rig, RigSession } from '../../../web/src/rig/rig.ts';
import { sampleMesh } from '../../fixtures/badInputs.ts';

const MiB = 2 ** 20;

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

const stage = (e: ReturnType<typeof estimateMemory>, name: MemoryStage) => e.stages.find((s) => s.stage === name)!;

/** A core whose every call throws: what is refused with it was refused before any work. */
const untouchable = new Proxy({}, {
  get: (_t, prop) => (prop === 'forStage' ? () => untouchable : () => { throw new Error(`core.${String(prop)} was called`); }),
}) as RignetCore;
/** Networks that are never run (only their feature settings are read). */
const noNets = { features: DEFAULT_FEATURES } as unknown as Nets;

/** nV vertices and 2 nV triangles, never looked at. */
const counted = (nV: number) => ({ positions: new Float32Array(nV * 3), faces: new Int32Array(nV * 6) });

function thrown(run: () => unknown): RigError {
  try {
    run();
  } catch (e) {
    if (e instanceof RigError) return e;
    throw e;
  }
  throw new Error('nothing was thrown');
}

describe('the memory estimate', () => {
  it('has every stage, in pipeline order, and a total at or above each stage\'s parts', () => {
    const e = estimateMemory({ vertices: 100_000, faces: 200_000, joints: 50 });
    expect(e.stages.map((s) => s.stage)).toEqual([...MEMORY_STAGES]);
    for (const s of e.stages) {
      expect(s.total).toBeGreaterThanOrEqual(s.core + s.nets + s.js);
      expect(s.coreHeap).toBeGreaterThanOrEqual(s.core);
    }
    expect(e.counts).toMatchObject({ vertices: 100_000, faces: 200_000, joints: 50, netVertices: 3000 });
  });

  it('grows linearly with the full mesh, the networks\' part stays at the vertex budget', () => {
    const a = estimateMemory({ vertices: 200_000, faces: 400_000, joints: 50 });
    const b = estimateMemory({ vertices: 400_000, faces: 800_000, joints: 50 });
    expect(stage(b, 'preprocess').core).toBe(2 * stage(a, 'preprocess').core);
    expect(stage(b, 'load').js).toBe(2 * stage(a, 'load').js);
    expect(stage(b, 'export').js).toBe(2 * stage(a, 'export').js);
    expect(stage(b, 'networks').nets).toBe(stage(a, 'networks').nets); // 3,000 network vertices both
    expect(stage(b, 'networks').core).toBe(stage(a, 'networks').core);
    expect(b.coreHeap).toBeGreaterThan(a.coreHeap);
    expect(b.total).toBeGreaterThan(a.total);
    // Below the vertex budget nothing is simplified: the repair alone.
    const small = estimateMemory({ vertices: 2000, faces: 4000 });
    expect(stage(small, 'preprocess').work).toBe('repair of the mesh');
    expect(stage(a, 'preprocess').work).toBe('repair and simplification of the full mesh');
    expect(small.counts.netVertices).toBe(2000);
  });

  it('grows with V x J in skinning (8 bytes an entry) and with J x J and the network vertices in the networks', () => {
    const j100 = estimateMemory({ vertices: 1_000_000, faces: 2_000_000, joints: 100 });
    const j200 = estimateMemory({ vertices: 1_000_000, faces: 2_000_000, joints: 200 });
    expect(stage(j200, 'skinning').core - stage(j100, 'skinning').core).toBe(8 * 1_000_000 * 100);
    expect(stage(j200, 'skinning').js).toBe(stage(j100, 'skinning').js); // the k = 8 influences, whatever J
    expect(stage(j200, 'networks').nets - stage(j100, 'networks').nets).toBe(2500 * (200 ** 2 - 100 ** 2));
    const finer = estimateMemory({ vertices: 1_000_000, faces: 2_000_000, joints: 100, vertexBudget: 6000 });
    expect(stage(finer, 'networks').nets).toBeGreaterThan(stage(j100, 'networks').nets);
    expect(stage(finer, 'skinning').nets).toBeGreaterThan(stage(j100, 'skinning').nets);
    // A given skeleton runs no joint or bone network.
    expect(stage(estimateMemory({ vertices: 1000, faces: 2000, joints: 4000, boneNetwork: false }), 'networks').nets).toBe(0);
    // Planned joints when none are given.
    expect(estimateMemory({ vertices: 1000, faces: 2000 }).counts.joints).toBe(PLANNED_JOINTS);
  });

  it('answers how far to decimate: the largest count that fits, and one more thousand does not', () => {
    const budget: MemoryBudget = { coreHeapBytes: CORE_HEAP_MAXIMUM, totalBytes: 1024 * MiB };
    const fit = verticesWithin({ vertices: 3_000_000, faces: 6_000_000 }, budget);
    expect(fit).toBeGreaterThan(100_000);
    expect(memoryProblem({ vertices: fit, faces: 2 * fit }, budget)).toBeNull();
    expect(memoryProblem({ vertices: fit + 1000, faces: 2 * (fit + 1000) }, budget)).not.toBeNull();
  });
});

describe('refusing before the work', () => {
  it('refuses a mesh past a small core budget before any core call, naming the stage, the estimate, the budget and the count to decimate to', () => {
    const budget = { coreHeapBytes: 64 * MiB, totalBytes: 8 * 2 ** 30 };
    const error = thrown(() => preprocess(untouchable, counted(100_000), DEFAULT_FEATURES, { memoryBudget: budget }));
    expect(error.stage).toBe('preprocess');
    expect(error.code).toBe('TOO_LARGE');
    const fit = verticesWithin({ vertices: 100_000, faces: 200_000 }, budget);
    const needed = Math.ceil(stage(estimateMemory({ vertices: 100_000, faces: 200_000 }), 'preprocess').coreHeap / MiB);
    expect(error.message).toBe(`not enough memory for this mesh (100,000 vertices, 200,000 triangles): the preprocess stage (repair and simplification of the full mesh) would need about ${needed.toLocaleString('en')} MiB of the geometry core's wasm memory, more than the 64 MiB allowed; decimate the mesh to at most ${fit.toLocaleString('en')} vertices first`);
    // Decimated as it says, the same mesh passes the check (and the work starts).
    expect(() => preprocess(untouchable, counted(fit), DEFAULT_FEATURES, { memoryBudget: budget })).toThrow('core.repairMesh was called');
  });

  it('refuses through rig, by the environment\'s budget or the options\', naming the stage the estimate puts first', async () => {
    const mesh = counted(50_000);
    const budget = { coreHeapBytes: CORE_HEAP_MAXIMUM, totalBytes: 150 * MiB };
    const first = memoryProblem({ vertices: 50_000, faces: 100_000 }, budget)!;
    expect(first.limit).toBe('total');
    for (const [env, options] of [[{ core: untouchable, nets: noNets, memory: budget }, {}], [{ core: untouchable, nets: noNets }, { memoryBudget: budget }]] as const) {
      const error = await rig(env, mesh, options).catch((e: unknown) => e);
      expect(error).toBeInstanceOf(RigError);
      expect((error as RigError).code).toBe('TOO_LARGE');
      expect((error as RigError).message).toMatch(new RegExp(`^not enough memory for this mesh \\(50,000 vertices, 100,000 triangles\\): the ${first.stage.stage} stage \\(.+\\) would need about [\\d,]+ MiB in all \\(the core's heap [\\d,]+, onnxruntime's [\\d,]+, arrays and the JS heap [\\d,]+ MiB\\), more than the 150 MiB allowed; decimate the mesh to at most [\\d,]+ vertices first`));
    }
    // A budget that is not two positive numbers is refused as such.
    expect(thrown(() => RigSession.create({ core: untouchable, nets: noNets, memory: { coreHeapBytes: 0, totalBytes: 1 } }, mesh)).code).toBe('BAD_MEMORY_BUDGET');
  });

  it('names the skinning stage for too many joints of a given skeleton, with that advice', () => {
    const error = memoryRefusal({ vertices: 500_000, faces: 1_000_000, joints: 1000, boneNetwork: false }, { coreHeapBytes: 2 * 2 ** 30, totalBytes: 64 * 2 ** 30 }, 'skinning')!;
    expect(error.stage).toBe('skinning');
    expect(error.message).toMatch(/the skinning stage \(the weights of 500,000 vertices x 1000 joints\) would need about [\d,]+ MiB of the geometry core's wasm memory, more than the 2,048 MiB allowed; decimate the mesh to at most [\d,]+ vertices first, or use fewer joints$/);
  });
});

describe('the default budgets', () => {
  it.each(['humanoid', 'quadruped'] as const)('does not refuse the %s sample, even at the most joints', async (name) => {
    const mesh = await sampleMesh(name);
    const counts = { vertices: mesh.positions.length / 3, faces: mesh.faces.length / 3 };
    expect(memoryProblem({ ...counts, joints: MAX_JOINTS }, DEFAULT_MEMORY_BUDGET)).toBeNull();
    expect(memoryProblem({ ...counts, joints: MAX_JOINTS }, nodeMemoryBudget())).toBeNull();
    const prepared = RigSession.create({ core, nets: noNets }, mesh).prepared;
    expect(prepared.net.memoryBudget).toEqual(DEFAULT_MEMORY_BUDGET);
    expect(prepared.net.fullFaces).toBe(prepared.mesh.faces.length / 3);
  });

  it('gives Node the core\'s wasm maximum and a share of the machine', () => {
    const b = nodeMemoryBudget();
    expect(b.coreHeapBytes).toBe(CORE_HEAP_MAXIMUM);
    expect(b.totalBytes).toBeGreaterThan(0);
  });
});
