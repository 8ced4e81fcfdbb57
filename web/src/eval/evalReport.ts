/**
 * The evaluation report: per-model rows -> one row per method and task (data-set means over valid
 * models, invalid models counted with their reasons, median seconds per model), and its markdown
 * with the published rows beside ours (docs/EVALUATION.md, report). Pure: the CLI supplies the
 * header (command line, machine, date, commit) and writes the files.
 */
import { FINDING_KINDS } from '../base/finding';
import { aggregateDataset, type DatasetAggregate, type ModelOutcome } from './datasetAggregate';
import { METHOD_TASKS, METHODS, type MethodName, type ModelEvaluation } from './evaluateModel';
import { PUBLISHED_SKELETON, PUBLISHED_SKINNING } from './publishedResults';
import { GROSS_CD_J2J, GROSS_JOINT_RATIO, type SkeletonMetrics } from './skeletonMetrics';
import type { SkinningMetrics } from './skinningMetrics';

export const METHOD_LABELS: Record<MethodName, string> = {
  rignet: 'rignet-web (ours)',
  geometric: 'Geometric baseline (medial points + mean-shift + MST)',
  inverseDistance: 'Inverse distance to bones (1/d², top 4)',
  heat: 'Bone heat (ours: the pipeline with rn_bone_heat for the network)',
  bbw: 'BBW (libigl, surface)',
};

export interface EvalReport {
  /** Markdown lines printed above the tables: command, machine, date, commit. */
  header: string[];
  /** The data set's name, e.g. "rignet-v1 val". */
  dataset: string;
  /** Remarks on the protocol of this run (joint set, subsets), printed under the tables. */
  notes: string[];
  models: ModelEvaluation[];
  skeleton: Partial<Record<MethodName, DatasetAggregate<SkeletonMetrics>>>;
  skinning: Partial<Record<MethodName, DatasetAggregate<SkinningMetrics>>>;
}

/** Aggregates every method's rows over the models it was run on. */
export function summariseEvaluations(models: ModelEvaluation[], header: string[], dataset: string, notes: string[] = []): EvalReport {
  const report: EvalReport = { header, dataset, notes, models, skeleton: {}, skinning: {} };
  for (const method of METHODS) {
    const skeletons: ModelOutcome<SkeletonMetrics>[] = [];
    const skins: ModelOutcome<SkinningMetrics>[] = [];
    for (const m of models) {
      const e = m.methods[method];
      if (e?.skeleton) skeletons.push({ name: m.name, ...e.skeleton });
      if (e?.skinning) skins.push({ name: m.name, ...e.skinning });
    }
    if (METHOD_TASKS[method].skeleton && skeletons.length) report.skeleton[method] = aggregateDataset(skeletons);
    if (METHOD_TASKS[method].skinning && skins.length) report.skinning[method] = aggregateDataset(skins);
  }
  return report;
}

const pct = (x: number | null | undefined, digits = 1) => (x === null || x === undefined || !Number.isFinite(x) ? '–' : (100 * x).toFixed(digits));
const num = (x: number | null | undefined, digits: number) => (x === null || x === undefined || !Number.isFinite(x) ? '–' : x.toFixed(digits));
const printed = (x: number | null, digits = 1) => (x === null ? '–' : x.toFixed(digits));
const seconds = (x: number | null) => (x === null || !Number.isFinite(x) ? '–' : x < 10 ? x.toFixed(2) : x.toFixed(1));

/** level: the heading level of the sections (2 in a report of its own, 3 under a data set's heading). */
export function formatEvalMarkdown(r: EvalReport, level = 2): string {
  const h = '#'.repeat(level);
  const out: string[] = [...r.header, ''];
  out.push(`${h} Skeletons (Table 1): ${r.dataset}`, '');
  out.push(`IoU, precision, recall and the Chamfer distances in % (distances x 100, the reference mesh scaled to longest side 1). Means over valid models. Gross failures: the % of valid models with CD-J2J above ${100 * GROSS_CD_J2J}% or a joint count off the reference's by more than ${GROSS_JOINT_RATIO}x either way.`, '');
  out.push('| method | data | models | invalid | IoU | Prec | Rec | CD-J2J | CD-J2B | CD-B2B | joints pred / ref | gross failures | s / model |');
  out.push('|---|---|---|---|---|---|---|---|---|---|---|---|---|');
  for (const method of METHODS) {
    const a = r.skeleton[method];
    if (!a) continue;
    const m = a.means;
    out.push(`| ${METHOD_LABELS[method]} | ${r.dataset} | ${a.models} | ${a.invalidModels} | ${pct(m?.iou)} | ${pct(m?.precision)} | ${pct(m?.recall)} | ${pct(m?.cdJ2J, 2)} | ${pct(m?.cdJ2B, 2)} | ${pct(m?.cdB2B, 2)} | ${num(m?.predictedJoints, 1)} / ${num(m?.referenceJoints, 1)} | ${pct(m?.grossFailure, 1)} | ${seconds(a.medianSeconds)} |`);
  }
  for (const p of PUBLISHED_SKELETON) {
    out.push(`| ${p.method} (published) | ${p.source} | 270 | – | ${printed(p.iou)} | ${printed(p.precision)} | ${printed(p.recall)} | ${printed(p.cdJ2J, 2)} | ${printed(p.cdJ2B, 2)} | ${printed(p.cdB2B, 2)} | – | – | – |`);
  }
  out.push('', `${h} Skinning on the reference skeleton (Table 2): ${r.dataset}`, '');
  out.push('Influence precision and recall in %; avg L1 per vertex; avg / max distance between the meshes deformed with reference and predicted weights under 10 seeded random poses (normalised units, not x 100).', '');
  out.push('| method | data | models | invalid | Prec | Rec | avg L1 | avg dist | max dist | s / model |');
  out.push('|---|---|---|---|---|---|---|---|---|---|');
  for (const method of METHODS) {
    const a = r.skinning[method];
    if (!a) continue;
    const m = a.means;
    out.push(`| ${METHOD_LABELS[method]} | ${r.dataset} | ${a.models} | ${a.invalidModels} | ${pct(m?.precision)} | ${pct(m?.recall)} | ${num(m?.avgL1, 3)} | ${num(m?.avgDistance, 4)} | ${num(m?.maxDistance, 3)} | ${seconds(a.medianSeconds)} |`);
  }
  for (const p of PUBLISHED_SKINNING) {
    out.push(`| ${p.method} (published) | ${p.source} | 270 | – | ${printed(p.precision)} | ${printed(p.recall)} | ${p.avgL1.toFixed(2)} | ${p.avgDistance.toFixed(4)} | ${p.maxDistance.toFixed(3)} | – |`);
  }
  out.push(...findingsSection(r, h));
  out.push('', 'Our rows are on a different split from the published ones (the paper\'s test split is not in our data), with our own random poses for the distances: compare loosely.');
  if (r.notes.length) out.push('', ...r.notes.map((n) => `- ${n}`));

  const invalid = invalidLines(r);
  out.push('', `${h} Invalid models`, '');
  out.push(...(invalid.length ? invalid : ['None.']));
  out.push('', `${h} Per model`, '', '<details><summary>one row per model</summary>', '', ...perModelTable(r.models), '', '</details>', '');
  return out.join('\n');
}

/** The share of skeletons with any structural finding (web/src/check) and the count of each kind,
 * for the predicted skeletons and for the references (how often the check flags an artist's rig). */
function findingsSection(r: EvalReport, h: string): string[] {
  const sets = [['rignet-web (ours)', 'predicted'], ['reference rigs', 'reference']] as const;
  const rows = sets.map(([label, which]) => {
    const checked = r.models.map((m) => m.findings?.[which]).filter((k) => k !== undefined);
    return { label, checked, flagged: checked.filter((k) => k.length > 0).length };
  }).filter((row) => row.checked.length > 0);
  if (!rows.length) return [];
  const out = ['', `${h} Structural findings: ${r.dataset}`, ''];
  out.push('The % of skeletons with any finding of the structural check (thresholds fitted on the reference rigs of train.txt), and how many findings of each kind there are in all.', '');
  out.push(`| skeletons | data | checked | with a finding | ${FINDING_KINDS.join(' | ')} |`);
  out.push(`|---|---|---|---|${FINDING_KINDS.map(() => '---|').join('')}`);
  for (const row of rows) {
    const counts = FINDING_KINDS.map((k) => row.checked.reduce((n, kinds) => n + kinds.filter((x) => x === k).length, 0));
    out.push(`| ${row.label} | ${r.dataset} | ${row.checked.length} | ${pct(row.flagged / row.checked.length, 1)} | ${counts.join(' | ')} |`);
  }
  return out;
}

/** "bone-outside x2, root-off-centre"; "–" when not checked, "none" when clean. */
function findingList(kinds: readonly string[] | undefined): string {
  if (!kinds) return '–';
  if (!kinds.length) return 'none';
  const counts = new Map<string, number>();
  for (const k of kinds) counts.set(k, (counts.get(k) ?? 0) + 1);
  return [...counts].map(([k, n]) => (n > 1 ? `${k} x${n}` : k)).join(', ');
}

function invalidLines(r: EvalReport): string[] {
  const lines: string[] = [];
  for (const [task, table] of [['skeleton', r.skeleton], ['skinning', r.skinning]] as const) {
    for (const method of METHODS) {
      const a = table[method];
      for (const i of a?.invalid ?? []) lines.push(`- ${METHOD_LABELS[method]}, ${task}, ${i.name}: ${i.reason}`);
    }
  }
  return lines;
}

function perModelTable(models: ModelEvaluation[]): string[] {
  const lines = [
    '| model | V | J ref | J ours | IoU | CD-J2J | CD-B2B | rig s | skin Prec | skin Rec | L1 | avg dist | geo IoU | geo CD-J2J | inv-d L1 | BBW L1 | findings (ours) |',
    '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|',
  ];
  for (const m of models) {
    const sk = m.methods.rignet?.skeleton;
    const sn = m.methods.rignet?.skinning;
    const g = m.methods.geometric?.skeleton?.metrics;
    const id = m.methods.inverseDistance?.skinning?.metrics;
    const bb = m.methods.bbw?.skinning?.metrics;
    const s = sk?.metrics.valid ? sk.metrics : undefined;
    const w = sn?.metrics.valid ? sn.metrics : undefined;
    const invalidMark = (x: { valid: boolean } | undefined) => (x && !x.valid ? 'invalid' : '–');
    lines.push([
      m.name, m.vertices, m.referenceJoints, s?.predictedJoints ?? invalidMark(sk?.metrics),
      pct(s?.iou), pct(s?.cdJ2J, 2), pct(s?.cdB2B, 2), seconds(sk?.seconds ?? null),
      pct(w?.precision), pct(w?.recall), num(w?.avgL1, 3), num(w?.avgDistance, 4),
      g?.valid ? pct(g.iou) : invalidMark(g), g?.valid ? pct(g.cdJ2J, 2) : '–',
      id?.valid ? num(id.avgL1, 3) : invalidMark(id), bb?.valid ? num(bb.avgL1, 3) : invalidMark(bb),
      findingList(m.findings?.predicted),
    ].join(' | ').replace(/^/, '| ').replace(/$/, ' |'));
  }
  return lines;
}
