/**
 * The rigging worker: owns the wasm core and the onnxruntime sessions (loaded once, from the page's
 * warm-up or its first request; a rig that had to wait for them says how long), keeps the current
 * RigSession, and answers the messages of rig/workerProtocol.ts. The UI thread never runs geometry
 * or networks, so it never freezes. An error nothing here caught is reported as a crash, and a wasm
 * trap as one too: the page then replaces this worker (rig/workerFailure.ts).
 */
import * as ort from 'onnxruntime-web/wasm';
import { fittedHumanoidRig } from '../avatar/fittedAvatar';
import { RigError } from '../base/rigError';
import type { Finding } from '../base/finding';
import type { Skeleton, StageName } from '../base/types';
import { loadCore } from '../core/loadCore';
import { loadNets } from '../nets/loadNets';
import { ortRuntimeFiles } from '../nets/ortRuntimeFiles';
import { chooseSkeleton } from '../rig/chooseSkeleton';
import { RigSession, type RigEnvironment } from '../rig/rig';
import { resultBuffers, type RigReply, type RigRequest, type WireError, type WorkerMessage, type WorkerRigResult } from '../rig/workerProtocol';

// Threads only when the page is cross-origin isolated (COOP/COEP); the runtime's files come from the
// site itself, never from a CDN.
ort.env.wasm.numThreads = self.crossOriginIsolated ? Math.min(4, navigator.hardwareConcurrency || 1) : 1;
ort.env.wasm.wasmPaths = ortRuntimeFiles(self.location.href);

let env: Promise<RigEnvironment> | undefined;
let loaded: RigEnvironment | undefined;
let session: RigSession | undefined;

/** The core and the networks, loaded once (the page's warm-up usually starts it), and the seconds
 * this call waited for them: undefined when they were ready already. */
async function environment(): Promise<{ e: RigEnvironment; waited?: number }> {
  if (loaded) return { e: loaded };
  const t = performance.now();
  env ??= Promise.all([loadCore(), loadNets(ort as never)]).then(([core, nets]) => ({ core, nets }));
  env.catch(() => { env = undefined; });  // a failed start (network, memory) is retried next time
  loaded = await env;
  return { e: loaded, waited: (performance.now() - t) / 1000 };
}

function post(msg: WorkerMessage, transfer: ArrayBuffer[] = []) {
  (self as unknown as Worker).postMessage(msg, transfer);
}

async function handle(req: RigRequest): Promise<RigReply> {
  const { e, waited } = await environment();
  if (req.type === 'warm') return { type: req.type, id: req.id };
  const progress = (stage: StageName, fraction: number) => post({ type: 'progress', id: req.id, stage, fraction });
  switch (req.type) {
    case 'rig':
    case 'skin':
      session = RigSession.create(e, req.mesh, progress, req.options);
      break;
    default:
      if (!session) throw new RigError('load', 'NO_SESSION', 'no mesh has been rigged yet');
  }
  const s = session!;
  s.onProgress = progress;  // a kept session reports under the current request's id
  if (req.type === 'fitHumanoid') {
    const fitted = await fittedHumanoidRig(e.core, s);
    return { type: req.type, id: req.id, result: { ...fitted, learntBandwidth: s.learntBandwidth, bandwidth: s.bandwidth, seconds: { ...fitted.seconds, ...(waited !== undefined ? { load: waited } : {}) } } };
  }
  let skeleton: Skeleton, findings: Finding[] | undefined;
  if (req.type === 'skin' || req.type === 'reskin') skeleton = req.skeleton;
  else if (req.type === 'reconnect') skeleton = await s.connect(req.joints, { symmetry: req.options.symmetry, root: req.options.root });
  else ({ skeleton, findings } = await chooseSkeleton(s, req.options));
  const result: WorkerRigResult = { ...s.result(skeleton, await s.skin(skeleton), findings), learntBandwidth: s.learntBandwidth, bandwidth: s.bandwidth };
  if (waited !== undefined) result.seconds.load = waited;
  return { type: req.type, id: req.id, result };
}

function wireError(err: unknown): WireError {
  // A trap leaves the wasm instance (the core's, onnxruntime's) unusable: the worker with it.
  const code = err instanceof WebAssembly.RuntimeError ? 'WORKER_CRASHED' : 'INTERNAL';
  const e = err instanceof RigError ? err : new RigError('core', code, (err as Error)?.message ?? String(err));
  return { stage: e.stage, code: e.code, message: e.message };
}

self.onmessage = async (event: MessageEvent<RigRequest>) => {
  const req = event.data;
  try {
    const reply = await handle(req);
    post(reply, reply.result ? resultBuffers(reply.result) : []);
  } catch (err) {
    post({ type: req.type, id: req.id, error: wireError(err) });
  }
};

// Reported, not left to the page's error event, which an unhandled rejection never reaches.
self.addEventListener('error', (e) => {
  e.preventDefault();
  post({ type: 'crashed', message: e.error instanceof Error ? described(e.error) : e.message });
});
self.addEventListener('unhandledrejection', (e) => {
  e.preventDefault();
  post({ type: 'crashed', message: e.reason instanceof Error ? described(e.reason) : String(e.reason) });
});

function described(err: Error): string {
  return `${err.name}: ${err.message}`;
}
