/**
 * The page side of `rignet bench --browser`, loaded into a headless Chromium page from the vite
 * dev server (web/src/cli/browserBenchRunner.ts drives it): fetches the inputs the runner made
 * (`meshUrl`: each size's encodeMesh bytes at meshUrl + size), starts browserBenchWorker.ts and
 * hands them over (transferred, not copied), relays its progress to the console, reports memory
 * when the worker asks, and resolves to the worker's measurements. Without meshUrl the worker
 * makes the inputs itself (and the memory figures then include that).
 */
import type { BrowserBench } from './benchReport';

export async function runBrowserBench(sizes: number[], runs: number, sampleUrl: string, meshUrl?: string): Promise<BrowserBench> {
  const meshes: Record<number, ArrayBuffer> = {};
  if (meshUrl) {
    for (const size of sizes) {
      const response = await fetch(`${meshUrl}${size}`);
      if (!response.ok) throw new Error(`bench: ${meshUrl}${size}: HTTP ${response.status}`);
      meshes[size] = await response.arrayBuffer();
    }
  }
  const worker = new Worker(new URL('./browserBenchWorker.ts', import.meta.url), { type: 'module' });
  return new Promise<BrowserBench>((resolve, reject) => {
    worker.onerror = (e) => reject(new Error(`bench worker: ${e.message}`));
    worker.onmessage = async (event: MessageEvent) => {
      const m = event.data;
      if (m.type === 'progress') console.log(`bench: ${m.text}`);
      else if (m.type === 'measure') worker.postMessage({ type: 'measured', ...(await pageMemory()) });
      else if (m.type === 'error') reject(new Error(m.message));
      else if (m.type === 'result') {
        const result = m.result as BrowserBench;
        result.notes.push(result.sizes.some((s) => s.memoryNote)
          ? 'memory: performance.memory.usedJSHeapSize of the page (its JS heap only: the peak of the renderer process was not available).'
          : 'memory: peak resident memory of the renderer process running the page and its worker (its VmHWM, sampled every 100 ms from Node: Chromium resets it now and then), up to the end of each size; a peak so far, so it covers every size up to that row.');
        result.notes.push(meshUrl
          ? 'inputs made outside the measured browser (in Node, by the same benchMeshes.ts on the same core) and handed to the worker as bytes: the memory is the pipeline\'s, not that of making the inputs.'
          : 'inputs made in the measured worker: the memory includes making them (for 100K, simplifying a 320K-vertex subdivision).');
        resolve(result);
      }
    };
    worker.postMessage({ type: 'start', sizes, runs, sampleUrl, meshes }, Object.values(meshes));
  }).finally(() => worker.terminate());
}

/** The renderer's peak resident memory, from the Node side (exposed by browserBenchRunner.ts), else
 * the page's JS heap (performance.memory: Chromium only, the page's heap without the worker's). */
async function pageMemory(): Promise<{ bytes: number; note?: string }> {
  const fromNode = (self as unknown as { rignetRendererPeakBytes?: () => Promise<number> }).rignetRendererPeakBytes;
  if (fromNode) {
    const bytes = await fromNode();
    if (Number.isFinite(bytes) && bytes > 0) return { bytes };
  }
  const p = performance as Performance & { memory?: { usedJSHeapSize: number } };
  return { bytes: p.memory?.usedJSHeapSize ?? Number.NaN, note: 'JS heap only' };
}
