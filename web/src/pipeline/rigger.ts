/**
 * The rig stage as the pipeline calls it, pluggable: the page runs it in its Web Worker
 * (workerRigger, through RigClient), Node in the caller's thread (networkRigger); other riggers
 * keep a file's own skeleton (`rignet skin`) or re-run part of a worker session (the app's edits).
 */
import type { RigResult } from '../base/types.ts';
import { rig, type ProgressCallback, type RigEnvironment, type RigOptions } from '../rig/rig.ts';
import type { RigClient } from '../rig/rigClient.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';
import type { OpenedModel } from './openModel.ts';

export type Rigger<R extends RigResult = RigResult> = (opened: OpenedModel, onProgress?: ProgressCallback) => Promise<R>;

/** rig() in this thread, on an environment made when first needed (after the file has been read).
 * The model's load warnings lead the rig's: a file-in, rig-out run reports them only here. */
export function networkRigger(environment: () => Promise<RigEnvironment>, options: RigOptions = {}): Rigger {
  return async (opened, onProgress) => {
    const result = await rig(await environment(), opened.mesh, options, onProgress);
    result.warnings.unshift(...opened.model.warnings);
    return result;
  };
}

/** A full rig in the page's rigging worker; the worker keeps the session for later requests. */
export function workerRigger(client: RigClient, options: RigOptions = {}): Rigger<WorkerRigResult> {
  return (opened, onProgress) => client.rig(opened.mesh, options, onProgress);
}
