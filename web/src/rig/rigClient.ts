/**
 * The rig stage in a Web Worker (worker/rigWorker.ts, started by the caller's makeWorker), seen
 * from the page: a RigSession's requests over rig/workerProtocol.ts, one promise per request,
 * progress callbacks, a time limit per request and cancel; and a warm-up, which has the worker load
 * the core and the networks before the first request needs them. Work inside wasm cannot be
 * interrupted, so cancelling (or a time limit running out) terminates the worker. So does a worker
 * that crashed or ran out of memory (workerFailure.ts): its requests fail with a RigError saying
 * which, in the stage each had reached, and the next request starts a fresh worker (which holds no
 * session: the caller hears of it through onLost). A worker the browser stopped without an event
 * (for memory) shows only as silence, which the time limit ends. The page stays usable.
 * prepare() has the worker preprocess a model ahead of its rig; a rig of that mesh with the same
 * preparation then sends no mesh and starts at the joint network.
 */
import { RigError } from '../base/rigError';
import type { Skeleton, StageName, TriangleMesh } from '../base/types';
import type { PrepareOptions } from './preprocess';
import type { RigOptions } from './rig';
import { WORKER_LOST, workerFailure } from './workerFailure';
import type { RigReply, RigRequest, WorkerMessage, WorkerRigResult } from './workerProtocol';

type Pending = {
  resolve: (r: RigReply) => void;
  reject: (e: Error) => void;
  onProgress?: (stage: StageName, fraction: number) => void;
  timer: ReturnType<typeof setTimeout>;
  /** The last stage it reported: where a crash caught it. */
  stage?: StageName;
};
type RequestBody = RigRequest extends infer R ? (R extends RigRequest ? Omit<R, 'id'> : never) : never;

export class RigClient {
  /** null until the first request, and again after a worker was lost. */
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  /** The live worker has answered a request: its core and networks are loaded. */
  private loaded = false;
  /** The mesh the live worker holds prepared, and how (prepare()); taken by the next rig. */
  private prepared: { mesh: TriangleMesh; options: PrepareOptions } | null = null;

  /**
   * timeLimitMs: a request still running after this stops the worker with a TIMEOUT error.
   * onLost: the worker was stopped (cancel, time limit, crash, out of memory, dispose), and the
   * session it held with it.
   */
  constructor(private readonly makeWorker: () => Worker, private readonly timeLimitMs = 120_000,
    private readonly onLost: (reason: RigError) => void = () => {}) {}

  /** The worker, started when first needed. Events of one already replaced are ignored. */
  private live(): Worker {
    if (this.worker) return this.worker;
    const worker = this.makeWorker();
    const crashed = (detail: string) => {
      if (worker === this.worker) this.lose(workerFailure('core', 'WORKER_CRASHED', `the rigging worker crashed (${detail})`));
    };
    worker.onmessage = (e: MessageEvent<WorkerMessage>) => {
      if (worker !== this.worker) return;
      if (e.data.type === 'crashed') crashed(e.data.message);
      else this.receive(e.data);
    };
    worker.onerror = (e) => {
      e.preventDefault();  // handled here: not logged again as the page's own
      crashed(e.message || 'no reason given');
    };
    worker.onmessageerror = () => crashed('one of its replies could not be read');
    this.worker = worker;
    return worker;
  }

  private receive(msg: Exclude<WorkerMessage, { type: 'crashed' }>) {
    const p = this.pending.get(msg.id);
    if (!p) return;
    if (msg.type === 'progress') {
      p.stage = msg.stage;
      return p.onProgress?.(msg.stage, msg.fraction);
    }
    this.pending.delete(msg.id);
    clearTimeout(p.timer);
    const reply = msg as RigReply;
    if (!reply.error) {
      // A mesh is prepared before the networks are in: only the other replies say they are.
      if (reply.type !== 'prepare') this.loaded = true;
      return p.resolve(reply);
    }
    const error = workerFailure(reply.error.stage, reply.error.code, reply.error.message);
    p.reject(error);
    if (WORKER_LOST.has(error.code)) this.lose(error);
  }

  /** Stops the worker: every request in it fails with `reason` (in the stage each had reached), and
   * the next request starts a fresh worker. */
  private lose(reason: RigError) {
    this.worker?.terminate();
    this.worker = null;
    this.loaded = false;
    this.prepared = null;
    for (const p of this.pending.values()) {
      clearTimeout(p.timer);
      p.reject(new RigError(p.stage ?? reason.stage, reason.code, reason.message));
    }
    this.pending.clear();
    this.onLost(reason);
  }

  /** Stop whatever is running: the worker is replaced (its session is lost). */
  cancel(reason = 'cancelled') {
    this.lose(new RigError('core', 'CANCELLED', reason));
  }

  /** Whether the worker has its core and networks loaded: it answered a request (a warm-up's or
   * any other but a prepare) since it started. A request made while not is likely to wait for them. */
  get ready(): boolean {
    return this.loaded;
  }

  private send(body: RequestBody, onProgress?: Pending['onProgress'], transfer: Transferable[] = []): Promise<RigReply> {
    const id = this.nextId++;
    return new Promise<RigReply>((resolve, reject) => {
      // Posted first: a request that cannot be cloned throws here, with nothing left behind.
      this.live().postMessage({ ...body, id } as RigRequest, transfer);
      const timer = setTimeout(() => this.lose(new RigError('core', 'TIMEOUT', silence(this.timeLimitMs))), this.timeLimitMs);
      this.pending.set(id, { resolve, reject, onProgress, timer });
    });
  }

  /** A request answered with a rig. */
  private rigRequest(body: RequestBody, onProgress?: Pending['onProgress']): Promise<WorkerRigResult> {
    return this.send(body, onProgress).then((reply) => reply.result!);
  }

  /** Starts the worker loading the core and the networks, so that the first request need not wait
   * for them; resolves once they are ready. */
  warm(): Promise<void> {
    return this.send({ type: 'warm' }).then(() => {});
  }
  /** Has the worker preprocess `mesh` now, as rig(mesh) with these options would (a model just
   * opened, before its rig is asked for); resolves once prepared, rejects as that rig would fail
   * (a rig sent after the failure sends the mesh again). */
  prepare(mesh: TriangleMesh, options: PrepareOptions = {}): Promise<void> {
    const preparation = { mesh, options };
    this.prepared = preparation;
    return this.send({ type: 'prepare', mesh: wireMesh(mesh), options }).then(() => {}, (error: unknown) => {
      if (this.prepared === preparation) this.prepared = null;
      throw error;
    });
  }
  /** Without sending the mesh when it is the one prepared, in the same way. */
  rig(mesh: TriangleMesh, options: RigOptions = {}, onProgress?: Pending['onProgress']) {
    const reuse = this.prepared?.mesh === mesh && samePreparation(this.prepared.options, options);
    this.prepared = null;  // the worker's prepared session becomes its session, or is dropped
    return this.rigRequest(reuse ? { type: 'rig', options } : { type: 'rig', mesh: wireMesh(mesh), options }, onProgress);
  }
  recluster(options: RigOptions, onProgress?: Pending['onProgress']) {
    return this.rigRequest({ type: 'recluster', options }, onProgress);
  }
  reconnect(joints: Float32Array, options: RigOptions = {}, onProgress?: Pending['onProgress']) {
    return this.rigRequest({ type: 'reconnect', joints, options }, onProgress);
  }
  reskin(skeleton: Skeleton, onProgress?: Pending['onProgress']) {
    return this.rigRequest({ type: 'reskin', skeleton }, onProgress);
  }
  /** The humanoid body fitted to the session's mesh, skinned (a declared biped). */
  fitHumanoid(onProgress?: Pending['onProgress']) {
    return this.rigRequest({ type: 'fitHumanoid' }, onProgress);
  }
  /** options: how the mesh is prepared (up axis, vertex budget), as for rig. */
  skin(mesh: TriangleMesh, skeleton: Skeleton, options: PrepareOptions = {}, onProgress?: Pending['onProgress']) {
    return this.rigRequest({ type: 'skin', mesh: wireMesh(mesh), skeleton, options }, onProgress);
  }

  dispose() {
    this.lose(new RigError('core', 'CANCELLED', 'the rigging worker was closed'));
  }
}

/** What a time limit running out means: most often a worker the browser stopped for its memory. */
function silence(ms: number): string {
  const limit = ms >= 120_000 ? `${Math.round(ms / 60_000)} minutes` : `${Math.round(ms / 1000)} s`;
  return `the rigging worker did not finish in ${limit}; it may have run out of memory (the browser then stops it without a word), or the model is too large for this device`;
}

/** Whether a mesh prepared with `a` is the one a rig with `b` would prepare. */
function samePreparation(a: PrepareOptions, b: PrepareOptions): boolean {
  return (a.up ?? '+y') === (b.up ?? '+y') && a.vertexBudget === b.vertexBudget
    && JSON.stringify(a.memoryBudget) === JSON.stringify(b.memoryBudget);
}

/** The mesh alone: a caller's richer object (extractMesh's, with its three.js parts) cannot be cloned
 * into the worker. The arrays are copied, not transferred: the page keeps using them. */
function wireMesh(mesh: TriangleMesh): TriangleMesh {
  return { positions: mesh.positions, faces: mesh.faces };
}
