/**
 * Deterministic benchmark inputs of a chosen vertex count, made from a built-in sample with no
 * external data: quadric simplification (rn_simplify) to go down; midpoint subdivision (every
 * triangle into four, one new vertex per edge) until the count passes the target, then
 * simplification to the target, to go up. The same input gives the same mesh on every machine.
 *
 * Making the 100K input means simplifying a 320K-vertex subdivision: that alone grows the wasm
 * core's heap (which never shrinks) by ~120 MiB, more than rigging the result needs. So the bench
 * builds its inputs in a process it does not measure and hands them over as bytes (encodeMesh /
 * decodeMesh): the measured process holds only what the pipeline itself uses.
 */
import type { TriangleMesh } from '../base/types';
import type { RignetCore } from '../core/rignetCore';

/** Targets of `rignet bench` (vertices). */
export const BENCH_SIZES = [1000, 5000, 20000, 100000];

/** A mesh within this fraction of the target is used as it is. */
const CLOSE_ENOUGH = 0.05;

/** Loop-free midpoint subdivision: #V + #E vertices, 4 #F faces, the surface unchanged. */
export function midpointSubdivide(mesh: TriangleMesh): TriangleMesh {
  const nV = mesh.positions.length / 3, nF = mesh.faces.length / 3;
  const midpoint = new Map<number, number>();
  const positions: number[] = Array.from(mesh.positions);
  // Edge key: (lo, hi) packed in one exact double (vertex indices stay far below 2^26).
  const mid = (a: number, b: number): number => {
    const key = a < b ? a * 67108864 + b : b * 67108864 + a;
    let m = midpoint.get(key);
    if (m === undefined) {
      m = positions.length / 3;
      for (let c = 0; c < 3; c++) positions.push((mesh.positions[3 * a + c] + mesh.positions[3 * b + c]) / 2);
      midpoint.set(key, m);
    }
    return m;
  };
  if (nV >= 67108864) throw new Error('midpointSubdivide: too many vertices');
  const faces = new Int32Array(12 * nF);
  for (let f = 0; f < nF; f++) {
    const a = mesh.faces[3 * f], b = mesh.faces[3 * f + 1], c = mesh.faces[3 * f + 2];
    const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    faces.set([a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca], 12 * f);
  }
  return { positions: new Float32Array(positions), faces };
}

/** The sample at about `target` vertices (within CLOSE_ENOUGH, or exactly after simplification). */
export function meshOfSize(core: RignetCore, sample: TriangleMesh, target: number): TriangleMesh {
  let mesh = sample;
  const count = (m: TriangleMesh) => m.positions.length / 3;
  while (count(mesh) < target * (1 - CLOSE_ENOUGH)) mesh = midpointSubdivide(mesh);
  if (Math.abs(count(mesh) - target) <= CLOSE_ENOUGH * target) return mesh;
  return core.simplify(mesh.positions, mesh.faces, target);
}

/** Bytes of a mesh: #V and #F (int32), then the positions (float32) and faces (int32), little-endian. */
export function encodeMesh(mesh: TriangleMesh): Uint8Array {
  const nV = mesh.positions.length / 3, nF = mesh.faces.length / 3;
  const bytes = new Uint8Array(8 + 12 * nV + 12 * nF);
  const view = new DataView(bytes.buffer);
  view.setInt32(0, nV, true);
  view.setInt32(4, nF, true);
  for (let i = 0; i < 3 * nV; i++) view.setFloat32(8 + 4 * i, mesh.positions[i]!, true);
  for (let i = 0; i < 3 * nF; i++) view.setInt32(8 + 12 * nV + 4 * i, mesh.faces[i]!, true);
  return bytes;
}

/** encodeMesh's bytes back to a mesh (fresh arrays). */
export function decodeMesh(bytes: ArrayBuffer | Uint8Array): TriangleMesh {
  const u8 = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const view = new DataView(u8.buffer, u8.byteOffset, u8.byteLength);
  if (u8.byteLength < 8) throw new Error('decodeMesh: too short');
  const nV = view.getInt32(0, true), nF = view.getInt32(4, true);
  if (nV < 0 || nF < 0 || u8.byteLength !== 8 + 12 * nV + 12 * nF) throw new Error(`decodeMesh: ${u8.byteLength} bytes do not hold ${nV} vertices and ${nF} faces`);
  const positions = new Float32Array(3 * nV), faces = new Int32Array(3 * nF);
  for (let i = 0; i < 3 * nV; i++) positions[i] = view.getFloat32(8 + 4 * i, true);
  for (let i = 0; i < 3 * nF; i++) faces[i] = view.getInt32(8 + 12 * nV + 4 * i, true);
  return { positions, faces };
}

/**
 * A mesh as a .glb file as a modelling tool would write it: one node, one mesh with positions,
 * area-weighted vertex normals and uint32 indices, one plain material. What the bench drops on
 * the app (the app path: load, rig, show), made outside the measured browser.
 */
export function meshGlb(mesh: TriangleMesh, name = 'bench'): Uint8Array {
  const nV = mesh.positions.length / 3, nF = mesh.faces.length / 3;
  const p = mesh.positions, f = mesh.faces;
  const normals = new Float32Array(3 * nV);
  for (let t = 0; t < nF; t++) {
    const a = 3 * f[3 * t]!, b = 3 * f[3 * t + 1]!, c = 3 * f[3 * t + 2]!;
    const ux = p[b]! - p[a]!, uy = p[b + 1]! - p[a + 1]!, uz = p[b + 2]! - p[a + 2]!;
    const vx = p[c]! - p[a]!, vy = p[c + 1]! - p[a + 1]!, vz = p[c + 2]! - p[a + 2]!;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) {
      normals[v] += nx;
      normals[v + 1] += ny;
      normals[v + 2] += nz;
    }
  }
  for (let v = 0; v < 3 * nV; v += 3) {
    const l = Math.hypot(normals[v]!, normals[v + 1]!, normals[v + 2]!);
    if (l > 0) for (let c = 0; c < 3; c++) normals[v + c]! /= l;
    else normals[v + 1] = 1;
  }
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < 3 * nV; i++) {
    min[i % 3] = Math.min(min[i % 3]!, p[i]!);
    max[i % 3] = Math.max(max[i % 3]!, p[i]!);
  }
  const views = [p, normals, Uint32Array.from(f)];
  const json = {
    asset: { version: '2.0', generator: 'rignet bench' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name }],
    materials: [{ name: 'material', pbrMetallicRoughness: { baseColorFactor: [0.8, 0.8, 0.8, 1], metallicFactor: 0, roughnessFactor: 0.8 } }],
    meshes: [{ name, primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material: 0 }] }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: nV, type: 'VEC3', min, max },
      { bufferView: 1, componentType: 5126, count: nV, type: 'VEC3' },
      { bufferView: 2, componentType: 5125, count: 3 * nF, type: 'SCALAR' },
    ],
    bufferViews: views.map((_, i) => ({
      buffer: 0,
      byteOffset: views.slice(0, i).reduce((s, v) => s + v.byteLength, 0),
      byteLength: views[i]!.byteLength,
      ...(i < 2 ? { target: 34962 } : { target: 34963 }),
    })),
    buffers: [{ byteLength: views.reduce((s, v) => s + v.byteLength, 0) }],
  };
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = Math.ceil(text.byteLength / 4) * 4;
  const binLength = json.buffers[0]!.byteLength; // a multiple of 4: float32 and uint32 only
  const out = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // 'glTF'
  view.setUint32(4, 2, true);
  view.setUint32(8, out.byteLength, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(text, 20);
  out.fill(0x20, 20 + text.byteLength, 20 + jsonLength);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true); // 'BIN\0'
  let at = 28 + jsonLength;
  for (const v of views) {
    out.set(new Uint8Array(v.buffer, v.byteOffset, v.byteLength), at);
    at += v.byteLength;
  }
  return out;
}
