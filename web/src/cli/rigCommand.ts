/**
 * `rignet rig` and `rignet skin`: model in, rigged GLB out, on the same library as the app.
 * rig: any rig already in the input is ignored; the whole pipeline runs.
 * skin: the input's own skeleton is kept and only the weights are predicted.
 * --profile avatar | mixamo | vrm writes the avatar-tool file instead (avatar/avatarExport.ts).
 * Many files or a directory at once: batchCommand.ts (each file through rigToFile, in workers).
 */
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { fileURLToPath } from 'node:url';
import { AVATAR_PROFILES, exportAvatar, type AvatarExport, type AvatarExportRequest, type AvatarProfile } from '../avatar/avatarExport.ts';
import { exportBipedAvatar } from '../avatar/fittedAvatar.ts';
import { motionFromFile } from '../avatar/modelClip.ts';
import { BUILT_IN_CLIPS, type BuiltInClip } from '../avatar/proceduralClips.ts';
import { RigError } from '../base/rigError.ts';
import type { RigResult } from '../base/types.ts';
import { formatIssues, validateGlb } from '../export/validateGlb.ts';
import type { ModelFile } from '../load/loadModel.ts';
import { readSkeleton } from '../load/readSkeleton.ts';
import { networkRigger, type Rigger } from '../pipeline/rigger.ts';
import { glbWriter, rigModelFile, type RigWriter } from '../pipeline/rigModelFile.ts';
import { UP_AXES, type UpAxis } from '../rig/orientation.ts';
import { SKIN_METHODS, type SkinMethod } from '../rig/boneHeatSkinning.ts';
import { skin, type RigOptions } from '../rig/rig.ts';
import { numberOption, UsageError, type ParsedCommand } from './cliArgs.ts';
import { parseQuietly, readModelFiles, writeOutput } from './modelFiles.ts';
import { nodeEnvironment, nodeRuntime, type NodeRuntime } from '../pipeline/nodeEnvironment.ts';

export const SAMPLE_PATH = fileURLToPath(new URL('../../public/samples/humanoid.glb', import.meta.url));

function outPath(command: string, args: ParsedCommand): string {
  const out = args.values.out;
  if (typeof out !== 'string' || out === '') throw new UsageError(`${command}: --out FILE is required`);
  if (!/\.(glb|vrm)$/i.test(out)) throw new UsageError(`${command}: --out must end in .glb`);
  if (/\.vrm$/i.test(out) && args.values.profile !== 'vrm') throw new UsageError(`${command}: a .vrm output needs --profile vrm`);
  return out;
}

/** --profile and its options; null for the plain GLB. */
export async function avatarRequest(command: string, args: ParsedCommand): Promise<AvatarExportRequest | null> {
  const v = args.values;
  const profile = v.profile;
  if (profile === undefined || profile === 'glb') {
    const stray = ['vrm-name', 'vrm-author', 'vrm-license-url', 'height', 'tpose', 'keep-pose', 'clip', 'biped'].find((o) => v[o] !== undefined);
    if (stray) throw new UsageError(`${command}: --${stray} needs --profile avatar, mixamo or vrm`);
    return null;
  }
  if (!AVATAR_PROFILES.includes(profile as AvatarProfile)) throw new UsageError(`${command}: --profile must be glb, ${AVATAR_PROFILES.join(', ')}, not "${String(profile)}"`);
  if (v.tpose && v['keep-pose']) throw new UsageError(`${command}: --tpose and --keep-pose contradict each other`);
  const request: AvatarExportRequest = {
    profile: profile as AvatarProfile,
    tPose: v.tpose ? true : v['keep-pose'] ? false : undefined,
    biped: v.biped === true ? true : undefined,
    height: v.height === undefined ? undefined : numberOption(command, 'height', v.height, 1.7, 0.01, 1000),
  };
  // The fit reads a body standing on the ground: along +y, the frame it works in.
  if (request.biped && v.up !== undefined && v.up !== '+y') throw new UsageError(`${command}: --biped needs the model upright along +y (the humanoid fit reads a standing body); --up is ${String(v.up)}`);
  if (request.profile === 'vrm') {
    const name = typeof v['vrm-name'] === 'string' ? v['vrm-name'] : '';
    const author = typeof v['vrm-author'] === 'string' ? v['vrm-author'] : '';
    request.meta = {
      name: name || basename(args.positionals[0] ?? 'humanoid').replace(/\.[^.]+$/, ''),
      authors: [author || 'unknown'],
      licenseUrl: typeof v['vrm-license-url'] === 'string' ? v['vrm-license-url'] : undefined,
    };
  } else if (v['vrm-name'] !== undefined || v['vrm-author'] !== undefined || v['vrm-license-url'] !== undefined) {
    throw new UsageError(`${command}: --vrm-name, --vrm-author and --vrm-license-url need --profile vrm`);
  }
  const clip = v.clip;
  if (typeof clip === 'string') {
    if (clip in BUILT_IN_CLIPS) request.clip = clip as BuiltInClip;
    else {
      const data = await readFile(clip).catch(() => {
        throw new UsageError(`${command}: --clip must be ${Object.keys(BUILT_IN_CLIPS).join(', ')} or a clip file; ${clip}: no such file`);
      });
      request.clip = await motionFromFile({ name: basename(clip), data: data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) as ArrayBuffer });
    }
  }
  return request;
}

export function rigOptions(args: ParsedCommand): RigOptions {
  const v = args.values;
  return {
    // Unset options stay undefined, so the library's defaults (clusteringDefaults.ts) apply.
    bandwidth: v.bandwidth === undefined ? undefined : numberOption('rig', 'bandwidth', v.bandwidth, 0, 0, 1),
    threshold: v.threshold === undefined ? undefined : numberOption('rig', 'threshold', v.threshold, 0, 0, 1),
    symmetry: !v['no-symmetry'],
    up: upOption(v.up),
    weights: skinOption('rig', v.skin),
  };
}

function skinOption(command: string, skin: unknown): SkinMethod | undefined {
  if (skin === undefined) return undefined;
  if (!(SKIN_METHODS as readonly unknown[]).includes(skin)) throw new UsageError(`${command}: --skin must be one of ${SKIN_METHODS.join(', ')}, got ${String(skin)}`);
  return skin as SkinMethod;
}

function upOption(up: unknown): UpAxis | undefined {
  if (up === undefined) return undefined;
  if (!(UP_AXES as readonly unknown[]).includes(up)) throw new UsageError(`rig: --up must be one of ${UP_AXES.join(', ')}, got ${String(up)}`);
  return up as UpAxis;
}

/** What `rignet rig --json` writes for one model (and what a batch line is made from). */
export interface RigSummary {
  input: string;
  output: string;
  vertices: number;
  faces: number;
  joints: number;
  profile?: AvatarProfile;
  humanoid?: boolean;
  labels?: number;
  seconds: RigResult['seconds'] & { total: number };
  /** The onnxruntime the networks ran on (pipeline/nodeEnvironment.ts). */
  runtime: NodeRuntime;
  warnings: string[];
  problems: (RigResult['findings'][number] & { jointNames: string[] })[];
}

/**
 * Rigs the model's files (plain GLB or an avatar profile), checks the GLB, writes it to `out`
 * with `write` and returns the summary. Prints nothing: the single-file and the batch form each
 * report it their own way.
 */
export async function rigToFile(out: string, files: ModelFile[], rigger: Rigger, started: number,
  avatar: AvatarExportRequest | null, write: (path: string, data: ArrayBuffer) => Promise<void> = writeOutput): Promise<RigSummary> {
  let made: AvatarExport | undefined;
  const writer: RigWriter = avatar
    ? async (opened, result) => {
      made = avatar.biped
        ? await exportBipedAvatar(await nodeEnvironment(), opened.model.object, result, opened.mesh, avatar)
        : await exportAvatar(opened.model.object, result, opened.mesh, avatar);
      return { rigged: made.rigged, bytes: made.bytes, warnings: made.notes };
    }
    : glbWriter({ influences: 4 });
  const rigged = await rigModelFile(files, rigger, { parse: parseQuietly, write: writer });
  const { result, warnings } = rigged;
  if (!made) {
    const validation = await validateGlb(rigged.bytes);
    if (validation.errors > 0) {
      throw new RigError('validate', 'INVALID_GLB', `the exported GLB fails the glTF validator: ${formatIssues(validation.messages.filter((i) => i.severity === 'error')).split('\n')[0]}`);
    }
  }
  await write(out, rigged.bytes);
  const profile = made ? { profile: avatar!.profile, humanoid: made.avatar.humanoid, labels: made.avatar.labels.filter(Boolean).length } : {};
  return {
    input: rigged.model.fileName,
    output: out,
    vertices: result.mesh.positions.length / 3,
    faces: result.mesh.faces.length / 3,
    joints: made ? made.avatar.result.skeleton.parents.length : result.skeleton.parents.length,
    ...profile,
    seconds: { ...result.seconds, total: (performance.now() - started) / 1000 },
    runtime: (await nodeRuntime()).name,
    warnings,
    // Of the rig's own skeleton (an avatar export re-fits it; its findings are still the cause).
    problems: result.findings.map((f) => ({ ...f, jointNames: f.joints.map((j) => result.skeleton.names[j]) })),
  };
}

/** Rigs the model at `inputs` (a model and its side files), writes it and prints the summary. */
async function writeRig(out: string, args: ParsedCommand, inputs: string[], rigger: Rigger, started: number,
  avatar: AvatarExportRequest | null): Promise<number> {
  const summary = await rigToFile(out, await readModelFiles(inputs), rigger, started, avatar);
  for (const w of summary.warnings) process.stderr.write(`warning: ${w}\n`);
  for (const p of summary.problems) process.stderr.write(`problem: ${p.message}\n`);
  if (typeof args.values.json === 'string') await writeOutput(args.values.json, JSON.stringify(summary, null, 2) + '\n');
  process.stdout.write(`${out}: ${summary.joints} joints, ${summary.vertices} vertices, ${summary.seconds.total.toFixed(2)} s\n`);
  return 0;
}

export async function runRig(args: ParsedCommand): Promise<number> {
  const started = performance.now();
  const out = outPath('rig', args);
  const avatar = await avatarRequest('rig', args);
  const inputs = args.positionals.length ? args.positionals : [SAMPLE_PATH];
  return writeRig(out, args, inputs, networkRigger(nodeEnvironment, rigOptions(args)), started, avatar);
}

/** skin() on the file's own skeleton; the load warnings, then the reading's repairs, lead the warnings (as rig's). */
const fileSkeletonSkinner = (method: SkinMethod | undefined): Rigger => async (opened, onProgress) => {
  let reading;
  try {
    reading = readSkeleton(opened.model.object, { extracted: opened.mesh });
  } catch (e) {
    throw new RigError('load', 'NO_SKELETON', `${opened.model.fileName}: no skeleton to keep (${(e as Error).message}); use rignet rig instead`);
  }
  const result = await skin(await nodeEnvironment(), opened.mesh, reading.skeleton, onProgress, '+y', method);
  result.warnings.unshift(...opened.model.warnings, ...reading.warnings);
  return result;
};

export async function runSkin(args: ParsedCommand): Promise<number> {
  const started = performance.now();
  const out = outPath('skin', args);
  const avatar = await avatarRequest('skin', args);
  if (args.positionals.length === 0) throw new UsageError('skin: give a rigged model (GLB/glTF or FBX with a skeleton)');
  return writeRig(out, args, args.positionals, fileSkeletonSkinner(skinOption('skin', args.values.skin)), started, avatar);
}
