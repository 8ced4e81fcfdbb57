import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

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
  },
});
