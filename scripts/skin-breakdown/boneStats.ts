/**
 * Per-bone and per-vertex skinning figures of one model for scripts/skin-breakdown.ts, on dense
 * #V x #J weights over a list of scored vertices.
 *
 * Influence is web/src/eval/skinningMetrics.ts's definition (a (vertex, joint) pair whose weight
 * exceeds INFLUENCE_THRESHOLD), reimplemented per column because skinningMetrics only exports the
 * whole-matrix counts (influencePrecisionRecall): summed over bones, tp / pred and tp / ref here are
 * exactly its precision and recall, and the sum of l1 over bones / #vertices its avg L1.
 */
import { INFLUENCE_THRESHOLD } from '../../web/src/eval/skinningMetrics.ts';
import { RELATIONS, relation } from './boneKinds.ts';

export interface BoneTallies {
  /** Per bone (#J): shared, predicted-only and reference-only influences, and the two counts. */
  tp: Float64Array;
  fp: Float64Array;
  fn: Float64Array;
  ref: Float64Array;
  pred: Float64Array;
  /** Per bone: sum over vertices of |w_ref - w_pred|, and the two weight masses. */
  l1: Float64Array;
  refMass: Float64Array;
  predMass: Float64Array;
}

export interface VertexTallies {
  /** Per scored vertex (in the order of the list): sum_j |w_ref - w_pred|, the influence counts. */
  l1: Float64Array;
  ref: Int32Array;
  pred: Int32Array;
  tp: Int32Array;
}

/** ref, pred: #V x nJ; vertices: the scored rows. */
export function tallies(ref: ArrayLike<number>, pred: ArrayLike<number>, nJ: number, vertices: readonly number[]): { bones: BoneTallies; vertices: VertexTallies } {
  const z = () => new Float64Array(nJ);
  const b: BoneTallies = { tp: z(), fp: z(), fn: z(), ref: z(), pred: z(), l1: z(), refMass: z(), predMass: z() };
  const n = vertices.length;
  const t: VertexTallies = { l1: new Float64Array(n), ref: new Int32Array(n), pred: new Int32Array(n), tp: new Int32Array(n) };
  vertices.forEach((v, i) => {
    for (let j = 0; j < nJ; j++) {
      const r = ref[v * nJ + j], p = pred[v * nJ + j];
      const isRef = r > INFLUENCE_THRESHOLD, isPred = p > INFLUENCE_THRESHOLD;
      const d = Math.abs(r - p);
      b.l1[j] += d;
      t.l1[i] += d;
      b.refMass[j] += r;
      b.predMass[j] += p;
      if (isRef) { b.ref[j]++; t.ref[i]++; }
      if (isPred) { b.pred[j]++; t.pred[i]++; }
      if (isRef && isPred) { b.tp[j]++; t.tp[i]++; }
      else if (isRef) b.fn[j]++;
      else if (isPred) b.fp[j]++;
    }
  });
  return { bones: b, vertices: t };
}

/**
 * Where the missing weight went: per vertex, each reference bone's deficit max(w_ref - w_pred, 0) is
 * spread over the bones with an excess max(w_pred - w_ref, 0) in proportion to the excesses, and
 * each such flow is counted under the relation of the receiving bone to the reference bone
 * (parent, child, sibling, ...). -> #J x RELATIONS.length masses (row: the reference bone that lost
 * the weight). Rows summing to 1 on both sides: the total is half the L1.
 */
export function missingMassByRelation(ref: ArrayLike<number>, pred: ArrayLike<number>, nJ: number, vertices: readonly number[],
  parents: ArrayLike<number>): Float64Array {
  const nR = RELATIONS.length;
  const out = new Float64Array(nJ * nR);
  const rel = new Int8Array(nJ * nJ).fill(-1);
  const relOf = (r: number, p: number) => {
    let k = rel[r * nJ + p];
    if (k < 0) { k = RELATIONS.indexOf(relation(parents, r, p)); rel[r * nJ + p] = k; }
    return k;
  };
  const deficits: number[] = [], excesses: number[] = [];
  for (const v of vertices) {
    deficits.length = 0;
    excesses.length = 0;
    let excessSum = 0;
    for (let j = 0; j < nJ; j++) {
      const d = ref[v * nJ + j] - pred[v * nJ + j];
      if (d > 0) deficits.push(j);
      else if (d < 0) { excesses.push(j); excessSum -= d; }
    }
    if (excessSum <= 0) continue;
    for (const r of deficits) {
      const deficit = ref[v * nJ + r] - pred[v * nJ + r];
      for (const p of excesses) {
        const share = (pred[v * nJ + p] - ref[v * nJ + p]) / excessSum;
        out[r * nR + relOf(r, p)] += deficit * share;
      }
    }
  }
  return out;
}

/**
 * How many of a vertex's reference influences are among its predicted bones ranked by weight, taking
 * as many as the reference has (the ranking's own recall, whatever the pruning): summed over the
 * vertices, with the reference influence count. pred: an unpruned #V x nJ field.
 */
export function rankedRecall(ref: ArrayLike<number>, pred: ArrayLike<number>, nJ: number, vertices: readonly number[]): { hit: number; total: number } {
  let hit = 0, total = 0;
  const order = Array.from({ length: nJ }, (_, j) => j);
  for (const v of vertices) {
    const want: number[] = [];
    for (let j = 0; j < nJ; j++) if (ref[v * nJ + j] > INFLUENCE_THRESHOLD) want.push(j);
    if (want.length === 0) continue;
    order.sort((a, b) => pred[v * nJ + b] - pred[v * nJ + a] || a - b);
    const top = new Set(order.slice(0, want.length).filter((j) => pred[v * nJ + j] > INFLUENCE_THRESHOLD));
    total += want.length;
    for (const j of want) if (top.has(j)) hit++;
  }
  return { hit, total };
}
