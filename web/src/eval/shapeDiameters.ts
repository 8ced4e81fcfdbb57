/**
 * The match threshold of the skeleton IoU: one local shape diameter per reference joint
 * (docs/EVALUATION.md). The C++ core measures the raw diameters (rn_local_shape_diameter: mean first-hit
 * distance of 14 rays in the plane perpendicular to the joint's bone, NaN when no ray hits, e.g. a
 * joint outside the mesh); this file applies the metric's fallback for the joints without one.
 */
import { median } from '../base/median';

/**
 * raw: #G diameters, NaN (or any non-finite value) where no ray hit.
 * Returns a new #G array where each missing diameter is the median of the model's finite ones.
 * Throws when no joint has a finite diameter: the reference mesh or skeleton is broken and no
 * threshold can be defined, which the caller must see rather than a silent 0% IoU.
 */
export function fillMissingDiameters(raw: Float32Array): Float32Array {
  const finite: number[] = [];
  for (let g = 0; g < raw.length; g++) if (Number.isFinite(raw[g])) finite.push(raw[g]);
  const filled = Float32Array.from(raw);
  if (finite.length === raw.length) return filled;
  if (finite.length === 0) {
    throw new Error(`shapeDiameters: none of the ${raw.length} reference joints has a diameter`);
  }
  const fallback = median(finite);
  for (let g = 0; g < filled.length; g++) if (!Number.isFinite(filled[g])) filled[g] = fallback;
  return filled;
}
