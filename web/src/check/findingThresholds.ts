/**
 * Per kind of structural finding, the severity above which a rig is flagged: the level that at
 * most 1% of the artist-made reference rigs of train.txt exceed (2163 rigs), never below the
 * kind's floor; fitted on training rigs only, never on the sets the check is reported on.
 * Written by `npx tsx scripts/calibrate-findings.ts --list train.txt --write`.
 */
import type { FindingKind } from '../base/finding.ts';

export const FINDING_THRESHOLDS: Record<FindingKind, number> = {
  'bone-outside': 4.98,
  'bones-cross': 6.55,
  'joint-off-centre': 4.01,
  'parallel-chains': 1.36,
  'limb-from-wrong-joint': 22.3,
  'broken-symmetry': 14.1,
  'root-off-centre': 0.283,
};
