/**
 * `rignet rig` and `rignet skin`: model in, rigged GLB out, on the same library as the app.
 * rig: any rig already in the input is ignored; the whole pipeline runs.
 * skin: the input's own skeleton is kept and only the weights are predicted.
 */
import { fileURLToPath } from 'node:url';
import { RigError } from '../core/rigError.ts';
import { buildSkinnedObject } from '../export/buildSkinnedObject.ts';
import { exportGlb } from '../export/exportGlb.ts';
import { formatIssues, validateGlb } from '../export/validateGlb.ts';
import { extractMesh } from '../load/extractMesh.ts';
import { readSkeleton } from '../load/readSkeleton.ts';
import { rig, skin, type RigOptions } from '../rig/rig.ts';
import type { RigResult, TriangleMesh } from '../rig/types.ts';
import { numberOption, UsageError, type ParsedCommand } from './cliArgs.ts';
import { readModel, writeOutput } from './modelFiles.ts';
import { nodeEnvironment } from './nodeEnvironment.ts';

export const SAMPLE_PATH = fileURLToPath(new URL('../../public/samples/humanoid.glb', import.meta.url));

function outPath(command: string, args: ParsedCommand): string {
  const out = args.values.out;
  if (typeof out !== 'string' || out === '') throw new UsageError(`${command}: --out FILE is required`);
  if (!/\.(glb|vrm)$/i.test(out)) throw new UsageError(`${command}: --out must end in .glb`);
  return out;
}

function rigOptions(args: ParsedCommand): RigOptions {
  const v = args.values;
  return {
    bandwidth: v.bandwidth === undefined ? undefined : numberOption('rig', 'bandwidth', v.bandwidth, 0.04, 0, 1),
    threshold: numberOption('rig', 'threshold', v.threshold, 1e-5, 0, 1),
    symmetry: !v['no-symmetry'],
  };
}

function triangleMesh(e: ReturnType<typeof extractMesh>): TriangleMesh {
  return { positions: e.positions, faces: Int32Array.from(e.indices) };
}

async function writeRig(out: string, args: ParsedCommand, source: import('three').Object3D,
  extracted: ReturnType<typeof extractMesh>, result: RigResult, started: number, inputName: string): Promise<number> {
  const built = buildSkinnedObject(source, result, { extracted });
  const warnings = [...result.warnings, ...built.warnings];
  const glb = await exportGlb(built.group, { influences: 4, warnings });
  const validation = await validateGlb(glb);
  if (validation.errors > 0) {
    throw new RigError('validate', 'INVALID_GLB', `the exported GLB fails the glTF validator: ${formatIssues(validation.messages.filter((i) => i.severity === 'error')).split('\n')[0]}`);
  }
  await writeOutput(out, glb);
  for (const w of warnings) process.stderr.write(`warning: ${w}\n`);
  const summary = {
    input: inputName,
    output: out,
    vertices: result.mesh.positions.length / 3,
    faces: result.mesh.faces.length / 3,
    joints: result.skeleton.parents.length,
    seconds: { ...result.seconds, total: (performance.now() - started) / 1000 },
    warnings,
  };
  if (typeof args.values.json === 'string') await writeOutput(args.values.json, JSON.stringify(summary, null, 2) + '\n');
  process.stdout.write(`${out}: ${summary.joints} joints, ${summary.vertices} vertices, ${summary.seconds.total.toFixed(2)} s\n`);
  return 0;
}

export async function runRig(args: ParsedCommand): Promise<number> {
  const started = performance.now();
  const out = outPath('rig', args);
  const inputs = args.positionals.length ? args.positionals : [SAMPLE_PATH];
  const options = rigOptions(args);
  const model = await readModel(inputs);
  const extracted = extractMesh(model.object, { weld: 'all' });
  const env = await nodeEnvironment();
  const result = await rig(env, triangleMesh(extracted), options);
  return writeRig(out, args, model.object, extracted, result, started, model.fileName);
}

export async function runSkin(args: ParsedCommand): Promise<number> {
  const started = performance.now();
  const out = outPath('skin', args);
  if (args.positionals.length === 0) throw new UsageError('skin: give a rigged model (GLB/glTF or FBX with a skeleton)');
  const model = await readModel(args.positionals);
  const extracted = extractMesh(model.object, { weld: 'all' });
  let reading;
  try {
    reading = readSkeleton(model.object, { extracted });
  } catch (e) {
    throw new RigError('load', 'NO_SKELETON', `${model.fileName}: no skeleton to keep (${(e as Error).message}); use rignet rig instead`);
  }
  const env = await nodeEnvironment();
  const result = await skin(env, triangleMesh(extracted), reading.skeleton);
  result.warnings.unshift(...reading.warnings);
  return writeRig(out, args, model.object, extracted, result, started, model.fileName);
}
