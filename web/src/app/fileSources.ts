/**
 * Where model files come from in the page: the file picker, a drop onto the page, or a URL (the
 * built-in sample). Each gives the bytes as ModelFile[] for parseModel.
 */
import type { ModelFile } from '../load/loadModel.ts';
import { ACCEPTED_EXTENSIONS, baseName } from '../load/modelFormat.ts';

export async function readFiles(files: Iterable<File>): Promise<ModelFile[]> {
  return Promise.all([...files].map(async (f) => ({ name: f.name, data: await f.arrayBuffer() })));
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

/** Sets up the picker: the button opens it, chosen files go to onFiles. */
export function installFilePicker(button: HTMLElement, input: HTMLInputElement, onFiles: (files: File[]) => void): void {
  input.accept = ACCEPTED_EXTENSIONS.join(',');
  button.addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    // Clear it so choosing the same file again still fires 'change'.
    input.value = '';
    if (files.length > 0) onFiles(files);
  });
}

/** Makes the whole page a drop target; `hint` shows while files are dragged over it. */
export function installDropZone(target: HTMLElement, hint: HTMLElement, onFiles: (files: File[]) => void): void {
  let depth = 0; // dragenter/dragleave fire for every child crossed
  const carriesFiles = (e: DragEvent) => e.dataTransfer?.types.includes('Files') ?? false;
  target.addEventListener('dragenter', (e) => {
    if (!carriesFiles(e)) return;
    e.preventDefault();
    depth++;
    hint.hidden = false;
  });
  target.addEventListener('dragover', (e) => {
    if (!carriesFiles(e)) return;
    e.preventDefault();
    e.dataTransfer!.dropEffect = 'copy';
  });
  target.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) hint.hidden = true;
  });
  target.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    hint.hidden = true;
    const files = [...(e.dataTransfer?.files ?? [])];
    if (files.length > 0) onFiles(files);
  });
}
