/**
 * The `rignet` subcommands: what each takes and does. Each `run` gets its parsed arguments and
 * returns the exit code (0 ok, 1 failure, 2 bad usage via UsageError).
 */
import { SKIN_METHODS } from '../rig/boneHeatSkinning.ts';
import { DEFAULT_BANDWIDTH, DEFAULT_THRESHOLD } from '../rig/clusteringDefaults.ts';
import { UP_AXES } from '../rig/orientation.ts';
import { BATCH_DETAILS, BATCH_OPTIONS, isBatchRig, runBatchRig } from './batchCommand.ts';
import { BENCH_DETAILS, BENCH_OPTIONS, runBench } from './benchCommand.ts';
import type { OptionSpec, ParsedCommand } from './cliArgs.ts';
import { EVAL_DETAILS, EVAL_OPTIONS, runEval } from './evalCommand.ts';
import { runRig, runSkin } from './rigCommand.ts';

export interface Command {
  name: string;
  summary: string;
  /** Synopsis after "rignet <name>". */
  usage: string;
  /** Option lines for --help, "  --out FILE   where to write". */
  details: string[];
  options: OptionSpec;
  run(args: ParsedCommand): Promise<number>;
}

const common: OptionSpec = { help: { type: 'boolean', short: 'h' } };

/** Export profiles for avatar tools (rig and skin). */
const PROFILE_OPTIONS: OptionSpec = {
  profile: { type: 'string' },
  'vrm-name': { type: 'string' },
  'vrm-author': { type: 'string' },
  'vrm-license-url': { type: 'string' },
  height: { type: 'string' },
  tpose: { type: 'boolean' },
  'keep-pose': { type: 'boolean' },
  biped: { type: 'boolean' },
  clip: { type: 'string' },
};

const PROFILE_DETAILS = [
  '  --profile P           glb (default) | avatar (metres, Y up, facing +Z, named joints)',
  '                        | mixamo (mixamorig: joint names) | vrm (VRM 1.0; write OUT.vrm)',
  '  --vrm-name N, --vrm-author A, --vrm-license-url U   VRM meta (U goes in otherLicenseUrl)',
  '  --height M            height in metres (humanoids: 1.7)',
  '  --tpose | --keep-pose straighten the arms to a T-pose (vrm: on unless --keep-pose)',
  '  --biped               the character is a biped: fit the standard humanoid body (the 22 Mixamo body joints)',
  '                        to the mesh and skin it, even where the skeleton is not read as a humanoid',
  '  --clip C              bake a clip in: idle | walk | swing | a BVH/GLB/VRMA/FBX file',
];

const SKIN_DETAIL = `  --skin METHOD         the weights: ${SKIN_METHODS.join(' | ')} (bone heat, as Blender's automatic weights; default network)`;

export const COMMANDS: Command[] = [
  {
    name: 'rig',
    summary: 'predict joints, bones and skinning weights for a model; write a rigged GLB',
    usage: '[MODEL [MODEL_RESOURCES...]] --out OUT.glb   (no MODEL: the built-in sample)\n'
      + '       rignet rig DIR|MODEL... --out OUT_DIR [--jobs N] [--shard I/N] [--force]   (many files)',
    details: [
      '  -o, --out FILE        the rigged GLB to write',
      `  --bandwidth H         mean-shift bandwidth (level of detail; default ${DEFAULT_BANDWIDTH ?? 'the learnt one'}, chosen on val)`,
      `  --threshold T         joint density threshold, for 1,000 clustered points (default ${DEFAULT_THRESHOLD}, chosen on val)`,
      '  --no-symmetry         do not mirror joints and bones across x = 0',
      `  --up AXIS             which axis of the model is up: ${UP_AXES.join(' ')} (default +y)`,
      '  --json FILE           write a summary: vertex and joint counts, seconds per stage',
      SKIN_DETAIL,
      ...PROFILE_DETAILS,
      ...BATCH_DETAILS,
    ],
    options: {
      ...common,
      out: { type: 'string', short: 'o' },
      skin: { type: 'string' },
      bandwidth: { type: 'string' },
      threshold: { type: 'string' },
      'no-symmetry': { type: 'boolean' },
      up: { type: 'string' },
      json: { type: 'string' },
      ...PROFILE_OPTIONS,
      ...BATCH_OPTIONS,
    },
    run: (args) => (isBatchRig(args) ? runBatchRig(args) : runRig(args)),
  },
  {
    name: 'skin',
    summary: 'predict skinning weights for a model that already has a skeleton',
    usage: 'RIGGED_MODEL --out OUT.glb',
    details: ['  -o, --out FILE        the skinned GLB to write', '  --json FILE           write a summary', SKIN_DETAIL, ...PROFILE_DETAILS],
    options: { ...common, out: { type: 'string', short: 'o' }, json: { type: 'string' }, skin: { type: 'string' }, ...PROFILE_OPTIONS },
    run: runSkin,
  },
  {
    name: 'eval',
    summary: "score predicted rigs against reference rigs (the paper's Tables 1 and 2)",
    usage: '--data DIR [--list ids.txt] [--limit N] [--out report.json] [--md report.md] [--name NAME]',
    details: EVAL_DETAILS,
    options: { ...common, ...EVAL_OPTIONS },
    run: runEval,
  },
  {
    name: 'bench',
    summary: 'time each pipeline stage and core step on 1K-100K-vertex inputs (Node, headless Chromium)',
    usage: '[core | memory | first-rig | browser | cli] [--browser] [--json FILE] [--md FILE] [--runs N]',
    details: BENCH_DETAILS,
    options: { ...common, ...BENCH_OPTIONS },
    run: runBench,
  },
];
