/**
 * Which files a batch rigs (`rignet rig DIR... FILE... -o OUT`), where each one's rigged file goes,
 * and which files beside it may be its side files.
 *
 * - A directory is walked (sorted; names starting with "." and the output directory skipped;
 *   symbolic links to files followed, to directories not). Its models are the files with a model
 *   extension the loader knows (modelFormat.ts: .glb .gltf .obj .fbx .stl .ply); the .bin, .mtl
 *   and image files are side files, never models.
 * - A model's side-file candidates are the side files of its folder and of the folders below it
 *   that hold no model of their own (a glTF's textures/ folder); the worker passes on only those
 *   the model (or its .mtl) names (sideFiles.ts), as `rignet rig model.gltf model.bin` would.
 * - A file given by name is a model unless it has a side-file extension; side files given by name
 *   are candidates for every model given by name (besides those of its own folder).
 * - The output is OUT/<path below the directory given>.glb (.vrm for --profile vrm): a.obj ->
 *   OUT/a.glb, chars/b.fbx -> OUT/chars/b.glb; two models that would share one (a.obj and a.fbx)
 *   keep their extension (OUT/a.obj.glb, OUT/a.fbx.glb).
 * - The list is sorted by path, so every pod of an Indexed Job sees the same list; --shard I/N
 *   takes every N-th file of it from the I-th (shardOf).
 */
import { readdir, realpath, stat } from 'node:fs/promises';
import { basename, dirname, join, relative, resolve } from 'node:path';
import { ACCEPTED_EXTENSIONS, extensionOf, formatFromExtension } from '../load/modelFormat.ts';
import { UsageError } from './cliArgs.ts';
import type { BatchFile } from './batchLine.ts';

export interface BatchInput extends BatchFile {
  /** Files that may be its side files (the worker keeps those the model names). */
  sideFiles: string[];
}

const SIDE_EXTENSIONS = new Set(ACCEPTED_EXTENSIONS.map((e) => e.slice(1)).filter((e) => formatFromExtension(`x.${e}`) === undefined));

export const isSideFile = (name: string): boolean => SIDE_EXTENSIONS.has(extensionOf(name));
const isModel = (name: string): boolean => formatFromExtension(name) !== undefined;

interface Found {
  file: string;
  /** Path below the directory given (the file name for a file given). */
  rel: string;
  sideFiles: string[];
}

/** Every model under `root` with its side-file candidates; `skip` (resolved) is not entered. */
async function walk(root: string, skip: string): Promise<Found[]> {
  const found: Found[] = [];
  // Returns the side files that belong to the folder above (none once this folder has a model).
  const visit = async (dir: string): Promise<string[]> => {
    const entries = (await readdir(dir, { withFileTypes: true })).filter((e) => !e.name.startsWith('.'));
    entries.sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
    const models: string[] = [], sides: string[] = [], below: string[] = [];
    for (const e of entries) {
      const path = join(dir, e.name);
      const isFile = e.isFile() || (e.isSymbolicLink() && (await stat(path).catch(() => undefined))?.isFile());
      if (e.isDirectory()) {
        if (resolve(path) !== skip) below.push(path);
      } else if (isFile) {
        if (isModel(e.name)) models.push(path);
        else if (isSideFile(e.name)) sides.push(path);
      }
    }
    for (const d of below) sides.push(...(await visit(d)));
    if (models.length === 0) return sides;
    for (const m of models) found.push({ file: m, rel: relative(root, m), sideFiles: sides });
    return [];
  };
  await visit(root);
  return found;
}

/** The side files directly in `dir`. */
async function sideFilesIn(dir: string): Promise<string[]> {
  const entries = await readdir(dir, { withFileTypes: true }).catch(() => []);
  return entries.filter((e) => e.isFile() && isSideFile(e.name)).map((e) => join(dir, e.name)).sort();
}

/** The models of `paths` (directories and files), each with its output under `outDir` and its candidates. */
export async function listBatchInputs(paths: readonly string[], outDir: string, extension: '.glb' | '.vrm'): Promise<BatchInput[]> {
  const out = resolve(outDir);
  const found: Found[] = [];
  const namedModels: string[] = [], namedSides: string[] = [];
  for (const path of paths) {
    const info = await stat(path).catch(() => undefined);
    if (!info) throw new UsageError(`rig: ${path}: no such file or directory`);
    if (info.isDirectory()) {
      if (resolve(path) === out) throw new UsageError(`rig: --out ${outDir} is the input directory ${path}; write the rigged files elsewhere`);
      found.push(...(await walk(path, out)));
    } else if (isSideFile(path)) namedSides.push(path);
    else namedModels.push(path);
  }
  const folders = new Map<string, Promise<string[]>>();
  for (const file of namedModels) {
    const dir = dirname(file);
    if (!folders.has(dir)) folders.set(dir, sideFilesIn(dir));
    const own = await folders.get(dir)!;
    found.push({ file, rel: basename(file), sideFiles: [...new Set([...own, ...namedSides])] });
  }
  // One entry per model file, however it was named.
  const seen = new Set<string>();
  const unique: Found[] = [];
  for (const f of found) {
    const key = await realpath(f.file).catch(() => resolve(f.file));
    if (seen.has(key)) continue;
    seen.add(key);
    unique.push(f);
  }
  return withOutputs(unique, outDir, extension).sort((a, b) => (a.file < b.file ? -1 : a.file > b.file ? 1 : 0));
}

function withOutputs(found: Found[], outDir: string, extension: string): BatchInput[] {
  const stem = (rel: string) => (extensionOf(rel) === '' ? rel : rel.slice(0, rel.length - extensionOf(rel).length - 1));
  const byStem = new Map<string, number>();
  for (const f of found) byStem.set(stem(f.rel), (byStem.get(stem(f.rel)) ?? 0) + 1);
  const inputs = found.map((f) => ({
    file: f.file,
    output: join(outDir, `${byStem.get(stem(f.rel))! > 1 ? f.rel : stem(f.rel)}${extension}`),
    sideFiles: f.sideFiles,
  }));
  const outputs = new Map<string, string>();
  for (const i of inputs) {
    if (resolve(i.output) === resolve(i.file)) throw new UsageError(`rig: ${i.file} would be overwritten by its own rig; write into another --out directory`);
    const other = outputs.get(i.output);
    if (other !== undefined) throw new UsageError(`rig: ${other} and ${i.file} would both be written to ${i.output}; rig them in separate runs`);
    outputs.set(i.output, i.file);
  }
  return inputs;
}

/** --shard I/N: the files at I, I + N, I + 2N, ... of the sorted list (0 <= I < N). */
export function shardOf<T>(items: readonly T[], shard: { index: number; count: number }): T[] {
  return items.filter((_, k) => k % shard.count === shard.index);
}
