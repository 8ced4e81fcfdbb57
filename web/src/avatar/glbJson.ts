/**
 * Reading and rewriting the JSON chunk of a binary glTF, leaving the binary chunk as it is: how the
 * export profiles add what three's GLTFExporter does not write (the VRMC_vrm extension, Mixamo's
 * "mixamorig:" node names, which three would strip from its own objects' names).
 * GLB layout: 12-byte header (magic "glTF", version 2, total length), then chunks of
 * (length, type, data padded to 4 bytes): JSON first (padded with spaces), then BIN.
 */
export type GltfJson = Record<string, unknown> & {
  nodes?: { name?: string }[];
  extensionsUsed?: string[];
  extensions?: Record<string, unknown>;
};

const MAGIC = 0x46546c67; // "glTF"
const JSON_CHUNK = 0x4e4f534a; // "JSON"

export function readGlbJson(glb: ArrayBuffer): GltfJson {
  const view = new DataView(glb);
  if (view.getUint32(0, true) !== MAGIC || view.getUint32(16, true) !== JSON_CHUNK) throw new Error('glbJson: not a binary glTF');
  const length = view.getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, length))) as GltfJson;
}

/** The same GLB with its JSON chunk replaced by `json`. */
export function writeGlbJson(glb: ArrayBuffer, json: GltfJson): ArrayBuffer {
  const view = new DataView(glb);
  const oldLength = view.getUint32(12, true);
  const rest = new Uint8Array(glb, 20 + oldLength); // the BIN chunk (header included), if any
  let text = new TextEncoder().encode(JSON.stringify(json));
  const padded = Math.ceil(text.length / 4) * 4;
  if (padded !== text.length) {
    const spaced = new Uint8Array(padded).fill(0x20);
    spaced.set(text);
    text = spaced;
  }
  const out = new Uint8Array(12 + 8 + padded + rest.length);
  const outView = new DataView(out.buffer);
  outView.setUint32(0, MAGIC, true);
  outView.setUint32(4, 2, true);
  outView.setUint32(8, out.length, true);
  outView.setUint32(12, padded, true);
  outView.setUint32(16, JSON_CHUNK, true);
  out.set(text, 20);
  out.set(rest, 20 + padded);
  return out.buffer;
}

/** Index of the node named `name`, or -1. */
export function nodeIndex(json: GltfJson, name: string): number {
  return (json.nodes ?? []).findIndex((n) => n.name === name);
}
