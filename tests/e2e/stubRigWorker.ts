/**
 * Stand-ins for the rigging worker, served in place of rigWorker.ts so the page's side of rigging
 * (progress bars, Cancel, errors, re-clustering, updates) can be tested without trained networks.
 * Each speaks the real protocol (rig/workerProtocol.ts).
 *
 * - 'chain': keeps the mesh a 'prepare' sends (answered at once) for the rig that sends none, and
 *   answers every other request with a chain of joints up the middle of the mesh, as many as
 *   0.2 / bandwidth (so the level-of-detail slider visibly changes the count), each vertex bound
 *   to its nearest joint; reskin / reconnect keep the joints they are given.
 * - 'flagged': as 'chain', and the structural check "finds" known problems in every skeleton it
 *   answers with (flaggedFindings below), so the page's findings list and fixes can be tested.
 * - 'hang': reports the first two stages, then never answers (for Cancel).
 * - 'fail': fails in the joints stage with a RigError-shaped error.
 * - 'crash', 'oom', 'die': as 'chain' for a 'prepare', a fresh rig ('Rig the model': no bandwidth
 *   given) and every request on a mesh prepared with a vertex budget under the networks' 3,000 (a
 *   retry with less detail); any other request reports its first stage, then throws an error nothing catches
 *   ('crash'), replies with an allocation failure as the real worker would relay a RangeError
 *   ('oom'), or closes the worker without a word, as a browser stopping it for memory ('die').
 *   A rig on a lowered budget warns "the networks saw at most N vertices", so tests see it arrived.
 */
import type { Page } from 'playwright-core';
import { ISOLATION_HEADERS } from './harness.ts';

export type StubWorkerKind = 'chain' | 'flagged' | 'hang' | 'fail' | 'crash' | 'oom' | 'die';

/**
 * The 'flagged' worker's findings of a skeleton of J joints named joint_0..: while the last joint
 * hangs from the one before it, "it belongs under joint_1" (a set-parent fix); with 4 joints or
 * more, "joint_1 and joint_2 were found twice" (a fix with fewer joints); always, "joint_0 is off
 * centre" (no fix).
 */
const FLAGGED_FINDINGS = String.raw`
function findingsOf(skeleton) {
  const J = skeleton.parents.length, name = (j) => skeleton.names[j];
  const out = [];
  const last = J - 1;
  if (J >= 3 && skeleton.parents[last] === last - 1 && last - 1 !== 1) {
    out.push({ kind: 'limb-from-wrong-joint', joints: [last, 1], bones: [last],
      message: 'the bone ' + name(last - 1) + ' -> ' + name(last) + ' runs past ' + name(1) + ': ' + name(last) + ' probably belongs under ' + name(1),
      fix: { action: 'set-parent', joint: last, parent: 1 } });
  }
  if (J >= 4) {
    out.push({ kind: 'parallel-chains', joints: [1, 2], bones: [2],
      message: 'the joints ' + name(1) + ' and ' + name(2) + ' were found twice', fix: { action: 'redetect', detail: 'lower' } });
  }
  out.push({ kind: 'joint-off-centre', joints: [0], bones: [], message: 'the joint ' + name(0) + ' is off the centre of the body' });
  return out;
}
`;

const CHAIN = String.raw`
let mesh = null, budget;
function chain(count) {
  const p = mesh.positions;
  let minY = Infinity, maxY = -Infinity, sx = 0, sz = 0;
  for (let i = 0; i < p.length; i += 3) { minY = Math.min(minY, p[i + 1]); maxY = Math.max(maxY, p[i + 1]); sx += p[i]; sz += p[i + 2]; }
  const n = p.length / 3;
  const joints = new Float32Array(count * 3);
  for (let j = 0; j < count; j++) joints.set([sx / n, minY + ((j + 0.5) / count) * (maxY - minY), sz / n], 3 * j);
  const parents = new Int32Array(count).map((_, j) => j - 1);
  return { joints, parents, names: Array.from({ length: count }, (_, j) => 'joint_' + j), root: 0 };
}
function skin(skeleton) {
  const p = mesh.positions, n = p.length / 3, J = skeleton.parents.length;
  const joints = new Uint16Array(n), weights = new Float32Array(n).fill(1);
  for (let v = 0; v < n; v++) {
    let best = 0, bestD = Infinity;
    for (let j = 0; j < J; j++) {
      const d = (p[3 * v] - skeleton.joints[3 * j]) ** 2 + (p[3 * v + 1] - skeleton.joints[3 * j + 1]) ** 2 + (p[3 * v + 2] - skeleton.joints[3 * j + 2]) ** 2;
      if (d < bestD) { best = j; bestD = d; }
    }
    joints[v] = best;
  }
  return { k: 1, joints, weights };
}
self.onmessage = (e) => {
  const r = e.data;
  if (r.mesh) { mesh = r.mesh; budget = r.options.vertexBudget; }
  if (r.type === 'prepare') return self.postMessage({ type: 'prepare', id: r.id });  // kept for the rig that sends no mesh
  for (const stage of ['preprocess', 'joints', 'connectivity', 'skinning']) self.postMessage({ type: 'progress', id: r.id, stage, fraction: 0 });
  let skeleton;
  if (r.type === 'reskin' || r.type === 'skin') skeleton = r.skeleton;
  else if (r.type === 'reconnect') {
    const count = r.joints.length / 3;
    skeleton = { joints: r.joints, parents: new Int32Array(count).map((_, j) => j - 1), names: Array.from({ length: count }, (_, j) => 'joint_' + j), root: 0 };
  } else {  // an explicit density threshold adds a joint, an up axis other than +y two, so tests can tell them apart
    const explicit = r.options && r.options.threshold !== undefined ? 1 : 0;
    const turned = r.options && r.options.up && r.options.up !== '+y' ? 2 : 0;
    skeleton = chain(Math.max(2, Math.round(0.2 / ((r.options && r.options.bandwidth) || 0.05))) + explicit + turned);
  }
  const n = mesh.positions.length / 3;
  const result = {
    mesh, vertexMap: Int32Array.from({ length: n }, (_, v) => v), skeleton, influences: skin(skeleton),
    seconds: { preprocess: 0.1, joints: 0.2, connectivity: 0.1, skinning: 0.3 }, learntBandwidth: 0.05,
    warnings: budget ? ['the networks saw at most ' + budget + ' vertices'] : [],
    findings: typeof findingsOf === 'function' ? findingsOf(skeleton) : [],
  };
  setTimeout(() => self.postMessage({ type: r.type, id: r.id, result }), 100);
};
`;

const HANG = String.raw`
self.onmessage = (e) => {
  const r = e.data;
  self.postMessage({ type: 'progress', id: r.id, stage: 'preprocess', fraction: 0 });
  setTimeout(() => self.postMessage({ type: 'progress', id: r.id, stage: 'joints', fraction: 0.2 }), 50);
};
`;

const FAIL = String.raw`
self.onmessage = (e) => {
  const r = e.data;
  self.postMessage({ type: 'progress', id: r.id, stage: 'joints', fraction: 0.2 });
  self.postMessage({ type: r.type, id: r.id, error: { stage: 'joints', code: 'NO_JOINTS', message: 'no joint found: lower the density threshold' } });
};
`;

/** Wraps CHAIN's onmessage: \`failure\` (a statement, with the request in r) ends the requests the
 * header comment says, mid-stage. */
function failing(failure: string): string {
  return String.raw`
const FIRST_STAGE = { rig: 'preprocess', skin: 'preprocess', recluster: 'joints', reconnect: 'connectivity', reskin: 'skinning' };
const answer = self.onmessage;
let prepared;
self.onmessage = (e) => {
  const r = e.data;
  if (r.mesh) prepared = r.options.vertexBudget;
  if (r.type === 'prepare' || (r.type === 'rig' && r.options.bandwidth === undefined) || prepared < 3000) return answer(e);
  self.postMessage({ type: 'progress', id: r.id, stage: FIRST_STAGE[r.type], fraction: 0.1 });
  setTimeout(() => { ${failure} }, 50);
};
`;
}

const FAILING: Record<'crash' | 'oom' | 'die', string> = {
  crash: failing(`throw new Error('the stand-in worker broke');`),
  oom: failing(`self.postMessage({ type: r.type, id: r.id, error: { stage: FIRST_STAGE[r.type], code: 'INTERNAL', message: 'Array buffer allocation failed' } });`),
  die: failing('self.close();'),
};

/** Every stand-in has its "networks" at once: a warm-up (the page sends one when it opens) is answered
 * straight away, as the real worker does once it has loaded them. */
const WARM = String.raw`
const answerRequest = self.onmessage;
self.onmessage = (e) => (e.data.type === 'warm' ? self.postMessage({ type: 'warm', id: e.data.id }) : answerRequest(e));
`;

/** Serves a stand-in in place of rigWorker.ts on this page; `kind` is asked on each load of the worker. */
export async function routeStubWorker(page: Page, kind: () => StubWorkerKind): Promise<void> {
  await page.route(/rigWorker\.ts/, (route) => route.fulfill({
    body: stubWorkerSource(kind()),
    contentType: 'text/javascript',
    headers: { ...ISOLATION_HEADERS, 'Cross-Origin-Resource-Policy': 'same-origin' },
  }));
}

export function stubWorkerSource(kind: StubWorkerKind): string {
  if (kind === 'crash' || kind === 'oom' || kind === 'die') return CHAIN + FAILING[kind] + WARM;
  return (kind === 'chain' ? CHAIN : kind === 'flagged' ? FLAGGED_FINDINGS + CHAIN : kind === 'hang' ? HANG : FAIL) + WARM;
}
