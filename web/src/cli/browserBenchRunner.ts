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
 *
 * Then the app path, in another fresh profile: the app itself (index.html, which opens the
 * built-in sample and loads the networks in its worker), the largest input written as a .glb and given to its file picker (the code a
 * dropped file takes: read, parse, show, merge), "Rig the model" clicked (the app's worker), the
 * rigged model built and drawn. Memory is the renderer's peak resident set, sampled from /proc
 * throughout (PeakSampler) and read at the end of each step.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { createServer as createNetServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encodeMesh, meshGlb, meshOfSize } from '../bench/benchMeshes.ts';
import type { AppBench, BrowserBench } from '../bench/benchReport.ts';
import { loadCore } from '../core/loadCore.ts';
import { openModelFiles } from './modelFiles.ts';
import { SAMPLE_PATH } from './rigCommand.ts';

const REPO_ROOT = fileURLToPath(new URL('../../..', import.meta.url));
export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--headless=new', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];
const BENCH_MODULE = '/src/bench/browserBench.ts';
// A small file of the site to open: the app itself would render (and compete for the cores).
const BLANK_PAGE = 'samples/humanoid_rig.txt';
const SAMPLE = '/samples/humanoid.glb';
/** Where the page fetches each size's input (+ the size); answered by this process, not vite. */
const MESH_URL = '/__rignet-bench/mesh-';

type ChromiumPeaks = { renderer: number; gpu: number };

/**
 * Peak resident sets of the Chromium using `profile`, sampled from /proc every `intervalMs`: the
 * largest renderer (the page; its dedicated workers run in the same process) and the GPU process.
 * Sampled, not read once at the end, because Chromium itself resets a process's VmHWM now and then
 * (its memory instrumentation), which would lose a peak reached before the reset. Between samples
 * VmHWM still catches what a sample would miss.
 */
class PeakSampler {
  private readonly peaks: ChromiumPeaks = { renderer: 0, gpu: 0 };
  private readonly pids = new Map<string, keyof ChromiumPeaks>();
  private lastScan = 0;
  private readonly timer: ReturnType<typeof setInterval>;

  constructor(private readonly profile: string, intervalMs = 100) {
    this.timer = setInterval(() => this.sample(), intervalMs);
  }

  /** The peaks so far, in bytes (0 where no such process was seen). */
  read(): ChromiumPeaks {
    this.sample();
    return { ...this.peaks };
  }

  stop(): void {
    clearInterval(this.timer);
  }

  private sample(): void {
    // New processes (a worker's renderer is the page's, but the GPU process starts late) every second.
    if (performance.now() - this.lastScan > 1000) this.scan();
    for (const [pid, kind] of this.pids) {
      try {
        const kb = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
        if (kb) this.peaks[kind] = Math.max(this.peaks[kind], Number(kb[1]) * 1024);
      } catch {
        this.pids.delete(pid); // the process ended
      }
    }
  }

  private scan(): void {
    this.lastScan = performance.now();
    for (const pid of readdirSync('/proc').filter((d) => /^\d+$/.test(d))) {
      if (this.pids.has(pid)) continue;
      try {
        const cmdline = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
        if (!cmdline.includes(this.profile)) continue;
        if (cmdline.includes('--type=renderer')) this.pids.set(pid, 'renderer');
        else if (cmdline.includes('--type=gpu-process')) this.pids.set(pid, 'gpu');
      } catch {
        // the process ended meanwhile
      }
    }
  }
}

export async function freePort(): Promise<number> {
  const server = createNetServer();
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  await new Promise((resolve) => server.close(resolve));
  return port;
}

/** The bench inputs as encodeMesh bytes, made from the built-in sample as the page would make
 * them, and the largest as a .glb for the app path. */
async function benchInputs(sizes: number[]): Promise<{ meshes: Map<number, Buffer>; glb: { size: number; bytes: Buffer } }> {
  const core = await loadCore();
  const sample = (await openModelFiles([SAMPLE_PATH])).mesh;
  const meshes = new Map<number, Buffer>();
  const largest = Math.max(...sizes);
  let glb: Buffer | undefined;
  for (const size of sizes) {
    const mesh = meshOfSize(core, sample, size);
    meshes.set(size, Buffer.from(encodeMesh(mesh)));
    if (size === largest) glb = Buffer.from(meshGlb(mesh, `bench-${size}`));
  }
  return { meshes, glb: { size: largest, bytes: glb! } };
}

export async function runBrowserBenchmark(sizes: number[], runs: number, timeoutMs = 1_800_000): Promise<BrowserBench> {
  const { meshes: inputs, glb } = await benchInputs(sizes);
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
    const sampler = new PeakSampler(profile);
    try {
      const page = context.pages()[0] ?? (await context.newPage());
      page.setDefaultTimeout(timeoutMs);
      // The page's progress lines ("bench: ...") and errors go to stderr.
      page.on('console', (m) => {
        if (m.text().startsWith('bench:') || m.type() === 'error') process.stderr.write(`browser: ${m.text()}\n`);
      });
      page.on('pageerror', (e) => process.stderr.write(`browser: ${e.message}\n`));
      await page.exposeFunction('rignetRendererPeakBytes', () => sampler.read().renderer);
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
      sampler.stop();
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
    process.stderr.write(`bench: the app on a dropped ${glb.size.toLocaleString('en')}-vertex .glb...\n`);
    try {
      result.app = await runApp(url, `bench-${glb.size}.glb`, glb.bytes, timeoutMs);
    } catch (error) {
      // The rows above stand; the report says the app path failed instead of leaving it out silently.
      result.notes.push(`the app path (bench-${glb.size}.glb dropped on the app, rigged, shown) FAILED: ${(error as Error).message}`);
    }
    return result;
  } finally {
    await server.close();
  }
}

/**
 * The app path in a fresh profile: the app page (it opens the built-in sample and its worker loads
 * the networks), then `bytes` given
 * to its file picker as `name` (what a drop does too: both call the same open()), "Rig the model",
 * and the rigged model drawn. The sampled peak is read at the end of each step; the last is the peak
 * of the whole visit. Times are wall clock from Node, so they include the page's waits.
 */
export async function runApp(url: string, name: string, bytes: Buffer, timeoutMs = 1_800_000): Promise<AppBench> {
  const { chromium } = await import('playwright-core');
  const profile = await mkdtemp(join(tmpdir(), 'rignet-bench-app-'));
  // A file on disk, as a user's drop gives the page: handed over by path, not as bytes through the
  // DevTools protocol (which would put a base64 copy into the measured page).
  const file = join(profile, name);
  await writeFile(file, bytes);
  const viewport = { width: 1280, height: 800 };
  const context = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, args: CHROMIUM_ARGS, viewport });
  const sampler = new PeakSampler(profile);
  const mib = (b: number) => b / 2 ** 20;
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.setDefaultTimeout(timeoutMs);
    page.on('console', (m) => {
      if (m.type() === 'error') process.stderr.write(`browser: ${m.text()}\n`);
    });
    page.on('pageerror', (e) => process.stderr.write(`browser: ${e.message}\n`));
    const body = (key: string) => page.evaluate((k) => document.body.dataset[k], key);
    const frames = () => page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.state === 'ready' && document.body.dataset.model === 'humanoid.glb');
    // The worker loads the networks from the page's first frame: waited for here, so the rig below
    // is the rig alone, as for a visitor who looked at the model first.
    await page.waitForFunction(() => document.body.dataset.networks === 'ready');
    const started = sampler.read();

    const t0 = performance.now();
    await page.setInputFiles('#file-input', file);
    await page.waitForFunction((n) => document.body.dataset.model === n || document.body.dataset.state === 'error', name);
    if ((await body('state')) !== 'ready') throw new Error(`bench app: ${name} did not open: ${await page.textContent('#status')}`);
    const openMs = performance.now() - t0;
    const opened = sampler.read();
    const stats = (await page.textContent('#status')) ?? '';

    const t1 = performance.now();
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' || document.body.dataset.rig === 'error');
    if ((await body('rig')) !== 'ready') throw new Error(`bench app: rigging ${name} failed: ${await page.textContent('#status')}`);
    await frames();
    const rigMs = performance.now() - t1;
    const rigged = sampler.read();
    // The status line after opening: "name · 1 mesh · 100,000 vertices · 199,996 triangles".
    const count = (label: string) => Number(new RegExp(`([\\d,]+) ${label}`).exec(stats)?.[1]?.replace(/,/g, '') ?? Number.NaN);
    return {
      fileName: name,
      fileBytes: bytes.byteLength,
      viewport: `${viewport.width} x ${viewport.height}`,
      vertices: count('vertices'),
      triangles: count('triangles'),
      joints: Number(await body('joints')),
      openMs,
      rigMs,
      startedMiB: mib(started.renderer),
      openedMiB: mib(opened.renderer),
      peakMiB: mib(rigged.renderer),
      gpuPeakMiB: rigged.gpu > 0 ? mib(rigged.gpu) : undefined,
    };
  } finally {
    sampler.stop();
    await context.close();
    await rm(profile, { recursive: true, force: true });
  }
}
