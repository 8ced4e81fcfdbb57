/**
 * Structural checks of a glTF 2.0 file before three's GLTFLoader sees it, so a broken file gets
 * a message that says what is wrong ("x.glb: not a valid glTF (bad JSON chunk)") rather than a
 * loader stack trace. GLB layout: 12-byte header (magic "glTF", version 2, total length), then
 * chunks of (length, type, data); the first is JSON, an optional second is BIN.
 */
import { checkGltfReferences } from './gltfReferences.ts';
import { LoadError } from './loadError.ts';

const GLB_MAGIC = 0x46546c67; // "glTF" little-endian
const CHUNK_JSON = 0x4e4f534a; // "JSON"
const CHUNK_BIN = 0x004e4942; // "BIN\0"

export interface GltfJson {
  asset?: { version?: string };
  buffers?: { uri?: string; byteLength?: number }[];
  images?: { uri?: string; bufferView?: number }[];
  meshes?: unknown[];
  [key: string]: unknown;
}

/** Checks a GLB container and returns its JSON; throws LoadError naming the fault. */
export function checkGlb(name: string, data: ArrayBuffer): GltfJson {
  const bad = (why: string) => new LoadError(name, `not a valid glTF (${why})`);
  if (data.byteLength < 20) throw bad(`truncated: ${data.byteLength} bytes is shorter than a GLB header`);
  const view = new DataView(data);
  if (view.getUint32(0, true) !== GLB_MAGIC) throw bad('no glTF header');
  const version = view.getUint32(4, true);
  if (version !== 2) throw bad(`GLB version ${version}; only glTF 2.0 is supported`);
  const length = view.getUint32(8, true);
  if (length > data.byteLength) throw bad(`truncated: header says ${length} bytes, file has ${data.byteLength}`);
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== CHUNK_JSON) throw bad('bad JSON chunk: first chunk is not JSON');
  if (20 + jsonLength > length) throw bad(`truncated: JSON chunk runs past the end of the file`);
  const json = parseJson(new Uint8Array(data, 20, jsonLength), () => bad('bad JSON chunk'));
  const binStart = 20 + jsonLength + ((4 - (jsonLength % 4)) % 4);
  if (binStart + 8 <= length && view.getUint32(binStart + 4, true) === CHUNK_BIN) {
    const binLength = view.getUint32(binStart, true);
    if (binStart + 8 + binLength > length) throw bad('truncated: BIN chunk runs past the end of the file');
    const declared = json.buffers?.[0]?.byteLength;
    if (declared !== undefined && declared > binLength) {
      throw bad(`truncated: buffer 0 declares ${declared} bytes, BIN chunk has ${binLength}`);
    }
  }
  return checkJson(name, json);
}

/** Checks a .gltf (JSON) file and returns its JSON. */
export function checkGltfJson(name: string, data: ArrayBuffer): GltfJson {
  const json = parseJson(new Uint8Array(data), () => new LoadError(name, 'not a valid glTF (bad JSON)'));
  return checkJson(name, json);
}

function parseJson(bytes: Uint8Array, fail: () => LoadError): GltfJson {
  let json: unknown;
  try {
    json = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
  } catch (cause) {
    const err = fail();
    (err as { cause?: unknown }).cause = cause;
    throw err;
  }
  if (json === null || typeof json !== 'object' || Array.isArray(json)) throw fail();
  return json as GltfJson;
}

function checkJson(name: string, json: GltfJson): GltfJson {
  const version = json.asset?.version;
  if (typeof version !== 'string') throw new LoadError(name, 'not a valid glTF (no asset.version)');
  if (!version.startsWith('2.')) throw new LoadError(name, `glTF ${version} is not supported; convert it to glTF 2.0`);
  checkGltfReferences(name, json);
  return json;
}

/** External files (buffers, images) a glTF refers to by relative URI, excluding data: URIs. */
export function externalUris(json: GltfJson): { buffers: string[]; images: string[] } {
  const external = (uri: string | undefined): uri is string => typeof uri === 'string' && !uri.startsWith('data:');
  return {
    buffers: (json.buffers ?? []).map((b) => b.uri).filter(external),
    images: (json.images ?? []).map((i) => i.uri).filter(external),
  };
}
