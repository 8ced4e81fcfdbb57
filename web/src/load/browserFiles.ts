/**
 * Model files in a browser page: File objects (the picker, a drop) and URLs (the built-in sample,
 * <rignet-viewer src>) read into the ModelFile[] parseModel takes.
 */
import type { ModelFile } from './loadModel.ts';
import { baseName } from './modelFormat.ts';

/** Reads dropped or picked files (already read ones pass through) into ModelFile[]. */
export async function readFiles(files: Iterable<File | ModelFile>): Promise<ModelFile[]> {
  return Promise.all(Array.from(files, async (f) => (f instanceof File ? { name: f.name, data: await f.arrayBuffer() } : f)));
}

/** Fetches one model file by URL; a missing file is an error naming it, not an HTML page parsed as a model. */
export async function fetchModelFile(url: string): Promise<ModelFile> {
  const name = baseName(new URL(url, document.baseURI).pathname) || url;
  let response: Response;
  try {
    response = await fetch(url);
  } catch (cause) {
    throw new Error(`${name}: could not be fetched (${(cause as Error).message})`, { cause });
  }
  // Dev servers answer unknown paths with index.html, status 200.
  if (!response.ok || (response.headers.get('content-type') ?? '').includes('text/html')) {
    throw new Error(`${name}: could not be fetched (${response.ok ? 'not found' : `HTTP ${response.status}`})`);
  }
  return { name, data: await response.arrayBuffer() };
}
