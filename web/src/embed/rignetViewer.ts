/**
 * <rignet-viewer>: the rigging pipeline (pipeline/) as one HTML element, a stage at a time. It
 * opens a model (the `src` URL, or load(files | url)), shows it in the three.js Viewer inside its
 * shadow DOM, rigs it in a Web Worker (RigClient; rig() or the `auto-rig` attribute), which starts
 * loading the core and the networks as the element connects, draws the skeleton overlay over the
 * rigged model, and writes the rig as a GLB (exportGlb()).
 *
 * Attributes: src, auto-rig, bandwidth, threshold, symmetry ("off" disables it), up (+y -y +z -z
 * +x -x). They are read when a load or a rig starts; changing `src` loads the new model.
 * Events (bubbling, composed): rignet-progress {stage, fraction}, rignet-rigged {result},
 * rignet-error {stage, code, message}. Every failure of a method is also its promise's rejection.
 * Registered as "rignet-viewer" by importing embed/index.ts.
 */
import { RigError, type RigStage } from '../base/rigError.ts';
import type { RiggedObject } from '../base/riggedObject.ts';
import type { RigResult, StageName } from '../base/types.ts';
import { exportGlb, type ExportGlbOptions } from '../export/exportGlb.ts';
import { fetchModelFile, readFiles } from '../load/browserFiles.ts';
import { LoadError, type LoadedModel, type ModelFile } from '../load/loadModel.ts';
import { openModel, type OpenedModel } from '../pipeline/openModel.ts';
import { riggedObject } from '../pipeline/riggedObject.ts';
import { workerRigger } from '../pipeline/rigger.ts';
import { UP_AXES, type UpAxis } from '../rig/orientation.ts';
import type { RigOptions } from '../rig/rig.ts';
import { RigClient } from '../rig/rigClient.ts';
import { SkeletonOverlay } from '../view/skeletonOverlay.ts';
import { Viewer } from '../view/viewer.ts';
import { boundingRadius } from '../view/weightProblems.ts';

export interface RignetProgressDetail { stage: StageName; fraction: number }
export interface RignetRiggedDetail { result: RigResult }
export interface RignetErrorDetail { stage: RigStage; code: string; message: string }

export interface RignetViewerEventMap {
  'rignet-progress': CustomEvent<RignetProgressDetail>;
  'rignet-rigged': CustomEvent<RignetRiggedDetail>;
  'rignet-error': CustomEvent<RignetErrorDetail>;
}

/** What load() accepts: a URL, or the model file with its resources (textures, .mtl, .bin). */
export type ModelSource = string | URL | FileList | Iterable<File | ModelFile>;

/** Longest a rig may run before the worker is stopped (as in the app). */
const TIME_LIMIT_MS = 300_000;

/** The rigging worker, bundled by vite (same-origin module worker: no CDN, works under COEP). */
export function createRigWorker(): Worker {
  return new Worker(new URL('../worker/rigWorker.ts', import.meta.url), { type: 'module' });
}

const STYLE = `
  :host { display: block; position: relative; width: 480px; height: 360px; contain: strict; }
  :host([hidden]) { display: none; }
  .view { position: absolute; inset: 0; overflow: hidden; }
  canvas { display: block; width: 100%; height: 100%; touch-action: none; }
`;

// Outside a browser (Node imports the library through embed/index.ts) there is no HTMLElement.
const ElementBase = (globalThis.HTMLElement ?? class {}) as typeof HTMLElement;

export class RignetViewerElement extends ElementBase {
  static readonly observedAttributes = ['src'];

  private readonly container: HTMLDivElement;
  private viewer: Viewer | null = null;
  private readonly overlay = new SkeletonOverlay();
  private client: RigClient | null = null;
  private opened: OpenedModel | null = null;
  private rigged: RiggedObject | null = null;
  private last: RigResult | null = null;
  /** Each load gets a number: a slower, older load or rig that finishes late is dropped. */
  private generation = 0;
  private loadedSrc: string | null = null;
  /** Rig requests of the current model in the worker. */
  private rigging = 0;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = STYLE;
    this.container = document.createElement('div');
    this.container.className = 'view';
    this.container.part.add('view');
    root.append(style, this.container);
    this.overlay.visible = false;
  }

  /** The last rig made for the current model, or null. */
  get result(): RigResult | null {
    return this.last;
  }

  /** The loaded model (three.js object, format, stats), or null. */
  get loadedModel(): LoadedModel | null {
    return this.opened?.model ?? null;
  }

  connectedCallback(): void {
    this.ensureViewer();
    // The worker loads the core and the networks while the model opens, not when rig() is called.
    // A load that fails is tried again, and reported, by rig().
    this.rigClient().warm().catch(() => {});
    const src = this.getAttribute('src');
    if (src && src !== this.loadedSrc) this.loadQuietly(src);
  }

  disconnectedCallback(): void {
    // The worker holds the networks (tens of MB): let it go; connecting again, or rig(), starts a new one.
    this.client?.dispose();
    this.client = null;
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (name === 'src' && value && this.isConnected && value !== this.loadedSrc) this.loadQuietly(value);
  }

  /**
   * Loads a model by URL (relative to the page) or from files, and shows it; a rig of the previous
   * model is dropped (one running is cancelled). With `auto-rig`, rigs it once shown.
   */
  async load(source: ModelSource): Promise<LoadedModel> {
    const generation = ++this.generation;
    const isUrl = typeof source === 'string' || source instanceof URL;
    if (isUrl) this.loadedSrc = String(source);
    // Cancelling restarts the worker (its networks are loaded again): only when a rig is running.
    if (this.rigging > 0) this.client?.cancel();
    this.rigging = 0;
    this.clearRig();
    let opened: OpenedModel;
    try {
      opened = await openModel(isUrl ? [await fetchModelFile(String(source))] : await readFiles(source));
    } catch (error) {
      throw this.fail(asRigError(error, 'load'), generation);
    }
    if (generation !== this.generation) throw new RigError('load', 'CANCELLED', 'another model was loaded meanwhile');
    const viewer = this.ensureViewer();
    this.opened = opened;
    viewer.setObject(opened.model.object);
    viewer.renderNow();
    // Preprocessed in the worker now, for a rig with the attributes' up axis; rig() reports a failure.
    this.rigClient().prepare(opened.mesh, { up: this.attributeOptions().up }).catch(() => {});
    if (this.hasAttribute('auto-rig')) this.rig().catch(() => {});
    return opened.model;
  }

  /**
   * Rigs the loaded model with the networks, in the worker: options override the attributes
   * (bandwidth, threshold, symmetry). Shows the rigged model and its skeleton, fires
   * rignet-rigged and resolves with the result (its seconds.load: the wait for the networks, when
   * the worker was still loading them).
   */
  async rig(options: RigOptions = {}): Promise<RigResult> {
    const generation = this.generation;
    const opened = this.opened;
    if (!opened) throw this.fail(new RigError('load', 'NO_MODEL', 'no model is loaded yet'), generation);
    let result: RigResult;
    this.rigging++;
    try {
      result = await workerRigger(this.rigClient(), { ...this.attributeOptions(), ...options })(opened, (stage, fraction) => {
        if (generation === this.generation) this.emit('rignet-progress', { stage, fraction });
      });
    } catch (error) {
      throw this.fail(asRigError(error, 'core'), generation);
    } finally {
      if (generation === this.generation) this.rigging--;
    }
    if (generation !== this.generation) throw new RigError('core', 'CANCELLED', 'another model was loaded meanwhile');
    try {
      this.show(result);
    } catch (error) {
      throw this.fail(asRigError(error, 'export'), generation);
    }
    this.emit('rignet-rigged', { result });
    return result;
  }

  /** The rigged model as a binary glTF 2.0 file (4 influences per vertex unless told otherwise). */
  async exportGlb(options: ExportGlbOptions = {}): Promise<ArrayBuffer> {
    if (!this.rigged) throw this.fail(new RigError('export', 'NO_RIG', 'nothing to export: the model is not rigged yet'), this.generation);
    try {
      return await exportGlb(this.rigged.group, options);
    } catch (error) {
      throw this.fail(asRigError(error, 'export'), this.generation);
    }
  }

  // ---------------------------------------------------------------- inside

  /** The worker's client, made on connecting (and again after a disconnect let it go). */
  private rigClient(): RigClient {
    this.client ??= new RigClient(createRigWorker, TIME_LIMIT_MS);
    return this.client;
  }

  private ensureViewer(): Viewer {
    if (!this.viewer) {
      this.viewer = new Viewer(this.container);
      this.viewer.overlay.add(this.overlay);
    }
    return this.viewer;
  }

  /** bandwidth, threshold, symmetry and up from the attributes; missing or unreadable ones are left to the defaults. */
  private attributeOptions(): RigOptions {
    const options: RigOptions = {};
    const bandwidth = Number.parseFloat(this.getAttribute('bandwidth') ?? '');
    const threshold = Number.parseFloat(this.getAttribute('threshold') ?? '');
    if (bandwidth > 0) options.bandwidth = bandwidth;
    if (threshold > 0) options.threshold = threshold;
    const symmetry = this.getAttribute('symmetry');
    if (symmetry !== null) options.symmetry = symmetry.trim().toLowerCase() !== 'off';
    const up = this.getAttribute('up')?.trim().toLowerCase();
    if ((UP_AXES as readonly (string | undefined)[]).includes(up)) options.up = up as UpAxis;
    return options;
  }

  private show(result: RigResult): void {
    const opened = this.opened!;
    const viewer = this.ensureViewer();
    this.clearRig();
    this.rigged = riggedObject(opened, result);
    opened.model.object.visible = false;
    viewer.overlay.add(this.rigged.group);
    this.overlay.setSkeleton(result.skeleton, boundingRadius(result.mesh.positions));
    this.overlay.visible = true;
    this.last = result;
    viewer.renderNow();
  }

  private clearRig(): void {
    this.last = null;
    this.overlay.visible = false;
    if (this.rigged) {
      this.viewer?.overlay.remove(this.rigged.group);
      for (const mesh of this.rigged.meshes) mesh.geometry.dispose();
      this.rigged = null;
    }
    if (this.opened) this.opened.model.object.visible = true;
    this.viewer?.requestRender();
  }

  private loadQuietly(src: string): void {
    this.load(src).catch(() => {});
  }

  /** Reports an error of the current model as rignet-error (stale ones and cancellations are not) and returns it. */
  private fail(error: RigError, generation: number): RigError {
    if (generation === this.generation && error.code !== 'CANCELLED') {
      this.emit('rignet-error', { stage: error.stage, code: error.code, message: error.message });
    }
    return error;
  }

  private emit<K extends keyof RignetViewerEventMap>(type: K, detail: RignetViewerEventMap[K]['detail']): void {
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
  }
}

function asRigError(error: unknown, stage: RigStage): RigError {
  if (error instanceof RigError) return error;
  if (error instanceof LoadError) return new RigError('load', 'LOAD_FAILED', error.message);
  return new RigError(stage, stage === 'load' ? 'LOAD_FAILED' : 'INTERNAL', (error as Error)?.message ?? String(error));
}

declare global {
  interface HTMLElementTagNameMap {
    'rignet-viewer': RignetViewerElement;
  }
  interface HTMLElementEventMap extends RignetViewerEventMap {}
}
