/**
 * The files our modules find by `new URL('./relative', import.meta.url)`, carried into the Node
 * build of the package. Vite's ssr build leaves such URLs as written, which resolve against the
 * bundle, not the sources; this plugin emits each file with the bundle (the core's .wasm, the
 * networks, the sample as assets; a .ts module, a worker thread's entry, as a chunk of its own) and
 * points the URL at the copy, so the bundle runs from wherever it is installed. URLs of folders (the
 * repository's root, used only by the measurement commands) and the files `skip` names are left
 * alone.
 */
import { existsSync, readFileSync, statSync } from 'node:fs';
import { basename, dirname, posix, resolve } from 'node:path';
import type { Plugin } from 'vite';

const RELATIVE_URL = /new URL\((['"])(\.\.?\/[^'"]+)\1,\s*import\.meta\.url\)/g;
const PLACEHOLDER = '__rignet_emitted_file__';

/** `skip(file)`: leave this file's URL as written (a browser-only worker, say). */
export function nodeBundleAssets(skip: (file: string) => boolean = () => false): Plugin {
  return {
    name: 'rignet-node-bundle-assets',
    transform(code, id) {
      if (!id.endsWith('.ts') || id.includes('/node_modules/')) return null;
      let changed = false;
      const rewritten = code.replace(RELATIVE_URL, (whole, _quote: string, path: string) => {
        const file = resolve(dirname(id), path);
        if (!existsSync(file) || !statSync(file).isFile() || skip(file)) return whole;
        const ref = file.endsWith('.ts')
          ? this.emitFile({ type: 'chunk', id: file, preserveSignature: 'strict' })
          : this.emitFile({ type: 'asset', name: basename(file), source: readFileSync(file) });
        changed = true;
        return `new URL(${JSON.stringify(PLACEHOLDER + ref)}, import.meta.url)`;
      });
      return changed ? { code: rewritten, map: null } : null;
    },
    renderChunk(code, chunk) {
      if (!code.includes(PLACEHOLDER)) return null;
      const from = posix.dirname(chunk.fileName);
      const replaced = code.replace(new RegExp(`${PLACEHOLDER}([\\w$-]+)`, 'g'), (_whole, ref: string) => {
        const target = posix.relative(from, this.getFileName(ref));
        return target.startsWith('.') ? target : `./${target}`;
      });
      return { code: replaced, map: null };
    },
  };
}
