/**
 * Instantiate the WebAssembly core once per thread. In the browser the .wasm is fetched from the
 * URL vite gives the committed artefact; in Node it is read from disk and handed over as
 * wasmBinary: the emscripten ES module is built for web/worker only, and in Node its own fetch of
 * the file:// URL fails and __dirname is undefined.
 */
import createRignetCore from '../../../wasm/dist/rignet_core.mjs';
import { RignetCore } from './rignetCore';

const wasmUrl = new URL('../../../wasm/dist/rignet_core.wasm', import.meta.url);
let instance: Promise<RignetCore> | undefined;

function isNode(): boolean {
  return typeof process !== 'undefined' && !!process.versions?.node;
}

export function loadCore(): Promise<RignetCore> {
  instance ??= (async () => {
    if (isNode()) {
      const fs = 'node:fs/promises';
      const { readFile } = await import(/* @vite-ignore */ fs);
      const { fileURLToPath } = await import(/* @vite-ignore */ 'node:url');
      const wasmBinary = await readFile(fileURLToPath(wasmUrl));
      return new RignetCore(await createRignetCore({ wasmBinary }));
    }
    return new RignetCore(await createRignetCore({ locateFile: () => wasmUrl.href }));
  })();
  return instance;
}
