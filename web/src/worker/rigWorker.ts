/**
 * The rigging worker: owns the wasm core and the onnxruntime sessions (loaded once, from the page's
 * warm-up or its first request; a rig that had to wait for them says how long), keeps the current
 * RigSession, and answers the messages of rig/workerProtocol.ts. A model the page has opened is
 * prepared (preprocessed) as soon as the core and the networks' feature settings are in, while the
 * sessions are still being made, so its rig starts at the joint network. The UI thread never runs
 * geometry or networks, so it never freezes. An error nothing here caught is reported as a crash,
 * and a wasm trap as one too: the page then replaces this worker (rig/workerFailure.ts).
 */
import * as ort from 'onnxruntime-web/wasm';
import { fittedHumanoidRig } from '../avatar/fittedAvatar';
import { RigError } from '../base/rigError';
import type { Finding } from '../base/finding';
import type { Skeleton, StageName } from '../base/types';
import { loadCore } from '../core/loadCore';
import { loadFeatures, loadNets } from '../nets/loadNets';
import type { Nets } from '../nets/netSession';
import { ortRuntimeFiles } from '../nets/ortRuntimeFiles';
import { chooseSkeleton } from '../rig/chooseSkeleton';
import { RigSession, type RigEnvironment } from '../rig/rig';
import { resultBuffers, type RigReply, type RigRequest, type WireError, type WorkerMessage, type WorkerRigResult } from '../rig/workerProtocol';
import { withStageTotals } from './stageTotals';

// Threads only when the page is cross-origin isolated (COOP/COEP); the runtime's files come from the
// site itself, never from a CDN.
ort.env.wasm.numThreads = self.crossOriginIsolated ? Math.min(4, navigator.hardwareConcurrency || 1) : 1;
ort.env.wasm.wasmPaths = ortRuntimeFiles(self.location.href);

let env: Promise<RigEnvironment> | undefined;
let loaded: RigEnvironment | undefined;
let preparing: Promise<RigEnvironment> | undefined;
let session: RigSession | undefined;
/** The session the last 'prepare' is making, for the next rig without a mesh. */
let prepared: Promise<RigSession> | undefined;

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

/** What preprocessing reads: the core and the networks' feature settings, in before the sessions
 * are made. Its nets are the loaded ones once they are in: a session prepared on it runs its later
 * stages on them, and a rig waits for them (environment()) before any network runs. */
function preparingEnvironment(): Promise<RigEnvironment> {
  preparing ??= Promise.all([loadCore(), loadFeatures()]).then(([core, features]): RigEnvironment => {
    const featuresOnly: Nets = { ort: ort as never, sessions: {} as Nets['sessions'], features };
    return { core, get nets() { return loaded?.nets ?? featuresOnly; } };
  });
  preparing.catch(() => { preparing = undefined; });
  return preparing;
}

/** A request's effect on the prepared session, as it arrives (before any await: the order of the
 * messages decides which mesh a rig is for). A 'prepare' starts a new one and drops the current
 * session (the page has opened another model); a rig without a mesh takes the prepared one, which
 * a rig with a mesh leaves unused. */
function arrive(req: RigRequest): Promise<RigSession> | undefined {
  if (req.type === 'prepare') {
    session = undefined;
    prepared = preparingEnvironment().then((e) => RigSession.create(e, req.mesh, () => {}, req.options));
    prepared.catch(() => {});  // reported by the prepare's reply, and by the rig's
    return prepared;
  }
  if (req.type !== 'rig') return undefined;
  const taken = req.mesh ? undefined : prepared;
  prepared = undefined;
  return taken;
}

function post(msg: WorkerMessage, transfer: ArrayBuffer[] = []) {
  (self as unknown as Worker).postMessage(msg, transfer);
}

/** reused: the prepared session a rig without a mesh took (arrive). */
async function handle(req: RigRequest, reused?: Promise<RigSession>): Promise<RigReply> {
  if (req.type === 'prepare') {
    await reused;
    return { type: req.type, id: req.id };
  }
  if (req.type === 'rig' && !req.mesh && !reused) throw new RigError('load', 'NOT_PREPARED', 'no mesh was prepared for this rig');
  const [{ e, waited }, preparedSession] = await Promise.all([environment(), reused]);
  if (req.type === 'warm') return { type: req.type, id: req.id };
  const progress = (stage: StageName, fraction: number) => post({ type: 'progress', id: req.id, stage, fraction });
  switch (req.type) {
    case 'rig':
    case 'skin':
      if (preparedSession) progress('preprocess', 0);  // done already: the networks are in
      session = preparedSession ?? RigSession.create(e, req.mesh!, progress, req.options);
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
  else ({ skeleton, findings } = await withStageTotals(s, (summing) => chooseSkeleton(summing, req.options)));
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
    const reply = await handle(req, arrive(req));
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
