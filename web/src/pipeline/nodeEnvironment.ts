/**
 * The pipeline's environment in Node: the wasm core and the networks on onnxruntime-web's Node
 * build (the same runtime and models as the browser, so CLI results match the app's).
 */
import { totalmem } from 'node:os';
import * as ort from 'onnxruntime-web';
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

let env: Promise<RigEnvironment> | undefined;

export function nodeEnvironment(): Promise<RigEnvironment> {
  ort.env.logLevel = 'error';
  env ??= Promise.all([loadCore(), loadNets(ort as unknown as OrtModule)]).then(([core, nets]) => ({ core, nets, memory: nodeMemoryBudget() }));
  return env;
}
