/**
 * The pipeline's environment in Node: the wasm core and the networks on onnxruntime. The runtime is
 * onnxruntime-node, the native build of the same library, when it is installed (an optional peer
 * dependency of the package: it loads the four networks several times faster than the wasm build
 * and runs them on every core, which is most of a small character's rig; docs/BENCHMARKS.md,
 * "Command line, wall clock"), else onnxruntime-web's Node build, the very runtime the browser uses.
 * RIGNET_ORT=web picks the latter anyway. Both run the same models on onnxruntime's CPU kernels.
 */
import { totalmem } from 'node:os';
import { loadCore } from '../core/loadCore.ts';
import { loadNets } from '../nets/loadNets.ts';
import type { OrtModule } from '../nets/netSession.ts';
import { CORE_HEAP_MAXIMUM, type MemoryBudget } from '../rig/memoryEstimate.ts';
import type { RigEnvironment } from '../rig/rig.ts';

/** Of the machine's memory (or the container's limit), the share a rig may count on: the rest is
 * the system's and other processes'. */
const USABLE_SHARE = 0.75;

/** What a rig may use in this process: the core's wasm maximum, and of the machine's memory (the
 * cgroup's limit when lower) its usable share less what the process already holds (the networks). */
export function nodeMemoryBudget(): MemoryBudget {
  const limit = Math.min(totalmem(), process.constrainedMemory?.() || Infinity);
  return { coreHeapBytes: CORE_HEAP_MAXIMUM, totalBytes: Math.max(256 * 2 ** 20, USABLE_SHARE * limit - process.memoryUsage.rss()) };
}

export type NodeRuntime = 'onnxruntime-node' | 'onnxruntime-web';

let runtime: Promise<{ name: NodeRuntime; ort: OrtModule }> | undefined;

/** The onnxruntime this process rigs with (see above). */
export function nodeRuntime(): Promise<{ name: NodeRuntime; ort: OrtModule }> {
  runtime ??= (async () => {
    if (process.env.RIGNET_ORT !== 'web') {
      // By a name in a variable: bundlers leave it to Node, where it may well be absent.
      const native = 'onnxruntime-node';
      const loaded = await import(/* @vite-ignore */ native).catch(() => null) as { default?: OrtModule } | null;
      if (loaded) return { name: 'onnxruntime-node' as const, ort: loaded.default ?? (loaded as unknown as OrtModule) };
    }
    return { name: 'onnxruntime-web' as const, ort: (await import('onnxruntime-web')) as unknown as OrtModule };
  })();
  return runtime;
}

let env: Promise<RigEnvironment> | undefined;
let threads: number | undefined;

/** Threads per network run, before nodeEnvironment() is first called: a batch worker takes one
 * (its `--jobs` are the cores it uses); unset, the runtime's own choice (the native one: every core). */
export function setNodeRuntimeThreads(n: number): void {
  threads = n;
}

export function nodeEnvironment(): Promise<RigEnvironment> {
  env ??= nodeRuntime().then(async ({ name, ort }) => {
    ort.env.logLevel = 'error';
    if (threads !== undefined) ort.env.wasm.numThreads = threads;
    const sessionOptions = name === 'onnxruntime-node'
      ? { executionProviders: ['cpu'], ...(threads !== undefined ? { intraOpNumThreads: threads, interOpNumThreads: 1 } : {}) }
      : {};
    const [core, nets] = await Promise.all([loadCore(), loadNets(ort, sessionOptions)]);
    return { core, nets, memory: nodeMemoryBudget() };
  });
  return env;
}
