// Hand-written types of the emscripten module built by scripts/build-wasm (rignet_core.mjs beside it):
// exports of wasm/include/rignet_core.h plus the heap views. Use rignetCore.ts, not this.
export interface RignetCoreModule {
  HEAPU8: Uint8Array;
  _malloc(bytes: number): number;
  _free(ptr: number): void;
  UTF8ToString(ptr: number): string;
  [cExport: `_rn_${string}`]: (...args: number[]) => number;
}
export interface RignetCoreModuleOptions {
  wasmBinary?: ArrayBuffer | Uint8Array;
  locateFile?: (path: string, prefix: string) => string;
}
export default function createRignetCore(options?: RignetCoreModuleOptions): Promise<RignetCoreModule>;
