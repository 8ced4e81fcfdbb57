#!/usr/bin/env node
// Seeds for the core fuzzers, cut from the sample characters: connected surface patches of at most
// 256 vertices and 512 faces, written in fuzz_mesh.h's byte layout (raw-float coordinates, small
// indices). The raw GLB bytes would be read as nonsense counts; a real patch starts the fuzzer on
// closed-up, manifold, character-like geometry, so mutations explore near the code paths that real
// inputs take. Plain Node, no dependencies: reads the first mesh primitive of each GLB.
//   node wasm/fuzz/make_seeds.mjs OUT_DIR SAMPLE.glb...
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';

const MAX_VERTICES = 256; // fuzz_mesh.h: nV = uint8 + 1
const MAX_FACES = 512; // fuzz_mesh.h: nF = uint16 % 512 + 1
const PATCHES_PER_SAMPLE = 4;

function readGlbMesh(path) {
  const b = readFileSync(path);
  const jsonLength = b.readUInt32LE(12);
  const json = JSON.parse(b.subarray(20, 20 + jsonLength).toString('utf8'));
  const binStart = 20 + jsonLength + 8;
  const prim = json.meshes[0].primitives[0];
  const accessor = (i) => {
    const a = json.accessors[i];
    const view = json.bufferViews[a.bufferView];
    return { a, offset: binStart + (view.byteOffset ?? 0) + (a.byteOffset ?? 0), stride: view.byteStride };
  };
  const pos = accessor(prim.attributes.POSITION);
  const stride = pos.stride ?? 12;
  const V = new Float32Array(pos.a.count * 3);
  for (let v = 0; v < pos.a.count; v++) for (let c = 0; c < 3; c++) V[3 * v + c] = b.readFloatLE(pos.offset + v * stride + 4 * c);
  const idx = accessor(prim.indices);
  const size = idx.a.componentType === 5125 ? 4 : 2;
  const F = new Uint32Array(idx.a.count);
  for (let i = 0; i < idx.a.count; i++) F[i] = size === 4 ? b.readUInt32LE(idx.offset + 4 * i) : b.readUInt16LE(idx.offset + 2 * i);
  return { V, F };
}

/** Faces grown outward from one face (breadth first), until the vertex or face budget is full. */
function patch({ V, F }, startFace) {
  const nF = F.length / 3;
  const facesOf = new Map();
  for (let f = 0; f < nF; f++) for (let c = 0; c < 3; c++) {
    const v = F[3 * f + c];
    if (!facesOf.has(v)) facesOf.set(v, []);
    facesOf.get(v).push(f);
  }
  const local = new Map(), faces = [], queue = [startFace], taken = new Set([startFace]);
  while (queue.length && faces.length < MAX_FACES) {
    const f = queue.shift();
    const corners = [F[3 * f], F[3 * f + 1], F[3 * f + 2]];
    const fresh = corners.filter((v) => !local.has(v)).length;
    if (local.size + fresh > MAX_VERTICES) continue;
    for (const v of corners) if (!local.has(v)) local.set(v, local.size);
    faces.push(corners.map((v) => local.get(v)));
    for (const v of corners) for (const g of facesOf.get(v)) if (!taken.has(g)) { taken.add(g); queue.push(g); }
  }
  const positions = new Float32Array(local.size * 3);
  for (const [v, i] of local) positions.set(V.subarray(3 * v, 3 * v + 3), 3 * i);
  return { positions, faces };
}

/** fuzz_mesh.h layout: nV-1 (u8), nF-1 (u16), param (f32), choice (u32), coordinates, indices. */
function encode({ positions, faces }, param, choice) {
  const nV = positions.length / 3, nF = faces.length;
  const out = Buffer.alloc(11 + positions.length * 5 + nF * 3 * 5);
  let p = 0;
  p = out.writeUInt8(nV - 1, p);
  p = out.writeUInt16LE(nF - 1, p);
  p = out.writeFloatLE(param, p);
  p = out.writeUInt32LE(choice, p);
  for (const x of positions) { p = out.writeUInt8(0x80, p); p = out.writeFloatLE(x, p); } // tag 0x80: a raw float follows
  for (const face of faces) for (const i of face) {
    if (i < 0xff) p = out.writeUInt8(i, p);
    else { p = out.writeUInt8(0xff, p); p = out.writeInt32LE(i, p); } // tag 0xff: a raw int follows
  }
  return out.subarray(0, p);
}

const [outDir, ...samples] = process.argv.slice(2);
if (!outDir || samples.length === 0) {
  console.error('usage: make_seeds.mjs OUT_DIR SAMPLE.glb...');
  process.exit(2);
}
mkdirSync(outDir, { recursive: true });
let written = 0;
for (const sample of samples) {
  const mesh = readGlbMesh(sample);
  const nF = mesh.F.length / 3;
  for (let k = 0; k < PATCHES_PER_SAMPLE; k++) {
    const piece = patch(mesh, Math.floor((k * nF) / PATCHES_PER_SAMPLE));
    // param: weld tolerance for repair (1e-6 as the app) or the mean-shift bandwidth (0.04); choice varies the joints.
    writeFileSync(join(outDir, `${basename(sample, '.glb')}_${k}.seed`), encode(piece, k % 2 ? 0.04 : 1e-6, 0x9e3779b9 * (k + 1) >>> 0));
    written++;
  }
}
console.log(`fuzz seeds: ${written} patches from ${samples.length} samples in ${outDir}`);
