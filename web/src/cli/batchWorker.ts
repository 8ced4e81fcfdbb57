/**
 * The worker thread's side of a batch (batchRig.ts starts it; batchProtocol.ts is what they say):
 * loads the core and the networks once, then rigs one file per message exactly as the single-file
 * `rignet rig` does (rigToFile), and answers with the file's line. A refused or failed file is a
 * line, never a dead worker; only a crash or a hang ends the thread, and the scheduler replaces it.
 *
 * Test hook, honoured only here: RIGNET_BATCH_FAULT="crash:NAME,hang:NAME" makes the worker throw
 * an uncaught error (crash) or block forever (hang) on the file named NAME (its base name), so the
 * tests can check that the batch reports that file failed and goes on; "start" makes every worker
 * fail to start, as with the networks missing.
 */
import { mkdir, rename, writeFile } from 'node:fs/promises';
import { basename, dirname } from 'node:path';
import { parentPort, workerData } from 'node:worker_threads';
import { installNodeExportPolyfills } from '../export/nodeExportPolyfills.ts';
import { networkRigger } from '../pipeline/rigger.ts';
import { errorToLine, okLine, type BatchLine } from './batchLine.ts';
import type { BatchInput } from './batchInputs.ts';
import { partialPath, type FromWorker, type ToWorker, type WorkerSetup } from './batchProtocol.ts';
import { errorLine } from './exitCode.ts';
import { readModelFiles } from './modelFiles.ts';
import { nodeEnvironment, setNodeRuntimeThreads } from '../pipeline/nodeEnvironment.ts';
import { avatarRequest, rigOptions, rigToFile } from './rigCommand.ts';
import { mentionedSideFiles } from './sideFiles.ts';

const port = parentPort!;
const setup = workerData as WorkerSetup;
const post = (message: FromWorker) => port.postMessage(message);

/** Writes the output whole or not at all (a later run skips an output that exists). */
async function writeWhole(path: string, data: ArrayBuffer): Promise<void> {
  await mkdir(dirname(path), { recursive: true });
  await writeFile(partialPath(path), new Uint8Array(data));
  await rename(partialPath(path), path);
}

async function rigOne(input: BatchInput, rig: ReturnType<typeof networkRigger>): Promise<BatchLine> {
  const started = performance.now();
  const seconds = () => (performance.now() - started) / 1000;
  try {
    const [model] = await readModelFiles([input.file]);
    const sides = await mentionedSideFiles(model!, input.sideFiles, readModelFiles);
    // Per file: a VRM's default name is the file's.
    const avatar = await avatarRequest('rig', { values: setup.values, positionals: [input.file] });
    const summary = await rigToFile(input.output, [model!, ...sides], rig, started, avatar, writeWhole);
    return okLine(input, { joints: summary.joints, vertices: summary.vertices, problems: summary.problems.length, warnings: summary.warnings.length }, seconds());
  } catch (error) {
    return errorToLine(input, error, seconds());
  }
}

/** RIGNET_BATCH_FAULT's entries, [kind, name]. */
const faults = (process.env.RIGNET_BATCH_FAULT ?? '').split(',').filter(Boolean).map((item) => item.split(':') as [string, string?]);

function injectedFault(file: string): void {
  for (const [kind, name] of faults) {
    if (name !== basename(file)) continue;
    if (kind === 'crash') throw new Error(`injected crash on ${name}`);
    // Blocks the thread as a core stuck in a loop would, without the CPU: only terminate() ends it.
    if (kind === 'hang') Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0);
  }
}

installNodeExportPolyfills();
// One thread per worker: --jobs is the batch's parallelism.
setNodeRuntimeThreads(1);
try {
  if (faults.some(([kind]) => kind === 'start')) throw new Error('injected start failure');
  const rig = networkRigger(nodeEnvironment, rigOptions({ values: setup.values, positionals: [] }));
  await nodeEnvironment();
  port.on('message', (message: ToWorker) => {
    injectedFault(message.input.file);
    void rigOne(message.input, rig).then((line) => post({ type: 'done', line }));
  });
  post({ type: 'ready' });
} catch (error) {
  post({ type: 'start-failed', reason: errorLine(error).slice('error: '.length) });
}
