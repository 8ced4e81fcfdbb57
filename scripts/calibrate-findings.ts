/**
 * Fits the structural check's thresholds (web/src/check/findingThresholds.ts) on the reference
 * rigs of train.txt: per kind of finding, the level of severity that at most 1% of these
 * artist-made rigs exceed (never below the kind's floor). Each reference is measured as the
 * pipeline measures a predicted rig: on the mesh preprocess() prepares for the networks, with the
 * skeleton brought to the networks' frame. Prints, per kind, the severity's quantiles and the
 * share of references each threshold flags, and how many references get any finding.
 *   npx tsx scripts/calibrate-findings.ts [--list train.txt] [--limit N] [--write]
 * --write rewrites findingThresholds.ts with the fitted values and this command. Reads
 * rignet-v1/ of the data root ($RIGNET_DATA, default ../shared/data) in place.
 */
import { existsSync, writeFileSync } from 'node:fs';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { FINDING_KINDS, type FindingKind } from '../web/src/base/finding.ts';
import { STRUCTURE_CHECKS, findingsOf, worstSeverities, type Thresholds } from '../web/src/check/structureCheck.ts';
import { measureStructure } from '../web/src/check/structureInputs.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { loadCore } from '../web/src/core/loadCore.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { DEFAULT_FEATURES } from '../web/src/nets/netSession.ts';
import { preprocess, toNetFrame } from '../web/src/rig/preprocess.ts';

/** The share of training references a threshold may flag, per kind. */
const FLAGGED_SHARE = 0.01;

const args = process.argv.slice(2);
const option = (name: string) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const list = option('--list') ?? 'train.txt';
const limit = option('--limit') === undefined ? undefined : Number(option('--limit'));
const data = dataPath('rignet-v1');
if (!existsSync(data)) {
  console.error(`calibrate-findings: ${data} is absent (set RIGNET_DATA to the data root); nothing to fit`);
  process.exit(2);
}
installNodePolyfills();
const core = await loadCore();

const rows: { name: string; worst: Thresholds; mirror: number }[] = [];
const inputsOf: ReturnType<typeof measureStructure>[] = [];
const entries = datasetEntries(data, list, limit);
const started = performance.now();
for (const [i, entry] of entries.entries()) {
  try {
    const ref = referenceRig(await openModelFiles([entry.path]), 'all');
    const prepared = preprocess(core, ref.mesh, DEFAULT_FEATURES);
    const skeleton = { ...ref.skeleton, joints: toNetFrame(core, prepared, ref.skeleton.joints) };
    const inputs = measureStructure(core, prepared.net, skeleton);
    inputsOf.push(inputs);
    rows.push({ name: entry.name, worst: worstSeverities(inputs), mirror: inputs.mirrorError });
  } catch (error) {
    console.error(`${entry.name}: skipped (${error instanceof Error ? error.message : String(error)})`);
  }
  if ((i + 1) % 100 === 0) console.error(`[${i + 1}/${entries.length}] ${((performance.now() - started) / 1000).toFixed(0)} s`);
}

function quantile(sorted: number[], q: number): number {
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]!;
}
const fmt = (x: number) => (Number.isFinite(x) ? x.toPrecision(3) : String(x));
const thresholds = {} as Thresholds;
console.log(`${rows.length} references of ${list} (${data})\n`);
console.log('| kind | severity | median | 90% | 95% | 98% | 99% | max | floor | threshold | flagged |');
console.log('|---|---|---|---|---|---|---|---|---|---|---|');
for (const check of STRUCTURE_CHECKS) {
  const values = rows.map((r) => r.worst[check.kind]).sort((a, b) => a - b);
  const fitted = Math.max(check.floor, quantile(values, 1 - FLAGGED_SHARE));
  thresholds[check.kind] = Number(fitted.toPrecision(3));
  const flagged = values.filter((v) => v > thresholds[check.kind]).length;
  console.log(`| ${check.kind} | ${check.severity} | ${fmt(quantile(values, 0.5))} | ${fmt(quantile(values, 0.9))} | ${fmt(quantile(values, 0.95))} | ${fmt(quantile(values, 0.98))} | ${fmt(quantile(values, 0.99))} | ${fmt(values.at(-1)!)} | ${check.floor} | ${fmt(thresholds[check.kind])} | ${(100 * flagged / rows.length).toFixed(1)}% |`);
}
const mirror = rows.map((r) => r.mirror).sort((a, b) => a - b);
console.log(`\nmirror error (x) quantiles: 10% ${fmt(quantile(mirror, 0.1))}, 25% ${fmt(quantile(mirror, 0.25))}, 50% ${fmt(quantile(mirror, 0.5))}, 75% ${fmt(quantile(mirror, 0.75))}, 90% ${fmt(quantile(mirror, 0.9))}`);
const withAny = inputsOf.filter((inputs) => findingsOf(inputs, thresholds).length > 0).length;
console.log(`references with any finding at these thresholds: ${withAny} of ${rows.length} (${(100 * withAny / rows.length).toFixed(1)}%)`);

if (args.includes('--write')) {
  const command = `npx tsx scripts/calibrate-findings.ts --list ${list}${limit !== undefined ? ` --limit ${limit}` : ''} --write`;
  const body = FINDING_KINDS.map((k: FindingKind) => `  '${k}': ${thresholds[k]},`).join('\n');
  writeFileSync(new URL('../web/src/check/findingThresholds.ts', import.meta.url), `/**
 * Per kind of structural finding, the severity above which a rig is flagged: the level that at
 * most ${100 * FLAGGED_SHARE}% of the artist-made reference rigs of ${list} exceed (${rows.length} rigs), never below the
 * kind's floor; fitted on training rigs only, never on the sets the check is reported on.
 * Written by \`${command}\`.
 */
import type { FindingKind } from '../base/finding.ts';

export const FINDING_THRESHOLDS: Record<FindingKind, number> = {
${body}
};
`);
  console.log('wrote web/src/check/findingThresholds.ts');
}
