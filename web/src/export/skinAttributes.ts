/**
 * Skinning weights as three.js / glTF vertex attributes.
 *
 * three's renderer reads four influences (skinIndex, skinWeight); glTF adds sets of four more
 * (JOINTS_1 / WEIGHTS_1, which GLTFExporter writes from attributes named joints_1 / weights_1).
 * A rigged mesh keeps the four it draws with as attributes, and all of its influences (up to 8)
 * beside them here, so the exporter can write 4 or 8 per vertex without losing precision.
 */
import { BufferAttribute, type BufferGeometry } from 'three';
import type { SkinInfluences } from '../base/types.ts';
import { influenceSets } from '../load/influenceSets.ts';

export type InfluenceSlots = 4 | 8;

/** The most influences per vertex kept beside a geometry (two glTF sets). */
export const MAX_INFLUENCES = 8;

// A WeakMap, not geometry.userData: GLTFExporter writes userData into the file as extras.
const fullInfluences = new WeakMap<BufferGeometry, SkinInfluences>();

/** Remembers a geometry's influences: #vertices x k (k <= 8), sorted descending, summing to 1. */
export function rememberInfluences(geometry: BufferGeometry, influences: SkinInfluences): void {
  fullInfluences.set(geometry, influences);
}

/** The influences remembered for a geometry, if it was built by buildSkinnedObject. */
export function rememberedInfluences(geometry: BufferGeometry): SkinInfluences | undefined {
  return fullInfluences.get(geometry);
}

/**
 * #N x k influences -> the top `slots` per vertex renormalised to sum 1, as attributes:
 * { skinIndex, skinWeight } for 4, plus { joints_1, weights_1 } for 8. Unused slots hold joint 0
 * with weight 0, as glTF asks.
 */
export function skinAttributes(influences: SkinInfluences, slots: InfluenceSlots): Record<string, BufferAttribute> {
  const { k } = influences;
  const count = influences.weights.length / k;
  const joints = new Uint16Array(count * slots);
  const weights = new Float32Array(count * slots);
  const used = Math.min(k, slots);
  for (let v = 0; v < count; v++) {
    let sum = 0;
    for (let s = 0; s < used; s++) sum += Math.max(influences.weights[v * k + s]!, 0);
    if (!(sum > 0)) throw new Error(`skinAttributes: vertex ${v} has no weight`);
    for (let s = 0; s < used; s++) {
      const w = Math.max(influences.weights[v * k + s]!, 0);
      if (w === 0) continue;
      joints[v * slots + s] = influences.joints[v * k + s]!;
      weights[v * slots + s] = w / sum;
    }
  }
  if (slots === 4) {
    return { skinIndex: new BufferAttribute(joints, 4), skinWeight: new BufferAttribute(weights, 4) };
  }
  return {
    skinIndex: new BufferAttribute(strided(joints, 0), 4),
    skinWeight: new BufferAttribute(strided(weights, 0), 4),
    joints_1: new BufferAttribute(strided(joints, 4), 4),
    weights_1: new BufferAttribute(strided(weights, 4), 4),
  };
}

/** Columns first..first+3 of an #N x 8 array. */
function strided<T extends Uint16Array | Float32Array>(source: T, first: number): T {
  const count = source.length / 8;
  const out = new (source.constructor as new (n: number) => T)(count * 4);
  for (let v = 0; v < count; v++) for (let c = 0; c < 4; c++) out[v * 4 + c] = source[v * 8 + first + c]!;
  return out;
}

/** A geometry's influences as its attributes hold them (skeleton bone indices), duplicates summed,
 * sorted descending, normalised; a vertex without weight goes to bone 0. */
export function attributeInfluences(geometry: BufferGeometry): SkinInfluences {
  const sets = influenceSets(geometry);
  const k = Math.max(1, sets.reduce((n, [index]) => n + index.itemSize, 0));
  const count = geometry.getAttribute('position').count;
  const joints = new Uint16Array(count * k);
  const weights = new Float32Array(count * k);
  for (let v = 0; v < count; v++) {
    const merged = new Map<number, number>();
    for (const [index, weight] of sets) {
      for (let c = 0; c < index.itemSize; c++) {
        const w = weight.getComponent(v, c);
        if (w > 0) merged.set(index.getComponent(v, c), (merged.get(index.getComponent(v, c)) ?? 0) + w);
      }
    }
    const sorted = [...merged].sort((a, b) => b[1] - a[1] || a[0] - b[0]);
    const sum = sorted.reduce((s, [, w]) => s + w, 0);
    if (sorted.length === 0) weights[v * k] = 1;
    sorted.forEach(([j, w], s) => {
      joints[v * k + s] = j;
      weights[v * k + s] = w / sum;
    });
  }
  return { k, joints, weights };
}
