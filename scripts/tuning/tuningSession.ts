/**
 * One model's network runs reused across a grid of settings, for choosing the pipeline's defaults
 * on val (scripts/choose-clustering.ts writes clusteringDefaults.ts, scripts/choose-skinning.ts
 * skinningDefaults.ts): the joint network runs once for every (bandwidth, threshold), the skin
 * network once per skeleton for every post-processing. The product's RigSession runs only the
 * setting it is asked for.
 */
import type { RigError } from '../../web/src/base/rigError.ts';
import type { Skeleton, SkinInfluences, TriangleMesh } from '../../web/src/base/types.ts';
import { runJointNet, type JointField } from '../../web/src/nets/jointNet.ts';
import { clusterAtThresholds, jointCountProblem, type ClusterOptions } from '../../web/src/rig/clusterJoints.ts';
import { skinInfluences, type SkinPostprocessing } from '../../web/src/rig/predictSkin.ts';
import { fromNetFrame, preprocess, type Prepared } from '../../web/src/rig/preprocess.ts';
import { checkSkinnable, skinFieldOf, type RigEnvironment } from '../../web/src/rig/rig.ts';

export class TuningSession {
  private field?: JointField;

  private constructor(private readonly env: RigEnvironment, readonly prepared: Prepared) {}

  static create(env: RigEnvironment, mesh: TriangleMesh): TuningSession {
    return new TuningSession(env, preprocess(env.core, mesh, env.nets.features));
  }

  /** The joint network's own learnt h, once the network has run. */
  get networkBandwidth(): number | undefined {
    return this.field?.bandwidth;
  }

  /** Joints in input units at each density threshold (one mean-shift convergence for all), or the
   * error RigSession.joints() would throw at that threshold; no fallback to another threshold. */
  async jointsAtThresholds(o: Omit<ClusterOptions, 'threshold'>, thresholds: readonly number[]): Promise<(Float32Array | RigError)[]> {
    const net = this.prepared.net;
    this.field ??= await runJointNet(this.env.nets, net);
    return clusterAtThresholds(this.env.core, this.field, net, o, thresholds).map((joints) =>
      jointCountProblem(joints.length / 3, net) ?? fromNetFrame(this.env.core, this.prepared, joints));
  }

  /** The weights under each post-processing, from one run of the skin network. */
  async skinPostprocessed(skeleton: Skeleton, settings: readonly SkinPostprocessing[]): Promise<SkinInfluences[]> {
    checkSkinnable(skeleton, this.prepared.net);
    const field = await skinFieldOf(this.env, this.prepared, skeleton);
    return settings.map((o) => skinInfluences(this.env.core, this.prepared, field, o));
  }
}
