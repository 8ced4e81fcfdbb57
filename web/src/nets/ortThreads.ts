/**
 * How many threads onnxruntime-web runs a network on, in a worker: none besides its own unless the
 * page is cross-origin isolated (no SharedArrayBuffer otherwise), and never every core. One core
 * is left to the page and the rest of the machine: onnxruntime's pool threads spin while they wait
 * for work, and on two cores a second one competes with the page, the worker's own geometry and
 * the browser's compiling, which made the first rig slower, not faster (docs/BENCHMARKS.md).
 */
export const MAX_ORT_THREADS = 4;

export function ortThreads(crossOriginIsolated: boolean, cores: number | undefined): number {
  return crossOriginIsolated ? Math.max(1, Math.min(MAX_ORT_THREADS, (cores || 1) - 1)) : 1;
}
