/**
 * `rignet bench cli`: the command line tool's wall-clock time measured from outside the process, as
 * a user or a build script gets it: `node bin/rignet.mjs rig FILE -o OUT.glb`, a fresh process per
 * run, once for the package's built CLI (lib/node/cli.js, rebuilt first by scripts/build-lib: what
 * `npm install rignet-web` runs) on each onnxruntime (native when onnxruntime-node is installed,
 * and the wasm build, RIGNET_ORT=web; pipeline/nodeEnvironment.ts), and once for the repository's
 * unbuilt one (its TypeScript through tsx). Inputs: meshes of about 1,200 and 80,000 vertices made from the built-in sample
 * (benchMeshes.ts), written as GLB, and the sample itself. The CLI's own "total" (its --json
 * summary) is shown beside the clock: the gap is process start-up and module loading.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { median } from '../base/median.ts';
import { meshGlb, meshOfSize } from '../bench/benchMeshes.ts';
import { CLI_WALL_CLOCK_HEADING, formatCliWallClockSection, spliceSection, type CliWallClockBench, type CliWallClockCase } from '../bench/benchReport.ts';
import { loadCore } from '../core/loadCore.ts';
import { openModel } from '../pipeline/openModel.ts';
import { writeOutput } from './modelFiles.ts';
import { SAMPLE_PATH } from './rigCommand.ts';
import { runInfo, runInfoLines } from './runHeader.ts';

const REPO = fileURLToPath(new URL('../../../', import.meta.url));
const BIN = join(REPO, 'bin/rignet.mjs');
const SIZES = [1_200, 80_000];
/** The built CLI on each runtime (RIGNET_ORT=web forces onnxruntime-web), and the unbuilt one on the default. */
interface Variant { cli: CliWallClockCase['cli']; ort: '' | 'web' }
const VARIANTS: Variant[] = [{ cli: 'built', ort: '' }, { cli: 'built', ort: 'web' }, { cli: 'tsx', ort: '' }];

/** One fresh `rignet rig` process: its wall clock and the total it reported. */
function timedRig(input: string, dir: string, variant: Variant): { wallS: number; totalS: number; joints: number; runtime: string } {
  const summary = join(dir, 'summary.json');
  const env = { ...process.env, RIGNET_CLI: variant.cli === 'tsx' ? '' : 'built', RIGNET_ORT: variant.ort };
  const started = performance.now();
  const run = spawnSync(process.execPath, [BIN, 'rig', input, '-o', join(dir, 'out.glb'), '--json', summary], { env, encoding: 'utf8' });
  const wallS = (performance.now() - started) / 1000;
  if (run.status !== 0) throw new Error(`bench cli: rignet rig ${input} exited ${run.status}: ${run.stderr.trim()}`);
  const s = JSON.parse(readFileSync(summary, 'utf8')) as { seconds: { total: number }; joints: number; runtime: string };
  return { wallS, totalS: s.seconds.total, joints: s.joints, runtime: s.runtime };
}

export async function benchCliWallClock(runs: number): Promise<CliWallClockBench> {
  const dir = mkdtempSync(join(tmpdir(), 'rignet-bench-cli-'));
  try {
    process.stderr.write('bench: building the package (scripts/build-lib)...\n');
    execFileSync('bash', [join(REPO, 'scripts/build-lib')], { stdio: ['ignore', 'ignore', 'inherit'] });
    const core = await loadCore();
    const sample = (await openModel([{ name: 'humanoid.glb', data: readFileSync(SAMPLE_PATH).buffer as ArrayBuffer }])).mesh;
    const inputs = SIZES.map((target) => {
      const mesh = meshOfSize(core, sample, target);
      const file = join(dir, `mesh-${target}.glb`);
      writeFileSync(file, meshGlb(mesh));
      return { name: `${(mesh.positions.length / 3).toLocaleString('en')}-vertex mesh from the sample`, vertices: mesh.positions.length / 3, file };
    });
    inputs.splice(1, 0, { name: 'the built-in sample', vertices: sample.positions.length / 3, file: SAMPLE_PATH });
    const loadAverage = loadavg();
    const cases: CliWallClockCase[] = [];
    for (const input of inputs) {
      for (const variant of VARIANTS) {
        process.stderr.write(`bench: ${input.name}, CLI ${variant.cli}${variant.ort ? `, RIGNET_ORT=${variant.ort}` : ''}, ${runs} runs...\n`);
        const timed = Array.from({ length: runs }, () => timedRig(input.file, dir, variant));
        cases.push({
          input: input.name, vertices: input.vertices, cli: variant.cli, runtime: timed[0]!.runtime, joints: timed[0]!.joints,
          wallS: median(timed.map((t) => t.wallS)), totalS: median(timed.map((t) => t.totalS)), runs,
        });
      }
    }
    return { cases, loadAverage, node: process.version };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** `rignet bench cli`: the section alone; with `md`, put in place of that file's own. */
export async function runCliWallClockBench(runs: number, md?: string): Promise<number> {
  const info = runInfo();
  const section = formatCliWallClockSection(await benchCliWallClock(runs), runInfoLines(info));
  if (md === undefined) process.stdout.write(section.join('\n') + '\n');
  else await writeOutput(md, spliceSection(existsSync(md) ? readFileSync(md, 'utf8') : '# Benchmarks\n', CLI_WALL_CLOCK_HEADING, section));
  return 0;
}
