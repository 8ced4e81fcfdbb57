/**
 * Default mean-shift settings, chosen on val.txt by scripts/choose-clustering.ts (best mean IoU over
 * 270 models at the learnt h among those with at least 1.05 x the references' joints per model; do not edit by hand: re-run it after retraining the joint network).
 * bandwidth null: the joint network's learnt h (0.0392 when chosen).
 */
export const DEFAULT_BANDWIDTH: number | null = null;
export const DEFAULT_THRESHOLD = 0.00003;
/** The joint network's learnt h when these were chosen (reports quote it). */
export const LEARNT_BANDWIDTH_WHEN_CHOSEN = 0.0392;
/** Val models the choice was made on. */
export const CHOSEN_ON_MODELS = 270;
