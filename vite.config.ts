import { fileURLToPath } from 'node:url';
import { defaultClientConditions, defineConfig } from 'vite';
import { contentSecurityPolicyMeta } from './web/build/contentSecurityPolicy.ts';
import { serveOrtRuntime } from './web/build/ortRuntime.ts';

const repoRoot = fileURLToPath(new URL('.', import.meta.url));

// Cross-origin isolation: SharedArrayBuffer, threaded wasm (core and onnxruntime) need it.
export const isolationHeaders = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

export default defineConfig({
  root: 'web',
  // Relative base: the built site works from any static host and any sub-path.
  base: './',
  publicDir: 'public',
  assetsInclude: ['**/*.wasm', '**/*.onnx', '**/*.glb'],
  resolve: {
    // onnxruntime-web/wasm's default build embeds its runtime's loader, whose
    // new URL('ort-wasm-simd-threaded.wasm', import.meta.url) makes vite emit a second, hashed copy
    // of the 14 MB binary that is never requested. This build loads both files from wasmPaths,
    // which names the copies the worker imports by URL (web/src/nets/ortRuntimeFiles.ts).
    conditions: ['onnxruntime-web-use-extern-wasm', ...defaultClientConditions],
  },
  server: {
    port: 5173,
    headers: isolationHeaders,
    // The app imports the committed core from wasm/dist and networks from models/, outside root.
    fs: { allow: [repoRoot] },
  },
  preview: {
    port: 4173,
    headers: isolationHeaders,
  },
  optimizeDeps: {
    // onnxruntime-web locates its own .wasm next to its module; pre-bundling breaks that.
    exclude: ['onnxruntime-web'],
  },
  plugins: [serveOrtRuntime(isolationHeaders), contentSecurityPolicyMeta()],
  worker: {
    format: 'es',
  },
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // Wasm and ONNX files are emitted as files, never inlined as base64.
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 2048,
    // The app, and the embedding example (docs/API.md).
    rollupOptions: {
      input: {
        main: fileURLToPath(new URL('web/index.html', import.meta.url)),
        embed: fileURLToPath(new URL('web/embed.html', import.meta.url)),
      },
    },
  },
});
