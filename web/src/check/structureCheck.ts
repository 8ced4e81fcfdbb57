/**
 * The structural check of a rig: every kind of check (one file each) over the rig's measurements
 * (structureInputs.ts), the candidates above their kind's threshold told as findings, worst first.
 */
import { FINDING_KINDS, type Finding, type FindingKind } from '../base/finding.ts';
import type { Skeleton, TriangleMesh } from '../base/types.ts';
import type { RignetCore } from '../core/rignetCore.ts';
import { boneOutside } from './boneOutside.ts';
import { bonesCross } from './bonesCross.ts';
import { brokenSymmetry } from './brokenSymmetry.ts';
import { FINDING_THRESHOLDS } from './findingThresholds.ts';
import { jointOffCentre } from './jointOffCentre.ts';
import { limbFromWrongJoint } from './limbFromWrongJoint.ts';
import { parallelChains } from './parallelChains.ts';
import { rootOffCentre } from './rootOffCentre.ts';
import type { Candidate, StructureCheckKind } from './structureCheckKind.ts';
import { measureStructure, type StructureInputs } from './structureInputs.ts';

export const STRUCTURE_CHECKS: readonly StructureCheckKind[] = [
  boneOutside, bonesCross, jointOffCentre, parallelChains, limbFromWrongJoint, brokenSymmetry, rootOffCentre,
];

/** At most this many findings of one kind are listed (the worst). */
const MAX_PER_KIND = 5;

export type Thresholds = Record<FindingKind, number>;

/** Per kind, the worst candidate's severity (0 when there is none): what the thresholds are fitted on. */
export function worstSeverities(inputs: StructureInputs): Thresholds {
  const out = Object.fromEntries(FINDING_KINDS.map((k) => [k, 0])) as Thresholds;
  for (const check of STRUCTURE_CHECKS) {
    for (const c of check.candidates(inputs)) out[check.kind] = Math.max(out[check.kind], c.severity);
  }
  return out;
}

function strip({ severity: _, ...finding }: Candidate): Finding {
  return finding;
}

/** The findings of a rig from its measurements. thresholds: per kind (default: the fitted ones). */
export function findingsOf(inputs: StructureInputs, thresholds: Partial<Thresholds> = FINDING_THRESHOLDS): Finding[] {
  const out: Finding[] = [];
  for (const check of STRUCTURE_CHECKS) {
    const limit = Math.max(check.floor, thresholds[check.kind] ?? check.floor);
    const found = check.candidates(inputs).filter((c) => c.severity > limit).sort((a, b) => b.severity - a.severity);
    if (!found.length) continue;
    if (check.merge) out.push(check.merge(inputs, found));
    else out.push(...found.slice(0, MAX_PER_KIND).map(strip));
  }
  return out;
}

/** mesh and skeleton in the networks' frame (longest side 1, feet at y = 0). */
export function checkStructure(core: RignetCore, mesh: TriangleMesh, skeleton: Skeleton,
  thresholds: Partial<Thresholds> = FINDING_THRESHOLDS): Finding[] {
  return findingsOf(measureStructure(core, mesh, skeleton), thresholds);
}
