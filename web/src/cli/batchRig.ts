/**
 * The batch's scheduling: `jobs` worker threads (batchWorker.ts), each loading the core and the
 * networks once and rigging one file at a time, fed from one queue in list order. One bad file
 * never stops the batch:
 * - a file the pipeline refuses or fails on comes back as its line, and the worker goes on;
 * - a worker that dies on a file (an uncaught error, out of memory, a native abort) has that file
 *   reported failed (WORKER_EXIT) and is replaced by a fresh one for the rest;
 * - a file with no result within the per-file time limit is reported failed (TIMEOUT), its worker
 *   terminated and replaced.
 * Only a worker that cannot start (the networks missing) stops the batch: the files not yet
 * started are reported failed (WORKER_START), since every worker would fail the same way.
 * Lines come in the order the files finish. A worker's console output goes to stderr, so stdout
 * carries nothing but the lines.
 */
import { unlink } from 'node:fs/promises';
import { Worker } from 'node:worker_threads';
import { failedLine, type BatchLine } from './batchLine.ts';
import type { BatchInput } from './batchInputs.ts';
import { partialPath, type FromWorker, type ToWorker, type WorkerSetup } from './batchProtocol.ts';

export interface BatchRunOptions {
  /** Worker threads at once (fewer when fewer files). */
  jobs: number;
  /** Per-file time limit, from the file's hand-over to its worker. */
  timeoutMs: number;
  setup: WorkerSetup;
  /** Called with each file's line as it comes. */
  onLine(line: BatchLine): void;
}

/** A worker has at least this long to load the core and the networks (or the per-file limit, if longer). */
const MIN_START_MS = 120_000;

// The package's CLI runs built (the Node build points this URL at the worker's own chunk); in the
// repository it runs unbuilt through tsx (bin/rignet.mjs), and a worker thread does not inherit the
// loader that registered, so it registers tsx itself before importing its .ts entry.
const WORKER_ENTRY = new URL('./batchWorker.ts', import.meta.url).href;

function workerBoot(): string {
  if (!WORKER_ENTRY.endsWith('.ts')) return `import(${JSON.stringify(WORKER_ENTRY)})`;
  return `import(${JSON.stringify(import.meta.resolve('tsx/esm/api'))})
  .then(({ register }) => { register(); return import(${JSON.stringify(WORKER_ENTRY)}); })`;
}

const oneLine = (s: string) => s.replace(/\s*\n\s*/g, '; ');

/** Rigs `inputs` on `jobs` workers; resolves with every file's line once all have one. */
export function runBatch(inputs: readonly BatchInput[], options: BatchRunOptions): Promise<BatchLine[]> {
  const queue = [...inputs];
  const lines: BatchLine[] = [];
  let live = 0;
  let startFailure: string | undefined;
  let done: (lines: BatchLine[]) => void;
  const finished = new Promise<BatchLine[]>((resolve) => { done = resolve; });
  const report = (line: BatchLine) => {
    lines.push(line);
    options.onLine(line);
  };
  const settle = () => {
    if (live > 0 || (queue.length > 0 && startFailure === undefined)) return;
    for (const input of queue.splice(0)) report(failedLine(input, 'WORKER_START', startFailure!, 0));
    done(lines);
  };

  const spawn = () => {
    live++;
    const worker = new Worker(workerBoot(), { eval: true, workerData: options.setup, stdout: true });
    worker.stdout.on('data', (chunk: Buffer) => process.stderr.write(chunk));
    let ready = false, stopping = false;
    let crash: Error | undefined;
    let current: { input: BatchInput; started: number; timer: NodeJS.Timeout } | undefined;
    const elapsed = () => (current ? (performance.now() - current.started) / 1000 : 0);
    const stop = () => {
      stopping = true;
      void worker.terminate();
    };
    /** The current file failed with its worker: report it, drop a half-written output. */
    const lose = (code: 'TIMEOUT' | 'WORKER_EXIT', reason: string) => {
      const { input, timer } = current!;
      clearTimeout(timer);
      report(failedLine(input, code, reason, elapsed()));
      current = undefined;
      void unlink(partialPath(input.output)).catch(() => undefined);
    };
    const startTimer = setTimeout(() => {
      startFailure ??= `the rigging worker did not start within ${Math.max(MIN_START_MS, options.timeoutMs) / 1000} s`;
      stop();
    }, Math.max(MIN_START_MS, options.timeoutMs));
    const next = () => {
      const input = queue.shift();
      if (input === undefined || startFailure !== undefined) {
        if (input !== undefined) queue.unshift(input);
        stop();
        return;
      }
      const timer = setTimeout(() => {
        lose('TIMEOUT', `no result within the per-file time limit of ${options.timeoutMs / 1000} s; its worker was stopped`);
        stop();
      }, options.timeoutMs);
      current = { input, started: performance.now(), timer };
      worker.postMessage({ type: 'rig', input } satisfies ToWorker);
    };
    worker.on('message', (message: FromWorker) => {
      if (message.type === 'ready') {
        clearTimeout(startTimer);
        ready = true;
        next();
      } else if (message.type === 'start-failed') {
        clearTimeout(startTimer);
        startFailure ??= `the rigging worker could not start: ${message.reason}`;
        stop();
      } else if (current) {
        clearTimeout(current.timer);
        report(message.line);
        current = undefined;
        next();
      }
    });
    worker.on('error', (error) => { crash = error; });
    worker.on('exit', (code) => {
      clearTimeout(startTimer);
      live--;
      const why = crash ? oneLine(crash.message) : `exit code ${code}`;
      if (current) lose('WORKER_EXIT', `its worker stopped while rigging it (${why}); a new worker goes on with the rest`);
      else if (!ready && !stopping) startFailure ??= `the rigging worker stopped before it was ready (${why})`;
      if (queue.length > 0 && startFailure === undefined && live < options.jobs) spawn();
      settle();
    });
  };

  for (let i = 0; i < Math.min(options.jobs, queue.length); i++) spawn();
  settle();
  return finished;
}
