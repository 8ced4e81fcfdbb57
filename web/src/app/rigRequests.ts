/**
 * The workspace's requests to the rigging worker (RigClient), one at a time: rig with the networks,
 * find the joints again, new weights for an edited skeleton, its bones connected anew. Each shows
 * its stages' progress in the rig panel and, when it ends, its rig (through the host) or what went
 * wrong; one for a model that was replaced meanwhile is dropped. It keeps track of what the worker
 * holds for the current model (nothing, a skin-only session, or the joint field too) so that each
 * request starts the session it needs: a worker stopped or lost holds nothing.
 *
 * A failure leaves the page as it was (the model, the rig shown, the edits, the undo history) and
 * stays in the rig panel until dismissed or the next request. When the worker ran out of memory,
 * crashed or did not finish, it offers to run the request again with less detail (lessDetail.ts);
 * the budget lowered then holds for the model's later requests, which say so.
 *
 * warm() starts the worker loading the core and the networks when the page opens, and prepare()
 * has it preprocess each model as it opens, so the first rig pays for neither after the click;
 * document.body.dataset.networks is 'loading', then 'ready' (removed when the worker is lost, with
 * its networks). A request that still waits for them shows "Loading networks" first. A fresh rig's status gives its time as the page's clock saw it, from
 * the click to the rig shown (rigTimes.ts).
 */
import { RigError } from '../base/rigError.ts';
import { cloneSkeleton } from '../base/skeletonEdits.ts';
import type { Skeleton, StageName } from '../base/types.ts';
import type { OpenedModel } from '../pipeline/openModel.ts';
import { workerRigger, type Rigger } from '../pipeline/rigger.ts';
import type { ClusterOptions } from '../rig/clusterJoints.ts';
import type { PrepareOptions } from '../rig/preprocess.ts';
import type { RigOptions } from '../rig/rig.ts';
import { RigClient } from '../rig/rigClient.ts';
import type { WorkerRigResult } from '../rig/workerProtocol.ts';
import { lessDetailNote, lowerVertexBudget } from './lessDetail.ts';
import { userMessage, warningText } from './rigMessages.ts';
import type { RigPanel } from './rigPanel.ts';
import type { RigSource } from './rigState.ts';
import { formatSeconds, secondsBetween, stageTimes } from './rigTimes.ts';
import type { StatusLine } from './statusLine.ts';

/** Longest a request may run before the worker is stopped (large meshes on slow machines). */
const TIME_LIMIT_MS = 300_000;

const ALL_STAGES: StageName[] = ['preprocess', 'joints', 'connectivity', 'skinning'];

export interface RequestHost {
  /** The model the requests are for. */
  opened(): OpenedModel | null;
  /** Whether a rig is shown: what a cancelled request leaves the page in. */
  hasRig(): boolean;
  /** A request starts: posing and picking stop. */
  starting(): void;
  /** A request's rig came back: show it; undoLabel names the action to undo (null: a fresh rig, a new history; RigHistory.showNew). */
  show(result: WorkerRigResult, source: RigSource, undoLabel: string | null): void;
  refresh(): void;
}

export class RigRequests {
  private client: RigClient | null = null;
  private running = false;
  /** What the worker holds for the current model: nothing, a skin-only session, or the joint field too. */
  private session: 'none' | 'skin' | 'network' = 'none';
  /** The most vertices the networks see of the current model: theirs (undefined) until a retry lowers it. */
  private vertexBudget: number | undefined;

  constructor(private readonly panel: RigPanel, private readonly status: StatusLine, private readonly host: RequestHost) {}

  get busy(): boolean {
    return this.running;
  }

  /** Loads the core and the networks in the worker now, before any request. */
  warm(): void {
    document.body.dataset.networks = 'loading';
    this.rigClient().warm().then(() => { document.body.dataset.networks = 'ready'; },
      // A failed load is tried again, and reported, by the next request; a lost worker took them along.
      () => { delete document.body.dataset.networks; });
  }

  /** The worker preprocesses the model just opened while its networks load, so that a rig of it
   * (as "Rig the model" asks for it) starts at the joint network. A failure is the rig's to report. */
  prepare(opened: OpenedModel): void {
    this.rigClient().prepare(opened.mesh, this.preparation()).catch(() => {});
  }

  /** A new model (or none): a running request is stopped, and the worker's session is stale. */
  reset(): void {
    if (this.running) this.client?.cancel('a new model was opened');
    this.running = false;
    this.session = 'none';
    this.vertexBudget = undefined;
  }

  cancel(): void {
    this.client?.cancel();
  }

  rigWithNetworks(options: RigOptions): void {
    void this.request('Rigging', ALL_STAGES, () => this.rigWithNetworks(options),
      (c) => workerRigger(c, { ...options, vertexBudget: this.vertexBudget }), (r, startedMs) => {
        this.session = 'network';
        this.host.show(r, 'network', null);
        const total = formatSeconds(secondsBetween(startedMs, performance.now()));
        const load = r.seconds.load === undefined ? '' : ` (${formatSeconds(r.seconds.load)} of it loading the networks)`;
        this.status.show(`Rigged: ${r.skeleton.parents.length} joints in ${total}${load}.${warningText(r.warnings)}`, r.warnings.length ? 'warning' : 'info');
      });
  }

  /** The joint field of the last network rig clustered again; when the worker no longer holds it
   * (stopped or lost since), the networks run again first. */
  recluster(options: ClusterOptions): void {
    const kept = this.session === 'network';
    void this.request('Finding joints', kept ? ['joints', 'connectivity', 'skinning'] : ALL_STAGES, () => this.recluster(options),
      (c) => (opened, p) => (kept ? c.recluster(options, p) : c.rig(opened.mesh, { ...options, ...this.preparation() }, p)), (r) => {
        this.session = 'network';
        this.host.show(r, 'network', 're-detect joints');
        this.status.show(`Joints found again: ${r.skeleton.parents.length} joints.`);
      });
  }

  /** Keeps the edited bones as they are; new weights for them. */
  updateWeights(edited: Skeleton, source: RigSource): void {
    const skeleton = cloneSkeleton(edited);
    const fresh = this.session === 'none';
    void this.request('Computing weights', fresh ? ['preprocess', 'skinning'] : ['skinning'], () => this.updateWeights(skeleton, source),
      (c) => (opened, p) => (fresh ? c.skin(opened.mesh, skeleton, this.preparation(), p) : c.reskin(skeleton, p)), (r) => {
        if (this.session === 'none') this.session = 'skin';
        this.host.show(r, source, 'update weights');
        this.status.show(`Weights updated for ${r.skeleton.parents.length} joints.`);
      });
  }

  /** Connects the edited joints into bones anew (BoneNet, RootNet unless a root is kept), then skins. */
  reconnect(edited: Skeleton, source: RigSource): void {
    const skeleton = cloneSkeleton(edited);
    const fresh = this.session === 'none';
    const symmetry = (document.getElementById('symmetry') as HTMLInputElement | null)?.checked ?? true;
    void this.request('Connecting bones', fresh ? ['preprocess', 'connectivity', 'skinning'] : ['connectivity', 'skinning'], () => this.reconnect(skeleton, source),
      (c) => async (opened, p) => {
        // A reconnect needs a worker session on this mesh; a skin request makes one (and waits for
        // the networks, when the worker has yet to load them).
        const load = fresh ? (await c.skin(opened.mesh, skeleton, this.preparation(), p)).seconds.load : undefined;
        const reconnected = await c.reconnect(skeleton.joints.slice(), { symmetry, root: skeleton.root }, p);
        if (load !== undefined) reconnected.seconds.load = load;
        return reconnected;
      }, (r) => {
        if (this.session === 'none') this.session = 'skin';
        // The joints went in in this order: they keep their names.
        if (r.skeleton.names.length === skeleton.names.length) r.skeleton.names = [...skeleton.names];
        this.host.show(r, source, 're-connect');
        this.status.show(`Bones re-connected: ${r.skeleton.parents.length} joints, root ${r.skeleton.names[r.skeleton.root]}.`);
      });
  }

  /** The user says the character is a biped: the humanoid body fitted to the mesh replaces the
   * shown skeleton, skinned (the worker's fitHumanoid; a session on this mesh is made first, with
   * the shown skeleton, when there is none). Undone like any other action. */
  fitHumanoid(shown: Skeleton, source: RigSource, done?: () => void): void {
    const skeleton = cloneSkeleton(shown);
    const fresh = this.session === 'none';
    void this.request('Fitting a humanoid body', fresh ? ['preprocess', 'skinning'] : ['skinning'], () => this.fitHumanoid(skeleton, source, done),
      (c) => async (opened, p) => {
        if (fresh) await c.skin(opened.mesh, skeleton, this.preparation(), p);
        return c.fitHumanoid(p);
      }, (r) => {
        if (this.session === 'none') this.session = 'skin';
        this.host.show(r, source, 'fit a humanoid body');
        this.status.show(`Humanoid body fitted: ${r.skeleton.parents.length} joints.`);
        done?.();
      });
  }

  /** How a fresh session prepares the mesh: as the rig shown was (a fresh rig's options say the same). */
  private preparation(): PrepareOptions {
    return { up: this.panel.upAxis, vertexBudget: this.vertexBudget };
  }

  /** The client, made when first needed (the warm-up, or the first request). */
  private rigClient(): RigClient {
    this.client ??= new RigClient(() => new Worker(new URL('../worker/rigWorker.ts', import.meta.url), { type: 'module' }), TIME_LIMIT_MS,
      () => {
        this.session = 'none';
        delete document.body.dataset.networks;
      });
    return this.client;
  }

  /** again: the same request made anew, for a retry with less detail. done: its rig came back;
   * startedMs: when the request started (performance.now()), to time it to the rig shown. */
  private async request(label: string, stages: StageName[], again: () => void, rigger: (client: RigClient) => Rigger<WorkerRigResult>,
    done: (r: WorkerRigResult, startedMs: number) => void): Promise<void> {
    const startedMs = performance.now();
    const opened = this.host.opened();
    if (this.running || !opened) return;
    const client = this.rigClient();
    const note = this.vertexBudget === undefined ? null : lessDetailNote(this.vertexBudget);
    this.running = true;
    this.host.starting();
    this.panel.setBusy(true);
    this.panel.startStages(stages, !client.ready);
    this.panel.showMessage(note ? `${label} ${note}…` : `${label}…`);
    this.status.show(`${label} ${opened.model.fileName}${note ? ` ${note}` : ''}…`);
    document.body.dataset.rig = 'running';
    this.host.refresh();
    try {
      const result = await rigger(client)(opened, (stage) => this.panel.progress(stage));
      if (opened !== this.host.opened()) return;
      this.panel.finishStages(stageTimes(result.seconds, stages));
      this.panel.showMessage(note ? `Done ${note}.` : null);
      this.running = false;
      document.body.dataset.networks = 'ready';
      done(result, startedMs);
      document.body.dataset.rig = 'ready';
    } catch (error) {
      if (opened !== this.host.opened()) return;
      this.panel.stopStages();
      const e = error instanceof RigError ? error : new RigError('core', 'INTERNAL', (error as Error)?.message ?? String(error));
      if (e.code === 'CANCELLED') {
        this.panel.showMessage('Cancelled. Nothing was changed.');
        this.status.show('Cancelled.');
        document.body.dataset.rig = this.host.hasRig() ? 'ready' : 'none';
      } else {
        const message = userMessage(e);
        const lower = lowerVertexBudget(e, this.vertexBudget, opened.mesh.positions.length / 3);
        this.panel.showFailure(message, lower === null ? null : {
          title: `Run it again ${lessDetailNote(lower)}`,
          run: () => {
            this.vertexBudget = lower;
            again();
          },
        });
        this.status.show(message, 'error');
        document.body.dataset.rig = 'error';
        console.error(error);
      }
    } finally {
      if (opened === this.host.opened()) {
        this.running = false;
        this.panel.setBusy(false);
        this.host.refresh();
      }
    }
  }
}
