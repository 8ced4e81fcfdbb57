/**
 * Skinning post-processing, chosen on val.txt by scripts/choose-skinning.ts: the best
 * min(precision, recall) over 270 models, on the reference skeletons
 * (precision 79.9%, recall 80.0%, avg L1 0.440). The paper: one pass, 0.35. Do not edit by hand: re-run it after retraining the skin network.
 */
/** One-ring averaging passes on the network's mesh. */
export const SKIN_SMOOTHING_ITERATIONS = 4;
/** Influences below this fraction of a vertex's largest weight are dropped. */
export const SKIN_RELATIVE_THRESHOLD = 0.6;
/** Val models the choice was made on. */
export const SKIN_CHOSEN_ON_MODELS = 270;
