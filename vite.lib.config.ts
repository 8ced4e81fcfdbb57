/**
 * The package's library build (`npm run build:lib`, run by `npm pack`), into lib/:
 *   --mode browser  lib/rignet.js, the ES module of web/src/embed/index.ts (the API and
 *                   <rignet-viewer>), with its worker, the core's wasm, the four networks and
 *                   onnxruntime's runtime beside it in lib/assets/, each found by
 *                   new URL(..., import.meta.url): a bundler that installs the package (vite,
 *                   webpack) emits them with the site, and a plain page loads them as they are;
 *   --mode node     lib/node/index.js (web/src/embed/node.ts, the same API with the Node
 *                   environment) and lib/node/cli.js (the `rignet` command), with their assets.
 * three is the site's own (a peer dependency), so one copy serves both; the Node build also
 * leaves onnxruntime-web and gltf-validator to the package's dependencies.
 */
import { fileURLToPath } from 'node:url';
import { defaultClientConditions, defineConfig, type Plugin, type UserConfig } from 'vite';
import { nodeBundleAssets } from './web/build/nodeBundleAssets.ts';

const at = (path: string) => fileURLToPath(new URL(path, import.meta.url));
const isThree = (id: string) => id === 'three' || id.startsWith('three/');

// What the site's bundler must recognise in our output. Vite writes an emitted file's URL as
// new URL(new URL("assets/x", import.meta.url).href, import.meta.url); a bundler takes only the
// plain new URL("assets/x", import.meta.url) for an asset (and, inside new Worker(...), for a worker
// to bundle with its own assets), so the two are folded into that. And vite wraps each dynamic
// import (the core's and the networks' Node-only file reads) in a helper it declares as
// __vitePreload; a site's vite injects its own under that name into the same module, so ours is
// renamed.
const NESTED_URL = /new URL\(\s*(?:\/\*[^*]*\*\/\s*)?new URL\(\s*("[^"]+")\s*,\s*import\.meta\.url\s*\)\.href\s*,\s*(?:"" \+ )?import\.meta\.url\s*\)/g;
function bundlerFriendlyOutput(): Plugin {
  return {
    name: 'rignet-bundler-friendly-output',
    renderChunk: (code) => ({
      code: code.replace(NESTED_URL, 'new URL($1, import.meta.url)').replaceAll('__vitePreload', '__rignetPreload'),
      map: null,
    }),
  };
}

function browserBuild(): UserConfig {
  return {
    root: at('web'),
    base: './',
    publicDir: false,
    plugins: [bundlerFriendlyOutput()],
    assetsInclude: ['**/*.wasm', '**/*.onnx'],
    // As the app (vite.config.ts): one copy of onnxruntime's binary, the one the worker names.
    resolve: { conditions: ['onnxruntime-web-use-extern-wasm', ...defaultClientConditions] },
    worker: { format: 'es', plugins: () => [bundlerFriendlyOutput()] },
    build: {
      outDir: at('lib'),
      emptyOutDir: true,
      target: 'es2022',
      assetsInlineLimit: 0,
      // Unminified, as libraries ship (the site's bundler minifies): the minifier would write
      // new URL(`x`, import.meta.url) with a template literal, which bundlers do not take for an asset.
      minify: false,
      // No modulepreload polyfill: the site's own build decides how it preloads.
      modulePreload: false,
      chunkSizeWarningLimit: 2048,
      rollupOptions: {
        input: { rignet: at('web/src/embed/index.ts') },
        preserveEntrySignatures: 'strict',
        external: isThree,
        output: { entryFileNames: '[name].js' },
      },
    },
  };
}

function nodeBuild(): UserConfig {
  return {
    root: at('web'),
    publicDir: false,
    // The page's rigging worker (and with it onnxruntime's browser runtime) has no use in Node.
    plugins: [nodeBundleAssets((file) => file.startsWith(at('web/src/worker/')))],
    build: {
      ssr: true,
      ssrEmitAssets: true,
      assetsInlineLimit: 0,
      outDir: at('lib/node'),
      emptyOutDir: true,
      target: 'node20',
      rollupOptions: {
        input: { index: at('web/src/embed/node.ts'), cli: at('web/src/cli/main.ts') },
        output: { entryFileNames: '[name].js', chunkFileNames: 'chunks/[name]-[hash].js', assetFileNames: 'assets/[name][extname]' },
      },
    },
  };
}

export default defineConfig(({ mode }) => {
  if (mode === 'browser') return browserBuild();
  if (mode === 'node') return nodeBuild();
  throw new Error(`vite.lib.config.ts: --mode browser or --mode node, not "${mode}"`);
});
