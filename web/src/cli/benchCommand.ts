/**
 * `rignet bench`: per-stage timings and peak memory of the pipeline on the built-in sample made
 * into ~1K, 5K, 20K and 100K-vertex inputs (benchMeshes.ts), in Node and, with --browser, in
 * headless Chromium; artefact sizes; and the core steps one by one (`rignet bench core`: wasm under
 * Node beside the native binary when it is built). Medians of --runs runs. `rignet bench memory`:
 * the memory estimate (rig/memoryEstimate.ts) beside the real peak per stage, on ~1K to 1M-vertex
 * inputs, written into its own section of the markdown file (the rest of the file is kept).
 * `rignet bench first-rig`: the first rig after navigation in the built app (firstRigBench.ts),
 * likewise; `rignet bench browser`: the pipeline in headless Chromium (browserBenchRunner.ts),
 * likewise.
 *
 * Each size runs in its own child process (`rignet bench --size N`), so its peak resident memory is
 * that size's alone and one size's garbage never slows the next. The parent makes each input and
 * hands it over as a file (`--mesh FILE`): making the 100K one (simplifying a 320K-vertex
 * subdivision) would otherwise dominate the child's peak.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { TriangleMesh } from '../base/types.ts';
import { BENCH_SIZES, decodeMesh, encodeMesh, meshGlb, meshOfSize } from '../bench/benchMeshes.ts';
import { BROWSER_HEADING, formatBenchMarkdown, formatBrowserSection, formatMemorySection, keepOtherSections, MEMORY_HEADING, spliceSection, type BenchReport, type SizedTimings } from '../bench/benchReport.ts';
import { benchScenes } from '../bench/benchScenes.ts';
import { benchCoreSteps, type CoreStepTiming } from '../bench/coreStepsBench.ts';
import { installWasmMemoryProbe, measureMemory, type MemoryRun } from '../bench/memoryBench.ts';
import { benchPipeline } from '../bench/pipelineBench.ts';
import { loadCore } from '../core/loadCore.ts';
import { runBrowserBenchmark } from './browserBenchRunner.ts';
import { benchFirstRig, runFirstRigBench } from './firstRigBench.ts';
import { numberOption, UsageError, type ParsedCommand } from './cliArgs.ts';
import { runCliWallClockBench } from './cliWallClockBench.ts';
import { openModelFiles, parseQuietly, readModelFiles, writeOutput } from './modelFiles.ts';
import { nodeEnvironment, nodeRuntime } from '../pipeline/nodeEnvironment.ts';
import { SAMPLE_PATH } from './rigCommand.ts';
import { formatRunHeader, runInfo, runInfoLines } from './runHeader.ts';

const REPO = fileURLToPath(new URL('../../../', import.meta.url));
const BIN = join(REPO, 'bin/rignet.mjs');
const NATIVE_BENCH = join(REPO, 'wasm/build/native/rignet_core_bench');
const CHILD_TIMEOUT_MS = 1_800_000;

/** `rignet bench memory`'s cases: ~1K to 1M vertices with the networks' joints, and two with a
 * chain of many joints (the J x J and V x J terms). */
export const MEMORY_CASES = ['1000', '10000', '100000', '1000000', '100000x200', '1000000x200'];

export const BENCH_DETAILS = [
  '  core               only the core steps, wasm under Node (and native when wasm/build/native/rignet_core_bench exists)',
  '  memory             only the memory estimate against the real peak per stage (open, rig, write a GLB), each case in its',
  `                     own process; --sizes cases: N vertices, or NxJ for a chain of J joints (default ${MEMORY_CASES.join(',')});`,
  '                     with --md, replaces its section of the file and keeps the rest',
  '  first-rig          only the first rig after navigation: the production build served statically, --runs visits in fresh',
  '                     headless Chromium profiles; with --md, replaces its section of the file and keeps the rest',
  '  browser            only the pipeline in headless Chromium (--sizes, then the app on the largest as a dropped .glb);',
  '                     with --md, replaces its section of the file and keeps the rest',
  '  cli                only the CLI\'s wall clock from outside the process: a fresh `rignet rig` per run, built and',
  '                     unbuilt, on 1.2K and 80K vertices and the sample; with --md, replaces its section of the file',
  '  --runs N           runs per measurement; the median is reported (default 3)',
  `  --sizes LIST       comma-separated vertex counts (default ${BENCH_SIZES.join(',')})`,
  '  --browser          also time the pipeline in headless Chromium (/usr/bin/chromium), the first rig after navigation (first-rig),',
  '                     and the app itself on the largest size as a dropped .glb (open, rig, show: its peak memory)',
  '  --no-core          skip the core steps section',
  '  --json FILE        write the measurements as JSON',
  '  --md FILE          write the markdown report (docs/BENCHMARKS.md)',
  '  --size N           time one size in this process and print one JSON line (what each size\'s child runs)',
  '  --mesh FILE        with --size: the input, as the parent made it (bench/benchMeshes.ts encodeMesh)',
];

export const BENCH_OPTIONS = {
  runs: { type: 'string' }, sizes: { type: 'string' }, browser: { type: 'boolean' }, 'no-core': { type: 'boolean' },
  json: { type: 'string' }, md: { type: 'string' }, size: { type: 'string' }, mesh: { type: 'string' }, joints: { type: 'string' },
} as const;

export async function runBench(args: ParsedCommand): Promise<number> {
  const v = args.values;
  const sub = args.positionals[0];
  if (!existsSync(join(REPO, 'vite.config.ts'))) throw new UsageError('bench measures a checkout of the rignet-web repository (it builds the app, drives Chromium and runs the native bench): run it there');
  if (args.positionals.length > 1 || (sub !== undefined && !['core', 'memory', 'first-rig', 'browser', 'cli'].includes(sub))) throw new UsageError(`bench: unexpected argument ${args.positionals.at(-1)} (only "core", "memory", "first-rig", "browser" or "cli")`);
  if (sub === 'memory') return runMemoryBench(v);
  const runs = Math.floor(numberOption('bench', 'runs', v.runs, 3, 1, 1000));
  if (sub === 'cli') return runCliWallClockBench(runs, typeof v.md === 'string' ? v.md : undefined);
  if (sub === 'first-rig') return runFirstRigBench(runs, typeof v.md === 'string' ? v.md : undefined, typeof v.json === 'string' ? v.json : undefined);
  if (v.size !== undefined) return childSize(Math.floor(numberOption('bench', 'size', v.size, 0, 0, 2_000_000)), runs, typeof v.mesh === 'string' ? v.mesh : undefined);
  const sizes = typeof v.sizes === 'string' ? v.sizes.split(',').map((s) => Math.floor(numberOption('bench', 'sizes', s.trim(), 0, 100, 2_000_000))) : BENCH_SIZES;
  if (sub === 'browser') return runBrowserSection(sizes, runs, typeof v.md === 'string' ? v.md : undefined, typeof v.json === 'string' ? v.json : undefined);

  const info = runInfo();
  const report: BenchReport = { header: formatRunHeader(sub === 'core' ? 'Benchmarks: core steps' : 'Benchmarks', info), artefacts: artefacts(), notes: [] };
  if (sub !== 'core') {
    report.node = await nodePipeline(sizes, runs);
    if (v.browser) {
      process.stderr.write('bench: headless Chromium...\n');
      report.firstRig = await benchFirstRig(runs);
      report.browser = await runBrowserBenchmark(sizes, runs);
    }
    report.notes.push('Inputs: the built-in humanoid sample (web/public/samples/humanoid.glb) simplified (rn_simplify) or midpoint-subdivided then simplified to each size (web/src/bench/benchMeshes.ts); deterministic. Made by the bench\'s own process and handed to the measured ones (the Node child of each size, the browser\'s worker) as bytes, so the memory figures are the pipeline\'s, not those of making the inputs.',
      'Stages as RigSession times them; core calls by a timing proxy around the core (web/src/bench/timedCore.ts); "not core" is the networks (onnxruntime-web, wasm) and the TypeScript around them.',
      `Machine shared with other jobs while measured; medians of ${runs} runs.`);
  }
  if (sub === 'core' || !v['no-core']) report.core = await coreSteps(runs);

  if (typeof v.json === 'string') await writeOutput(v.json, JSON.stringify({ info, ...report }, null, 1) + '\n');
  let md = formatBenchMarkdown(report);
  const doc = typeof v.md === 'string' && existsSync(v.md) ? readFileSync(v.md, 'utf8') : '';
  md = keepOtherSections(md, doc, report);
  if (typeof v.md === 'string') await writeOutput(v.md, md);
  else process.stdout.write(md);
  return 0;
}

/** `rignet bench browser`: the browser section alone; with `md`, put in place of that file's own
 * (the rest of the file is kept). */
async function runBrowserSection(sizes: number[], runs: number, md?: string, json?: string): Promise<number> {
  const info = runInfo();
  const loadAverage = loadavg();
  const browser = await runBrowserBenchmark(sizes, runs);
  if (json !== undefined) await writeOutput(json, JSON.stringify({ info, loadAverage, browser }, null, 1) + '\n');
  const section = formatBrowserSection(browser, [...runInfoLines(info), `- medians of ${runs} runs; load average ${loadAverage.map((l) => l.toFixed(2)).join(' / ')} (1 / 5 / 15 min) as they began`]);
  if (md === undefined) process.stdout.write(section.join('\n') + '\n');
  else await writeOutput(md, spliceSection(existsSync(md) ? readFileSync(md, 'utf8') : '# Benchmarks\n', BROWSER_HEADING, section));
  return 0;
}

/** One size in this process: one JSON line on stdout (size 0: only load the environment). */
async function childSize(size: number, runs: number, meshFile?: string): Promise<number> {
  const t0 = performance.now();
  const env = await nodeEnvironment();
  const environmentMs = performance.now() - t0;
  let timings: SizedTimings | undefined;
  if (size > 0) {
    const mesh = meshFile ? decodeMesh(readFileSync(meshFile)) : meshOfSize(env.core, await sampleMesh(), size);
    timings = { ...(await benchPipeline(env, mesh, runs)), target: size };
  }
  const peakRssMiB = process.resourceUsage().maxRSS / 1024;
  process.stdout.write(JSON.stringify({ environmentMs, peakRssMiB, timings }) + '\n');
  return 0;
}

function child(size: number, runs: number, meshFile?: string): { environmentMs: number; peakRssMiB: number; timings?: SizedTimings } {
  process.stderr.write(`bench: ${size ? `${size.toLocaleString('en')} vertices` : 'environment only'} (${runs} runs)...\n`);
  const r = spawnSync(process.execPath, [BIN, 'bench', '--size', String(size), '--runs', String(runs), ...(meshFile ? ['--mesh', meshFile] : [])], {
    encoding: 'utf8', timeout: CHILD_TIMEOUT_MS, stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 1 << 26,
  });
  const line = r.stdout?.trim().split('\n').at(-1);
  if (r.status !== 0 || !line) throw new Error(`bench: the ${size}-vertex run failed (exit ${r.status ?? r.signal})`);
  return JSON.parse(line);
}

async function nodePipeline(sizes: number[], runs: number): Promise<NonNullable<BenchReport['node']>> {
  const baseline = child(0, runs);
  const rows: SizedTimings[] = [];
  const core = await loadCore();
  const sample = await sampleMesh();
  const dir = mkdtempSync(join(tmpdir(), 'rignet-bench-'));
  try {
    for (const size of sizes) {
      const file = join(dir, `mesh-${size}.bin`);
      writeFileSync(file, encodeMesh(meshOfSize(core, sample, size)));
      const c = child(size, runs, file);
      rows.push({ ...c.timings!, peakRssMiB: c.peakRssMiB });
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  // The children resolve the runtime as this process does (the same environment).
  return { environmentMs: baseline.environmentMs, baselineRssMiB: baseline.peakRssMiB, sizes: rows, runtime: (await nodeRuntime()).name };
}

async function coreSteps(runs: number): Promise<NonNullable<BenchReport['core']>> {
  const core = await loadCore();
  const wasm: CoreStepTiming[] = [];
  for (const scene of benchScenes()) {
    process.stderr.write(`bench core: ${scene.name}, ${(scene.mesh.positions.length / 3).toLocaleString('en')} vertices (wasm)...\n`);
    wasm.push(...benchCoreSteps(core, scene, runs));
  }
  // The whole pipeline on each scene at its 40 bones (the issue's "5K vertices, 40 bones" case).
  const env = await nodeEnvironment();
  const scenes: NonNullable<NonNullable<BenchReport['core']>['scenes']> = [];
  for (const scene of benchScenes()) {
    process.stderr.write(`bench core: the pipeline on ${scene.name}, ${(scene.mesh.positions.length / 3).toLocaleString('en')} vertices, ${scene.parents.length} bones...\n`);
    const timings = await benchPipeline(env, scene.mesh, runs, scene);
    scenes.push({ ...timings, vertexBudget: env.nets.features.vertex_budget, scene: scene.name });
  }
  let native: CoreStepTiming[] = [];
  let nativeNote = 'No native figures: wasm/build/native/rignet_core_bench is not built (scripts/build-native).';
  if (existsSync(NATIVE_BENCH)) {
    process.stderr.write('bench core: native binary...\n');
    try {
      const text = execFileSync(NATIVE_BENCH, [], { encoding: 'utf8', timeout: 600_000 });
      native = text.split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l) as CoreStepTiming);
      nativeNote = 'Native: wasm/build/native/rignet_core_bench (median of 3, its own timer), run right after the wasm steps.';
    } catch (error) {
      nativeNote = `The native benchmark failed: ${(error as Error).message.split('\n')[0]}`;
    }
  }
  return { wasm, native, nativeNote, scenes };
}

type BenchValues = ParsedCommand['values'];

/** `rignet bench memory`: each case in a child (`--size N --mesh FILE.glb [--joints J]`), the parent
 * making the inputs (the sample at each size, as a GLB) so that the child's memory is the rig's. */
async function runMemoryBench(v: BenchValues): Promise<number> {
  if (typeof v.mesh === 'string') {
    const joints = v.joints === undefined ? undefined : Math.floor(numberOption('bench', 'joints', v.joints, 0, 1, 4096));
    const mesh = v.mesh;
    const probe = installWasmMemoryProbe();  // before the core and onnxruntime make their memories
    const env = await nodeEnvironment();
    const run = await measureMemory(env, () => readModelFiles([mesh]), probe, parseQuietly, joints);
    process.stdout.write(JSON.stringify(run) + '\n');
    return 0;
  }
  const cases = (typeof v.sizes === 'string' ? v.sizes.split(',') : MEMORY_CASES).map((c) => {
    const [n, j] = c.trim().split('x');
    return {
      size: Math.floor(numberOption('bench', 'sizes', n, 0, 100, 16_000_000)),
      joints: j === undefined ? undefined : Math.floor(numberOption('bench', 'sizes', j, 0, 1, 4096)),
    };
  });
  const info = runInfo();
  const core = await loadCore();
  const sample = await sampleMesh();
  const dir = mkdtempSync(join(tmpdir(), 'rignet-bench-memory-'));
  const runs: MemoryRun[] = [];
  const made = new Map<number, string>();
  try {
    for (const c of cases) {
      let file = made.get(c.size);
      if (!file) {
        file = join(dir, `mesh-${c.size}.glb`);
        writeFileSync(file, meshGlb(meshOfSize(core, sample, c.size)));
        made.set(c.size, file);
      }
      process.stderr.write(`bench memory: ${c.size.toLocaleString('en')} vertices${c.joints ? `, a chain of ${c.joints} joints` : ''}...\n`);
      const r = spawnSync(process.execPath, ['--expose-gc', BIN, 'bench', 'memory', '--mesh', file, ...(c.joints ? ['--joints', String(c.joints)] : [])], {
        encoding: 'utf8', timeout: CHILD_TIMEOUT_MS, stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 1 << 26,
      });
      const line = r.stdout?.trim().split('\n').at(-1);
      if (r.status !== 0 || !line) throw new Error(`bench memory: the ${c.size}-vertex run failed (exit ${r.status ?? r.signal})`);
      runs.push(JSON.parse(line) as MemoryRun);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  const section = formatMemorySection({ info: runInfoLines(info), runs });
  if (typeof v.json === 'string') await writeOutput(v.json, JSON.stringify({ info, runs }, null, 1) + '\n');
  if (typeof v.md === 'string') {
    const doc = existsSync(v.md) ? readFileSync(v.md, 'utf8') : '# Benchmarks\n';
    await writeOutput(v.md, spliceSection(doc, MEMORY_HEADING, section));
  } else process.stdout.write(section.join('\n') + '\n');
  return 0;
}

function artefacts(): { name: string; bytes: number }[] {
  const files: string[] = [];
  const onnx = join(REPO, 'models/onnx');
  if (existsSync(onnx)) files.push(...readdirSync(onnx).filter((f) => f.endsWith('.onnx')).sort().map((f) => `models/onnx/${f}`));
  files.push('wasm/dist/rignet_core.wasm', 'wasm/dist/rignet_core.mjs',
    'node_modules/onnxruntime-web/dist/ort-wasm-simd-threaded.wasm', 'node_modules/onnxruntime-web/dist/ort-wasm-simd-threaded.mjs');
  return files.filter((f) => existsSync(join(REPO, f))).map((name) => ({ name, bytes: statSync(join(REPO, name)).size }));
}

async function sampleMesh(): Promise<TriangleMesh> {
  return (await openModelFiles([SAMPLE_PATH])).mesh;
}
