// extractMesh: world-space merge, welding of unindexed geometry, bind pose of skinned meshes.
import {
  Bone, BoxGeometry, BufferAttribute, BufferGeometry, Float32BufferAttribute, Group, InterleavedBuffer, InterleavedBufferAttribute,
  Mesh, MeshBasicMaterial, Object3D, Skeleton, SkinnedMesh, Uint16BufferAttribute, Vector3, type Matrix4,
} from 'three';
import { describe, expect, it } from 'vitest';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { file, toGlb, toStl, transformedScene } from '../../fixtures/testModels.ts';

function bounds(positions: Float32Array): { min: number[]; max: number[] } {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3]!, positions[i]!);
    max[i % 3] = Math.max(max[i % 3]!, positions[i]!);
  }
  return { min, max };
}

function signedVolume(positions: Float32Array, faces: Int32Array): number {
  let v = 0;
  for (let t = 0; t < faces.length; t += 3) {
    const [a, b, c] = [faces[t]! * 3, faces[t + 1]! * 3, faces[t + 2]! * 3];
    const [ax, ay, az, bx, by, bz, cx, cy, cz] = [a, a + 1, a + 2, b, b + 1, b + 2, c, c + 1, c + 2].map((k) => positions[k]!);
    v += (ax! * (by! * cz! - bz! * cy!) - ay! * (bx! * cz! - bz! * cx!) + az! * (bx! * cy! - by! * cx!)) / 6;
  }
  return v;
}

/** extractMesh as it was before the typed-array rewrite (string-keyed weld, JS arrays): the oracle. */
function referenceExtract(object: Object3D, weldAll: boolean) {
  object.updateWorldMatrix(true, true);
  const meshes: Mesh[] = [];
  const visit = (node: Object3D) => {
    if (!node.visible) return;
    if ((node as Mesh).isMesh && (node as Mesh).geometry?.getAttribute('position')) {
      const g = (node as Mesh).geometry as BufferGeometry;
      if ((g.getIndex()?.count ?? g.getAttribute('position').count) >= 3) meshes.push(node as Mesh);
    }
    for (const child of node.children) visit(child);
  };
  visit(object);
  const positions: number[] = [];
  const indices: number[] = [];
  const parts: { vertexOffset: number; vertexCount: number; triangleOffset: number; triangleCount: number; vertexMap: Uint32Array }[] = [];
  const p = new Vector3();
  for (const mesh of meshes) {
    const g = mesh.geometry as BufferGeometry;
    const m: Matrix4 = mesh.matrixWorld;
    const position = g.getAttribute('position');
    const weld = weldAll || g.getIndex() === null;
    const vertexOffset = positions.length / 3, triangleOffset = indices.length / 3;
    const map = new Uint32Array(position.count);
    const seen = new Map<string, number>();
    let next = 0;
    for (let i = 0; i < position.count; i++) {
      const x = position.getX(i) + 0, y = position.getY(i) + 0, z = position.getZ(i) + 0;
      if (weld) {
        const key = `${x},${y},${z}`;
        const existing = seen.get(key);
        if (existing !== undefined) { map[i] = existing + vertexOffset; continue; }
        seen.set(key, next);
      }
      p.set(x, y, z).applyMatrix4(m);
      positions.push(p.x, p.y, p.z);
      map[i] = vertexOffset + next++;
    }
    const index = g.getIndex();
    const count = index ? index.count : position.count;
    const flip = m.determinant() < 0;
    for (let t = 0; t + 2 < count; t += 3) {
      const [a, b, c] = [t, t + 1, t + 2].map((k) => map[index ? index.getX(k) : k]!) as [number, number, number];
      if (a === b || b === c || a === c) continue;
      if (flip) indices.push(a, c, b);
      else indices.push(a, b, c);
    }
    parts.push({ vertexOffset, vertexCount: positions.length / 3 - vertexOffset, triangleOffset, triangleCount: indices.length / 3 - triangleOffset, vertexMap: map });
  }
  return { positions: new Float32Array(positions), faces: new Int32Array(indices), parts };
}

/** A seeded soup of triangles over a small grid of positions: many exact duplicates, some -0. */
function duplicatedGeometry(seed: number, triangles: number, indexed: boolean): BufferGeometry {
  let s = seed;
  const rand = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const coordinate = () => [-0, 0, 0.1, -0.25, 1 / 3, 7, -1e-7][Math.floor(rand() * 7)]!;
  const corners = 3 * triangles;
  const xyz = new Float32Array(3 * corners).map(coordinate);
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(xyz, 3));
  if (indexed) g.setIndex(Array.from({ length: corners }, () => Math.floor(rand() * corners)));
  return g;
}

describe('extractMesh', () => {
  it('gives exactly what the string-keyed weld gave, for every kind of geometry', () => {
    const root = new Group();
    const soup = new Mesh(duplicatedGeometry(1, 400, false));
    soup.position.set(1, 2, 3);
    const indexed = new Mesh(duplicatedGeometry(2, 300, true));
    indexed.rotation.set(0.3, 1.1, -0.4);
    const mirrored = new Mesh(duplicatedGeometry(3, 200, false));
    mirrored.scale.set(-2, 1, 1);
    // Interleaved positions and quantised (normalised int16) positions, both indexed.
    const interleaved = new BufferGeometry();
    const buffer = new InterleavedBuffer(new Float32Array(Array.from({ length: 6 * 60 }, (_, i) => (i % 6 < 3 ? [0, 1, -0, 2][(i * 7) % 4]! : 5))), 6);
    interleaved.setAttribute('position', new InterleavedBufferAttribute(buffer, 3, 0));
    interleaved.setIndex(Array.from({ length: 90 }, (_, i) => (i * 13) % 60));
    const quantised = new BufferGeometry();
    quantised.setAttribute('position', new BufferAttribute(new Int16Array(Array.from({ length: 3 * 50 }, (_, i) => [0, 32767, -32767, 100][(i * 5) % 4]!)), 3, true));
    quantised.setIndex(Array.from({ length: 120 }, (_, i) => (i * 7) % 50));
    const inside = new Group();
    inside.position.set(0, -1, 0);
    inside.add(new Mesh(interleaved), new Mesh(quantised));
    root.add(soup, indexed, mirrored, inside);
    for (const weld of ['unindexed', 'all'] as const) {
      const got = extractMesh(root, { weld });
      const want = referenceExtract(root, weld === 'all');
      expect(got.positions).toEqual(want.positions);
      expect(got.faces).toEqual(want.faces);
      expect(got.parts.map(({ mesh: _, ...rest }) => rest)).toEqual(want.parts);
    }
    // The soup really welds: far fewer vertices than corners.
    expect(extractMesh(soup).positions.length / 3).toBeLessThan(400);
  });


  it('merges meshes in world space, keeping indexed vertices', async () => {
    const { object } = await parseModel([file('scene.glb', await toGlb(transformedScene()))]);
    const mesh = extractMesh(object);
    expect(mesh.positions.length).toBe(48 * 3);
    expect(mesh.faces.length).toBe(24 * 3);
    const b = bounds(mesh.positions);
    [2, -2, -1].forEach((v, k) => expect(b.min[k]).toBeCloseTo(v, 5));
    [6, 2, 1].forEach((v, k) => expect(b.max[k]).toBeCloseTo(v, 5));
    expect(mesh.parts.map((p) => [p.vertexOffset, p.vertexCount, p.triangleOffset, p.triangleCount])).toEqual([
      [0, 24, 0, 12], [24, 24, 12, 12],
    ]);
    expect(mesh.parts[1]!.vertexMap[0]).toBe(24);
    expect(Math.max(...mesh.faces)).toBe(47);
    // Outward-facing triangles: a closed mesh's signed volume is its volume (2x4x2 + 2x2x2).
    expect(signedVolume(mesh.positions, mesh.faces)).toBeCloseTo(16 + 8, 4);
  });

  it("welds an STL's unindexed triangles into a connected mesh", async () => {
    const { object } = await parseModel([file('scene.stl', toStl(transformedScene(), true))]);
    const mesh = extractMesh(object);
    expect(mesh.positions.length / 3).toBe(16); // 8 corners per box
    expect(mesh.faces.length / 3).toBe(24);
    expect(mesh.parts[0]!.vertexMap.length).toBe(72);
    expect(signedVolume(mesh.positions, mesh.faces)).toBeCloseTo(24, 4);
  });

  it("welds everything with weld: 'all'", () => {
    const mesh = extractMesh(new Mesh(new BoxGeometry(1, 1, 1)), { weld: 'all' });
    expect(mesh.positions.length / 3).toBe(8);
    expect(mesh.faces.length / 3).toBe(12);
  });

  it('drops triangles that welding collapses, and skips lines, points and hidden meshes', () => {
    const geometry = new BufferGeometry();
    // Two triangles, the second degenerate (two corners at the same place).
    geometry.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1], 3));
    const root = new Group();
    root.add(new Mesh(geometry));
    const hidden = new Mesh(new BoxGeometry());
    hidden.visible = false;
    root.add(hidden);
    const mesh = extractMesh(root);
    expect(Array.from(mesh.faces)).toEqual([0, 1, 2]);
    expect(mesh.positions.length / 3).toBe(4);
    expect(mesh.parts).toHaveLength(1);
  });

  it('keeps faces outward under a mirroring transform', () => {
    const box = new Mesh(new BoxGeometry(2, 2, 2));
    box.scale.set(-1, 1, 1);
    const mesh = extractMesh(box);
    expect(signedVolume(mesh.positions, mesh.faces)).toBeCloseTo(8, 5);
  });

  it('takes a posed skinned mesh in its bind pose', () => {
    // A 1 x 2 column of two bones; the upper bone is then bent 90 degrees.
    const geometry = new BufferGeometry();
    const positions = [0, 0, 0, 1, 0, 0, 0, 2, 0, 1, 2, 0];
    geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    geometry.setIndex([0, 1, 2, 1, 3, 2]);
    geometry.setAttribute('skinIndex', new Uint16BufferAttribute([0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0], 4));
    geometry.setAttribute('skinWeight', new BufferAttribute(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), 4));
    const root = new Bone();
    const upper = new Bone();
    upper.position.y = 1;
    root.add(upper);
    const skinned = new SkinnedMesh(geometry, new MeshBasicMaterial());
    skinned.add(root);
    skinned.position.set(10, 0, 0);
    skinned.updateMatrixWorld(true);
    skinned.bind(new Skeleton([root, upper]));
    upper.rotation.z = Math.PI / 2;
    skinned.updateMatrixWorld(true);
    const posed = skinned.getVertexPosition(2, new Vector3());
    expect(posed.y).toBeCloseTo(1, 5); // really deformed...

    const mesh = extractMesh(skinned);
    expect(Array.from(mesh.positions)).toEqual(positions.map((v, i) => (i % 3 === 0 ? v + 10 : v))); // ...but not here
  });
});
