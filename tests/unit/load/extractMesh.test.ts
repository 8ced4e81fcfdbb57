// extractMesh: world-space merge, welding of unindexed geometry, bind pose of skinned meshes.
import {
  Bone, BoxGeometry, BufferAttribute, BufferGeometry, Float32BufferAttribute, Group, Mesh, MeshBasicMaterial, Skeleton,
  SkinnedMesh, Uint16BufferAttribute, Vector3,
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

function signedVolume(positions: Float32Array, indices: Uint32Array): number {
  let v = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t]! * 3, indices[t + 1]! * 3, indices[t + 2]! * 3];
    const [ax, ay, az, bx, by, bz, cx, cy, cz] = [a, a + 1, a + 2, b, b + 1, b + 2, c, c + 1, c + 2].map((k) => positions[k]!);
    v += (ax! * (by! * cz! - bz! * cy!) - ay! * (bx! * cz! - bz! * cx!) + az! * (bx! * cy! - by! * cx!)) / 6;
  }
  return v;
}

describe('extractMesh', () => {
  it('merges meshes in world space, keeping indexed vertices', async () => {
    const { object } = await parseModel([file('scene.glb', await toGlb(transformedScene()))]);
    const mesh = extractMesh(object);
    expect(mesh.positions.length).toBe(48 * 3);
    expect(mesh.indices.length).toBe(24 * 3);
    const b = bounds(mesh.positions);
    [2, -2, -1].forEach((v, k) => expect(b.min[k]).toBeCloseTo(v, 5));
    [6, 2, 1].forEach((v, k) => expect(b.max[k]).toBeCloseTo(v, 5));
    expect(mesh.parts.map((p) => [p.vertexOffset, p.vertexCount, p.triangleOffset, p.triangleCount])).toEqual([
      [0, 24, 0, 12], [24, 24, 12, 12],
    ]);
    expect(mesh.parts[1]!.vertexMap[0]).toBe(24);
    expect(Math.max(...mesh.indices)).toBe(47);
    // Outward-facing triangles: a closed mesh's signed volume is its volume (2x4x2 + 2x2x2).
    expect(signedVolume(mesh.positions, mesh.indices)).toBeCloseTo(16 + 8, 4);
  });

  it("welds an STL's unindexed triangles into a connected mesh", async () => {
    const { object } = await parseModel([file('scene.stl', toStl(transformedScene(), true))]);
    const mesh = extractMesh(object);
    expect(mesh.positions.length / 3).toBe(16); // 8 corners per box
    expect(mesh.indices.length / 3).toBe(24);
    expect(mesh.parts[0]!.vertexMap.length).toBe(72);
    expect(signedVolume(mesh.positions, mesh.indices)).toBeCloseTo(24, 4);
  });

  it("welds everything with weld: 'all'", () => {
    const mesh = extractMesh(new Mesh(new BoxGeometry(1, 1, 1)), { weld: 'all' });
    expect(mesh.positions.length / 3).toBe(8);
    expect(mesh.indices.length / 3).toBe(12);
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
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2]);
    expect(mesh.positions.length / 3).toBe(4);
    expect(mesh.parts).toHaveLength(1);
  });

  it('keeps faces outward under a mirroring transform', () => {
    const box = new Mesh(new BoxGeometry(2, 2, 2));
    box.scale.set(-1, 1, 1);
    const mesh = extractMesh(box);
    expect(signedVolume(mesh.positions, mesh.indices)).toBeCloseTo(8, 5);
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
