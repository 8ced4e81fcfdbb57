/**
 * Hit and false-alarm rates of the orientation warnings (web/src/rig/orientation.ts) on the RigNet
 * data set, which is upright (Y up, facing +Z): each model as it is (a warning is a false alarm)
 * and turned over (a warning is a hit): upside down (180 degrees about x, or about z), lying on its
 * front or back (90 degrees about x, either way), on its side (90 about z), facing sideways (90
 * about y). Each model is prepared as preprocess() does (repair, normalise, simplify to the
 * network's vertex budget), then the network mesh is turned and normalised again (simplifying
 * the turned mesh instead would only change the simplifier's tie-breaks).
 *   npx tsx scripts/orientation-check.ts [--list val.txt] [--limit N]   rates per list (default: val.txt and train.txt)
 *   npx tsx scripts/orientation-check.ts --data DIR   every model of a flat folder, e.g. $RIGNET_DATA/quaternius-cc0
 *   npx tsx scripts/orientation-check.ts --fit [--limit N]              fit UPRIGHT_WEIGHTS on train.txt, margins table
 * Reads rignet-v1/ of the data root ($RIGNET_DATA, default ../shared/data) in place; exits with a
 * message when it is absent.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { loadCore } from '../web/src/core/loadCore.ts';
import type { RignetCore } from '../web/src/core/rignetCore.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { DEFAULT_FEATURES } from '../web/src/nets/netSession.ts';
import { openModel } from '../web/src/pipeline/openModel.ts';
import {
  FEATURE_NAMES, UP_CANDIDATES, UPRIGHT_MARGIN, UPRIGHT_WEIGHTS, groundMeasures, orientationWarnings, uprightFeatures,
} from '../web/src/rig/orientation.ts';

type Turn = (x: number, y: number, z: number) => [number, number, number];
/** Variant -> the turn and the warning that is right for it (null: none is). */
const VARIANTS: { name: string; turn: Turn; expect: 'upside' | 'lying' | 'side' | null }[] = [
  { name: 'upright (as in the data set)', turn: (x, y, z) => [x, y, z], expect: null },
  { name: 'upside down, 180 about x', turn: (x, y, z) => [x, -y, -z], expect: 'upside' },
  { name: 'upside down, 180 about z', turn: (x, y, z) => [-x, -y, z], expect: 'upside' },
  { name: 'lying on its front, 90 about x', turn: (x, y, z) => [x, -z, y], expect: 'lying' },
  { name: 'lying on its back, -90 about x', turn: (x, y, z) => [x, z, -y], expect: 'lying' },
  { name: 'lying on its side, 90 about z', turn: (x, y, z) => [y, -x, z], expect: 'side' },
  { name: 'facing sideways, 90 about y', turn: (x, y, z) => [z, y, -x], expect: 'side' },
];

function kind(warning: string): 'upside' | 'lying' | 'side' | null {
  if (/mirror-symmetric about/.test(warning)) return 'side';
  if (/looks upside down/.test(warning)) return 'upside';
  if (/lying on its back or front/.test(warning)) return 'lying';
  return null;
}

const args = process.argv.slice(2);
const option = (name: string) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const limit = option('--limit') === undefined ? undefined : Number(option('--limit'));
const fit = args.includes('--fit');
const data = option('--data') ?? dataPath('rignet-v1');
if (!existsSync(data)) {
  console.error(`orientation-check: ${data} is absent (set RIGNET_DATA to the data root: see its README.md); nothing to measure`);
  process.exit(2);
}
installNodePolyfills();
const core = await loadCore();

/** The network-resolution mesh of one model, normalised, as preprocess() builds it. */
async function netMesh(path: string, name: string): Promise<{ positions: Float32Array; faces: Int32Array }> {
  const bytes = readFileSync(path);
  const { mesh } = await openModel([{ name, data: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer }]);
  const r = core.repairMesh(mesh.positions, mesh.faces, 1e-6);
  const normalized = core.applyNormalization(r.positions, core.normalization(r.positions));
  if (normalized.length / 3 <= DEFAULT_FEATURES.vertex_budget) return { positions: normalized, faces: r.faces };
  return core.simplify(normalized, r.faces, DEFAULT_FEATURES.vertex_budget);
}

function turned(c: RignetCore, p: Float32Array, turn: Turn): Float32Array {
  const out = new Float32Array(p.length);
  for (let i = 0; i < p.length; i += 3) out.set(turn(p[i]!, p[i + 1]!, p[i + 2]!), i);
  return c.applyNormalization(out, c.normalization(out));
}

const pct = (n: number, of: number) => `${((100 * n) / of).toFixed(1)}%`;

async function measure(list: string | undefined): Promise<void> {
  const entries = datasetEntries(data, list, limit);
  const counts = VARIANTS.map(() => ({ any: 0, right: 0, side: 0, upside: 0, lying: 0 }));
  const started = performance.now();
  for (const entry of entries) {
    const net = await netMesh(entry.path, entry.name);
    VARIANTS.forEach((v, i) => {
      const kinds = orientationWarnings(core, turned(core, net.positions, v.turn), net.faces).map(kind).filter((k) => k !== null);
      const c = counts[i]!;
      if (kinds.length) c.any++;
      if (v.expect && kinds.includes(v.expect)) c.right++;
      for (const k of kinds) c[k]++;
    });
  }
  const n = entries.length;
  console.log(`\n${list ?? data}: ${n} models, ${((performance.now() - started) / 1000).toFixed(0)} s (margin ${UPRIGHT_MARGIN})\n`);
  console.log('| variant | any orientation warning | the right one | side/sideways | upside down | lying on back/front |');
  console.log('|---|---|---|---|---|---|');
  VARIANTS.forEach((v, i) => {
    const c = counts[i]!;
    console.log(`| ${v.name} | ${pct(c.any, n)}${v.expect ? '' : ' (false alarms)'} | ${v.expect ? pct(c.right, n) : '-'} | ${pct(c.side, n)} | ${pct(c.upside, n)} | ${pct(c.lying, n)} |`);
  });
}

/** Softmax over the four candidates (the upright one is the answer), on standardised features. */
function fitWeights(X: number[][][]): number[] {
  const D = FEATURE_NAMES.length, rows = X.flat();
  const mu = Array.from({ length: D }, (_, d) => rows.reduce((s, r) => s + r[d]!, 0) / rows.length);
  const sd = Array.from({ length: D }, (_, d) => Math.sqrt(rows.reduce((s, r) => s + (r[d]! - mu[d]!) ** 2, 0) / rows.length) || 1);
  const Z = X.map((m) => m.map((r) => r.map((x, d) => (x - mu[d]!) / sd[d]!)));
  const w = new Array<number>(D).fill(0);
  for (let it = 0; it < 3000; it++) {
    const g = new Array<number>(D).fill(0);
    for (const m of Z) {
      const s = m.map((r) => r.reduce((a, x, d) => a + x * w[d]!, 0));
      const top = Math.max(...s), e = s.map((x) => Math.exp(x - top)), sum = e.reduce((a, b) => a + b, 0);
      for (let d = 0; d < D; d++) g[d]! -= m[0]![d]! - m.reduce((a, r, k) => a + (e[k]! / sum) * r[d]!, 0);
    }
    for (let d = 0; d < D; d++) w[d]! -= 0.1 * (g[d]! / Z.length + 1e-3 * w[d]!);
  }
  return w.map((x, d) => x / sd[d]!);
}

async function fitOnTrain(): Promise<void> {
  const entries = datasetEntries(data, 'train.txt', limit);
  const X: number[][][] = [];
  for (const entry of entries) {
    const net = await netMesh(entry.path, entry.name);
    const g = groundMeasures(core, net.positions, net.faces);
    X.push(UP_CANDIDATES.map((u) => uprightFeatures(g, u)));  // candidate 0 (+y) is the right one
  }
  const w = fitWeights(X);
  console.log(`fitted on ${entries.length} train.txt models: UPRIGHT_WEIGHTS = [${w.map((x) => x.toFixed(3)).join(', ')}]`);
  console.log(`(in orientation.ts: [${UPRIGHT_WEIGHTS.join(', ')}]; features: ${FEATURE_NAMES.join(', ')})\n`);
  // Rates of the ground-contact cue alone, from the upright features: the turned models' candidates
  // are the same four, relabelled (upside down: -y is the given up; lying: +z or -z).
  console.log('| margin | false alarms | upside down | lying (+z up) | lying (-z up) |\n|---|---|---|---|---|');
  for (let m = 0; m <= 3.001; m += 0.25) {
    const rate = (given: number) => X.filter((c) => {
      const s = c.map((r) => r.reduce((a, x, d) => a + x * w[d]!, 0));
      return Math.max(...s.filter((_, k) => k !== given)) - s[given]! > m;
    }).length;
    console.log(`| ${m.toFixed(2)} | ${pct(rate(0), X.length)} | ${pct(rate(1), X.length)} | ${pct(rate(2), X.length)} | ${pct(rate(3), X.length)} |`);
  }
}

if (fit) await fitOnTrain();
else if (option('--data') && !option('--list')) await measure(undefined);
else for (const list of option('--list') ? [option('--list')!] : ['val.txt', 'train.txt']) await measure(list);
