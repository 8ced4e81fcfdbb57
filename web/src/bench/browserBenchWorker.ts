/**
 * The worker of `rignet bench --browser`: the pipeline runs in a Web Worker as in the app (the
 * app's rigWorker.ts), where onnxruntime may use threads; on a page's main thread its threaded
 * build cannot block and would hang. Loads the core and the networks as the app's worker does,
 * rigs the built-in sample once, untimed (the sizes then run on code already compiled; the first
 * rig after navigation is measured in the built app instead, cli/firstRigBench.ts), then times
 * each size, asking the page to measure memory after each (only the page can).
 *
 * The inputs come with 'start' (encodeMesh bytes per size, made outside the measured browser), or
 * else are made here from the sample (benchMeshes.ts).
 *
 * Messages: in {type: 'start', sizes, runs, sampleUrl, meshes?} and {type: 'measured', bytes, note};
 * out {type: 'progress', text}, {type: 'measure'}, {type: 'result', result}, {type: 'error', message}.
 */
import * as ort from 'onnxruntime-web/wasm';
import { loadCore } from '../core/loadCore';
import { loadNets } from '../nets/loadNets';
import { ortRuntimeFiles } from '../nets/ortRuntimeFiles';
import { openModel } from '../pipeline/openModel';
import { rig, type RigEnvironment } from '../rig/rig';
import { decodeMesh, meshOfSize } from './benchMeshes';
import type { BrowserBench, SizedTimings } from './benchReport';
import { benchPipeline } from './pipelineBench';

type Incoming =
  | { type: 'start'; sizes: number[]; runs: number; sampleUrl: string; meshes?: Record<number, ArrayBuffer> }
  | { type: 'measured'; bytes: number; note?: string };

const scope = self as unknown as Worker;
const post = (m: unknown) => scope.postMessage(m);
let measured: ((m: { bytes: number; note?: string }) => void) | undefined;

async function bench(sizes: number[], runs: number, sampleUrl: string, given: Record<number, ArrayBuffer> = {}): Promise<BrowserBench> {
  const threads = self.crossOriginIsolated ? Math.min(4, navigator.hardwareConcurrency || 1) : 1;
  ort.env.wasm.numThreads = threads;
  ort.env.wasm.wasmPaths = ortRuntimeFiles(self.location.href);
  post({ type: 'progress', text: `loading the core and the networks (${threads} onnxruntime threads)` });
  const core = await loadCore();
  post({ type: 'progress', text: 'core ready; loading the networks' });
  const nets = await loadNets(ort as never);
  const env: RigEnvironment = { core, nets };

  const bytes = await (await fetch(sampleUrl)).arrayBuffer();
  const sample = (await openModel([{ name: 'humanoid.glb', data: bytes }])).mesh;
  post({ type: 'progress', text: 'a first rig of the sample, untimed' });
  await rig(env, sample);

  const timed: SizedTimings[] = [];
  for (const target of sizes) {
    post({ type: 'progress', text: `${target} vertices, ${runs} runs` });
    const encoded = given[target];
    delete given[target];
    const mesh = encoded ? decodeMesh(encoded) : meshOfSize(core, sample, target);
    const t = await benchPipeline(env, mesh, runs);
    const memory = await new Promise<{ bytes: number; note?: string }>((resolve) => {
      measured = resolve;
      post({ type: 'measure' });
    });
    timed.push({ ...t, target, memoryMiB: memory.bytes / 2 ** 20, memoryNote: memory.note });
  }
  return {
    userAgent: navigator.userAgent, crossOriginIsolated: self.crossOriginIsolated, ortThreads: threads, sizes: timed, notes: [],
  };
}

scope.onmessage = (event: MessageEvent<Incoming>) => {
  const m = event.data;
  if (m.type === 'measured') {
    measured?.(m);
    return;
  }
  bench(m.sizes, m.runs, m.sampleUrl, m.meshes)
    .then((result) => post({ type: 'result', result }))
    .catch((e: unknown) => post({ type: 'error', message: e instanceof Error ? e.message : String(e) }));
};
