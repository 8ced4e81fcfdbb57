/**
 * What a failure of the rigging worker means, decided in one place: an allocation failure anywhere
 * in it (a wasm heap that cannot grow, the core's malloc, onnxruntime's buffers, a JavaScript
 * ArrayBuffer) is OUT_OF_MEMORY, however it was reported; an error nothing in the worker caught, a
 * wasm trap or a reply that cannot be read is WORKER_CRASHED. After either the worker is replaced:
 * a wasm heap never shrinks, and an aborted wasm instance stays unusable.
 */
import { RigError, type RigStage } from '../base/rigError';

/** Allocation failures as they read: emscripten's "Cannot enlarge memory arrays" and "Aborted(OOM)",
 * V8's "Array buffer allocation failed", "Out of memory: Cannot allocate Wasm memory" and
 * "Maximum memory size exceeded", the core's "cannot allocate N bytes" and "out of memory"
 * (RN_ERR_OUT_OF_MEMORY), onnxruntime's "failed to allocate a buffer" and std::bad_alloc. */
const ALLOCATION_FAILED = /cannot enlarge memory|out of memory|\bOOM\b|array buffer allocation failed|maximum memory size exceeded|cannot allocate|failed to allocate|bad_alloc/i;

/** The codes after which the worker is replaced. */
export const WORKER_LOST: ReadonlySet<string> = new Set(['WORKER_CRASHED', 'OUT_OF_MEMORY']);

/** An error from the worker (a reply's, one it reported uncaught, or its error event's) as the page's RigError. */
export function workerFailure(stage: RigStage, code: string, message: string): RigError {
  const outOfMemory = code === 'RN_ERR_OUT_OF_MEMORY' || ALLOCATION_FAILED.test(message);
  return new RigError(stage, outOfMemory ? 'OUT_OF_MEMORY' : code, message);
}
