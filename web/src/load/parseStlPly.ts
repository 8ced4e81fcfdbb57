/**
 * The geometry-only formats, STL (binary or ASCII) and PLY (ASCII or binary), through three's
 * STLLoader and PLYLoader; each gives one mesh with the default material (vertex colours kept).
 * Headers are checked first: both loaders read past the end of a broken file instead of failing.
 */
import type { Object3D } from 'three';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { meshWithDefaultMaterial } from './defaultMaterial.ts';
import { LoadError, loaderMessage } from './loadError.ts';

const STL_HEADER_BYTES = 84;
const STL_TRIANGLE_BYTES = 50;

export function parseStl(name: string, data: ArrayBuffer): Object3D {
  const head = new TextDecoder().decode(new Uint8Array(data, 0, Math.min(data.byteLength, 512)));
  const ascii = /^\s*solid\b/.test(head) && /facet|endsolid/.test(head + ' ');
  if (!ascii) {
    if (data.byteLength < STL_HEADER_BYTES) throw new LoadError(name, `not a valid STL (${data.byteLength} bytes is shorter than a binary STL header)`);
    const triangles = new DataView(data).getUint32(80, true);
    const expected = STL_HEADER_BYTES + triangles * STL_TRIANGLE_BYTES;
    // Some exporters pad the end; a file too short for its triangle count is truncated or not STL.
    if (data.byteLength < expected) {
      throw new LoadError(name, `not a valid STL (header says ${triangles} triangles, ${expected} bytes; file has ${data.byteLength})`);
    }
  }
  try {
    return meshWithDefaultMaterial(new STLLoader().parse(data), stem(name));
  } catch (cause) {
    throw new LoadError(name, `not a valid STL (${loaderMessage(cause)})`, { cause });
  }
}

export function parsePly(name: string, data: ArrayBuffer): Object3D {
  const head = new TextDecoder().decode(new Uint8Array(data, 0, Math.min(data.byteLength, 65536)));
  if (!/^ply\r?\n/.test(head)) throw new LoadError(name, `not a valid PLY (no "ply" header)`);
  if (!/\nformat\s+(ascii|binary_little_endian|binary_big_endian)\s/.test(head)) throw new LoadError(name, 'not a valid PLY (no format line)');
  if (!/\nend_header\r?\n/.test(head)) throw new LoadError(name, 'not a valid PLY (no end_header)');
  let geometry;
  try {
    geometry = new PLYLoader().parse(data);
  } catch (cause) {
    throw new LoadError(name, `not a valid PLY (${cause instanceof RangeError ? 'truncated' : loaderMessage(cause)})`, { cause });
  }
  // Without a face list PLYLoader returns a bare point cloud.
  if (!geometry.getIndex()) throw new LoadError(name, 'no faces found (a point cloud has no surface to rig)');
  return meshWithDefaultMaterial(geometry, stem(name));
}

function stem(name: string): string {
  const dot = name.lastIndexOf('.');
  return dot > 0 ? name.slice(0, dot) : name;
}
