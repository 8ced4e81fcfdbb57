/**
 * A model's side files in a batch: of the candidates beside it (batchInputs.ts), those whose name
 * the model mentions (a glTF's buffer and image URIs, an OBJ's mtllib, an FBX's texture paths),
 * and those its mentioned .mtl files mention in turn (their texture maps). Names match as the
 * loader matches them (droppedResources.ts): by the last path component, any case, plain or
 * URI-encoded. A model that names none gets none, so a folder of GLBs reads no extra bytes.
 */
import { basename } from 'node:path';
import type { ModelFile } from '../load/loadModel.ts';
import { extensionOf } from '../load/modelFormat.ts';

/** How much of a file is searched at a time (binary FBX geometry can run to hundreds of MiB). */
const CHUNK = 1 << 24;
/** Overlap of the chunks: no file name mentioned is longer. */
const OVERLAP = 1 << 12;

/** The text in which a model names its side files, lower-cased, as chunks: a GLB's JSON chunk, else the whole file. */
function* searchText(data: ArrayBuffer): Generator<string> {
  const bytes = new Uint8Array(data);
  const view = new DataView(data);
  if (bytes.length >= 20 && String.fromCharCode(...bytes.subarray(0, 4)) === 'glTF') {
    const length = Math.min(view.getUint32(12, true), bytes.length - 20);
    yield new TextDecoder().decode(bytes.subarray(20, 20 + length)).toLowerCase();
    return;
  }
  const latin1 = new TextDecoder('latin1');
  for (let start = 0; start < bytes.length; start += CHUNK) {
    yield latin1.decode(bytes.subarray(start, Math.min(bytes.length, start + CHUNK + OVERLAP))).toLowerCase();
  }
}

function mentioned(data: ArrayBuffer, names: Map<string, string>): string[] {
  const hits = new Set<string>();
  for (const text of searchText(data)) {
    for (const [forms, path] of names) {
      if (!hits.has(path) && forms.split('\0').some((n) => text.includes(n))) hits.add(path);
    }
  }
  return [...hits];
}

/**
 * The candidates `model` (and the .mtl files it names) mention, read with `read` (the CLI's
 * readModelFiles: refused before reading when too large).
 */
export async function mentionedSideFiles(model: ModelFile, candidates: readonly string[],
  read: (paths: string[]) => Promise<ModelFile[]>): Promise<ModelFile[]> {
  if (candidates.length === 0) return [];
  // Each candidate's searched forms, "\0"-joined: the name as is and URI-encoded, lower-cased.
  const names = new Map<string, string>();
  for (const path of candidates) {
    const name = basename(path);
    const forms = [...new Set([name, encodeURI(name), encodeURIComponent(name)].map((n) => n.toLowerCase()))];
    if (!names.has(forms.join('\0'))) names.set(forms.join('\0'), path);
  }
  const taken = new Map<string, ModelFile>();
  let next = mentioned(model.data, names);
  while (next.length > 0) {
    const files = await read(next);
    next.forEach((path, i) => taken.set(path, files[i]!));
    next = files.filter((f) => extensionOf(f.name) === 'mtl')
      .flatMap((f) => mentioned(f.data, names))
      .filter((path, i, all) => !taken.has(path) && all.indexOf(path) === i);
  }
  return [...taken.values()];
}
