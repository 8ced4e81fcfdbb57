/**
 * The skin attributes a geometry carries, as three.js names them: skinIndex / skinWeight (glTF's
 * JOINTS_0 / WEIGHTS_0), then joints_n / weights_n for each further set of four (GLTFLoader's
 * names for JOINTS_n / WEIGHTS_n). Read by readSkeleton and, for a mesh it did not build, by the
 * exporter.
 */
import type { BufferAttribute, BufferGeometry } from 'three';

/** The (index, weight) attribute pairs of a geometry: skinIndex/skinWeight, then joints_n/weights_n
 * (the names GLTFLoader gives JOINTS_n/WEIGHTS_n). */
export function influenceSets(geometry: BufferGeometry): [BufferAttribute, BufferAttribute][] {
  const sets: [BufferAttribute, BufferAttribute][] = [];
  const index = geometry.getAttribute('skinIndex');
  const weight = geometry.getAttribute('skinWeight');
  if (!index || !weight) return sets;
  sets.push([index as BufferAttribute, weight as BufferAttribute]);
  for (let n = 1; ; n++) {
    const moreIndex = geometry.getAttribute(`joints_${n}`);
    const moreWeight = geometry.getAttribute(`weights_${n}`);
    if (!moreIndex || !moreWeight) break;
    sets.push([moreIndex as BufferAttribute, moreWeight as BufferAttribute]);
  }
  return sets;
}
