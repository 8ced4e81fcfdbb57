/**
 * The skeleton a rig returns, chosen among candidates by the structural check. When the default
 * clustering's skeleton has a limb found twice (parallel-chains) or a bone that runs past another
 * joint (limb-from-wrong-joint: a knot of joints where a limb meets the body), coarser clusterings
 * are tried (a larger mean-shift bandwidth finds each limb once), finest first, and the first
 * without those findings and with no more findings in all is taken; otherwise the default stays.
 * Other findings do not trigger it: a coarser bandwidth has fewer findings mostly because it has
 * fewer joints (a wing or a leg lost), which is no fix. Only the mean-shift and the connectivity run again: the
 * joint network's field is kept by the session. Measured against the default alone
 * (docs/EVALUATION.md, Structural check): IoU and precision up, recall down, on train, val and CC0.
 */
import type { Finding, FindingKind } from '../base/finding';
import { RigError } from '../base/rigError';
import type { Skeleton } from '../base/types';
import type { RigOptions, RigSession } from './rig';

/** The findings a coarser clustering can mend. */
export const COARSER_MENDS: ReadonlySet<FindingKind> = new Set<FindingKind>(['parallel-chains', 'limb-from-wrong-joint']);

/** Bandwidths tried, as factors of the default, finest first. */
export const CANDIDATE_BANDWIDTH_FACTORS = [1, 1.25, 1.5625] as const;

export interface ChosenSkeleton {
  skeleton: Skeleton;
  findings: Finding[];
  /** The mean-shift bandwidth its joints came from. */
  bandwidth: number;
}

/** With an explicit bandwidth (the user's slider) only that one is used. */
export async function chooseSkeleton(session: RigSession, o: RigOptions = {}): Promise<ChosenSkeleton> {
  const connect = async (bandwidth: number | undefined): Promise<ChosenSkeleton> => {
    const joints = await session.joints({ ...o, bandwidth });
    const skeleton = await session.connect(joints, { symmetry: o.symmetry, root: o.root });
    return { skeleton, findings: session.check(skeleton), bandwidth: session.bandwidth! };
  };
  const doubled = (c: ChosenSkeleton) => c.findings.some((f) => COARSER_MENDS.has(f.kind));
  const byDefault = await connect(o.bandwidth);
  if (o.bandwidth !== undefined || !doubled(byDefault)) return byDefault;
  for (const factor of CANDIDATE_BANDWIDTH_FACTORS.slice(1)) {
    let candidate: ChosenSkeleton;
    try {
      candidate = await connect(byDefault.bandwidth * factor);
    } catch (error) {
      if (error instanceof RigError && error.stage === 'joints') continue;  // no joints at this bandwidth
      throw error;
    }
    if (!doubled(candidate) && candidate.findings.length <= byDefault.findings.length) return candidate;
  }
  // The session's clustering warnings and timings are the last run's: run the default's again.
  await session.joints({ ...o, bandwidth: byDefault.bandwidth });
  return byDefault;
}
