/**
 * Where the skin weights go wrong on production characters (issue #24 item 1): `rignet skin` on
 * the CC0 set's own skeletons, scored per bone and per vertex instead of per model.
 *
 * Per model (../shared/data/quaternius-cc0/*.glb, the reference rig with its deforming joints, as
 * `rignet eval --joints deforming` scores it): our weights exactly as eval computes them
 * (pipelineMethod(env).weights) and the bone-heat baseline's (pipelineMethod(env, 'heat')), scored
 * by eval's skinningScorer per model, then per reference bone (its own influence precision / recall
 * and its share of the L1, grouped by bone kind from names and tree, boneKinds.ts), per vertex
 * (by thickness, shell, reference influence count) and per model (skeleton size, shells, vertex
 * count, thin parts). Two candidate causes measured: (a) the reference weight on bones outside the
 * skin network's k = 5 candidates (the nearest bones by the volumetric geodesic distance it is
 * given, rn_skin_features); (b) the pruning of influences below SKIN_RELATIVE_THRESHOLD x the
 * vertex's largest: the same network run post-processed at lower thresholds (skinField /
 * skinInfluences of web/src/rig/predictSkin.ts). Two experiments on the same network, measured, not
 * adopted: fewer smoothing passes, and virtual end joints after the leaf bones (withLeafTails). (A
 * tail reaching 0.8 of the way from the leaf to the surface along its bone, by ray cast, read CC0
 * P / R / L1 85.7 / 54.7 / 0.613 against 82.2 / 52.6 / 0.737, but val.txt 76.5 / 76.2 / 0.526 against
 * 80.9 / 78.8 / 0.439 (`rignet eval --methods rignet`): the network was trained on leaves as points.)
 *
 *   npx tsx scripts/skin-breakdown.ts [--data DIR] [--md FILE] [--list FILE] [--limit N] [--joints deforming|all]
 *
 * DIR: a folder of rigged models, as `rignet eval --data` reads it (default: the data root's
 * quaternius-cc0; exit 2 when absent); --list, --limit: as eval's. --joints: the reference's
 * joints (default deforming, as for game rigs; all for rignet-v1, as eval scores it).
 * Figures are in % and in eval's metric frame; every model counts equally (a vertex weighs 1 / the
 * model's scored vertices), so a kind's L1 contributions add up to the data set's avg L1.
 */
import { existsSync, writeFileSync } from 'node:fs';
import type { SkinInfluences } from '../web/src/base/types.ts';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { datasetEntries, type DatasetEntry } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import { denseWeights } from '../web/src/eval/denseWeights.ts';
import { pipelineMethod, skinningScorer } from '../web/src/eval/evaluateModel.ts';
import { scaled } from '../web/src/eval/normalisation.ts';
import { referenceRig, type ReferenceJoints } from '../web/src/eval/referenceRig.ts';
import { influencePrecisionRecall, INFLUENCE_THRESHOLD, type SkinningMetrics } from '../web/src/eval/skinningMetrics.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { heatField } from '../web/src/rig/boneHeatSkinning.ts';
import { skinInfluences } from '../web/src/rig/predictSkin.ts';
import { makePiecesRigid } from '../web/src/rig/rigidPieces.ts';
import { preprocess, toNetFrame } from '../web/src/rig/preprocess.ts';
import { skinFieldOf } from '../web/src/rig/rig.ts';
import { SKIN_RELATIVE_THRESHOLD, SKIN_SMOOTHING_ITERATIONS } from '../web/src/rig/skinningDefaults.ts';
import {
  BONE_KIND_LABELS, BONE_KINDS, boneKinds, relation, RELATIONS, rigidShellBones, SIZE_BINS, sizeBin, TREE_PLACE_LABELS, TREE_PLACES, treePlaces,
  withLeafTails, type BoneKind, type TreePlace,
} from './skin-breakdown/boneKinds.ts';
import { missingMassByRelation, rankedRecall, tallies } from './skin-breakdown/boneStats.ts';

const args = process.argv.slice(2);
const option = (name: string) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
};
const dir = option('--data') ?? dataPath('quaternius-cc0');
const mdFile = option('--md');
const limit = Number(option('--limit') ?? 0) || undefined;
const joints = (option('--joints') ?? 'deforming') as ReferenceJoints;
if (joints !== 'deforming' && joints !== 'all') {
  console.error(`skin-breakdown: --joints ${joints}: expected deforming or all`);
  process.exit(1);
}
if (!existsSync(dir)) {
  console.error(`skin-breakdown: ${dir} is absent (the CC0 set: set RIGNET_DATA to the data root, or pass --data DIR)`);
  process.exit(2);
}
let entries: DatasetEntry[];
try {
  entries = datasetEntries(dir, option('--list'), limit);
} catch (error) {
  console.error(`skin-breakdown: ${(error as Error).message}`);
  process.exit(2);
}

/** Post-processing thresholds the same network run is scored at (the default last). */
const THRESHOLDS = [0, 0.1, 0.2, 0.35, 0.5, SKIN_RELATIVE_THRESHOLD].filter((t, i, a) => a.indexOf(t) === i);
const DEFAULT_T = THRESHOLDS.indexOf(SKIN_RELATIVE_THRESHOLD);
/** Thickness bins (metric frame: the mesh's longest side is 1); 0 = the inward ray left the mesh. */
const THICKNESS_BINS = [0.01, 0.03, 0.1, Infinity];
const THIN = 0.02;
/** Experiments: one-ring smoothing passes (at the default threshold), and leaf-tail lengths (x the parent bone). */
const SMOOTHING = [0, 1, 2];
const TAILS = [{ factor: 0.5, weightedOnly: false }, { factor: 1, weightedOnly: false }, { factor: 1, weightedOnly: true }];
const LOW_POLY = 2000;

installNodePolyfills();
const started = performance.now();
const env = await nodeEnvironment();
const core = env.core.forStage('eval');

/** Weighted sums by group key: add(key, {field: value}) x weight. */
class Sums {
  readonly map = new Map<string, Record<string, number>>();
  add(key: string, values: Record<string, number>, weight = 1): void {
    const s = this.map.get(key) ?? {};
    for (const [k, v] of Object.entries(values)) s[k] = (s[k] ?? 0) + v * weight;
    this.map.set(key, s);
  }
  get(key: string): Record<string, number> {
    return this.map.get(key) ?? {};
  }
}

interface Quick { precision: number; recall: number; avgL1: number; dominant: number }

interface ModelRow {
  name: string;
  vertices: number;
  joints: number;
  shells: number;
  thinShare: number;
  ours: SkinningMetrics;
  heat: SkinningMetrics;
  oursAt: Quick[];
  heatAt: Quick[];
  experiments: Quick[];
  refPerVertex: number;
  oursPerVertex: number;
  outside5: number;
  outsideFace: number;
  rankRecall: number;
  worst: string;
}

const rows: ModelRow[] = [];
const byKind = new Sums(), byPlace = new Sums(), byRelation = new Sums();
const byRefCount = new Sums(), byThickness = new Sums(), byShell = new Sums(), byDominant = new Sums(), byDominantPlace = new Sums();
/** The column of the largest weight of row v (lowest index on ties). */
const argmax = (a: Float32Array, v: number, nJ: number) => {
  let best = 0;
  for (let j = 1; j < nJ; j++) if (a[v * nJ + j] > a[v * nJ + best]) best = j;
  return best;
};
let maxPipelineDifference = 0, maxMetricDifference = 0;
const skipped: string[] = [];

for (const { name, path } of entries) {
  try {
    const t0 = performance.now();
    const ref = referenceRig(await openModelFiles([path]), joints);
    const { mesh, skeleton } = ref;
    const nV = mesh.positions.length / 3, nJ = skeleton.parents.length, parents = skeleton.parents;
    const { score } = skinningScorer(env.core, ref);

    // Ours and heat exactly as `rignet eval` computes them.
    const ours = await pipelineMethod(env).weights(mesh, skeleton);
    const heat = await pipelineMethod(env, 'heat').weights(mesh, skeleton);
    const oursM = score(ours), heatM = score(heat);

    // The same pipeline step by step: the network's (and heat's) field once, post-processed at every threshold.
    const prepared = preprocess(env.core, mesh, env.nets.features);
    const netJoints = toNetFrame(env.core, prepared, skeleton.joints);
    const field = await skinFieldOf(env, prepared, skeleton);
    const hField = heatField(env.core, prepared, netJoints, parents);
    const dense = (inf: Parameters<typeof denseWeights>[0]) => denseWeights(inf, nV, nJ, { vertexMap: prepared.vertexMap });
    // The pipeline's last step too: separate rigid pieces bound to one bone (rigidPieces.ts).
    const rigidOf = (inf: SkinInfluences) => makePiecesRigid(env.core, { positions: prepared.normalized, faces: prepared.mesh.faces }, netJoints, parents, inf);
    const oursAtT = THRESHOLDS.map((t) => dense(rigidOf(skinInfluences(env.core, prepared, field, { relativeThreshold: t }))));
    const heatAtT = THRESHOLDS.map((t) => dense(skinInfluences(env.core, prepared, hField, { smoothingIterations: 0, relativeThreshold: t })));
    for (let i = 0; i < ours.length; i++) maxPipelineDifference = Math.max(maxPipelineDifference, Math.abs(ours[i] - oursAtT[DEFAULT_T]![i]));

    // Scored vertices: those the repair keeps (skinningScorer's rule, the same 1e-6 weld as preprocess).
    const kept: number[] = [];
    for (let v = 0; v < nV; v++) if (prepared.vertexMap[v] >= 0) kept.push(v);
    const nK = kept.length, w = 1 / nK;
    const keptRows = (a: Float32Array) => {
      const out = new Float32Array(nK * nJ);
      kept.forEach((v, i) => out.set(a.subarray(v * nJ, (v + 1) * nJ), i * nJ));
      return out;
    };
    const refRows = keptRows(ref.weights);
    const quick = (a: Float32Array): Quick => {
      const p = keptRows(a);
      let l1 = 0, right = 0;
      for (let i = 0; i < p.length; i++) l1 += Math.abs(p[i] - refRows[i]);
      for (let i = 0; i < nK; i++) if (argmax(p, i, nJ) === argmax(refRows, i, nJ)) right++;
      return { ...influencePrecisionRecall(refRows, p), avgL1: l1 / nK, dominant: right / nK };
    };

    // Geometry of the repaired mesh: shells, thickness (metric frame).
    const repairedV = prepared.mesh.positions.length / 3;
    const comps = core.connectedComponents(prepared.mesh.faces, repairedV);
    const thickness = core.vertexThickness(scaled(prepared.mesh.positions, ref.scale), prepared.mesh.faces, 1).thickness;
    const componentOf = Int32Array.from({ length: nV }, (_, v) => (prepared.vertexMap[v] >= 0 ? comps.component[prepared.vertexMap[v]] : -1));
    const size = new Array<number>(comps.count).fill(0);
    for (const v of kept) size[componentOf[v]]++;
    const largest = size.indexOf(Math.max(...size));
    const shells = size.filter((s) => s > 0).length;

    // Bone classes.
    const referenceMass = new Float64Array(nJ);
    for (const v of kept) for (let j = 0; j < nJ; j++) referenceMass[j] += ref.weights[v * nJ + j];
    const weighted = Uint8Array.from(referenceMass, (m) => (m > 0 ? 1 : 0));
    const rigid = rigidShellBones(ref.weights, nJ, componentOf, comps.count);
    const kinds = boneKinds(skeleton.names, parents, rigid);
    const places = treePlaces(parents, weighted);

    // Experiments on the same network: fewer smoothing passes; virtual tails on the leaf bones
    // (their columns added back to the leaf's before the post-processing); `weighted`: the
    // reference's knowledge of which leaves deform (an oracle variant; on a deforming subset every leaf does).
    const experiments: Float32Array[] = SMOOTHING.map((n) => dense(rigidOf(skinInfluences(env.core, prepared, field, { smoothingIterations: n }))));
    for (const { factor, weightedOnly } of TAILS) {
      const tailed = withLeafTails(skeleton.joints, parents, factor, weightedOnly ? weighted : undefined);
      const nT = tailed.parents.length;
      const f = await skinFieldOf(env, prepared, { joints: tailed.joints, parents: tailed.parents, root: skeleton.root, names: [] });
      const nNet = f.weights.length / nT, merged = new Float32Array(nNet * nJ);
      for (let v = 0; v < nNet; v++) for (let j = 0; j < nT; j++) merged[v * nJ + tailed.owner[j]!] += f.weights[v * nT + j]!;
      experiments.push(dense(rigidOf(skinInfluences(env.core, prepared, { weights: merged, jointCount: nJ }))));
    }

    // The skin network's candidates: the k nearest bones by volumetric geodesic distance per net vertex.
    const k = env.nets.features.skin_k, net = prepared.net;
    const sc = env.core.forStage('skinning');
    const distances = sc.volumetricGeodesic(net.positions, net.faces, netJoints, parents);
    const { bones: candidates } = sc.skinFeatures(net.positions, netJoints, parents, distances, k);
    const outside5 = new Float64Array(nJ);  // per reference bone: its mass outside the nearest net vertex's candidates
    let outside5Total = 0, outsideFaceTotal = 0;
    for (const v of kept) {
      const r = prepared.vertexMap[v]!;
      let corners: number[], nearest: number;
      if (!prepared.transfer) { corners = [r]; nearest = r; } else {
        const f = prepared.transfer.face[r]!, b = prepared.transfer.bary;
        corners = [net.faces[3 * f]!, net.faces[3 * f + 1]!, net.faces[3 * f + 2]!];
        const c = [b[3 * r]!, b[3 * r + 1]!, b[3 * r + 2]!];
        nearest = corners[c.indexOf(Math.max(...c))]!;
      }
      const strict = new Set(candidates.subarray(nearest * k, nearest * k + k));
      const union = new Set(corners.flatMap((c) => Array.from(candidates.subarray(c * k, c * k + k))));
      for (let j = 0; j < nJ; j++) {
        const m = ref.weights[v * nJ + j];
        if (m <= 0) continue;
        if (!strict.has(j)) { outside5[j] += m; outside5Total += m; }
        if (!union.has(j)) outsideFaceTotal += m;
      }
    }

    // Per bone and per vertex.
    const o = tallies(ref.weights, ours, nJ, kept), h = tallies(ref.weights, heat, nJ, kept);
    {
      const sum = (a: Float64Array) => a.reduce((x, y) => x + y, 0);
      const p = sum(o.bones.tp) / sum(o.bones.pred), rc = sum(o.bones.tp) / sum(o.bones.ref), l1 = sum(o.bones.l1) / nK;
      maxMetricDifference = Math.max(maxMetricDifference, Math.abs(p - oursM.precision), Math.abs(rc - oursM.recall), Math.abs(l1 - oursM.avgL1));
    }
    const flows = missingMassByRelation(ref.weights, ours, nJ, kept, parents);
    for (let j = 0; j < nJ; j++) {
      const values = {
        refMass: o.bones.refMass[j], ref: o.bones.ref[j], outside5: outside5[j],
        tp: o.bones.tp[j], pred: o.bones.pred[j], fn: o.bones.fn[j], l1: o.bones.l1[j], predMass: o.bones.predMass[j],
        hTp: h.bones.tp[j], hPred: h.bones.pred[j], hL1: h.bones.l1[j], hPredMass: h.bones.predMass[j],
      };
      byKind.add(kinds[j], values, w);
      byPlace.add(places[j], values, w);
      byKind.add(kinds[j], { count: 1 });  // bones: a count, not weighted
      byPlace.add(places[j], { count: 1 });
      RELATIONS.forEach((rel, i) => byRelation.add(kinds[j], { [rel]: flows[j * RELATIONS.length + i] }, w));
    }
    kept.forEach((v, i) => {
      const values = {
        vertices: 1, l1: o.vertices.l1[i], ref: o.vertices.ref[i], pred: o.vertices.pred[i], tp: o.vertices.tp[i],
        hL1: h.vertices.l1[i], hPred: h.vertices.pred[i], hTp: h.vertices.tp[i],
      };
      const n = o.vertices.ref[i];
      byRefCount.add(n >= 4 ? '4+' : String(n), values, w);
      const t = thickness[prepared.vertexMap[v]!]!;
      byThickness.add(t <= 0 ? 'none' : String(THICKNESS_BINS.findIndex((b) => t < b)), values, w);
      byShell.add(componentOf[v] === largest ? 'largest' : 'other', values, w);
      // The vertex's dominant bone: ours (and heat's) against the reference's.
      const refTop = argmax(ref.weights, v, nJ), oursTop = argmax(ours, v, nJ), heatTop = argmax(heat, v, nJ);
      byDominant.add(oursTop === refTop ? 'same' : relation(parents, refTop, oursTop), { vertices: 1, l1: o.vertices.l1[i] }, w);
      byDominant.add(heatTop === refTop ? 'same' : relation(parents, refTop, heatTop), { hVertices: 1, hL1: h.vertices.l1[i] }, w);
      const oursRel = oursTop === refTop ? 'same' : relation(parents, refTop, oursTop);
      byDominantPlace.add(places[refTop]!, { vertices: 1, [oursRel]: 1, l1: o.vertices.l1[i], hSame: heatTop === refTop ? 1 : 0 }, w);
      byDominantPlace.add(kinds[refTop]!, { vertices: 1, [oursRel]: 1, l1: o.vertices.l1[i], hSame: heatTop === refTop ? 1 : 0 }, w);
      byDominant.add('all', { refMax: ref.weights[v * nJ + refTop], oursMax: ours[v * nJ + oursTop], heatMax: heat[v * nJ + heatTop] }, w);
    });

    // The bones that lose and gain the most weight, for the worst-model table.
    const lost = new Float64Array(nJ), gained = new Float64Array(nJ);
    for (const v of kept) for (let j = 0; j < nJ; j++) {
      const d = ref.weights[v * nJ + j] - ours[v * nJ + j];
      if (d > 0) lost[j] += d; else gained[j] -= d;
    }
    const half = lost.reduce((x, y) => x + y, 0);
    const describe = (j: number) => `${skeleton.names[j]} (${kinds[j]}, ${places[j]}, ${pct(referenceMass[j] / nK)}% of the reference weight, ours `
      + (referenceMass[j] > 0 ? `${(o.bones.predMass[j] / referenceMass[j]).toFixed(2)}x` : `${pct(o.bones.predMass[j] / nK)}%`) + ')';
    const jl = lost.indexOf(Math.max(...lost)), jg = gained.indexOf(Math.max(...gained));
    const rel = relation(parents, jl, jg);
    const worst = `${pct(lost[jl]! / half)}% of the misplaced weight is lost by ${describe(jl)}; ${pct(gained[jg]! / half)}% goes to ${describe(jg)}, `
      + (rel === 'other' ? 'on another branch' : `its ${rel}`);
    const ranked = rankedRecall(ref.weights, oursAtT[0]!, nJ, kept);
    let thin = 0;
    for (const v of kept) { const t = thickness[prepared.vertexMap[v]!]!; if (t > 0 && t < THIN) thin++; }
    const refMassTotal = referenceMass.reduce((x, y) => x + y, 0);
    rows.push({
      name, vertices: nK, joints: nJ, shells, thinShare: thin / nK, ours: oursM, heat: heatM,
      oursAt: oursAtT.map(quick), heatAt: heatAtT.map(quick), experiments: experiments.map(quick),
      refPerVertex: o.bones.ref.reduce((x, y) => x + y, 0) / nK, oursPerVertex: o.bones.pred.reduce((x, y) => x + y, 0) / nK,
      outside5: outside5Total / refMassTotal, outsideFace: outsideFaceTotal / refMassTotal,
      rankRecall: ranked.total > 0 ? ranked.hit / ranked.total : 0, worst,
    });
    process.stderr.write(`${name}: ${nK} V, ${nJ} J, ${shells} shells, L1 ${oursM.avgL1.toFixed(3)}, ${((performance.now() - t0) / 1000).toFixed(1)} s\n`);

  } catch (error) {
    // One model that fails (to load, or in a method) is left out and named in the report, never stops the run.
    skipped.push(`${name}: ${(error as Error).message ?? String(error)}`);
    process.stderr.write(`${name}: skipped: ${(error as Error).message}\n`);
  }
}

// ---- report ---------------------------------------------------------------------------------

function pct(x: number): string {
  return Number.isFinite(x) ? (100 * x).toFixed(1) : '–';
}
const f3 = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : '–');
const f2 = (x: number) => (Number.isFinite(x) ? x.toFixed(2) : '–');
const nModels = rows.length;
const mean = (list: ModelRow[], f: (r: ModelRow) => number) => list.reduce((s, r) => s + f(r), 0) / list.length;
const table = (head: string[], body: string[][]) => [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...body.map((r) => `| ${r.join(' | ')} |`)];

const out: string[] = [];
const command = `npx tsx scripts/skin-breakdown.ts${args.length ? ` ${args.join(' ')}` : ''}`;
out.push(...formatRunHeader(`Skinning breakdown: ${dir.split('/').filter(Boolean).pop()}`, { ...runInfo(), command }), '');
out.push(
  `${nModels} models, each on its own reference skeleton (${joints === 'deforming' ? 'deforming joints' : 'every joint of the file'}), weights from \`rignet skin\` (the skin network, ${SKIN_SMOOTHING_ITERATIONS} one-ring passes, `
  + `influences below ${SKIN_RELATIVE_THRESHOLD} x the vertex's largest dropped) and from bone heat (same transfer and pruning, no smoothing). `
  + `Influence: weight > ${INFLUENCE_THRESHOLD} (skinningMetrics.ts). Per-bone and per-vertex figures pool the vertices of all models with each model weighing 1 `
  + '(a vertex: 1 / its model\'s scored vertices); "L1 contrib." of a group adds up over the groups to the data set\'s avg L1; '
  + '"missed" is the share of all reference influences that the group\'s misses make (adds up to 100 - pooled recall).',
  '',
);
const o0 = { p: mean(rows, (r) => r.ours.precision), r: mean(rows, (r) => r.ours.recall), l1: mean(rows, (r) => r.ours.avgL1), d: mean(rows, (r) => r.ours.avgDistance) };
const h0 = { p: mean(rows, (r) => r.heat.precision), r: mean(rows, (r) => r.heat.recall), l1: mean(rows, (r) => r.heat.avgL1), d: mean(rows, (r) => r.heat.avgDistance) };
out.push(`Means over models (as \`rignet eval\`): ours precision ${pct(o0.p)}, recall ${pct(o0.r)}, avg L1 ${f3(o0.l1)}, avg dist ${o0.d.toFixed(4)}; `
  + `heat ${pct(h0.p)} / ${pct(h0.r)} / ${f3(h0.l1)} / ${h0.d.toFixed(4)}. Reference influences per vertex ${f2(mean(rows, (r) => r.refPerVertex))}, ours ${f2(mean(rows, (r) => r.oursPerVertex))}.`, '');

// By bone kind and by place in the tree.
const refTotal = [...byKind.map.values()].reduce((s, v) => s + (v.ref ?? 0), 0);
const massTotal = [...byKind.map.values()].reduce((s, v) => s + (v.refMass ?? 0), 0);
const boneRow = (label: string, s: Record<string, number>) => [
  label, String(s.count ?? 0), pct((s.refMass ?? 0) / massTotal), pct(s.tp / s.pred), pct(s.tp / s.ref), f2(s.predMass / s.refMass), f3((s.l1 ?? 0) / nModels),
  pct((s.fn ?? 0) / refTotal), pct(s.outside5 / s.refMass), pct(s.hTp / s.hPred), pct(s.hTp / s.ref), f2(s.hPredMass / s.refMass), f3((s.hL1 ?? 0) / nModels),
];
const boneHead = ['bones', 'ref weight %', 'Prec', 'Rec', 'mass ours / ref', 'L1 contrib.', 'missed %', 'ref weight outside 5-NN %', 'heat Prec', 'heat Rec', 'heat mass / ref', 'heat L1 contrib.'];
out.push('### By bone kind', '', 'Kind from the bone\'s name and tree (scripts/skin-breakdown/boneKinds.ts); "rigid" also takes any bone that holds a whole separate shell of the mesh at >= 0.99. '
  + '"mass ours / ref": the weight we give the kind\'s bones over the weight the reference gives them (below 1: their weight goes to other bones). '
  + '"ref weight outside 5-NN": the share of the kind\'s reference weight on vertices whose skin-network candidates (the 5 nearest bones by volumetric geodesic distance, at the nearest network vertex) do not include the bone.', '');
out.push(...table(['kind', ...boneHead], BONE_KINDS.filter((kd) => byKind.map.has(kd)).map((kd) => boneRow(BONE_KIND_LABELS[kd as BoneKind], byKind.get(kd)))), '');
out.push('### By place in the tree', '', ...table(['place', ...boneHead], TREE_PLACES.filter((p) => byPlace.map.has(p)).map((p) => boneRow(TREE_PLACE_LABELS[p as TreePlace], byPlace.get(p)))), '');

// Where the missing weight goes.
out.push('### Where the missing weight goes (ours)', '', 'Per vertex, each bone\'s shortfall (reference minus ours, where positive) is split over the bones we over-weight, in proportion; '
  + 'the table gives each receiving bone\'s relation to the bone that lost the weight, as a % of the kind\'s shortfall, and the shortfall itself (half the kind\'s L1 contribution when rows sum to 1).', '');
out.push(...table(['kind of the bone that lost weight', 'shortfall (per model)', ...RELATIONS], BONE_KINDS.filter((kd) => byRelation.map.has(kd)).map((kd) => {
  const s = byRelation.get(kd), total = RELATIONS.reduce((a, r) => a + (s[r] ?? 0), 0);
  return [BONE_KIND_LABELS[kd as BoneKind], f3(total / nModels), ...RELATIONS.map((r) => pct((s[r] ?? 0) / total))];
})), '');

// Per model groups.
const modelHead = ['models', 'Prec', 'Rec', 'avg L1', 'avg dist', 'heat Prec', 'heat Rec', 'heat L1', 'ref infl / vertex', 'ours infl / vertex', 'ref weight outside 5-NN %', 'Rec unpruned', 'L1 unpruned'];
const modelRow = (label: string, list: ModelRow[]) => list.length === 0 ? [label, '0', ...modelHead.slice(1).map(() => '–')] : [
  label, String(list.length), pct(mean(list, (r) => r.ours.precision)), pct(mean(list, (r) => r.ours.recall)), f3(mean(list, (r) => r.ours.avgL1)),
  mean(list, (r) => r.ours.avgDistance).toFixed(4), pct(mean(list, (r) => r.heat.precision)), pct(mean(list, (r) => r.heat.recall)), f3(mean(list, (r) => r.heat.avgL1)),
  f2(mean(list, (r) => r.refPerVertex)), f2(mean(list, (r) => r.oursPerVertex)), pct(mean(list, (r) => r.outside5)),
  pct(mean(list, (r) => r.oursAt[0]!.recall)), f3(mean(list, (r) => r.oursAt[0]!.avgL1)),
];
out.push('### By skeleton size (deforming joints)', '', ...table(['joints', ...modelHead], SIZE_BINS.map((b) => modelRow(b, rows.filter((r) => sizeBin(r.joints) === b)))), '');
const medianThin = [...rows].map((r) => r.thinShare).sort((a, b) => a - b)[Math.floor(nModels / 2)]!;
out.push('### By mesh kind', '', `Shells: connected components of the repaired mesh. Thin: the share of vertices whose inward thickness (rn_vertex_thickness, metric frame) is below ${THIN}; `
  + `the median model has ${pct(medianThin)}% such vertices.`, '');
out.push(...table(['mesh', ...modelHead], [
  modelRow('one shell', rows.filter((r) => r.shells === 1)),
  modelRow('2-9 shells', rows.filter((r) => r.shells > 1 && r.shells < 10)),
  modelRow('10+ shells', rows.filter((r) => r.shells >= 10)),
  modelRow(`low-poly (< ${LOW_POLY} vertices)`, rows.filter((r) => r.vertices < LOW_POLY)),
  modelRow(`>= ${LOW_POLY} vertices`, rows.filter((r) => r.vertices >= LOW_POLY)),
  modelRow('thin share <= median', rows.filter((r) => r.thinShare <= medianThin)),
  modelRow('thin share > median', rows.filter((r) => r.thinShare > medianThin)),
]), '');

// Per vertex.
const vertexHead = ['vertices %', 'avg L1', 'L1 contrib.', 'Rec', 'ours infl / vertex', 'heat L1', 'heat Rec'];
const vertexRow = (label: string, s: Record<string, number>) => [
  label, pct(s.vertices / nModels), f3(s.l1 / s.vertices), f3(s.l1 / nModels), pct(s.tp / s.ref), f2(s.pred / s.vertices), f3(s.hL1 / s.vertices), pct(s.hTp / s.ref),
];
const thicknessLabel = (key: string) => key === 'none' ? 'no inward hit (open surface)' : `${key === '0' ? 0 : THICKNESS_BINS[Number(key) - 1]} – ${THICKNESS_BINS[Number(key)]}`;
out.push('### Per vertex', '', 'By the number of reference influences of the vertex:', '',
  ...table(['reference influences', ...vertexHead], ['1', '2', '3', '4+'].filter((k) => byRefCount.map.has(k)).map((k) => vertexRow(k, byRefCount.get(k)))), '',
  'By inward thickness (metric frame):', '',
  ...table(['thickness', ...vertexHead], ['0', '1', '2', '3', 'none'].filter((k) => byThickness.map.has(k)).map((k) => vertexRow(thicknessLabel(k), byThickness.get(k)))), '',
  'By shell:', '',
  ...table(['shell', ...vertexHead], [['largest', 'the largest shell of its mesh'], ['other', 'any other shell']].filter(([k]) => byShell.map.has(k!)).map(([k, l]) => vertexRow(l!, byShell.get(k!)))), '');

// The dominant bone.
const all = byDominant.get('all');
out.push('### The dominant bone', '', 'Per vertex: is our largest weight on the reference\'s largest bone, and if not, how the bone we chose relates to it. '
  + `Mean largest weight per vertex: reference ${f2(all.refMax! / nModels)}, ours ${f2(all.oursMax! / nModels)}, heat ${f2(all.heatMax! / nModels)}.`, '');
out.push(...table(['our largest weight is on', 'vertices %', 'avg L1', 'L1 contrib.', 'heat vertices %', 'heat avg L1', 'heat L1 contrib.'],
  (['same', ...RELATIONS] as string[]).filter((k) => byDominant.map.has(k)).map((k) => {
    const d = byDominant.get(k);
    return [k === 'same' ? 'the reference\'s largest bone' : `its ${k === 'other' ? 'unrelated bone (another branch)' : k}`,
      pct((d.vertices ?? 0) / nModels), f3(d.l1! / d.vertices!), f3((d.l1 ?? 0) / nModels),
      pct((d.hVertices ?? 0) / nModels), f3(d.hL1! / d.hVertices!), f3((d.hL1 ?? 0) / nModels)];
  })), '');

const dominantRow = (label: string, d: Record<string, number>) => [label, pct(d.vertices! / nModels), pct((d.same ?? 0) / d.vertices!),
  ...RELATIONS.map((r) => pct((d[r] ?? 0) / d.vertices!)), f3(d.l1! / nModels), pct(d.hSame! / d.vertices!)];
const dominantHead = ['vertices %', 'ours right %', ...RELATIONS.map((r) => (r === 'other' ? 'on another branch %' : `on its ${r} %`)), 'L1 contrib.', 'heat right %'];
out.push('By the reference\'s largest bone, its place in the tree and its kind:', '',
  ...table(['reference\'s largest bone', ...dominantHead], [
    ...TREE_PLACES.filter((p) => byDominantPlace.map.has(p)).map((p) => dominantRow(TREE_PLACE_LABELS[p as TreePlace], byDominantPlace.get(p))),
    ...BONE_KINDS.filter((kd) => byDominantPlace.map.has(kd)).map((kd) => dominantRow(BONE_KIND_LABELS[kd as BoneKind], byDominantPlace.get(kd))),
  ]), '');

// Candidate causes.
out.push('### Candidate causes', '');
out.push(`(a) The 5-nearest candidate set: ${pct(mean(rows, (r) => r.outside5))}% of the reference weight (mean over models) lies on bones that are not among the k = 5 candidates of the vertex's nearest network vertex; `
  + `${pct(mean(rows, (r) => r.outsideFace))}% on bones among the candidates of none of the three corners of the network face it is carried from (the smoothing passes can still bring weight from further). `
  + `The ranking itself: taking at each vertex as many of our unpruned bones, by weight, as the reference has influences finds ${pct(mean(rows, (r) => r.rankRecall))}% of the reference influences.`, '');
out.push(`(b) The pruning: the same network run (and the same heat field) post-processed at lower thresholds (0: every positive weight, still cut to the 8 largest). Means over models.`, '');
out.push(...table(['relative threshold', 'Prec', 'Rec', 'avg L1', 'heat Prec', 'heat Rec', 'heat L1'], THRESHOLDS.map((t, i) => [
  `${t}${i === DEFAULT_T ? ' (default)' : ''}`, pct(mean(rows, (r) => r.oursAt[i]!.precision)), pct(mean(rows, (r) => r.oursAt[i]!.recall)), f3(mean(rows, (r) => r.oursAt[i]!.avgL1)),
  pct(mean(rows, (r) => r.heatAt[i]!.precision)), pct(mean(rows, (r) => r.heatAt[i]!.recall)), f3(mean(rows, (r) => r.heatAt[i]!.avgL1)),
])), '');
const r6 = mean(rows, (r) => r.oursAt[DEFAULT_T]!.recall), rU = mean(rows, (r) => r.oursAt[0]!.recall);
out.push(`Of the recall lost at the default (${pct(1 - r6)} points), the pruning accounts for ${pct(rU - r6)} (recall ${pct(r6)} -> ${pct(rU)} unpruned) and the field's own support for ${pct(1 - rU)}.`, '');
out.push(`(c) Experiments on the same network and the same post-processing (not the pipeline's behaviour): fewer one-ring smoothing passes; and a virtual end joint after every leaf bone, `
  + 'at leaf + f x (leaf - parent), so that the network sees the leaf\'s bone as a segment rather than a point, its weight added back to the leaf\'s before the pruning '
  + '(scripts/skin-breakdown/boneKinds.ts withLeafTails). "dominant right": the share of vertices whose largest weight is on the reference\'s largest bone. Means over models.', '');
const experimentLabels = [...SMOOTHING.map((n) => `${n} smoothing passes`), ...TAILS.map((t) => `leaf tails, f = ${t.factor}${t.weightedOnly ? ', only leaves with reference weight (oracle)' : ', every leaf'}`)];
out.push(...table(['variant', 'Prec', 'Rec', 'avg L1', 'dominant right %'], [
  [`the pipeline (${SKIN_SMOOTHING_ITERATIONS} passes, threshold ${SKIN_RELATIVE_THRESHOLD})`, pct(o0.p), pct(o0.r), f3(o0.l1), pct(mean(rows, (r) => r.oursAt[DEFAULT_T]!.dominant))],
  ...experimentLabels.map((label, i) => [label, pct(mean(rows, (r) => r.experiments[i]!.precision)), pct(mean(rows, (r) => r.experiments[i]!.recall)),
    f3(mean(rows, (r) => r.experiments[i]!.avgL1)), pct(mean(rows, (r) => r.experiments[i]!.dominant))]),
]), '');

// Worst models.
const worst = [...rows].sort((a, b) => b.ours.avgL1 - a.ours.avgL1).slice(0, 10);
out.push('### The 10 worst models (ours, by avg L1)', '', ...table(
  ['model', 'V', 'J', 'shells', 'Prec', 'Rec', 'avg L1', 'heat L1', 'outside 5-NN %', 'Rec unpruned', 'reason: the bones that lose and gain the most weight'],
  worst.map((r) => [r.name, String(r.vertices), String(r.joints), String(r.shells), pct(r.ours.precision), pct(r.ours.recall), f3(r.ours.avgL1), f3(r.heat.avgL1),
    pct(r.outside5), pct(r.oursAt[0]!.recall), r.worst]),
), '');
out.push('<details><summary>every model</summary>', '', ...table(
  ['model', 'V', 'J', 'shells', 'thin %', 'Prec', 'Rec', 'avg L1', 'heat L1', 'ref / ours infl', 'outside 5-NN %', 'Rec unpruned', 'ranked Rec', 'the bones that lose and gain the most weight'],
  rows.map((r) => [r.name, String(r.vertices), String(r.joints), String(r.shells), pct(r.thinShare), pct(r.ours.precision), pct(r.ours.recall), f3(r.ours.avgL1), f3(r.heat.avgL1),
    `${f2(r.refPerVertex)} / ${f2(r.oursPerVertex)}`, pct(r.outside5), pct(r.oursAt[0]!.recall), pct(r.rankRecall), r.worst]),
), '', '</details>', '');
const seconds = (performance.now() - started) / 1000;
if (skipped.length) out.push('Left out (failed):', '', ...skipped.map((x) => `- ${x}`), '');
out.push(`Checks: our step-by-step weights at the default threshold differ from \`pipelineMethod(env).weights\` by at most ${maxPipelineDifference.toExponential(1)}; `
  + `the per-bone tallies reproduce eval's precision / recall / L1 to ${maxMetricDifference.toExponential(1)}. Time: ${seconds.toFixed(0)} s for ${nModels} models.`);

const report = out.join('\n') + '\n';
if (mdFile) writeFileSync(mdFile, report);
console.log(report);
console.error(`skin-breakdown: ${nModels} models in ${seconds.toFixed(1)} s${mdFile ? `, report in ${mdFile}` : ''}`);
