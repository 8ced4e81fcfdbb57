/**
 * The browser side of `rignet bench --browser`: loaded into a headless Chromium page from the
 * vite dev server (web/src/cli/browserBenchRunner.ts drives it). Loads the core and the networks as
 * the app's worker does (onnxruntime-web/wasm, threads when cross-origin isolated, the runtime
 * served by the site), rigs the built-in sample once (the first rig after page load, measured from
 * navigation start), then times the pipeline per size like the Node benchmark.
 */
import * as ort from 'onnxruntime-web/wasm';
import { loadCore } from '../core/loadCore';
import { extractMesh } from '../load/extractMesh';
import { parseModel } from '../load/loadModel';
import { loadNets } from '../nets/loadNets';
import { rig, type RigEnvironment } from '../rig/rig';
import type { TriangleMesh } from '../rig/types';
import { meshOfSize } from './benchMeshes';
import type { BrowserBench, SizedTimings } from './benchReport';
import { benchPipeline } from './pipelineBench';

const MEMORY_TIMEOUT_MS = 20_000;

export async function runBrowserBench(sizes: number[], runs: number, sampleUrl: string): Promise<BrowserBench> {
  const threads = self.crossOriginIsolated ? Math.min(4, navigator.hardwareConcurrency || 1) : 1;
  ort.env.wasm.numThreads = threads;
  ort.env.wasm.wasmPaths = new URL('/ort/', location.href).href;
  const [core, nets] = await Promise.all([loadCore(), loadNets(ort as never)]);
  const environmentReadyMs = performance.now();
  const env: RigEnvironment = { core, nets };

  const bytes = await (await fetch(sampleUrl)).arrayBuffer();
  const extracted = extractMesh((await parseModel([{ name: 'humanoid.glb', data: bytes }])).object, { weld: 'all' });
  const sample: TriangleMesh = { positions: extracted.positions, faces: Int32Array.from(extracted.indices) };
  await rig(env, sample);
  const firstRigMs = performance.now();

  const timed: SizedTimings[] = [];
  const notes: string[] = [];
  for (const target of sizes) {
    const mesh = meshOfSize(core, sample, target);
    const t = await benchPipeline(env, mesh, runs);
    const memory = await pageMemory();
    timed.push({ ...t, target, memoryMiB: memory.bytes / 2 ** 20, memoryNote: memory.note });
  }
  if (timed.some((t) => t.memoryNote === 'JS heap only')) {
    notes.push('memory: performance.memory.usedJSHeapSize (the JS heap; wasm memories are not included) where measureUserAgentSpecificMemory did not answer.');
  } else {
    notes.push('memory: performance.measureUserAgentSpecificMemory() after each size (JS heaps and wasm memories of the page, which only grow).');
  }
  return { userAgent: navigator.userAgent, crossOriginIsolated: self.crossOriginIsolated, ortThreads: threads, environmentReadyMs, firstRigMs, firstRigVertices: sample.positions.length / 3, sizes: timed, notes };
}

async function pageMemory(): Promise<{ bytes: number; note?: string }> {
  const p = performance as Performance & {
    measureUserAgentSpecificMemory?: () => Promise<{ bytes: number }>;
    memory?: { usedJSHeapSize: number };
  };
  if (p.measureUserAgentSpecificMemory && self.crossOriginIsolated) {
    const timeout = new Promise<undefined>((resolve) => setTimeout(() => resolve(undefined), MEMORY_TIMEOUT_MS));
    const result = await Promise.race([p.measureUserAgentSpecificMemory().catch(() => undefined), timeout]);
    if (result) return { bytes: result.bytes };
  }
  return { bytes: p.memory?.usedJSHeapSize ?? Number.NaN, note: 'JS heap only' };
}
