/**
 * What exporting needs in Node beyond load/nodePolyfills.ts: the original bytes of every image a
 * loader reads, so exportGlb can embed textures without a canvas to re-encode them.
 *
 * Install before loading the model (the CLI: first thing). Images still load as the placeholders
 * of nodePolyfills.ts; each one's URL (a blob: or data: URL made by the loader, or a dropped
 * resource) is fetched before the loader hears of the image, since loaders revoke blob URLs right
 * after. A failed fetch only means that texture is dropped at export. Does nothing in a browser.
 */
import { ImageLoader } from 'three';
import { installNodePolyfills } from '../load/nodePolyfills.ts';
import { rememberImageBytes } from './originalImages.ts';

let installed = false;

export function installNodeExportPolyfills(): void {
  installNodePolyfills();
  if (installed || typeof document !== 'undefined') return;
  installed = true;

  const placeholderLoad = ImageLoader.prototype.load;
  ImageLoader.prototype.load = function loadKeepingBytes(url, onLoad, onProgress, onError) {
    let fetched: Promise<void> | undefined;
    const key = `${url}#bytes`;
    // Keep the manager busy until the bytes are in, so "all loaded" still means all.
    this.manager.itemStart(key);
    const image = placeholderLoad.call(
      this,
      url,
      (loaded) => {
        void (fetched ?? Promise.resolve()).then(() => {
          onLoad?.(loaded);
          this.manager.itemEnd(key);
        });
      },
      onProgress,
      (error) => {
        onError?.(error);
        this.manager.itemEnd(key);
      },
    );
    const src = (image as { src?: string }).src;
    fetched = src
      ? fetch(src)
          .then((response) => (response.ok ? response.arrayBuffer() : Promise.reject(new Error(String(response.status)))))
          .then((bytes) => rememberImageBytes(image, bytes))
          .catch(() => undefined)
      : Promise.resolve();
    return image;
  };
}
