/**
 * The synthetic scenes of the native core benchmark (wasm/tools/rignet_core_bench.cpp, built from
 * wasm/tests/fixtures.h), rebuilt vertex for vertex here so `rignet bench core` times the wasm core
 * on exactly the inputs the native binary times: rows of the two line up.
 * - "sphere": a UV sphere of diameter 1 centred at (0, 0.5, 0), 40 joints in a chain up its axis;
 * - "limbs": 13 capped cylinders (radius 0.05, length 0.45) radiating from (0, 0.5, 0) along
 *   Fibonacci-sphere directions; a root and 3 joints along each limb (40 joints).
 */
import type { TriangleMesh } from '../base/types';

export interface BenchScene {
  name: 'sphere' | 'limbs';
  mesh: TriangleMesh;
  joints: Float32Array;
  parents: Int32Array;
}

class MeshBuilder {
  readonly V: number[] = [];
  readonly F: number[] = [];
  get nV(): number {
    return this.V.length / 3;
  }
  vertex(x: number, y: number, z: number): number {
    this.V.push(Math.fround(x), Math.fround(y), Math.fround(z));
    return this.nV - 1;
  }
  face(a: number, b: number, c: number): void {
    this.F.push(a, b, c);
  }
  mesh(): TriangleMesh {
    return { positions: new Float32Array(this.V), faces: new Int32Array(this.F) };
  }
}

/** fixtures.h uv_sphere. */
function uvSphere(m: MeshBuilder, rings: number, segments: number, r: number, cx: number, cy: number, cz: number): void {
  const top = m.vertex(cx, cy + r, cz);
  for (let i = 1; i < rings; i++) {
    const theta = (Math.PI * i) / rings;
    for (let j = 0; j < segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      m.vertex(cx + r * Math.sin(theta) * Math.cos(phi), cy + r * Math.cos(theta), cz + r * Math.sin(theta) * Math.sin(phi));
    }
  }
  const bottom = m.vertex(cx, cy - r, cz);
  const at = (ring: number, seg: number) => 1 + (ring - 1) * segments + (seg % segments);
  for (let j = 0; j < segments; j++) m.face(top, at(1, j + 1), at(1, j));
  for (let i = 1; i < rings - 1; i++) {
    for (let j = 0; j < segments; j++) {
      m.face(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.face(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  for (let j = 0; j < segments; j++) m.face(bottom, at(rings - 1, j), at(rings - 1, j + 1));
}

/** fixtures.h cylinder: capped, radius r about the y axis from y0 to y1 (positions in doubles). */
function cylinder(r: number, y0: number, y1: number, segments: number, rings: number): { V: number[]; F: number[] } {
  const V: number[] = [], F: number[] = [];
  for (let k = 0; k <= rings; k++) {
    for (let j = 0; j < segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      V.push(r * Math.cos(phi), y0 + ((y1 - y0) * k) / rings, r * Math.sin(phi));
    }
  }
  const at = (k: number, j: number) => k * segments + (j % segments);
  for (let k = 0; k < rings; k++) {
    for (let j = 0; j < segments; j++) {
      F.push(at(k, j), at(k + 1, j + 1), at(k, j + 1));
      F.push(at(k, j), at(k + 1, j), at(k + 1, j + 1));
    }
  }
  const bottom = V.length / 3;
  V.push(0, y0, 0);
  const top = V.length / 3;
  V.push(0, y1, 0);
  for (let j = 0; j < segments; j++) {
    F.push(bottom, at(0, j), at(0, j + 1));
    F.push(top, at(rings, j + 1), at(rings, j));
  }
  // The C++ fixture stores float32: round as it does before the limbs transform reads them back.
  return { V: V.map(Math.fround), F };
}

export function sphereScene(rings: number, segments: number): BenchScene {
  const m = new MeshBuilder();
  uvSphere(m, rings, segments, 0.5, 0, 0.5, 0);
  const joints: number[] = [], parents: number[] = [];
  for (let j = 0; j < 40; j++) {
    joints.push(0, Math.fround(0.05 + (0.9 * j) / 39), 0);
    parents.push(j - 1);
  }
  return { name: 'sphere', mesh: m.mesh(), joints: new Float32Array(joints), parents: new Int32Array(parents) };
}

export function limbsScene(segments: number, rings: number): BenchScene {
  const m = new MeshBuilder();
  const joints: number[] = [0, 0.5, 0], parents: number[] = [-1];
  const limbs = 13;
  for (let l = 0; l < limbs; l++) {
    const y = 1 - (2 * (l + 0.5)) / limbs, rad = Math.sqrt(1 - y * y);
    const phi = l * 2.399963229728653;
    const d = [rad * Math.cos(phi), y, rad * Math.sin(phi)];
    const a = [-d[2], 0, d[0]];
    let n = Math.sqrt(a[0] * a[0] + a[2] * a[2]);
    if (n < 1e-9) [a[0], a[2], n] = [1, 0, 1];
    a[0] /= n;
    a[2] /= n;
    const b = [d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]];
    const c = cylinder(0.05, 0, 0.45, segments, rings);
    const offset = m.nV;
    for (let v = 0; v < c.V.length / 3; v++) {
      const x = c.V[3 * v], h = c.V[3 * v + 1], z = c.V[3 * v + 2];
      m.vertex(x * a[0] + h * d[0] + z * b[0], 0.5 + x * a[1] + h * d[1] + z * b[1], x * a[2] + h * d[2] + z * b[2]);
    }
    for (const i of c.F) m.F.push(i + offset);
    for (let k = 1; k <= 3; k++) {
      const t = 0.14 * k;
      joints.push(t * d[0], 0.5 + t * d[1], t * d[2]);
      parents.push(k === 1 ? 0 : parents.length - 1);
    }
  }
  return { name: 'limbs', mesh: m.mesh(), joints: new Float32Array(joints), parents: new Int32Array(parents) };
}

/** The native benchmark's four scenes, in its order: ~5K then ~50K vertices. */
export function benchScenes(): BenchScene[] {
  return [sphereScene(50, 100), limbsScene(24, 15), sphereScene(158, 316), limbsScene(64, 60)];
}
