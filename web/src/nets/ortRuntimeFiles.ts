/**
 * Where a worker finds onnxruntime-web's wasm runtime: its emscripten module (.mjs, which also
 * starts the runtime's thread workers) and its binary (.wasm), imported by URL so the bundler (ours,
 * or that of a site installing the package) emits them with the code and the page fetches them
 * from its own site, never from a CDN. The dev server serves both untransformed
 * (web/build/ortRuntime.ts): its module transform would rewrite the emscripten module.
 */
import ortModuleUrl from 'onnxruntime-web/ort-wasm-simd-threaded.mjs?url';
import ortBinaryUrl from 'onnxruntime-web/ort-wasm-simd-threaded.wasm?url';

/** For ort.env.wasm.wasmPaths, in a worker whose script is at `workerUrl`. */
export function ortRuntimeFiles(workerUrl: string): { mjs: string; wasm: string } {
  return { mjs: new URL(ortModuleUrl, workerUrl).href, wasm: new URL(ortBinaryUrl, workerUrl).href };
}
