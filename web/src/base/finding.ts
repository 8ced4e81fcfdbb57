/**
 * A structural finding about a rig: something an animator would reject (a bone outside the body,
 * two chains in one limb, a limb hanging from the wrong joint), with the joints and bones it is
 * about and the fix the app can offer. web/src/check computes them.
 */

export const FINDING_KINDS = [
  'bone-outside', 'bones-cross', 'joint-off-centre', 'parallel-chains',
  'limb-from-wrong-joint', 'broken-symmetry', 'root-off-centre',
] as const;
export type FindingKind = (typeof FINDING_KINDS)[number];

/** What the user can do about a finding, in one click where the app supports it. */
export type FindingFix =
  | { action: 'set-parent'; joint: number; parent: number }
  | { action: 'set-root'; joint: number }
  | { action: 'reconnect' }
  | { action: 'redetect'; detail: 'lower' | 'higher'; symmetry?: boolean };

export interface Finding {
  kind: FindingKind;
  /** Joints it is about (skeleton indices). */
  joints: number[];
  /** Bones it is about, each named by its child joint (the bone parents[j] -> j). */
  bones: number[];
  /** Plain words, naming the joints. */
  message: string;
  fix?: FindingFix;
}
