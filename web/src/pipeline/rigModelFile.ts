/**
 * The whole pipeline in one call: a model file's bytes -> parse and merge (openModel) -> rig (the
 * caller's Rigger: in this thread, in a worker, on the file's own skeleton) -> the rigged
 * three.js object -> the file to hand out, by default the rigged GLB. The CLI runs it as it is;
 * the page and <rignet-viewer> run its stages one at a time, showing each result as it comes.
 */
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult } from '../base/types.ts';
import { exportGlb, type ExportGlbOptions } from '../export/exportGlb.ts';
import type { ModelFile } from '../load/loadModel.ts';
import type { ProgressCallback } from '../rig/rig.ts';
import { openModel, type ModelParser, type OpenedModel } from './openModel.ts';
import { riggedObject } from './riggedObject.ts';
import type { Rigger } from './rigger.ts';

/** A rigged object and the file written from it, with what the writing dropped or changed. */
export interface WrittenRig {
  rigged: RiggedObject;
  bytes: ArrayBuffer;
  warnings: string[];
}

/** The last stage: the opened model and its rig -> the file (a plain GLB, an avatar profile, ...). */
export type RigWriter = (opened: OpenedModel, result: RigResult) => Promise<WrittenRig>;

/** The rigged GLB of the model as it is (units, pose and materials of the file). */
export function glbWriter(options: Omit<ExportGlbOptions, 'warnings'> = {}): RigWriter {
  return async (opened, result) => {
    const rigged = riggedObject(opened, result);
    const warnings = [...rigged.warnings];
    const bytes = await exportGlb(rigged.group, { ...options, warnings });
    return { rigged, bytes, warnings };
  };
}

export interface RigFileOptions {
  /** How the files are read (default parseModel). */
  parse?: ModelParser;
  onProgress?: ProgressCallback;
  /** What is written (default glbWriter()). */
  write?: RigWriter;
}

export interface RiggedFile extends OpenedModel {
  result: RigResult;
  rigged: RiggedObject;
  /** The written file. */
  bytes: ArrayBuffer;
  /** The rig's warnings, then the writer's. */
  warnings: string[];
}

export async function rigModelFile(files: ModelFile[], rigger: Rigger, options: RigFileOptions = {}): Promise<RiggedFile> {
  const opened = await openModel(files, options.parse);
  const result = await rigger(opened, options.onProgress);
  const written = await (options.write ?? glbWriter())(opened, result);
  return { ...opened, result, rigged: written.rigged, bytes: written.bytes, warnings: [...result.warnings, ...written.warnings] };
}
