// RigClient with a stand-in Worker: a worker that crashes (error event, unreadable reply, a crash it
// reports), runs out of memory (however the allocation failure reads) or does not finish in time is
// replaced; its requests fail with a RigError saying which, in the stage they had reached; the
// caller hears of the loss; and the next request goes to a fresh worker and succeeds. A model
// prepared ahead of its rig is sent to the worker once.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { RigError } from '../../../web/src/base/rigError';
import type { TriangleMesh } from '../../../web/src/base/types';
import { RigClient } from '../../../web/src/rig/rigClient';
import type { RigRequest, WorkerMessage, WorkerRigResult } from '../../../web/src/rig/workerProtocol';

class FakeWorker {
  onmessage: ((e: { data: WorkerMessage }) => void) | null = null;
  onerror: ((e: { message: string; preventDefault(): void }) => void) | null = null;
  onmessageerror: (() => void) | null = null;
  readonly posted: RigRequest[] = [];
  terminated = false;
  postMessage(msg: RigRequest): void {
    this.posted.push(msg);
  }
  terminate(): void {
    this.terminated = true;
  }
  /** The worker's side: a message to the page. */
  send(msg: WorkerMessage): void {
    this.onmessage?.({ data: msg });
  }
  /** An error nothing in the worker caught, as the browser reports it to the page. */
  error(message: string): void {
    this.onerror?.({ message, preventDefault: () => {} });
  }
  last(): RigRequest {
    return this.posted.at(-1)!;
  }
}

const MESH: TriangleMesh = { positions: new Float32Array(9), faces: new Int32Array([0, 1, 2]) };
const RESULT = { warnings: [] } as unknown as WorkerRigResult;

function client(timeLimitMs?: number) {
  const workers: FakeWorker[] = [];
  const lost: RigError[] = [];
  const c = new RigClient(() => {
    workers.push(new FakeWorker());
    return workers.at(-1) as unknown as Worker;
  }, timeLimitMs, (reason) => lost.push(reason));
  return { c, workers, lost };
}

/** A request's rejection, as a RigError. */
async function failure(p: Promise<unknown>): Promise<RigError> {
  const e = await p.then(() => null, (err: unknown) => err);
  expect(e).toBeInstanceOf(RigError);
  return e as RigError;
}

/** A fresh request on a fresh worker succeeds. */
async function nextSucceeds(c: RigClient, workers: FakeWorker[], count: number): Promise<void> {
  const next = c.rig(MESH);
  expect(workers.length).toBe(count);
  const w = workers.at(-1)!;
  w.send({ type: 'rig', id: w.last().id, result: RESULT });
  await expect(next).resolves.toBe(RESULT);
}

afterEach(() => {
  vi.useRealTimers();
});

describe('RigClient: a lost worker is replaced', () => {
  it('starts no worker before the first request, and keeps one across requests', async () => {
    const { c, workers } = client();
    expect(workers.length).toBe(0);
    await nextSucceeds(c, workers, 1);
    await nextSucceeds(c, workers, 1);
  });

  it('an error event fails the requests in the stage they reached, and the next one goes to a fresh worker', async () => {
    const { c, workers, lost } = client();
    const first = c.rig(MESH);
    const second = c.reskin({ joints: new Float32Array(3), parents: new Int32Array([-1]), names: ['a'], root: 0 });
    const w = workers[0]!;
    w.send({ type: 'progress', id: w.posted[0]!.id, stage: 'joints', fraction: 0.2 });
    w.error('Uncaught Error: boom');
    const e = await failure(first);
    expect([e.code, e.stage, e.message]).toEqual(['WORKER_CRASHED', 'joints', 'the rigging worker crashed (Uncaught Error: boom)']);
    expect((await failure(second)).stage).toBe('core');  // it reported no stage
    expect(w.terminated).toBe(true);
    expect(lost.map((r) => r.code)).toEqual(['WORKER_CRASHED']);
    await nextSucceeds(c, workers, 2);
  });

  it('a crash the worker reports (an unhandled rejection) and an unreadable reply are crashes too', async () => {
    const { c, workers } = client();
    const first = c.rig(MESH);
    workers[0]!.send({ type: 'crashed', message: 'TypeError: x is undefined' });
    expect((await failure(first)).message).toBe('the rigging worker crashed (TypeError: x is undefined)');
    const second = c.rig(MESH);
    workers[1]!.onmessageerror!();
    expect((await failure(second)).code).toBe('WORKER_CRASHED');
    await nextSucceeds(c, workers, 3);
  });

  it('events of a replaced worker are ignored', async () => {
    const { c, workers } = client();
    const first = c.rig(MESH);
    workers[0]!.error('boom');
    await failure(first);
    const next = c.rig(MESH);
    workers[0]!.error('late');
    workers[0]!.send({ type: 'rig', id: workers[1]!.last().id, error: { stage: 'joints', code: 'NO_JOINTS', message: 'stale' } });
    workers[1]!.send({ type: 'rig', id: workers[1]!.last().id, result: RESULT });
    await expect(next).resolves.toBe(RESULT);
  });

  it('an ordinary error keeps the worker and its session', async () => {
    const { c, workers, lost } = client();
    const first = c.rig(MESH);
    workers[0]!.send({ type: 'rig', id: 1, error: { stage: 'joints', code: 'NO_JOINTS', message: 'no joint found' } });
    expect((await failure(first)).code).toBe('NO_JOINTS');
    expect(workers[0]!.terminated).toBe(false);
    expect(lost).toEqual([]);
    await nextSucceeds(c, workers, 1);
  });
});

describe('RigClient: the warm-up', () => {
  it('starts the worker loading, resolves once it answers, and a request sent meanwhile goes to the same worker', async () => {
    const { c, workers } = client();
    expect(c.ready).toBe(false);
    const warm = c.warm();
    expect(workers.length).toBe(1);
    const w = workers[0]!;
    expect(w.last()).toEqual({ type: 'warm', id: 1 });
    const rig = c.rig(MESH);  // before the networks are ready: it waits for the same load, in the same worker
    expect(workers.length).toBe(1);
    expect(c.ready).toBe(false);
    w.send({ type: 'warm', id: 1 });
    await expect(warm).resolves.toBeUndefined();
    expect(c.ready).toBe(true);
    w.send({ type: 'rig', id: 2, result: RESULT });
    await expect(rig).resolves.toBe(RESULT);
  });

  it('a request answered counts as ready too; a lost worker is not, and a failed warm-up is not', async () => {
    const { c, workers } = client();
    await nextSucceeds(c, workers, 1);
    expect(c.ready).toBe(true);
    const warm = c.warm();
    c.cancel();
    expect((await failure(warm)).code).toBe('CANCELLED');
    expect(c.ready).toBe(false);
    const again = c.warm();
    workers[1]!.send({ type: 'warm', id: workers[1]!.last().id, error: { stage: 'load', code: 'MODEL_MISSING', message: 'joint.onnx: HTTP 404' } });
    expect((await failure(again)).code).toBe('MODEL_MISSING');
    expect(c.ready).toBe(false);
  });
});

describe('RigClient: allocation failures are OUT_OF_MEMORY, however they read', () => {
  const replies: [string, string][] = [
    ['RN_ERR_OUT_OF_MEMORY', 'rn_closest_points: out of memory'],
    ['RN_ERR_OUT_OF_MEMORY', 'rignet core: cannot allocate 1073741824 bytes'],
    ['INTERNAL', 'Array buffer allocation failed'],
    ['INTERNAL', 'Cannot enlarge memory arrays to size 4294967296 bytes'],
    ['WORKER_CRASHED', 'Aborted(OOM)'],
    ['INTERNAL', 'WebAssembly.Memory.grow(): Maximum memory size exceeded'],
    ['INTERNAL', 'Out of memory: Cannot allocate Wasm memory for new instance'],
    ['INTERNAL', 'failed to allocate a buffer of size 52428800.'],
    ['INTERNAL', 'std::bad_alloc'],
  ];
  it.each(replies)('a reply %s "%s" replaces the worker', async (code, message) => {
    const { c, workers, lost } = client();
    const first = c.rig(MESH);
    workers[0]!.send({ type: 'rig', id: 1, error: { stage: 'preprocess', code, message } });
    const e = await failure(first);
    expect([e.code, e.stage, e.message]).toEqual(['OUT_OF_MEMORY', 'preprocess', message]);
    expect(workers[0]!.terminated).toBe(true);
    expect(lost.map((r) => r.code)).toEqual(['OUT_OF_MEMORY']);
    await nextSucceeds(c, workers, 2);
  });

  it('an error event for one, and a crash report of one, too', async () => {
    const { c, workers } = client();
    const first = c.rig(MESH);
    workers[0]!.error('Uncaught RangeError: Array buffer allocation failed');
    expect((await failure(first)).code).toBe('OUT_OF_MEMORY');
    const second = c.rig(MESH);
    workers[1]!.send({ type: 'crashed', message: 'RuntimeError: Aborted(OOM)' });
    expect((await failure(second)).code).toBe('OUT_OF_MEMORY');
  });

  it('a wasm trap that is no allocation failure is a crash', async () => {
    const { c, workers } = client();
    const first = c.rig(MESH);
    workers[0]!.send({ type: 'rig', id: 1, error: { stage: 'core', code: 'WORKER_CRASHED', message: 'memory access out of bounds' } });
    expect((await failure(first)).code).toBe('WORKER_CRASHED');
    expect(workers[0]!.terminated).toBe(true);
  });
});

describe('RigClient: time limit and cancel', () => {
  it('a worker silent past the time limit (stopped by the browser) is replaced, saying what may have happened', async () => {
    vi.useFakeTimers();
    const { c, workers, lost } = client(300_000);
    const first = c.rig(MESH);
    workers[0]!.send({ type: 'progress', id: 1, stage: 'skinning', fraction: 0.6 });
    vi.advanceTimersByTime(299_999);
    expect(workers[0]!.terminated).toBe(false);
    vi.advanceTimersByTime(1);
    const e = await failure(first);
    expect([e.code, e.stage]).toEqual(['TIMEOUT', 'skinning']);
    expect(e.message).toBe('the rigging worker did not finish in 5 minutes; it may have run out of memory (the browser then stops it without a word), or the model is too large for this device');
    expect(workers[0]!.terminated).toBe(true);
    expect(lost.map((r) => r.code)).toEqual(['TIMEOUT']);
    await nextSucceeds(c, workers, 2);
  });

  it('an answer in time clears the limit', async () => {
    vi.useFakeTimers();
    const { c, workers } = client(1000);
    await nextSucceeds(c, workers, 1);
    vi.advanceTimersByTime(5000);
    expect(workers[0]!.terminated).toBe(false);
  });

  it('cancel fails the request as CANCELLED, whatever the reason given, and the next one goes to a fresh worker', async () => {
    const { c, workers } = client();
    const first = c.rig(MESH);
    c.cancel('a new model was opened');
    const e = await failure(first);
    expect([e.code, e.message]).toEqual(['CANCELLED', 'a new model was opened']);
    await nextSucceeds(c, workers, 2);
  });

  it('a request that cannot be posted throws, leaving no timer behind', async () => {
    vi.useFakeTimers();
    const lost: RigError[] = [];
    const w = new FakeWorker();
    w.postMessage = () => { throw new DOMException('could not be cloned', 'DataCloneError'); };
    const c = new RigClient(() => w as unknown as Worker, 1000, (reason) => lost.push(reason));
    await expect(c.rig(MESH)).rejects.toThrow('could not be cloned');
    vi.advanceTimersByTime(5000);
    expect(lost).toEqual([]);
    expect(w.terminated).toBe(false);
  });
});

describe('RigClient: a model prepared ahead of its rig', () => {
  const SKELETON = { joints: new Float32Array(3), parents: new Int32Array([-1]), names: ['a'], root: 0 };
  /** A request left unanswered (the worker is cancelled or dropped with the test). */
  const unsettled = (p: Promise<unknown>) => { p.catch(() => {}); };

  it('sends the mesh once: a rig of it, prepared the same way, sends none', async () => {
    const { c, workers } = client();
    const prepared = c.prepare(MESH, { up: '+z' });
    const w = workers[0]!;
    expect(w.last()).toEqual({ type: 'prepare', id: 1, mesh: MESH, options: { up: '+z' } });
    const rig = c.rig(MESH, { up: '+z', threshold: 0.1 });  // before the prepare is answered: the worker orders them
    expect(w.last()).toEqual({ type: 'rig', id: 2, options: { up: '+z', threshold: 0.1 } });
    w.send({ type: 'prepare', id: 1 });
    await expect(prepared).resolves.toBeUndefined();
    expect(c.ready).toBe(false);  // a mesh is prepared before the networks are in
    w.send({ type: 'rig', id: 2, result: RESULT });
    await expect(rig).resolves.toBe(RESULT);
    expect(c.ready).toBe(true);
    // Taken: the next rig sends its mesh again.
    unsettled(c.rig(MESH, { up: '+z' }));
    expect(w.last()).toMatchObject({ type: 'rig', mesh: MESH });
  });

  it('a rig of another mesh, or of it prepared otherwise, sends its mesh', () => {
    const { c, workers } = client();
    const other: TriangleMesh = { positions: new Float32Array(9), faces: new Int32Array([0, 2, 1]) };
    const w = () => workers[0]!;
    unsettled(c.prepare(MESH));
    unsettled(c.rig(other));
    expect(w().last()).toMatchObject({ type: 'rig', mesh: other });
    for (const options of [{ up: '-y' as const }, { vertexBudget: 1500 }, { memoryBudget: { coreHeapBytes: 1, totalBytes: 2 } }]) {
      unsettled(c.prepare(MESH));
      unsettled(c.rig(MESH, options));
      expect(w().last()).toMatchObject({ type: 'rig', mesh: MESH, options });
    }
    unsettled(c.prepare(MESH, { up: '+y' }));
    unsettled(c.rig(MESH));  // +y is the default
    expect(w().last()).not.toHaveProperty('mesh');
    // Other requests leave the preparation for the rig.
    unsettled(c.prepare(MESH));
    unsettled(c.skin(MESH, SKELETON));
    unsettled(c.rig(MESH));
    expect(w().last()).not.toHaveProperty('mesh');
  });

  it('a failed prepare, or a lost worker, is forgotten: the rig sends the mesh again', async () => {
    const { c, workers } = client();
    const prepared = c.prepare(MESH);
    workers[0]!.send({ type: 'prepare', id: 1, error: { stage: 'preprocess', code: 'TOO_LARGE', message: 'decimate it' } });
    expect((await failure(prepared)).code).toBe('TOO_LARGE');
    unsettled(c.rig(MESH));
    expect(workers[0]!.last()).toMatchObject({ type: 'rig', mesh: MESH });

    const again = c.prepare(MESH);
    c.cancel();
    expect((await failure(again)).code).toBe('CANCELLED');
    unsettled(c.rig(MESH));
    expect(workers[1]!.last()).toMatchObject({ type: 'rig', mesh: MESH });
  });
});
