/**
 * Which files `rignet eval` scores: a data set folder in the rignet-v1 layout (DIR/glb/<id>.glb,
 * ids from a list such as DIR/val.txt) or a flat folder of rigged models (quaternius-cc0/*.glb).
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { basename, extname, join } from 'node:path';
import { UsageError } from './cliArgs.ts';

export interface DatasetEntry {
  /** The id: the file name without extension. */
  name: string;
  path: string;
}

const MODEL_EXTENSIONS = new Set(['.glb', '.gltf', '.fbx', '.vrm']);

/** list: a file of ids (or file names), one per line; a bare name is also looked up inside dir. */
export function datasetEntries(dir: string, list?: string, limit?: number): DatasetEntry[] {
  if (!existsSync(dir) || !statSync(dir).isDirectory()) throw new UsageError(`eval: --data ${dir} is not a folder`);
  const modelDir = existsSync(join(dir, 'glb')) && statSync(join(dir, 'glb')).isDirectory() ? join(dir, 'glb') : dir;
  let entries: DatasetEntry[];
  if (list !== undefined) {
    const listPath = existsSync(list) ? list : join(dir, list);
    if (!existsSync(listPath)) throw new UsageError(`eval: --list ${list}: no such file (nor in ${dir})`);
    const ids = readFileSync(listPath, 'utf8').split(/\r?\n/).map((l) => l.trim()).filter((l) => l && !l.startsWith('#'));
    entries = ids.map((id) => {
      const file = MODEL_EXTENSIONS.has(extname(id).toLowerCase()) ? id : `${id}.glb`;
      return { name: basename(file, extname(file)), path: join(modelDir, file) };
    });
  } else {
    entries = readdirSync(modelDir)
      .filter((f) => MODEL_EXTENSIONS.has(extname(f).toLowerCase()))
      .sort()
      .map((f) => ({ name: basename(f, extname(f)), path: join(modelDir, f) }));
  }
  if (entries.length === 0) throw new UsageError(`eval: no model files in ${modelDir}`);
  return limit !== undefined ? entries.slice(0, limit) : entries;
}
