/**
 * The rig stage in a Web Worker (worker/rigWorker.ts, started by the caller's makeWorker), seen
 * from the page: a RigSession's requests over rig/workerProtocol.ts, one promise per request,
 * progress callbacks, a time limit per request and cancel. Work inside wasm cannot be interrupted,
 * so cancelling (or a time limit running out) terminates the worker and starts a fresh one; the
 * page stays usable.
 */
import { RigError } from '../base/rigError';
import type { Skeleton, StageName, TriangleMesh } from '../base/types';
import type { RigOptions } from './rig';
import type { RigReply, RigRequest, WorkerMessage, WorkerRigResult } from './workerProtocol';

type Pending = { resolve: (r: WorkerRigResult) => void; reject: (e: Error) => void; onProgress?: (stage: StageName, fraction: number) => void; timer?: ReturnType<typeof setTimeout> };
type RequestBody = RigRequest extends infer R ? (R extends RigRequest ? Omit<R, 'id'> : never) : never;

export class RigClient {
  private worker!: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();

  /** timeLimitMs: a request still running after this is cancelled with a TIMEOUT error. */
  constructor(private readonly makeWorker: () => Worker, private readonly timeLimitMs = 120_000) {
    this.start();
  }

  private start() {
    this.worker = this.makeWorker();
    this.worker.onmessage = (e: MessageEvent<WorkerMessage>) => this.receive(e.data);
    this.worker.onerror = (e) => this.failAll(new RigError('core', 'WORKER_CRASHED', `the rigging worker failed: ${e.message || 'unknown error'}`));
  }

  private receive(msg: WorkerMessage) {
    const p = this.pending.get(msg.id);
    if (!p) return;
    if (msg.type === 'progress') return p.onProgress?.(msg.stage, msg.fraction);
    this.pending.delete(msg.id);
    clearTimeout(p.timer);
    const reply = msg as RigReply;
    if (reply.error) p.reject(new RigError(reply.error.stage, reply.error.code, reply.error.message));
    else p.resolve(reply.result!);
  }

  private failAll(err: Error) {
    for (const p of this.pending.values()) { clearTimeout(p.timer); p.reject(err); }
    this.pending.clear();
  }

  /** Stop whatever is running: the worker is replaced (its session is lost). */
  cancel(reason = 'cancelled') {
    this.worker.terminate();
    this.failAll(new RigError('core', reason === 'cancelled' ? 'CANCELLED' : 'TIMEOUT', reason));
    this.start();
  }

  private send(body: RequestBody, onProgress?: Pending['onProgress'], transfer: Transferable[] = []): Promise<WorkerRigResult> {
    const id = this.nextId++;
    return new Promise<WorkerRigResult>((resolve, reject) => {
      const timer = setTimeout(() => this.cancel(`stopped after ${Math.round(this.timeLimitMs / 1000)} s: the model is too large or too complex for this device`), this.timeLimitMs);
      this.pending.set(id, { resolve, reject, onProgress, timer });
      this.worker.postMessage({ ...body, id } as RigRequest, transfer);
    });
  }

  rig(mesh: TriangleMesh, options: RigOptions = {}, onProgress?: Pending['onProgress']) {
    return this.send({ type: 'rig', mesh: wireMesh(mesh), options }, onProgress);
  }
  recluster(options: RigOptions, onProgress?: Pending['onProgress']) {
    return this.send({ type: 'recluster', options }, onProgress);
  }
  reconnect(joints: Float32Array, options: RigOptions = {}, onProgress?: Pending['onProgress']) {
    return this.send({ type: 'reconnect', joints, options }, onProgress);
  }
  reskin(skeleton: Skeleton, onProgress?: Pending['onProgress']) {
    return this.send({ type: 'reskin', skeleton }, onProgress);
  }
  skin(mesh: TriangleMesh, skeleton: Skeleton, onProgress?: Pending['onProgress']) {
    return this.send({ type: 'skin', mesh: wireMesh(mesh), skeleton }, onProgress);
  }

  dispose() {
    this.worker.terminate();
    this.failAll(new RigError('core', 'CANCELLED', 'the rigging worker was closed'));
  }
}

/** The mesh alone: a caller's richer object (extractMesh's, with its three.js parts) cannot be cloned
 * into the worker. The arrays are copied, not transferred: the page keeps using them. */
function wireMesh(mesh: TriangleMesh): TriangleMesh {
  return { positions: mesh.positions, faces: mesh.faces };
}
