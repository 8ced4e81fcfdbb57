/**
 * onnxruntime-web's wasm runtime in the dev server: the worker imports its two files by URL
 * (web/src/nets/ortRuntimeFiles.ts), and the dev server would answer the .mjs transformed, as a
 * module of the app; this serves both as they are, with the isolation headers, since the .mjs also
 * starts the runtime's thread workers. Builds emit the two files as assets instead.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';

const ORT_FILES = ['ort-wasm-simd-threaded.mjs', 'ort-wasm-simd-threaded.wasm'];
const ORT_DIST = fileURLToPath(new URL('../../node_modules/onnxruntime-web/dist/', import.meta.url));

export function serveOrtRuntime(isolationHeaders: Record<string, string>): Plugin {
  return {
    name: 'rignet-ort-runtime',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        // Only the runtime's own requests: the worker's `?url` imports of them are modules to transform.
        const file = ORT_FILES.find((f) => req.url?.endsWith(`/onnxruntime-web/dist/${f}`));
        if (!file) return next();
        res.setHeader('Content-Type', file.endsWith('.wasm') ? 'application/wasm' : 'text/javascript');
        res.setHeader('Cross-Origin-Resource-Policy', 'same-origin');
        for (const [k, v] of Object.entries(isolationHeaders)) res.setHeader(k, v);
        res.end(readFileSync(ORT_DIST + file));
      });
    },
  };
}
