/**
 * Node side of `rignet bench --browser`: serves the app's sources with vite (the repository's
 * vite.config.ts, so the same headers, cross-origin isolation and onnxruntime files as the app),
 * opens headless Chromium (/usr/bin/chromium through playwright-core; never downloaded) on a page
 * of that origin and runs web/src/bench/browserBench.ts in it.
 *
 * A first, throw-away browser profile loads the modules once so vite has transformed them and
 * optimised its dependencies; the measured run then uses a fresh profile (empty HTTP and Cache API
 * caches), so its first rig pays the downloads and compiles a first visit pays, but not vite's
 * one-off transforms.
 *
 * The inputs of each size are made here, in Node (benchMeshes.ts on the same wasm core, so the
 * same meshes), and served to the page: making the 100K one would otherwise grow the measured
 * renderer by more than rigging it does.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { createServer as createNetServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encodeMesh, meshOfSize } from '../bench/benchMeshes.ts';
import type { BrowserBench } from '../bench/benchReport.ts';
import { loadCore } from '../core/loadCore.ts';
import { extractMesh } from '../load/extractMesh.ts';
import { readModel } from './modelFiles.ts';
import { SAMPLE_PATH } from './rigCommand.ts';

const REPO_ROOT = fileURLToPath(new URL('../../..', import.meta.url));
const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const CHROMIUM_ARGS = [
  '--headless=new', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];
const BENCH_MODULE = '/src/bench/browserBench.ts';
// A small file of the site to open: the app itself would render (and compete for the cores).
const BLANK_PAGE = 'samples/humanoid_rig.txt';
const SAMPLE = '/samples/humanoid.glb';
/** Where the page fetches each size's input (+ the size); answered by this process, not vite. */
const MESH_URL = '/__rignet-bench/mesh-';

/** Largest VmHWM (peak resident set) among the renderer processes of the Chromium using `profile`. */
function rendererPeakBytes(profile: string): number {
  let peak = 0;
  for (const pid of readdirSync('/proc').filter((d) => /^\d+$/.test(d))) {
    try {
      const cmdline = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
      if (!cmdline.includes('--type=renderer') || !cmdline.includes(profile)) continue;
      const kb = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
      if (kb) peak = Math.max(peak, Number(kb[1]) * 1024);
    } catch {
      // the process ended meanwhile
    }
  }
  return peak;
}

async function freePort(): Promise<number> {
  const server = createNetServer();
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  await new Promise((resolve) => server.close(resolve));
  return port;
}

/** The bench inputs as encodeMesh bytes, made from the built-in sample as the page would make them. */
async function benchInputs(sizes: number[]): Promise<Map<number, Buffer>> {
  const core = await loadCore();
  const e = extractMesh((await readModel([SAMPLE_PATH])).object, { weld: 'all' });
  const sample = { positions: e.positions, faces: Int32Array.from(e.indices) };
  return new Map(sizes.map((size) => [size, Buffer.from(encodeMesh(meshOfSize(core, sample, size)))]));
}

export async function runBrowserBenchmark(sizes: number[], runs: number, timeoutMs = 1_800_000): Promise<BrowserBench> {
  const inputs = await benchInputs(sizes);
  const { createServer } = await import('vite');
  const { chromium } = await import('playwright-core');
  const port = await freePort();
  const server = await createServer({
    configFile: join(REPO_ROOT, 'vite.config.ts'),
    root: join(REPO_ROOT, 'web'),
    logLevel: 'warn',
    clearScreen: false,
    server: { host: '127.0.0.1', port, strictPort: true, open: false, hmr: false },
  });
  await server.listen();
  const url = `http://127.0.0.1:${port}/`;
  const run = async (measure: boolean): Promise<BrowserBench | undefined> => {
    const profile = await mkdtemp(join(tmpdir(), 'rignet-bench-chromium-'));
    const context = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, args: CHROMIUM_ARGS });
    try {
      const page = context.pages()[0] ?? (await context.newPage());
      page.setDefaultTimeout(timeoutMs);
      // The page's progress lines ("bench: ...") and errors go to stderr.
      page.on('console', (m) => {
        if (m.text().startsWith('bench:') || m.type() === 'error') process.stderr.write(`browser: ${m.text()}\n`);
      });
      page.on('pageerror', (e) => process.stderr.write(`browser: ${e.message}\n`));
      await page.exposeFunction('rignetRendererPeakBytes', () => rendererPeakBytes(profile));
      await context.route(`**${MESH_URL}*`, (route) => {
        const bytes = inputs.get(Number(new URL(route.request().url()).pathname.slice(MESH_URL.length)));
        return bytes ? route.fulfill({ body: bytes, contentType: 'application/octet-stream' }) : route.fulfill({ status: 404 });
      });
      page.on('response', (r) => {
        if (r.status() >= 400) process.stderr.write(`browser: HTTP ${r.status()} ${r.url()}\n`);
      });
      await page.goto(url + BLANK_PAGE);
      return await page.evaluate(async ({ module, sizes, runs, sample, meshUrl, measure }) => {
        const m = await import(/* @vite-ignore */ module);
        return measure ? m.runBrowserBench(sizes, runs, sample, meshUrl) : undefined;
      }, { module: BENCH_MODULE, sizes, runs, sample: SAMPLE, meshUrl: MESH_URL, measure });
    } finally {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    }
  };
  try {
    // Warm vite (a dependency re-optimisation may reload the page once: try twice).
    await run(false).catch(() => run(false));
    const result = await run(true);
    if (!result) throw new Error('bench: the browser returned no result');
    result.notes.unshift(`served by the vite dev server (unbundled modules, ${url}); modules transformed before the measured profile opened.`);
    return result;
  } finally {
    await server.close();
  }
}
