/**
 * Files in and out for the CLI: read a model (with its side files: .bin, textures) from disk into
 * the loaders' pure parse, and write results. Only here does the CLI touch the file system.
 */
import { readFile, stat, writeFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { parseModel, type LoadedModel } from '../load/loadModel.ts';
import { LoadError } from '../load/loadError.ts';
import { UsageError } from './cliArgs.ts';

/** Larger inputs are refused before reading: parsing alone would exhaust memory. */
const MAX_FILE_BYTES = 1 << 30;

export async function readModel(paths: string[]): Promise<LoadedModel> {
  const files = [];
  for (const path of paths) {
    const info = await stat(path).catch(() => undefined);
    if (!info) throw new UsageError(`${path}: no such file`);
    if (!info.isFile()) throw new UsageError(`${path}: not a file`);
    if (info.size > MAX_FILE_BYTES) throw new LoadError(basename(path), `the file is ${(info.size / 2 ** 20).toFixed(0)} MiB; at most 1024 MiB are accepted`);
    const data = await readFile(path);
    files.push({ name: basename(path), data: data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) as ArrayBuffer });
  }
  return parseModel(files);
}

export async function writeOutput(path: string, data: ArrayBuffer | string): Promise<void> {
  await writeFile(path, typeof data === 'string' ? data : new Uint8Array(data));
}
