/**
 * `rignet eval --data DIR`: score the pipeline and the baselines against the reference rigs of a
 * data set (docs/EVALUATION.md; the paper's Tables 1 and 2) and write the JSON and markdown reports.
 * Each model: read its rig (the reference), strip it, rig the bare mesh, skin the reference
 * skeleton, score. A model that cannot be read or rigged is an invalid row, never a stopped run;
 * the JSON is rewritten every few models so a long run that is cut short keeps what it measured.
 */
import { existsSync, readFileSync } from 'node:fs';
import { basename, resolve } from 'node:path';
import { loadCore } from '../core/loadCore.ts';
import { formatEvalMarkdown, summariseEvaluations, type EvalReport } from '../eval/evalReport.ts';
import { evaluateModel, METHOD_TASKS, METHODS, type MethodName, type ModelEvaluation } from '../eval/evaluateModel.ts';
import { referenceRig, type ReferenceRig } from '../eval/referenceRig.ts';
import { CHOSEN_ON_MODELS, DEFAULT_BANDWIDTH, DEFAULT_THRESHOLD, LEARNT_BANDWIDTH_WHEN_CHOSEN } from '../rig/clusteringDefaults.ts';
import { SKIN_CHOSEN_ON_MODELS, SKIN_RELATIVE_THRESHOLD, SKIN_SMOOTHING_ITERATIONS } from '../rig/skinningDefaults.ts';
import { readBbwWeights, writeMeshDump } from './bbwExchange.ts';
import { numberOption, UsageError, type ParsedCommand } from './cliArgs.ts';
import { datasetEntries } from './evalDataset.ts';
import { errorLine } from './exitCode.ts';
import { openModelFiles, writeOutput } from './modelFiles.ts';
import { nodeEnvironment } from '../pipeline/nodeEnvironment.ts';
import { formatRunHeader, runInfo, runInfoLines } from './runHeader.ts';

/** CLI spelling of each method. */
const METHOD_FLAGS: Record<string, MethodName> = {
  rignet: 'rignet', geometric: 'geometric', 'inverse-distance': 'inverseDistance', heat: 'heat', bbw: 'bbw',
};
const DEFAULT_METHODS = 'rignet,geometric,inverse-distance,heat';
const SAVE_EVERY = 10;

export const EVAL_DETAILS = [
  '  --data DIR            a data set: DIR/glb/<id>.glb (rignet-v1) or a flat folder of rigged GLBs',
  '  --list FILE           ids to score, one per line (a bare name is also looked up in DIR, e.g. val.txt)',
  '  --limit N             only the first N models',
  '  --out FILE            the JSON report (per-model rows, means, invalid models)',
  '  --md FILE             the markdown report (tables beside the published figures)',
  '  --name NAME           the data set\'s name in the report (default: folder and list)',
  `  --methods LIST        comma-separated: rignet, geometric, inverse-distance, heat, bbw (default ${DEFAULT_METHODS}, plus bbw with --bbw)`,
  '  --joints all|deforming  reference joints: all (RigNet data) or weighted + connecting (game rigs; default all)',
  '  --dump DIR            also write each model\'s scored mesh and skeleton for scripts/baseline_bbw.py',
  '  --bbw DIR             merge the BBW weights scripts/baseline_bbw.py wrote in DIR',
  '  --from A.json,B.json  no scoring: one markdown (--md) from the JSON reports of earlier runs, e.g. docs/QUALITY.md',
];

export const EVAL_OPTIONS = {
  data: { type: 'string' }, list: { type: 'string' }, limit: { type: 'string' },
  out: { type: 'string', short: 'o' }, md: { type: 'string' }, name: { type: 'string' },
  methods: { type: 'string' }, joints: { type: 'string' }, dump: { type: 'string' }, bbw: { type: 'string' },
  from: { type: 'string' },
} as const;

export async function runEval(args: ParsedCommand): Promise<number> {
  const v = args.values;
  const str = (k: string) => (typeof v[k] === 'string' ? (v[k] as string) : undefined);
  if (str('from')) return mergeReports(str('from')!.split(',').filter(Boolean), str('md'));
  const data = str('data');
  if (!data) throw new UsageError('eval: --data DIR is required');
  if (args.positionals.length) throw new UsageError(`eval: unexpected argument ${args.positionals[0]} (the data set goes after --data)`);
  const limit = v.limit === undefined ? undefined : numberOption('eval', 'limit', v.limit, 0, 1);
  const entries = datasetEntries(data, str('list'), limit === undefined ? undefined : Math.floor(limit));
  const bbwDir = str('bbw');
  const methods = parseMethods(str('methods') ?? (bbwDir ? `${DEFAULT_METHODS},bbw` : DEFAULT_METHODS));
  if (methods.includes('bbw') && !bbwDir) throw new UsageError('eval: the bbw method needs --bbw DIR (the output of scripts/baseline_bbw.py)');
  const joints = str('joints') ?? 'all';
  if (joints !== 'all' && joints !== 'deforming') throw new UsageError(`eval: --joints must be all or deforming, not "${joints}"`);
  const dataset = str('name') ?? `${basename(resolve(data))}${str('list') ? ` ${basename(str('list')!).replace(/\.txt$/, '')}` : ''}`;

  const env = methods.includes('rignet') ? await nodeEnvironment() : { core: await loadCore() };
  const info = runInfo();
  const notes = protocolNotes(joints, methods, bbwDir);
  const rows: ModelEvaluation[] = [];
  const save = async (final: boolean) => {
    const report = summariseEvaluations(rows, formatRunHeader(`Quality: ${dataset}`, info), dataset, notes);
    if (str('out')) await writeOutput(str('out')!, JSON.stringify(jsonReport(report, info, { data, list: str('list'), joints, methods, complete: final }), null, 1) + '\n');
    if (final && str('md')) await writeOutput(str('md')!, formatEvalMarkdown(report));
    return report;
  };

  for (const [i, entry] of entries.entries()) {
    let reference: ReferenceRig | undefined;
    let failure: string | undefined;
    try {
      reference = referenceRig(await openModelFiles([entry.path]), joints);
    } catch (error) {
      failure = `reference: ${errorLine(error).replace(/^error: /, '')}`;
    }
    let row: ModelEvaluation;
    if (!reference) {
      row = failedModel(entry.name, methods.filter((m) => m !== 'bbw' || (bbwDir && readBbwWeights(bbwDir, entry.name))), failure!);
    } else {
      if (str('dump')) writeMeshDump(str('dump')!, entry.name, reference);
      const bbw = bbwDir ? readBbwWeights(bbwDir, entry.name) : undefined;
      row = await evaluateModel(env, entry.name, reference, {
        methods,
        externalWeights: bbw ? { bbw: bbw.weights } : {},
        externalSeconds: bbw ? { bbw: bbw.seconds } : {},
      });
    }
    rows.push(row);
    process.stderr.write(`[${i + 1}/${entries.length}] ${progressLine(row, failure)}\n`);
    if ((i + 1) % SAVE_EVERY === 0) await save(false);
  }
  const report = await save(true);
  process.stdout.write(summaryLines(report).join('\n') + '\n');
  return 0;
}

/** Several runs' JSON reports -> one markdown: this command's header, then each data set with its own run's header. */
async function mergeReports(files: string[], md?: string): Promise<number> {
  if (!md) throw new UsageError('eval: --from needs --md FILE to write');
  const out = [...formatRunHeader('Quality', runInfo()), '', 'Each data set below was scored by its own run (its command, machine, date and commit under its heading); this file merges their JSON reports.', ''];
  for (const file of files) {
    if (!existsSync(file)) throw new UsageError(`eval: --from ${file}: no such file`);
    const j = JSON.parse(readFileSync(file, 'utf8')) as ReturnType<typeof jsonReport>;
    if (!j.options?.complete) process.stderr.write(`warning: ${file} is from a run that did not finish (${j.models.length} models)\n`);
    const header = [`## ${j.dataset}`, '', ...runInfoLines(j.info), `- report: ${file}${j.options?.complete ? '' : ' (run not finished)'}`];
    out.push(formatEvalMarkdown(summariseEvaluations(j.models, header, j.dataset, j.notes), 3));
  }
  await writeOutput(md, out.join('\n'));
  process.stdout.write(`${md}: ${files.length} data sets\n`);
  return 0;
}

function parseMethods(list: string): MethodName[] {
  const methods = list.split(',').map((s) => s.trim()).filter(Boolean).map((s) => {
    const m = METHOD_FLAGS[s];
    if (!m) throw new UsageError(`eval: unknown method "${s}"; methods are ${Object.keys(METHOD_FLAGS).join(', ')}`);
    return m;
  });
  return METHODS.filter((m) => methods.includes(m));
}

function protocolNotes(joints: string, methods: MethodName[], bbwDir?: string): string[] {
  const notes = [
    joints === 'deforming'
      ? 'Reference skeleton: the deforming joints (joints with weight plus the parents that keep them connected), as docs/EVALUATION.md describes for game rigs.'
      : 'Reference skeleton: every joint of the file.',
    'Skinning rows are scored on the vertices the pipeline keeps after repair (vertices used by no face are left out, for every method alike).',
  ];
  if (methods.includes('rignet')) notes.push(`rignet-web clustering: bandwidth h ${DEFAULT_BANDWIDTH ?? 'learnt'} and density threshold ${DEFAULT_THRESHOLD} (for 1,000 clustered points: scaled by 1,000 / #points), chosen on ${CHOSEN_ON_MODELS} val models by scripts/choose-clustering.ts (web/src/rig/clusteringDefaults.ts); the joint network's learnt h is ${LEARNT_BANDWIDTH_WHEN_CHOSEN}. Skinning post-processing: ${SKIN_SMOOTHING_ITERATIONS} one-ring smoothing passes, then influences below ${SKIN_RELATIVE_THRESHOLD} x the vertex's largest dropped (the paper: 1 pass, 0.35; ours chosen on ${SKIN_CHOSEN_ON_MODELS} val models by scripts/choose-skinning.ts, web/src/rig/skinningDefaults.ts); then each separate piece of the mesh that holds no joint and at most one bone moves wholly with its heaviest bone (web/src/rig/rigidPieces.ts).`);
  if (methods.includes('rignet')) notes.push('rignet-web seconds: the whole rig() (preprocess, joints, connectivity, skinning) for the skeleton row; skin() on the reference skeleton for the skinning row; 2 shared CPU cores.');
  if (methods.includes('geometric')) notes.push('Geometric baseline: vertices pushed inward along -normal by half their thickness (rn_vertex_thickness), clustered by the core mean-shift (h = 0.05, density share 1e-4, symmetric; both chosen on 40 training models), root nearest the centroid, Euclidean MST (web/src/eval/geometricSkeleton.ts).');
  if (methods.includes('heat')) notes.push('Bone-heat baseline: the pipeline\'s skinning with rn_bone_heat (Baran and Popovic 2007, the method of Blender\'s automatic weights: per bone the screened cotangent-Laplacian equilibrium from the vertices that see it as their nearest bone) in place of the skin network, on the same simplified mesh, transfer and pruning, without the one-ring smoothing (web/src/rig/boneHeatSkinning.ts).');
  if (methods.includes('inverseDistance')) notes.push('Inverse-distance baseline: w ~ 1/d² to each joint\'s bone (segments to its children; a leaf: the joint), 4 largest kept, renormalised (web/src/eval/inverseDistanceSkinning.ts).');
  if (methods.includes('bbw')) notes.push(`BBW baseline: scripts/baseline_bbw.py (libigl bbw on the surface triangle mesh, handles = surface vertices nearest each bone; see the script), weights read from ${bbwDir}; only the models it was run on have a row (its "models" count); its seconds are the Python solve alone.`);
  return notes;
}

function failedModel(name: string, methods: MethodName[], reason: string): ModelEvaluation {
  const bad = { metrics: { valid: false as const, reason }, seconds: 0 };
  const row: ModelEvaluation = { name, vertices: 0, faces: 0, referenceJoints: 0, fileJoints: 0, droppedVertices: 0, methods: {} };
  for (const m of methods) {
    row.methods[m] = {
      ...(METHOD_TASKS[m].skeleton ? { skeleton: bad } : {}),
      ...(METHOD_TASKS[m].skinning ? { skinning: bad } : {}),
    };
  }
  return row;
}

function progressLine(row: ModelEvaluation, failure?: string): string {
  if (failure) return `${row.name}: ${failure}`;
  const parts: string[] = [];
  for (const [method, e] of Object.entries(row.methods)) {
    const bits: string[] = [];
    const s = e.skeleton?.metrics, w = e.skinning?.metrics;
    if (s) bits.push(s.valid ? `IoU ${(100 * s.iou).toFixed(0)}% J2J ${(100 * s.cdJ2J).toFixed(1)}% (${s.predictedJoints} j, ${e.skeleton!.seconds.toFixed(1)} s)` : `skeleton invalid: ${s.reason}`);
    if (w) bits.push(w.valid ? `L1 ${w.avgL1.toFixed(2)}` : `skin invalid: ${w.reason}`);
    parts.push(`${method} ${bits.join(', ')}`);
  }
  return `${row.name} (${row.vertices} v, ${row.referenceJoints} j): ${parts.join('; ')}`;
}

function summaryLines(r: EvalReport): string[] {
  const lines = [`${r.dataset}: ${r.models.length} models`];
  for (const [method, a] of Object.entries(r.skeleton)) {
    const m = a.means;
    lines.push(`  ${method} skeleton: ${a.models - a.invalidModels}/${a.models} valid` + (m ? `, IoU ${(100 * m.iou).toFixed(1)}%, Prec ${(100 * m.precision).toFixed(1)}%, Rec ${(100 * m.recall).toFixed(1)}%, CD-J2J ${(100 * m.cdJ2J).toFixed(2)}%, CD-J2B ${(100 * m.cdJ2B).toFixed(2)}%, CD-B2B ${(100 * m.cdB2B).toFixed(2)}%` : '') + `, median ${a.medianSeconds?.toFixed(2)} s`);
  }
  for (const [method, a] of Object.entries(r.skinning)) {
    const m = a.means;
    lines.push(`  ${method} skinning: ${a.models - a.invalidModels}/${a.models} valid` + (m ? `, Prec ${(100 * m.precision).toFixed(1)}%, Rec ${(100 * m.recall).toFixed(1)}%, L1 ${m.avgL1.toFixed(3)}, avg dist ${m.avgDistance.toFixed(4)}, max dist ${m.maxDistance.toFixed(3)}` : '') + `, median ${a.medianSeconds?.toFixed(2)} s`);
  }
  return lines;
}

function jsonReport(r: EvalReport, info: ReturnType<typeof runInfo>, options: Record<string, unknown>) {
  return { info, dataset: r.dataset, options, notes: r.notes, skeleton: r.skeleton, skinning: r.skinning, models: r.models };
}
