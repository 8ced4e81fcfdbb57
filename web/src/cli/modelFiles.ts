/**
 * Files in and out for the CLI: read a model (with its side files: .bin, textures) from disk into
 * the loaders' pure parse, and write results. Only here does the CLI touch the file system.
 */
import { readFile, stat, writeFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { MAX_MODEL_BYTES, parseModel, tooLarge, type LoadedModel, type ModelFile } from '../load/loadModel.ts';
import { openModel, type OpenedModel } from '../pipeline/openModel.ts';
import { UsageError } from './cliArgs.ts';

/** The files at `paths` (a model and its side files) as bytes, refused before reading when too large. */
export async function readModelFiles(paths: string[]): Promise<ModelFile[]> {
  const files: ModelFile[] = [];
  for (const path of paths) {
    const info = await stat(path).catch(() => undefined);
    if (!info) throw new UsageError(`${path}: no such file`);
    if (!info.isFile()) throw new UsageError(`${path}: not a file`);
    // Refused before reading (parseModel checks the same limit for the app's drops).
    if (info.size > MAX_MODEL_BYTES) throw tooLarge(basename(path), info.size);
    const data = await readFile(path);
    files.push({ name: basename(path), data: data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) as ArrayBuffer });
  }
  return files;
}

/** parseModel with three's console notes kept as the model's warnings (withLoaderLogs). */
export async function parseQuietly(files: ModelFile[]): Promise<LoadedModel> {
  const { value: model, logs } = await withLoaderLogs(() => parseModel(files));
  model.warnings.push(...logs);
  return model;
}

/** The model at `paths` opened as the pipeline opens it (openModel), read the CLI's way. */
export async function openModelFiles(paths: string[]): Promise<OpenedModel> {
  return openModel(await readModelFiles(paths), parseQuietly);
}

/**
 * three's loaders write to the console as they go (PLYLoader dumps the whole geometry when a
 * position is NaN; OBJLoader names each line it skips). The CLI owes its caller exactly one
 * "error: ..." line for a refused file, so while parsing, their messages are held: kept as the
 * model's warnings (first line only) when it loads, dropped when it does not (the error says why).
 */
async function withLoaderLogs<T>(run: () => Promise<T>): Promise<{ value: T; logs: string[] }> {
  const logs: string[] = [];
  const saved = { log: console.log, warn: console.warn, error: console.error };
  const hold = (first: unknown) => { logs.push(String(first).split('\n')[0]!); };
  Object.assign(console, { log: hold, warn: hold, error: hold });
  try {
    return { value: await run(), logs };
  } finally {
    Object.assign(console, saved);
  }
}

export async function writeOutput(path: string, data: ArrayBuffer | string): Promise<void> {
  await writeFile(path, typeof data === 'string' ? data : new Uint8Array(data));
}
