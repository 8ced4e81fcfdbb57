/**
 * Where model files come from in the page: the file picker or a drop onto the page (each hands
 * over File objects; load/browserFiles.ts reads them, or fetches a URL, into ModelFile[]).
 */
import { ACCEPTED_EXTENSIONS } from '../load/modelFormat.ts';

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
