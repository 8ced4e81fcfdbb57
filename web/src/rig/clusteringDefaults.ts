/**
 * Default mean-shift settings, chosen on val.txt by scripts/choose-clustering.ts (best mean IoU over
 * 40 models; do not edit by hand: re-run it after retraining the joint network).
 * bandwidth null: the joint network's learnt h (0.0400 when chosen).
 */
export const DEFAULT_BANDWIDTH: number | null = 0.05;
export const DEFAULT_THRESHOLD = 0.0001;
