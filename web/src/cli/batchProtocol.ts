/**
 * What the batch scheduler (batchRig.ts) and its worker threads (batchWorker.ts) say to each
 * other. A worker starts with the rig's option values, loads the core and the networks, says
 * "ready", then rigs one file per "rig" message and answers each with its line.
 */
import type { ParsedCommand } from './cliArgs.ts';
import type { BatchInput } from './batchInputs.ts';
import type { BatchLine } from './batchLine.ts';

/** workerData: the `rignet rig` option values (every file of a batch is rigged with the same). */
export interface WorkerSetup {
  values: ParsedCommand['values'];
}

export type ToWorker = { type: 'rig'; input: BatchInput };

export type FromWorker =
  | { type: 'ready' }
  /** The core or the networks could not be loaded: no file can be rigged. */
  | { type: 'start-failed'; reason: string }
  | { type: 'done'; line: BatchLine };

/** Where a worker writes an output before renaming it into place, so an output that exists is whole. */
export const partialPath = (output: string): string => `${output}.partial`;
