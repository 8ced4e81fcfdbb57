/**
 * The pipeline: preprocess -> joints (network field + mean-shift) -> connectivity -> skinning.
 * A RigSession keeps the expensive intermediate results (the prepared mesh, the joint network's
 * field) so the viewer can re-cluster with another bandwidth or threshold, or re-connect and
 * re-skin an edited skeleton, without re-running what did not change.
 * Works the same in a Web Worker, a page or Node: the caller passes the core and the networks.
 */
import type { Finding } from '../base/finding';
import { RigError } from '../base/rigError';
import type { RigResult, Skeleton, SkinInfluences, StageName, TriangleMesh } from '../base/types';
import { checkStructure } from '../check/structureCheck';
import type { RignetCore } from '../core/rignetCore';
import { runJointNet, type JointField } from '../nets/jointNet';
import type { Nets } from '../nets/netSession';
import { heatField, type SkinMethod } from './boneHeatSkinning';
import { DEFAULT_BANDWIDTH } from './clusteringDefaults';
import { chooseSkeleton } from './chooseSkeleton';
import { clusterJoints, weightBudgetExceeded, type ClusterOptions } from './clusterJoints';
import { connectJoints } from './connectJoints';
import type { UpAxis } from './orientation';
import { skinField, skinInfluences, type SkinField } from './predictSkin';
import { fromNetFrame, preprocess, toNetFrame, type MemoryPlan, type NetMesh, type Prepared, type PrepareOptions } from './preprocess';
import type { MemoryBudget } from './memoryEstimate';
import { makePiecesRigid } from './rigidPieces';
import { validateInfluences, validateSkeleton } from './validateRig';

export interface RigEnvironment {
  core: RignetCore;
  nets: Nets;
  /** What a rig may use of this environment's memory (memoryEstimate.ts); default
   * DEFAULT_MEMORY_BUDGET (a browser tab). Node sets it from the machine (pipeline/nodeEnvironment.ts);
   * RigOptions.memoryBudget overrides it for one run. */
  memory?: MemoryBudget;
}

/** up (default +y, as RigNet expects: set it for a Z-up export, a mesh lying on its back or upside
 * down) and vertexBudget (how finely the networks see the mesh) come from PrepareOptions. */
export interface RigOptions extends ClusterOptions, PrepareOptions {
  /** Joint index to use as root instead of RootNet's choice (corrections). */
  root?: number;
  /** How the weights are computed: the skin network (default) or bone heat. */
  weights?: SkinMethod;
}

/** stage, and the fraction of the whole run done when it starts (0..1). */
export type ProgressCallback = (stage: StageName, fraction: number) => void;

/** Rough share of run time per stage on a 5K-vertex mesh, for an honest progress bar. */
const STAGE_SHARE: Record<StageName, [number, number]> = {
  preprocess: [0, 0.2], joints: [0.2, 0.45], connectivity: [0.45, 0.6], skinning: [0.6, 1],
};

function now(): number {
  return (globalThis.performance ?? Date).now() / 1000;
}

export class RigSession {
  readonly seconds: Record<StageName, number> = { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 };
  private field?: JointField;
  /** What the last clustering told the user (e.g. a lowered density threshold). */
  private clusterWarnings: string[] = [];
  /** The mean-shift bandwidth of the last clustering. */
  bandwidth?: number;

  private constructor(private readonly env: RigEnvironment, readonly prepared: Prepared,
    public onProgress: ProgressCallback) {}

  /** plan: for the memory estimate, the joints of a skeleton given to skin (no joint or bone
   * network then); by default it plans for PLANNED_JOINTS, and the joints found are checked again. */
  static create(env: RigEnvironment, mesh: TriangleMesh, onProgress: ProgressCallback = () => {}, prepare: PrepareOptions = {}, plan: MemoryPlan = {}): RigSession {
    onProgress('preprocess', STAGE_SHARE.preprocess[0]);
    const t = now();
    const prepared = preprocess(env.core, mesh, env.nets.features, { ...prepare, memoryBudget: prepare.memoryBudget ?? env.memory }, plan);
    const s = new RigSession(env, prepared, onProgress);
    s.seconds.preprocess = now() - t;
    return s;
  }

  /** The bandwidth used when none is given, once the joint network has run: the one chosen on
   * val (clusteringDefaults.ts) or else the network's learnt h. */
  get learntBandwidth(): number | undefined {
    return this.field ? DEFAULT_BANDWIDTH ?? this.field.bandwidth : undefined;
  }

  /** Joints in input units (#J x 3). Runs the joint network once per session. */
  async joints(o: ClusterOptions = {}): Promise<Float32Array> {
    this.onProgress('joints', STAGE_SHARE.joints[0]);
    const t = now();
    const net = this.prepared.net;
    this.field ??= await runJointNet(this.env.nets, net);
    this.clusterWarnings = [];
    this.bandwidth = o.bandwidth ?? this.learntBandwidth;
    const normalized = clusterJoints(this.env.core, net, this.field, { ...o, bandwidth: this.bandwidth }, this.clusterWarnings);
    this.seconds.joints = now() - t;
    return fromNetFrame(this.env.core, this.prepared, normalized);
  }

  /** Connect joints (input units) into a skeleton. */
  async connect(joints: Float32Array, o: { symmetry?: boolean; root?: number } = {}): Promise<Skeleton> {
    this.onProgress('connectivity', STAGE_SHARE.connectivity[0]);
    const t = now();
    const normalized = toNetFrame(this.env.core, this.prepared, joints);
    const c = await connectJoints(this.env.core, this.env.nets, this.prepared.net, normalized, o);
    this.seconds.connectivity = now() - t;
    const nJ = c.parents.length;
    const skeleton = { joints, parents: c.parents, root: c.root, names: Array.from({ length: nJ }, (_, j) => `joint_${j}`) };
    validateSkeleton(skeleton);
    return skeleton;
  }

  /** Skinning weights for a skeleton (input units) on the repaired full-resolution mesh. */
  async skin(skeleton: Skeleton, method: SkinMethod = 'network'): Promise<SkinInfluences> {
    checkSkinnable(skeleton, this.prepared.net);
    this.onProgress('skinning', STAGE_SHARE.skinning[0]);
    const t = now();
    const joints = toNetFrame(this.env.core, this.prepared, skeleton.joints);
    const field = method === 'heat'
      ? heatField(this.env.core, this.prepared, joints, skeleton.parents)
      : await skinField(this.env.core, this.env.nets, this.prepared, joints, skeleton.parents);
    // Heat is smooth already: none of the network's one-ring passes; and it stays the plain
    // baseline (Baran-Popovic), without the rigid pieces.
    let influences = skinInfluences(this.env.core, this.prepared, field, method === 'heat' ? { smoothingIterations: 0 } : {});
    if (method === 'network') {
      const mesh = { positions: this.prepared.normalized, faces: this.prepared.mesh.faces };
      influences = makePiecesRigid(this.env.core.forStage('skinning'), mesh, joints, skeleton.parents, influences);
    }
    this.seconds.skinning = now() - t;
    validateInfluences(influences, this.prepared.mesh.positions.length / 3, skeleton.parents.length);
    this.onProgress('skinning', 1);
    return influences;
  }

  /** What is structurally wrong with a skeleton (input units) on this mesh (web/src/check). */
  check(skeleton: Skeleton): Finding[] {
    const core = this.env.core.forStage('connectivity');
    return checkStructure(core, this.prepared.net, { ...skeleton, joints: toNetFrame(core, this.prepared, skeleton.joints) });
  }

  result(skeleton: Skeleton, influences: SkinInfluences, findings: Finding[] = this.check(skeleton)): RigResult {
    return {
      mesh: this.prepared.mesh,
      vertexMap: this.prepared.vertexMap,
      skeleton,
      influences,
      seconds: { ...this.seconds },
      warnings: [...this.prepared.warnings, ...this.clusterWarnings],
      findings,
    };
  }
}

/** Before any skinning work (and any progress): the skeleton is valid and its weights fit in memory. */
export function checkSkinnable(skeleton: Skeleton, net: NetMesh): void {
  validateSkeleton(skeleton);
  // The same memory budget rig's joints meet (clusterJoints), for a skeleton from a file or edits.
  const tooLarge = weightBudgetExceeded(skeleton.parents.length, net, 'skinning', 'use a skeleton with fewer joints');
  if (tooLarge) throw tooLarge;
}

/** The skin network's weights for a skeleton in input units. */
export function skinFieldOf(env: RigEnvironment, prepared: Prepared, skeleton: Skeleton): Promise<SkinField> {
  return skinField(env.core, env.nets, prepared, toNetFrame(env.core, prepared, skeleton.joints), skeleton.parents);
}

/** Rig a mesh end to end: joints, hierarchy, root and weights for the full-resolution mesh. */
export async function rig(env: RigEnvironment, mesh: TriangleMesh, options: RigOptions = {},
  onProgress?: ProgressCallback): Promise<RigResult> {
  const session = RigSession.create(env, mesh, onProgress, options);
  const { skeleton, findings } = await chooseSkeleton(session, options);
  return session.result(skeleton, await session.skin(skeleton, options.weights), findings);
}

/** Predict weights for a given skeleton (input units), e.g. the one already in a rigged file. */
export async function skin(env: RigEnvironment, mesh: TriangleMesh, skeleton: Skeleton,
  onProgress?: ProgressCallback, up: UpAxis = '+y', method: SkinMethod = 'network'): Promise<RigResult> {
  if (skeleton.parents.length === 0) throw new RigError('skinning', 'NO_JOINTS', 'the skeleton has no joints');
  const session = RigSession.create(env, mesh, onProgress, { up }, { joints: skeleton.parents.length, boneNetwork: false });
  return session.result(skeleton, await session.skin(skeleton, method));
}
