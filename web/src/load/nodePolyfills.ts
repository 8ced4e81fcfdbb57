/**
 * The few browser globals three.js's loaders and exporters touch, for Node (CLI, unit tests).
 *
 * Node 20 has Blob, URL.createObjectURL, fetch of blob: and data: URLs, TextDecoder and
 * ReadableStream, but not `self`, FileReader, ProgressEvent, or any image decoder. Images are
 * replaced by empty placeholders: in Node a model is only parsed for its geometry, never drawn.
 * Calling this in a browser does nothing.
 */
import { ImageLoader } from 'three';

let installed = false;

export function installNodePolyfills(): void {
  if (installed || typeof document !== 'undefined') return;
  installed = true;
  const g = globalThis as Record<string, unknown>;

  // GLTFLoader reads self.URL.
  if (g.self === undefined) g.self = globalThis;

  // FileLoader reports download progress with ProgressEvent.
  if (g.ProgressEvent === undefined) {
    g.ProgressEvent = class ProgressEvent extends Event {
      readonly lengthComputable: boolean;
      readonly loaded: number;
      readonly total: number;
      constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
        super(type);
        this.lengthComputable = init.lengthComputable ?? false;
        this.loaded = init.loaded ?? 0;
        this.total = init.total ?? 0;
      }
    };
  }

  // GLTFExporter turns its Blob into an ArrayBuffer / data URI with FileReader.
  if (g.FileReader === undefined) g.FileReader = NodeFileReader;

  // No <img> in Node: every image "loads" as an empty placeholder, asynchronously, through the
  // loading manager, so loaders that wait for their textures still finish.
  ImageLoader.prototype.load = function loadPlaceholder(url, onLoad) {
    if (this.path !== undefined) url = this.path + url;
    url = this.manager.resolveURL(url);
    const image = { width: 0, height: 0, complete: true, src: url } as unknown as HTMLImageElement;
    this.manager.itemStart(url);
    setTimeout(() => {
      onLoad?.(image);
      this.manager.itemEnd(url);
    }, 0);
    return image;
  };
}

/** The part of the DOM FileReader that GLTFExporter uses: readAsArrayBuffer, readAsDataURL, onloadend. */
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  error: unknown = null;
  onload: ((ev: { target: NodeFileReader }) => void) | null = null;
  onloadend: ((ev: { target: NodeFileReader }) => void) | null = null;
  onerror: ((ev: { target: NodeFileReader }) => void) | null = null;

  readAsArrayBuffer(blob: Blob): void {
    this.read(blob.arrayBuffer());
  }

  readAsDataURL(blob: Blob): void {
    this.read(
      blob.arrayBuffer().then(
        (data) => `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(data).toString('base64')}`,
      ),
    );
  }

  private read(pending: Promise<ArrayBuffer | string>): void {
    pending.then(
      (result) => {
        this.result = result;
        this.onload?.({ target: this });
        this.onloadend?.({ target: this });
      },
      (error: unknown) => {
        this.error = error;
        this.onerror?.({ target: this });
        this.onloadend?.({ target: this });
      },
    );
  }
}
