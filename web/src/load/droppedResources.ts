/**
 * Serves the files dropped beside a model (a glTF's .bin and textures, an OBJ's .mtl and maps,
 * an FBX's textures) to three's loaders: a LoadingManager whose URL modifier maps each
 * requested name to a blob: URL of the dropped file with that name. Names are matched without
 * folders and case (FBX files carry absolute Windows paths). A name not dropped is recorded and
 * turned into an empty data: URL so the loader fails fast instead of asking the web server.
 */
import { LoadingManager } from 'three';
import { baseName } from './modelFormat.ts';

export const MISSING_URL = 'data:application/octet-stream;base64,';

const MIME_BY_EXTENSION: Record<string, string> = {
  png: 'image/png', jpg: 'image/jpeg', jpeg: 'image/jpeg', webp: 'image/webp', gif: 'image/gif',
  bmp: 'image/bmp', ktx2: 'image/ktx2', bin: 'application/octet-stream',
};

export class DroppedResources {
  readonly manager = new LoadingManager();
  /** Names a loader asked for that were not among the dropped files, in order of request. */
  readonly missing: string[] = [];
  private readonly byName = new Map<string, { name: string; data: ArrayBuffer }>();
  private readonly urls = new Map<string, string>();
  private pending = 0;
  private idleWaiters: (() => void)[] = [];

  constructor(files: { name: string; data: ArrayBuffer }[]) {
    for (const f of files) this.byName.set(baseName(f.name).toLowerCase(), f);
    this.manager.setURLModifier((url) => this.resolve(url));
    this.manager.itemStart = wrapCount(this.manager.itemStart.bind(this.manager), () => this.pending++);
    this.manager.itemEnd = wrapCount(this.manager.itemEnd.bind(this.manager), () => this.finishOne());
  }

  /** The dropped file a (possibly relative, encoded, Windows-style) name refers to. */
  find(url: string): { name: string; data: ArrayBuffer } | undefined {
    let name = url;
    try {
      name = decodeURIComponent(url);
    } catch {
      // Keep the raw name: a '%' that is not an escape.
    }
    return this.byName.get(baseName(name.split(/[?#]/)[0]!).toLowerCase());
  }

  /**
   * Resolves true once every item a loader started has ended (textures load after parse()
   * returns), or false after timeoutMs.
   */
  whenIdle(timeoutMs: number): Promise<boolean> {
    if (this.pending === 0) return Promise.resolve(true);
    return new Promise((resolve) => {
      const timer = setTimeout(() => resolve(false), timeoutMs);
      this.idleWaiters.push(() => {
        clearTimeout(timer);
        resolve(true);
      });
    });
  }

  /** Frees the blob: URLs. Call once the model and its textures are loaded. */
  dispose(): void {
    for (const url of this.urls.values()) URL.revokeObjectURL(url);
    this.urls.clear();
  }

  private resolve(url: string): string {
    if (url.startsWith('data:') || url.startsWith('blob:')) return url;
    const file = this.find(url);
    if (!file) {
      const name = baseName(url);
      if (!this.missing.includes(name)) this.missing.push(name);
      return MISSING_URL;
    }
    const key = baseName(file.name).toLowerCase();
    let blobUrl = this.urls.get(key);
    if (!blobUrl) {
      const type = MIME_BY_EXTENSION[key.slice(key.lastIndexOf('.') + 1)] ?? '';
      blobUrl = URL.createObjectURL(new Blob([file.data], { type }));
      this.urls.set(key, blobUrl);
    }
    return blobUrl;
  }

  private finishOne(): void {
    this.pending = Math.max(0, this.pending - 1);
    if (this.pending > 0) return;
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const w of waiters) w();
  }
}

function wrapCount(original: (url: string) => void, count: () => void): (url: string) => void {
  return (url: string) => {
    count();
    original(url);
  };
}
