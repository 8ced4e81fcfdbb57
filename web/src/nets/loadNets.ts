/**
 * Load the committed networks (models/onnx/*.onnx) once per thread. In the browser the bytes are
 * fetched from the URLs vite gives the artefacts and kept in the Cache API, so a second visit
 * compiles from the cache without the network; in Node they are read from disk. The onnxruntime
 * module is passed in: the worker imports 'onnxruntime-web/wasm', Node onnxruntime-node or
 * 'onnxruntime-web' (pipeline/nodeEnvironment.ts). The feature settings preprocessing reads
 * (loadFeatures) come from the same bytes, read once, before any session is made.
 */
import type * as Ort from 'onnxruntime-web';
import { createNets, DEFAULT_FEATURES, featureConfigOf, NET_NAMES, type FeatureConfig, type NetName, type Nets, type OrtModule } from './netSession';

const MODEL_URLS: Record<NetName, URL> = {
  joint: new URL('../../../models/onnx/joint.onnx', import.meta.url),
  bone: new URL('../../../models/onnx/bone.onnx', import.meta.url),
  root: new URL('../../../models/onnx/root.onnx', import.meta.url),
  skin: new URL('../../../models/onnx/skin.onnx', import.meta.url),
};
const CACHE_NAME = 'rignet-models-v1';

let instance: Promise<Nets> | undefined;
const read = new Map<NetName, Promise<Uint8Array>>();

async function fetchCached(url: URL): Promise<Uint8Array> {
  const cache = typeof caches !== 'undefined' ? await caches.open(CACHE_NAME).catch(() => undefined) : undefined;
  let response = await cache?.match(url.href);
  if (!response) {
    response = await fetch(url.href);
    if (!response.ok) throw new Error(`${url.pathname}: HTTP ${response.status}`);
    // Stored meanwhile, not waited for: the sessions need the bytes, not the cache.
    cache?.put(url.href, response.clone()).catch(() => undefined);
  }
  return new Uint8Array(await response.arrayBuffer());
}

async function readFromDisk(url: URL): Promise<Uint8Array> {
  const { readFile } = await import(/* @vite-ignore */ 'node:fs/promises');
  const { fileURLToPath } = await import(/* @vite-ignore */ 'node:url');
  return new Uint8Array(await readFile(fileURLToPath(url)));
}

/** A network's bytes, read once per thread (a failed read is tried again next time). */
function modelBytes(net: NetName): Promise<Uint8Array> {
  let bytes = read.get(net);
  if (!bytes) {
    const node = typeof process !== 'undefined' && !!process.versions?.node;
    bytes = node ? readFromDisk(MODEL_URLS[net]) : fetchCached(MODEL_URLS[net]);
    bytes.catch(() => read.delete(net));
    read.set(net, bytes);
  }
  return bytes;
}

/** `sessionOptions`: onnxruntime's, on top of the wasm execution provider (Node's native runtime
 * names its own, 'cpu'). */
export function loadNets(ort: OrtModule, sessionOptions: Ort.InferenceSession.SessionOptions = {}): Promise<Nets> {
  instance ??= createNets(ort, modelBytes, sessionOptions);
  instance.catch(() => { instance = undefined; });
  return instance;
}

/** The feature settings preprocessing reads (the first network's that has them, as createNets takes
 * them; not the skin network's own, which only skinning reads), as soon as their bytes are in: a
 * mesh can be prepared while the sessions are being made. */
export async function loadFeatures(): Promise<FeatureConfig> {
  for (const net of NET_NAMES) {
    const found = featureConfigOf(await modelBytes(net));
    if (found) return found;
  }
  return DEFAULT_FEATURES;
}
