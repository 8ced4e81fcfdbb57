/**
 * The memory estimate (rig/memoryEstimate.ts) against the real peaks: a model file opened, rigged
 * and written as the CLI does it (openModel, RigSession, glbWriter), with each stage's memory
 * measured as it ran, beside the estimate for the same counts. Node only (process.memoryUsage).
 *
 * Measured per stage:
 * - the core's wasm memory (its buffer's byteLength) at the end of the stage: it only grows, so it
 *   is the stage's peak heap so far;
 * - onnxruntime's wasm memory likewise (every other WebAssembly.Memory of the process: the probe
 *   below sees them as they are made);
 * - JavaScript arrays: process.memoryUsage().arrayBuffers (which counts no wasm memory), the most
 *   seen at any core call or network run of the stage, less its value before the file was read;
 * - the process's peak resident memory (getrusage's maxRSS) at the end of the stage, less the
 *   resident memory before the file was read: everything, wasm pages actually touched included.
 */
import type { Skeleton, StageName } from '../base/types';
import type { RignetCore } from '../core/rignetCore';
import type { ModelFile } from '../load/loadModel';
import type { Nets } from '../nets/netSession';
import { openModel, type ModelParser } from '../pipeline/openModel';
import { glbWriter } from '../pipeline/rigModelFile';
import { estimateMemory, MEMORY_STAGES, type MemoryEstimate, type MemoryStage } from '../rig/memoryEstimate';
import { RigSession, type RigEnvironment } from '../rig/rig';
import { coreCallProxy } from './coreCallProxy';

export interface StagePeak {
  stage: MemoryStage;
  /** Bytes: the core's and onnxruntime's wasm memories after the stage. */
  coreHeap: number;
  netsHeap: number;
  /** Bytes of ArrayBuffers at the stage's largest sample, above the baseline. */
  js: number;
  /** Bytes of V8's heap (heapTotal: JS objects, not their ArrayBuffers) at the largest sample, above the baseline. */
  v8: number;
  /** Bytes: peak resident memory at the end of the stage, above the baseline's resident memory. */
  rss: number;
}

export interface MemoryRun {
  vertices: number;
  faces: number;
  fileBytes: number;
  netVertices: number;
  joints: number;
  /** Joints given instead of the network's (a chain), or undefined for the network's own. */
  fixedJoints?: number;
  /** Bytes before the file was read (environment loaded): resident, wasm memories, ArrayBuffers. */
  baseline: { rss: number; coreHeap: number; netsHeap: number; arrayBuffers: number };
  measured: StagePeak[];
  estimate: MemoryEstimate;
  seconds: number;
}

/** Every WebAssembly.Memory the process makes or instantiates from now on (onnxruntime's shared
 * memory is constructed in JS, the core's is exported by its instance). Install before loading. */
export function installWasmMemoryProbe(): { memories: Set<WebAssembly.Memory> } {
  const g = globalThis as unknown as { __rignetMemoryProbe?: { memories: Set<WebAssembly.Memory> } };
  if (g.__rignetMemoryProbe) return g.__rignetMemoryProbe;
  const probe = { memories: new Set<WebAssembly.Memory>() };
  g.__rignetMemoryProbe = probe;
  const W = WebAssembly as unknown as Record<string, unknown>;
  const NativeMemory = WebAssembly.Memory;
  W.Memory = new Proxy(NativeMemory, {
    construct(target, args, newTarget) {
      const m = Reflect.construct(target, args, newTarget) as WebAssembly.Memory;
      probe.memories.add(m);
      return m;
    },
  });
  const collect = (instance: WebAssembly.Instance) => {
    for (const value of Object.values(instance.exports)) if (value instanceof NativeMemory) probe.memories.add(value);
  };
  const instantiate = WebAssembly.instantiate.bind(WebAssembly);
  W.instantiate = async (...args: Parameters<typeof WebAssembly.instantiate>) => {
    const r = await (instantiate as (...a: unknown[]) => Promise<WebAssembly.Instance | WebAssembly.WebAssemblyInstantiatedSource>)(...args);
    collect(r instanceof WebAssembly.Instance ? r : r.instance);
    return r;
  };
  if (WebAssembly.instantiateStreaming) {
    const streaming = WebAssembly.instantiateStreaming.bind(WebAssembly);
    W.instantiateStreaming = async (...args: Parameters<typeof WebAssembly.instantiateStreaming>) => {
      const r = await streaming(...args);
      collect(r.instance);
      return r;
    };
  }
  const NativeInstance = WebAssembly.Instance;
  W.Instance = new Proxy(NativeInstance, {
    construct(target, args, newTarget) {
      const i = Reflect.construct(target, args, newTarget) as WebAssembly.Instance;
      collect(i);
      return i;
    },
  });
  return probe;
}

/** The core's own wasm memory (RignetCore keeps its emscripten module as `m`). */
function coreBuffer(core: RignetCore): ArrayBufferLike {
  return (core as unknown as { m: { HEAPU8: Uint8Array } }).m.HEAPU8.buffer;
}

/** A chain of n joints up the middle of the mesh's bounding box, 10% to 90% of its height (input
 * units): a skeleton of a chosen size for connectivity and skinning. */
export function chainJoints(positions: Float32Array, n: number): Float32Array {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3]!, positions[i]!);
    hi[i % 3] = Math.max(hi[i % 3]!, positions[i]!);
  }
  const out = new Float32Array(3 * n);
  for (let j = 0; j < n; j++) {
    const t = n === 1 ? 0.5 : 0.1 + (0.8 * j) / (n - 1);
    out.set([(lo[0]! + hi[0]!) / 2, lo[1]! + t * (hi[1]! - lo[1]!), (lo[2]! + hi[2]!) / 2], 3 * j);
  }
  return out;
}

/**
 * Opens `files`, rigs the model (with `fixedJoints`: the network's joint stage runs, then a chain of
 * that many joints is connected and skinned instead of the joints found) and writes the GLB,
 * measuring each stage. Install the probe before `env` was made.
 */
export async function measureMemory(env: RigEnvironment, read: () => Promise<ModelFile[]>, probe: { memories: Set<WebAssembly.Memory> },
  parse?: ModelParser, fixedJoints?: number): Promise<MemoryRun> {
  const heaps = () => {
    // The core's buffer as it is now (growing replaces it); every other memory is onnxruntime's.
    const core = coreBuffer(env.core);
    let nets = 0;
    for (const m of probe.memories) if (m.buffer !== core) nets += m.buffer.byteLength;
    return { core: core.byteLength, nets };
  };
  const maxRss = () => process.resourceUsage().maxRSS * 1024;
  // What loading left for the collector (the networks' and onnxruntime's file bytes) goes first,
  // so that it is not counted against the rig; the child runs with --expose-gc.
  for (let i = 0; i < 3; i++) {
    globalThis.gc?.();
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
  const base = process.memoryUsage(), maxRss0 = maxRss();
  const h0 = heaps();
  const baseline = { rss: base.rss, coreHeap: h0.core, netsHeap: h0.nets, arrayBuffers: base.arrayBuffers };
  const measured = new Map<MemoryStage, StagePeak>();
  let current: MemoryStage = 'load';
  let jsPeak = 0, v8Peak = 0, rssPeak = base.rss;
  const sample = () => {
    const u = process.memoryUsage();
    jsPeak = Math.max(jsPeak, u.arrayBuffers - base.arrayBuffers);
    v8Peak = Math.max(v8Peak, u.heapTotal - base.heapTotal);
    rssPeak = Math.max(rssPeak, u.rss);
  };
  // The peak resident memory: getrusage's when the process passed its peak from before the file
  // was read (loading the networks), else the largest resident memory sampled (a lower bound).
  const close = (stage: MemoryStage) => {
    sample();
    const h = heaps(), m = maxRss();
    measured.set(stage, { stage, coreHeap: h.core, netsHeap: h.nets, js: jsPeak, v8: v8Peak, rss: (m > maxRss0 ? m : rssPeak) - base.rss });
    jsPeak = v8Peak = 0;
  };
  const enter = (stage: MemoryStage) => {
    if (stage === current) return;
    close(current);
    current = stage;
  };
  const started = performance.now();
  const files = await read();
  const opened = await openModel(files, parse);
  sample();
  const stageOf = (s: StageName): MemoryStage => (s === 'joints' || s === 'connectivity' ? 'networks' : s);
  const probed: RigEnvironment = { ...env, core: sampledCore(env.core, sample), nets: sampledNets(env.nets, sample) };
  const mesh = opened.mesh;
  const session = RigSession.create(probed, mesh, (s) => enter(stageOf(s)));
  enter('preprocess');
  const found = await session.joints();
  const skeleton: Skeleton = await session.connect(fixedJoints ? chainJoints(mesh.positions, fixedJoints) : found);
  const result = session.result(skeleton, await session.skin(skeleton));
  enter('export');
  const written = await glbWriter()(opened, result);
  sample();
  close('export');
  const seconds = (performance.now() - started) / 1000;
  const counts = {
    vertices: mesh.positions.length / 3, faces: mesh.faces.length / 3, joints: skeleton.parents.length,
    netVertices: session.prepared.net.positions.length / 3, fileBytes: files.reduce((s, f) => s + f.data.byteLength, 0),
  };
  if (!written.bytes.byteLength) throw new Error('bench memory: the export wrote nothing');
  return { ...counts, fixedJoints, baseline, measured: MEMORY_STAGES.map((s) => measured.get(s)!), estimate: estimateMemory(counts), seconds };
}

/** The core with `sample` run before and after every call (whichever stage's view made it). */
function sampledCore(core: RignetCore, sample: () => void): RignetCore {
  return coreCallProxy(core, (_, call) => {
    sample();
    try {
      return call();
    } finally {
      sample();
    }
  });
}

/** The networks with `sample` run before and after every inference. */
function sampledNets(nets: Nets, sample: () => void): Nets {
  const sessions = Object.fromEntries(Object.entries(nets.sessions).map(([name, s]) => [name, new Proxy(s, {
    get(t, prop, receiver) {
      const value = Reflect.get(t, prop, receiver);
      if (prop !== 'run' || typeof value !== 'function') return typeof value === 'function' ? value.bind(t) : value;
      return async (...args: unknown[]) => {
        sample();
        try {
          return await (value as (...a: unknown[]) => Promise<unknown>).apply(t, args);
        } finally {
          sample();
        }
      };
    },
  })])) as Nets['sessions'];
  return { ...nets, sessions };
}
