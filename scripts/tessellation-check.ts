/**
 * Does the skeleton depend on how the surface is tessellated (issue #20, item 5)? Each model is
 * rigged as users get it (rig(), the default clustering and skeleton choice) in six variants of the
 * same surface, all in the model's own frame, and every pair of variants' skeletons is scored with
 * the project's skeleton metric (skeletonMetrics: Hungarian-matched joints closer than the local
 * shape diameter, docs/EVALUATION.md), the diameters measured on the original mesh at the "reference"
 * skeleton's joints, everything scaled by 1 / the original mesh's longest bounding-box side as eval
 * does. The metric is not symmetric (the radius is the reference's), so a pair's IoU is the mean of
 * its two directions. Done-when (issue #20): IoU >= 80% between any two variants of a character.
 *
 * The variants (scripts/tessellation/meshVariants.ts has the pure operations):
 *   as is      the opened mesh (openModelFiles: merged, welded by position).
 *   300        quadric simplification (core.simplify) to 300 vertices.
 *   3K         above 3,000 vertices: simplified to 3,000; below: 4-to-1 midpoint subdivision
 *              (refine: a new vertex at each edge's midpoint, shared by its two triangles, on the
 *              flat triangles) until there are 3,000, then simplified to 3,000.
 *   100K       subdivided (as above) until at least 70,000 vertices; simplified to 100,000 when
 *              above 140,000.
 *   uneven     the triangles whose centroid lies on the +x side of the bounding-box centre
 *              subdivided twice (1-to-4, each time), the other half as is: 16x the triangle
 *              density on one side; the triangles along the cut are split 1-to-2 or 1-to-3 so the
 *              mesh stays conforming (no crack).
 *   shells     cut into separate pieces by the cell of each triangle's centroid (y measured from
 *              the bottom, as a fraction of the height H; x from the centre, as a fraction of the
 *              width W): head y > 0.8 H; legs y < 0.45 H; in between, the two sides |x| > 0.3 W
 *              (forearms and hands of a T-pose) and the torso. A vertex used by several cells is
 *              duplicated, one copy per cell, and each copy moved 0.2% of the longest side into
 *              its own piece, so the shells are 0.4% apart and the pipeline's 1e-6 weld does not
 *              join them back: like a character whose head, hands and clothes are separate shells.
 * The pipeline then repairs each variant and, above 3,000 vertices (the networks' vertex budget),
 * simplifies it to 3,000: so "as is", "3K", "100K" and "uneven" reach the networks at 3,000 vertices
 * and "300" at 300. For "uneven" the report gives the density ratio that is left in the networks'
 * mesh (vertices on the +x side / the -x side), against the as-is mesh's.
 * Val models also get each variant's IoU against their reference rig (as rignet eval scores it).
 *   npx tsx scripts/tessellation-check.ts [--list val.txt] [--limit N] [--md FILE] [--no-samples]
 * Models: the two samples (web/public/samples/{humanoid,quadruped}.glb) and the first N models of
 * the list (default val.txt, all) in rignet-v1/ of the data root ($RIGNET_DATA, default
 * ../shared/data); exits 2 with a message when that is absent.
 */
import { existsSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import type { Skeleton, TriangleMesh } from '../web/src/base/types.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import type { RignetCore } from '../web/src/core/rignetCore.ts';
import { normalisationScale, scaled } from '../web/src/eval/normalisation.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { skeletonMetrics } from '../web/src/eval/skeletonMetrics.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { preprocess } from '../web/src/rig/preprocess.ts';
import { rig } from '../web/src/rig/rig.ts';
import { centroids, refine, shuffled, splitShells } from './tessellation/meshVariants.ts';

const args = process.argv.slice(2);
const option = (name: string) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const list = option('--list') ?? 'val.txt';
const limit = option('--limit') === undefined ? undefined : Number(option('--limit'));
const mdFile = option('--md');
const data = dataPath('rignet-v1');
if (!existsSync(data)) {
  console.error(`tessellation-check: ${data} is absent (set RIGNET_DATA to the data root: see its README.md); nothing to measure`);
  process.exit(2);
}
installNodePolyfills();
const env = await nodeEnvironment();
const core = env.core;
const started = performance.now();

const VARIANTS = ['as is', 'shuffled', '300', '3K', '100K', 'uneven', 'shells'] as const;
type VariantName = (typeof VARIANTS)[number];
const PAIRS: [number, number][] = [];
for (let i = 0; i < VARIANTS.length; i++) for (let j = i + 1; j < VARIANTS.length; j++) PAIRS.push([i, j]);
/** The pairs of the issue's variants (the shuffled control left out). */
const CONTROL = VARIANTS.indexOf('shuffled');
const ISSUE_PAIRS = PAIRS.map((_, p) => p).filter((p) => !PAIRS[p]!.includes(CONTROL));
const SHELL_GAP = 0.002;  // x the longest bounding-box side, each side of a cut

function vertexCount(m: TriangleMesh): number { return m.positions.length / 3; }

function subdivideTo(m: TriangleMesh, atLeast: number): TriangleMesh {
  while (vertexCount(m) < atLeast) m = refine(m);
  return m;
}

function bounds(m: TriangleMesh) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < m.positions.length; i++) {
    const c = i % 3, x = m.positions[i]!;
    if (x < lo[c]!) lo[c] = x;
    if (x > hi[c]!) hi[c] = x;
  }
  return { lo, hi, centre: lo.map((l, c) => (l + hi[c]!) / 2), size: lo.map((l, c) => hi[c]! - l) };
}

function makeVariant(c: RignetCore, mesh: TriangleMesh, name: VariantName): TriangleMesh {
  const b = bounds(mesh);
  switch (name) {
    case 'as is': return mesh;
    case 'shuffled': return shuffled(mesh, 205);
    case '300': return c.simplify(mesh.positions, mesh.faces, 300);
    case '3K': return c.simplify(...spread(subdivideTo(mesh, 3000)), 3000);
    case '100K': {
      const s = subdivideTo(mesh, 70_000);
      return vertexCount(s) > 140_000 ? c.simplify(s.positions, s.faces, 100_000) : s;
    }
    case 'uneven': {
      const cx = b.centre[0]!;
      const side = (m: TriangleMesh) => { const k = centroids(m); return (f: number) => k[3 * f]! > cx; };
      const once = refine(mesh, side(mesh));
      return refine(once, side(once));
    }
    case 'shells': {
      const [x0, y0] = [b.centre[0]!, b.lo[1]!], [w, h] = [b.size[0]!, b.size[1]!];
      const cellOf = (x: number, y: number) => {
        const t = (y - y0) / h, s = (x - x0) / w;
        if (t > 0.8) return 0;
        if (t < 0.45) return 1;
        return s > 0.3 ? 2 : s < -0.3 ? 3 : 4;
      };
      return splitShells(mesh, cellOf, SHELL_GAP * Math.max(...b.size));
    }
  }
}

function spread(m: TriangleMesh): [Float32Array, Int32Array] { return [m.positions, m.faces]; }

/** Net-mesh vertices on the +x side over those on the -x side (the networks' frame is centred on x). */
function netDensityRatio(mesh: TriangleMesh): number {
  const p = preprocess(core, mesh, env.nets.features);
  if (p.turned) return NaN;
  let plus = 0, minus = 0;
  for (let i = 0; i < p.net.positions.length; i += 3) (p.net.positions[i]! > 0 ? plus++ : minus++);
  return plus / Math.max(1, minus);
}

interface ModelResult {
  name: string;
  vertices: number[];        // per variant, the input's
  components: number[];      // per variant (repairMesh's count, after the weld)
  joints: (number | null)[]; // null: rig failed
  seconds: number[];
  pairIoU: number[];         // per PAIRS entry
  pairJ2J: number[];         // CD-J2J, metric frame (NaN when a side failed)
  referenceIoU: (number | null)[]; // per variant against the file's rig (val only)
  densityRatio: [number, number]; // as is, uneven
}

const results: ModelResult[] = [];
const failures: string[] = [];

async function measure(name: string, path: string, withReference: boolean): Promise<void> {
  const opened = await openModelFiles([path]);
  const mesh: TriangleMesh = { positions: opened.mesh.positions, faces: opened.mesh.faces };
  const s = normalisationScale(mesh.positions);
  const original = scaled(mesh.positions, s);
  const diametersAt = (k: Skeleton) => core.localShapeDiameter(original, mesh.faces, scaled(k.joints, s), k.parents);
  const r: ModelResult = {
    name, vertices: [], components: [], joints: [], seconds: [], pairIoU: [], pairJ2J: [], referenceIoU: [], densityRatio: [NaN, NaN],
  };
  const skeletons: (Skeleton | null)[] = [];
  let reference: { skeleton: Skeleton; diameters: Float32Array } | null = null;
  if (withReference) {
    const ref = referenceRig(opened);
    reference = { skeleton: ref.skeleton, diameters: diametersAt(ref.skeleton) };
  }
  for (const v of VARIANTS) {
    const variant = makeVariant(core, mesh, v);
    r.vertices.push(vertexCount(variant));
    r.components.push(core.repairMesh(variant.positions, variant.faces, 1e-6).report.components);
    const t = performance.now();
    let k: Skeleton | null = null;
    try {
      k = (await rig(env, variant)).skeleton;
    } catch (e) {
      failures.push(`${name} ${v}: ${(e as Error).message.split('\n')[0]}`);
    }
    r.seconds.push((performance.now() - t) / 1000);
    skeletons.push(k);
    r.joints.push(k ? k.parents.length : null);
    if (v === 'uneven') r.densityRatio = [netDensityRatio(mesh), netDensityRatio(variant)];
    if (reference) {
      const m = k ? skeletonMetrics({ joints: scaled(k.joints, s), parents: k.parents },
        { joints: scaled(reference.skeleton.joints, s), parents: reference.skeleton.parents }, reference.diameters) : null;
      r.referenceIoU.push(m && m.valid ? m.iou : 0);
    } else r.referenceIoU.push(null);
  }
  const diameters = skeletons.map((k) => (k ? diametersAt(k) : null));
  for (const [i, j] of PAIRS) {
    const a = skeletons[i], b = skeletons[j];
    if (!a || !b) { r.pairIoU.push(0); r.pairJ2J.push(NaN); continue; }
    const sa = { joints: scaled(a.joints, s), parents: a.parents }, sb = { joints: scaled(b.joints, s), parents: b.parents };
    const ab = skeletonMetrics(sb, sa, diameters[i]!), ba = skeletonMetrics(sa, sb, diameters[j]!);
    r.pairIoU.push(((ab.valid ? ab.iou : 0) + (ba.valid ? ba.iou : 0)) / 2);
    r.pairJ2J.push(ab.valid ? ab.cdJ2J : NaN);
  }
  results.push(r);
  const min = Math.min(...ISSUE_PAIRS.map((p) => r.pairIoU[p]!));
  process.stderr.write(`${name}: ${r.vertices[0]} vertices, joints ${r.joints.map((j) => j ?? '-').join('/')}, min IoU ${(100 * min).toFixed(0)}%, ${r.seconds.reduce((a, b) => a + b, 0).toFixed(0)} s\n`);
}

const samples = args.includes('--no-samples') ? [] : ['humanoid', 'quadruped'].map((n) => ({
  name: `sample:${n}`, path: fileURLToPath(new URL(`../web/public/samples/${n}.glb`, import.meta.url)), withReference: false,
}));
const entries = [...samples, ...datasetEntries(data, list, limit).map((e) => ({ ...e, withReference: true }))];
for (const e of entries) {
  try {
    await measure(e.name, e.path, e.withReference);
  } catch (error) {
    failures.push(`${e.name}: ${(error as Error).message.split('\n')[0]}`);
  }
}
const seconds = (performance.now() - started) / 1000;

// ---- the report ----
const mean = (xs: number[]) => (xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : NaN);
const pct = (x: number, digits = 1) => (Number.isFinite(x) ? (100 * x).toFixed(digits) : '–');
const n = results.length;
const val = results.filter((r) => r.referenceIoU[0] !== null);
const lines: string[] = [];
const say = (line = '') => { lines.push(line); console.log(line); };
const pairName = (p: number) => `${VARIANTS[PAIRS[p]![0]]} – ${VARIANTS[PAIRS[p]![1]]}`;
const worstOf = (r: ModelResult, pairs: number[]) => pairs.reduce((w, p) => (r.pairIoU[p]! < r.pairIoU[w]! ? p : w), pairs[0]!);

const minIoU = results.map((r) => r.pairIoU[worstOf(r, ISSUE_PAIRS)]!);
const worstPair = results.map((r) => worstOf(r, ISSUE_PAIRS));
const pairOf = (a: VariantName, b: VariantName) => PAIRS.findIndex(([i, j]) => VARIANTS[i] === a && VARIANTS[j] === b);
const control = results.map((r) => r.pairIoU[pairOf('as is', 'shuffled')]!);
const above = results.filter((r) => r.vertices[0]! > 3000);
say(`${n} models (${n - val.length} samples, ${val.length} from ${list}), ${VARIANTS.length} variants each, ${(seconds / 60).toFixed(1)} min in all (${(seconds / Math.max(1, n)).toFixed(0)} s a model)`);
say();
say(`**The done-when (IoU >= 80% between any two of the issue's six variants): the minimum pairwise IoU per model, averaged, is ${pct(mean(minIoU))}%; ` +
  `${minIoU.filter((x) => x >= 0.8).length} of ${n} models have every pair >= 80%.**`);
say();
say(`The noise floor: the same triangles with the vertices and faces shuffled ("shuffled", not one of the issue's variants) against "as is": mean IoU ${pct(mean(control))}%, ` +
  `${control.filter((x) => x >= 0.8).length} / ${n} models >= 80%; and on the ${above.length} models above 3,000 vertices, whose "3K" variant is the network mesh of "as is" up to float rounding ` +
  `(simplified before normalising rather than after), "as is – 3K" ${pct(mean(above.map((r) => r.pairIoU[pairOf('as is', '3K')]!)))}%.`);
say();
say('Per variant (means over the models): input vertices, connected pieces after the pipeline\'s weld, joints of the rig, IoU against the file\'s reference rig (val models only), time of rig().');
say();
say('| variant | vertices | pieces | joints | IoU vs reference % | rig s | failed |');
say('|---|---|---|---|---|---|---|');
VARIANTS.forEach((v, i) => {
  const ok = results.filter((r) => r.joints[i] !== null);
  say(`| ${v} | ${mean(results.map((r) => r.vertices[i]!)).toFixed(0)} | ${mean(results.map((r) => r.components[i]!)).toFixed(1)} | ` +
    `${mean(ok.map((r) => r.joints[i]!)).toFixed(1)} | ${pct(mean(val.map((r) => r.referenceIoU[i]!)))} | ` +
    `${mean(results.map((r) => r.seconds[i]!)).toFixed(1)} | ${n - ok.length} |`);
});
say();
say('Per pair of variants: mean IoU over the models (each pair scored both ways round and averaged), the share of models at IoU >= 80%, how many models have this pair as their worst (among the issue\'s variants), and the mean CD-J2J (% of the longest side).');
say();
say('| pair | IoU % | models >= 80% | worst pair of | CD-J2J % |');
say('|---|---|---|---|---|');
PAIRS.forEach((_, p) => {
  const ious = results.map((r) => r.pairIoU[p]!);
  const j2j = results.map((r) => r.pairJ2J[p]!).filter(Number.isFinite);
  say(`| ${pairName(p)} | ${pct(mean(ious))} | ${pct(ious.filter((x) => x >= 0.8).length / n, 0)}% | ` +
    `${ISSUE_PAIRS.includes(p) ? worstPair.filter((w) => w === p).length : '–'} | ${pct(mean(j2j), 2)} |`);
});
say();
say('Each variant against the issue\'s other five: mean IoU over those pairs, and the models where all five are >= 80%.');
say();
say('| variant | mean IoU with the others % | models with all of them >= 80% |');
say('|---|---|---|');
VARIANTS.forEach((v, i) => {
  const mine = (i === CONTROL ? PAIRS.map((_, p) => p) : ISSUE_PAIRS).filter((p) => PAIRS[p]!.includes(i));
  const per = results.map((r) => mine.map((p) => r.pairIoU[p]!));
  say(`| ${v}${i === CONTROL ? ' (with all six)' : ''} | ${pct(mean(per.flat()))} | ${per.filter((xs) => xs.every((x) => x >= 0.8)).length} / ${n} |`);
});
const ratios = results.map((r) => r.densityRatio).filter(([a, b]) => Number.isFinite(a) && Number.isFinite(b));
say();
say(`The uneven variant as the networks see it: network-mesh vertices on the subdivided (+x) side over those on the other side, median ${median(ratios.map((r) => r[1]))
  .toFixed(2)} (the as-is mesh's: ${median(ratios.map((r) => r[0])).toFixed(2)}; the input's triangles on that side are 16 to 1).`);
if (failures.length) {
  say();
  say(`Failures (a failed rig scores IoU 0 in its pairs): ${failures.length}`);
  say();
  for (const f of failures) say(`- ${f}`);
}
const perModel = [
  `| model | vertices | joints (${VARIANTS.join(' / ')}) | min IoU % | worst pair |`, '|---|---|---|---|---|',
  ...results.map((r, m) => `| ${r.name} | ${r.vertices[0]} | ${r.joints.map((j) => j ?? '–').join(' / ')} | ${pct(minIoU[m]!, 0)} | ${pairName(worstPair[m]!)} |`),
];

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2) : NaN;
}

if (mdFile) {
  const info = { ...runInfo(), command: `npx tsx scripts/tessellation-check.ts ${args.join(' ')}` };
  writeFileSync(mdFile, [
    ...formatRunHeader('Tessellation: the same surface, the same skeleton?', info), '',
    'Issue #20, item 5: the same character at 300, 3K and 100K vertices, remeshed unevenly, or split into separate shells should get the same skeleton; done when the skeleton IoU is >= 80% between any two variants of a character. Each model is rigged by `rig()` (the pipeline as users get it) in each variant of its surface, in its own frame, and each pair of skeletons is scored with the project\'s skeleton IoU (docs/EVALUATION.md: joints matched one to one, a match closer than the local shape diameter at the reference joint, measured on the original mesh), both ways round and averaged. The variants (`scripts/tessellation-check.ts` says exactly how each is made):',
    '',
    '- **as is**: the model as opened (merged, welded by position);',
    '- **shuffled** (the control, not one of the issue\'s): the same triangles, vertices and faces in a random order;',
    '- **300**: quadric simplification to 300 vertices;',
    '- **3K**: simplified to 3,000 vertices, or (when smaller) 4-to-1 midpoint-subdivided until above and then simplified to 3,000;',
    '- **100K**: midpoint-subdivided to at least 70,000 vertices (simplified to 100,000 when above 140,000);',
    '- **uneven**: the triangles on the +x side subdivided twice (16x the density), the -x side as it is, conforming along the cut;',
    '- **shells**: cut into head, legs, two forearm/hand pieces and torso by height and width bands, the seam vertices duplicated and pulled 0.2% of the size into their own piece: separate shells 0.4% apart.',
    '',
    'Every variant above 3,000 vertices reaches the networks simplified to 3,000 (the pipeline\'s vertex budget).',
    '',
    ...lines, '',
    '<details><summary>Per model</summary>', '',
    ...perModel, '', '</details>', '',
  ].join('\n'));
}
