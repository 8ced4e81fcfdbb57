/**
 * parseModel: dropped or fetched files -> a three.js object ready to show, or a LoadError.
 *
 * Pure: the files come in as bytes (no fetching, no DOM), so the same code runs in the page, in
 * the Node CLI (after installNodePolyfills()) and in tests. The model file is picked from the drop
 * by extension (checked against its first bytes); the other files serve as its resources.
 * Materials and textures are kept; geometry-only formats get a default material. A model with no
 * triangles is an error: there is nothing to rig.
 */
import type { Object3D } from 'three';
import { checkGeometry } from './checkGeometry.ts';
import { DroppedResources, MISSING_URL } from './droppedResources.ts';
import { LoadError, loaderMessage } from './loadError.ts';
import { baseName, detectFormat, pickModelFile, type ModelFormat } from './modelFormat.ts';
import { modelStats, type ModelStats } from './modelStats.ts';
import { parseFbx } from './parseFbx.ts';
import { parseGltf } from './parseGltf.ts';
import { parseObj } from './parseObj.ts';
import { parsePly, parseStl } from './parseStlPly.ts';
import { dropUnloadedTextures } from './unloadedTextures.ts';

export { LoadError } from './loadError.ts';
export type { ModelFormat } from './modelFormat.ts';

/** Larger model files are refused: parsing would need several times their size in memory. */
export const MAX_MODEL_BYTES = 1 << 30;

/** How long to wait for textures a loader fetches after parse() has returned. */
const RESOURCE_TIMEOUT_MS = 20_000;

export interface ModelFile {
  /** File name, as dropped; folders are ignored when matching resources. */
  name: string;
  data: ArrayBuffer;
}

export interface LoadedModel {
  object: Object3D;
  format: ModelFormat;
  /** Name of the model file among the inputs (the others were its resources). */
  fileName: string;
  /** Problems that did not stop the load, each "file: what", e.g. a texture not dropped. */
  warnings: string[];
  stats: ModelStats;
}

export async function parseModel(files: ModelFile[]): Promise<LoadedModel> {
  const file = pickModelFile(files);
  const name = baseName(file.name);
  if (file.data.byteLength > MAX_MODEL_BYTES) throw tooLarge(name, file.data.byteLength);
  const { format, warning } = detectFormat(file);
  const warnings: string[] = warning ? [warning] : [];
  const resources = new DroppedResources(files);

  try {
    const object = await parseFormat(format, name, file.data, resources, warnings);
    // Loaders that fetch textures asynchronously (FBX, MTL) have started them by now.
    if (!(await resources.whenIdle(RESOURCE_TIMEOUT_MS))) warnings.push(`${name}: some textures did not finish loading`);
    else dropUnloadedTextures(object, MISSING_URL);
    for (const missing of resources.missing) {
      const note = `${name}: ${missing} not found; drop it together with the model`;
      if (!warnings.some((w) => w.includes(missing))) warnings.push(note);
    }
    const stats = modelStats(object);
    if (stats.triangles === 0) throw new LoadError(name, 'no faces found');
    checkGeometry(name, object);
    object.name ||= name;
    return { object, format, fileName: name, warnings, stats };
  } catch (error) {
    if (error instanceof LoadError) throw error;
    throw new LoadError(name, `could not be read as ${format.toUpperCase()} (${loaderMessage(error)})`, { cause: error });
  } finally {
    resources.dispose();
  }
}

function parseFormat(
  format: ModelFormat,
  name: string,
  data: ArrayBuffer,
  resources: DroppedResources,
  warnings: string[],
): Promise<Object3D> | Object3D {
  switch (format) {
    case 'glb':
      return parseGltf(name, data, true, resources, warnings);
    case 'gltf':
      return parseGltf(name, data, false, resources, warnings);
    case 'obj':
      return parseObj(name, data, resources, warnings);
    case 'fbx':
      return parseFbx(name, data, resources);
    case 'stl':
      return parseStl(name, data);
    case 'ply':
      return parsePly(name, data);
  }
}

export function tooLarge(name: string, bytes: number): LoadError {
  return new LoadError(name, `the file is ${(bytes / 2 ** 20).toFixed(0)} MiB; at most ${MAX_MODEL_BYTES / 2 ** 20} MiB are accepted`);
}
