import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defaultClientConditions, defineConfig, type Plugin } from 'vite';
import { contentSecurityPolicyMeta } from './web/contentSecurityPolicy.ts';

const repoRoot = fileURLToPath(new URL('.', import.meta.url));

// onnxruntime-web loads its wasm runtime (and, with threads, its worker module) by URL from
// ort.env.wasm.wasmPaths: serve the two files at <base>ort/ in dev and emit them there in builds,
// from node_modules, so the site needs no CDN and the 12 MB binary is not committed.
const ORT_FILES = ['ort-wasm-simd-threaded.mjs', 'ort-wasm-simd-threaded.wasm'];
const ortDist = fileURLToPath(new URL('node_modules/onnxruntime-web/dist/', import.meta.url));
function serveOrtRuntime(): Plugin {
  return {
    name: 'rignet-ort-runtime',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const file = ORT_FILES.find((f) => req.url?.split('?')[0].endsWith(`/ort/${f}`));
        if (!file) return next();
        res.setHeader('Content-Type', file.endsWith('.wasm') ? 'application/wasm' : 'text/javascript');
        res.setHeader('Cross-Origin-Resource-Policy', 'same-origin');
        // The .mjs also starts onnxruntime's thread workers: they must be isolated like the page.
        for (const [k, v] of Object.entries(isolationHeaders)) res.setHeader(k, v);
        res.end(readFileSync(ortDist + file));
      });
    },
    generateBundle() {
      for (const f of ORT_FILES) this.emitFile({ type: 'asset', fileName: `ort/${f}`, source: readFileSync(ortDist + f) });
    },
  };
}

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
    // of the 14 MB binary that is never requested (wasmPaths points at ort/). This build loads both
    // files from wasmPaths instead.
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
  plugins: [serveOrtRuntime(), contentSecurityPolicyMeta()],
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
