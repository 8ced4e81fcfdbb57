/**
 * The page: opens the built-in sample (or ?model=URL), then any file the user picks or drops.
 * A load either completes and replaces the model, or fails and leaves the previous one in place
 * with the error in the status line; nothing is shown half-loaded.
 *
 * Meanwhile the rigging worker loads the core and the networks (data-networks, rigRequests.ts).
 *
 * document.body.dataset.state is 'loading', 'ready' or 'error' (after the frame is drawn), and
 * data-model names what is shown: the end-to-end tests wait on these.
 */
import { fetchModelFile, readFiles } from '../load/browserFiles.ts';
import { LoadError, type LoadedModel, type ModelFile } from '../load/loadModel.ts';
import { openModel, type OpenedModel } from '../pipeline/openModel.ts';
import { Viewer } from '../view/viewer.ts';
import { installDropZone, installFilePicker } from './fileSources.ts';
import { RigWorkspace } from './rigWorkspace.ts';
import { StatusLine } from './statusLine.ts';

const SAMPLE_URL = 'samples/humanoid.glb';

function element<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`page is missing #${id}`);
  return found as T;
}

const status = new StatusLine(element('status'));
let viewer: Viewer;
try {
  viewer = new Viewer(element('view'));
} catch (error) {
  status.show(`This browser cannot show 3D (WebGL 2 is unavailable): ${(error as Error).message}`, 'error');
  document.body.dataset.state = 'error';
  throw error;
}

const workspace = new RigWorkspace(viewer, status, element('view-hint'), element('weight-legend'));
// For the end-to-end tests: where a joint is drawn, to click it.
(window as unknown as { rignetWorkspace: RigWorkspace }).rignetWorkspace = workspace;

/** Each load gets a number; a slower, older load that finishes late is dropped. */
let latestLoad = 0;

async function open(source: () => Promise<ModelFile[]>, label: string): Promise<void> {
  const load = ++latestLoad;
  document.body.dataset.state = 'loading';
  status.show(`Loading ${label}…`);
  let opened: OpenedModel;
  try {
    opened = await openModel(await source());
  } catch (error) {
    if (load !== latestLoad) return;
    const message = error instanceof LoadError || error instanceof Error ? error.message : String(error);
    status.show(viewer.object ? `${message} (still showing the previous model)` : message, 'error');
    document.body.dataset.state = 'error';
    console.error(error);
    return;
  }
  if (load !== latestLoad) return;
  const { model } = opened;
  viewer.setObject(model.object);
  workspace.setModel(opened);
  viewer.renderNow();
  const summary = describe(model);
  if (model.warnings.length > 0) status.show(`${summary}. ${model.warnings.join('; ')}`, 'warning');
  else status.show(summary);
  document.body.dataset.model = model.fileName;
  document.body.dataset.state = 'ready';
}

function describe(model: LoadedModel): string {
  const { meshes, vertices, triangles, skinned } = model.stats;
  const n = (x: number) => x.toLocaleString('en-US');
  const parts = [
    `${model.fileName}`,
    `${n(meshes)} mesh${meshes === 1 ? '' : 'es'}`,
    `${n(vertices)} vertices`,
    `${n(triangles)} triangles`,
  ];
  if (skinned) parts.push('already skinned');
  return parts.join(' · ');
}

function openFiles(files: File[]): void {
  const label = files.length === 1 ? files[0]!.name : `${files.length} files`;
  void open(() => readFiles(files), label);
}

installFilePicker(element('open-file'), element<HTMLInputElement>('file-input'), openFiles);
installDropZone(document.body, element('drop-hint'), openFiles);

const about = element<HTMLDialogElement>('about');
element('about-link').addEventListener('click', (e) => {
  e.preventDefault();
  about.showModal();
});

const startUrl = new URLSearchParams(location.search).get('model') ?? SAMPLE_URL;
void open(async () => [await fetchModelFile(startUrl)], startUrl.split('/').pop() ?? startUrl);
// The worker loads the core and the networks (seconds) while the model opens and the user looks at
// it, not after the click on Rig; from the first frame on, so the page is drawn first.
requestAnimationFrame(() => setTimeout(() => workspace.warmUp(), 0));
