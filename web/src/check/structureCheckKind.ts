/**
 * One kind of structural check: from a rig's measurements, candidates each with a severity
 * (larger is worse). A candidate becomes a finding when its severity exceeds the kind's
 * threshold, which is the larger of the kind's floor (the least severity that is wrong by
 * definition, e.g. two bones closer than the limb's radius) and the level that almost no
 * artist-made rig of the training set reaches (findingThresholds.ts).
 */
import type { Finding, FindingKind } from '../base/finding.ts';
import type { StructureInputs } from './structureInputs.ts';

export interface Candidate extends Finding {
  severity: number;
}

export interface StructureCheckKind {
  kind: FindingKind;
  floor: number;
  /** What the severity measures, for the calibration report. */
  severity: string;
  candidates(inputs: StructureInputs): Candidate[];
  /** Several findings of this kind are told as one (default: one finding each). */
  merge?: (inputs: StructureInputs, found: Candidate[]) => Finding;
}

export function jointName(inputs: StructureInputs, j: number): string {
  return inputs.skeleton.names[j] ?? `joint ${j}`;
}

export function boneName(inputs: StructureInputs, j: number): string {
  return `${jointName(inputs, inputs.skeleton.parents[j]!)} → ${jointName(inputs, j)}`;
}

/** Bones by child joint. */
export function boneList(inputs: StructureInputs): number[] {
  const out: number[] = [];
  inputs.skeleton.parents.forEach((p, j) => p >= 0 && out.push(j));
  return out;
}

export function percent(x: number): string {
  return `${Math.round(100 * x)}%`;
}

/** Whether two bones (by child joint) meet: they share a joint, or joints at one place (site). */
export function bonesMeet(inputs: StructureInputs, a: number, b: number): boolean {
  const { site, skeleton } = inputs;
  const ends = (j: number) => [site[j]!, site[skeleton.parents[j]!]!];
  const [a0, a1] = ends(a), [b0, b1] = ends(b);
  return a0 === b0 || a0 === b1 || a1 === b0 || a1 === b1;
}

/** Closer than this x the radius is exactly on it: a bone laid along another, or through a joint,
 * by construction (an artist's helper or twist bones); a detection is never that exact. */
const CONSTRUCTION = 0.02;

export function isConstruction(distance: number, radius: number): boolean {
  return distance < CONSTRUCTION * radius;
}
