/**
 * The one message union between the page and the rigging worker. Every reply echoes the request's
 * type and id, with either a result or an error; progress messages may come before it, and a crash
 * report instead of it.
 * Large arrays travel as transferred buffers, never copied.
 */
import type { RigStage } from '../base/rigError';
import type { RigResult, Skeleton, StageName, TriangleMesh } from '../base/types';
import type { PrepareOptions } from './preprocess';
import type { RigOptions } from './rig';

export type RigRequest =
  /** Load the core and the networks now, before anything is asked of them (the page sends it when it
   * opens): answered, with no result, once they are ready. A request sent meanwhile waits for the
   * same load. */
  | { type: 'warm'; id: number }
  /** Preprocess a mesh before its rig is asked for (the page sends it when a model opens), as soon
   * as the core and the networks' feature settings are in, while the sessions are still being made;
   * the worker keeps it, in place of its session, for the next 'rig' without a mesh. Answered, with
   * no result, once prepared; a failure is the rig's too (its reply says so again). */
  | { type: 'prepare'; id: number; mesh: TriangleMesh; options: PrepareOptions }
  /** Full rig of a new mesh, or without one of the mesh the last 'prepare' sent (prepared with the
   * same up axis, vertex and memory budgets as these options'); the worker keeps the session for
   * the requests below. */
  | { type: 'rig'; id: number; mesh?: TriangleMesh; options: RigOptions }
  /** Re-cluster the current session's joint field (new bandwidth / threshold / symmetry), then connect and skin. */
  | { type: 'recluster'; id: number; options: RigOptions }
  /** Connect edited joints (input units) and skin them. */
  | { type: 'reconnect'; id: number; joints: Float32Array; options: RigOptions }
  /** Skin an edited skeleton as it is. */
  | { type: 'reskin'; id: number; skeleton: Skeleton }
  /** The character is a biped (the user says so): the standard humanoid body fitted to the
   * session's mesh (avatar/fittedAvatar.ts fittedHumanoidSkeleton) in place of its skeleton, skinned. */
  | { type: 'fitHumanoid'; id: number }
  /** Predict weights for a given skeleton on a new mesh, prepared as a rig's would be. */
  | { type: 'skin'; id: number; mesh: TriangleMesh; skeleton: Skeleton; options: PrepareOptions };

export interface WireError {
  stage: RigStage;
  code: string;
  message: string;
}

/** A rig from the worker: with the bandwidths the detection controls start from, after a network
 * run: the network's (the slider's reference) and the one this rig's joints came from. Its
 * seconds.load: how long the request waited for the core and the networks to load, when they were
 * not ready as it arrived (absent when they were). */
export type WorkerRigResult = RigResult & {
  learntBandwidth?: number;
  bandwidth?: number;
  seconds: RigResult['seconds'] & { load?: number };
};

export interface RigReply {
  type: RigRequest['type'];
  id: number;
  /** Every successful reply but a warm-up's and a prepare's. */
  result?: WorkerRigResult;
  error?: WireError;
}

export interface ProgressMessage {
  type: 'progress';
  id: number;
  stage: StageName;
  fraction: number;
}

/** An error nothing in the worker caught (a callback's, an unawaited promise's): its state is
 * unknown, so every request in it fails and the page replaces it. */
export interface CrashMessage {
  type: 'crashed';
  message: string;
}

export type WorkerMessage = RigReply | ProgressMessage | CrashMessage;

/** The buffers of a result to transfer instead of copying: the freshly made skeleton and weights.
 * The mesh is copied: the worker's session keeps using it for the next request. */
export function resultBuffers(r: RigResult): ArrayBuffer[] {
  const arrays = [r.skeleton.joints, r.skeleton.parents, r.influences.joints, r.influences.weights];
  return [...new Set(arrays.map((a) => a.buffer as ArrayBuffer))];
}
