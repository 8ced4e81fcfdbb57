// parseModel on every supported format, each file written by three's own exporter in the test.
import { Box3, Mesh, MeshStandardMaterial, Vector3, type Object3D, type Texture } from 'three';
import { describe, expect, it } from 'vitest';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { asciiFbxCube } from '../../fixtures/asciiFbx.ts';
import {
  RED, bytesOf, colorHex, colouredTriangle, file, redBox, solidPng, toGlb, toGltfWithBin, toObj, toPly, toStl,
  transformedScene,
} from '../../fixtures/testModels.ts';

function meshes(object: Object3D): Mesh[] {
  const found: Mesh[] = [];
  object.traverse((n) => {
    if ((n as Mesh).isMesh) found.push(n as Mesh);
  });
  return found;
}

function worldBounds(object: Object3D): Box3 {
  object.updateWorldMatrix(true, true);
  return new Box3().setFromObject(object);
}

function expectBounds(box: Box3, min: [number, number, number], max: [number, number, number]) {
  for (let k = 0; k < 3; k++) {
    expect(box.min.getComponent(k)).toBeCloseTo(min[k]!, 5);
    expect(box.max.getComponent(k)).toBeCloseTo(max[k]!, 5);
  }
}

describe('parseModel: glTF', () => {
  it('loads a GLB with its node transforms and materials', async () => {
    const model = await parseModel([file('scene.glb', await toGlb(transformedScene()))]);
    expect(model.format).toBe('glb');
    expect(model.fileName).toBe('scene.glb');
    expect(model.warnings).toEqual([]);
    expect(model.stats).toMatchObject({ meshes: 2, triangles: 24, vertices: 48 });
    expectBounds(worldBounds(model.object), [2, -2, -1], [6, 2, 1]);
    for (const m of meshes(model.object)) expect(colorHex(m.material)).toBe(RED);
  });

  it('loads a .gltf with its .bin and a texture dropped beside it', async () => {
    const { json, bin } = await toGltfWithBin(redBox(), 'box.bin');
    json.images = [{ uri: 'textures/skin.png' }];
    json.textures = [{ source: 0 }];
    json.materials[0].pbrMetallicRoughness.baseColorTexture = { index: 0 };
    const model = await parseModel([
      file('box.gltf', JSON.stringify(json)),
      file('box.bin', bin),
      file('skin.png', solidPng(4, 4, [0, 255, 0])),
    ]);
    expect(model.format).toBe('gltf');
    expect(model.warnings).toEqual([]);
    expect(model.stats.triangles).toBe(12);
    const material = meshes(model.object)[0]!.material as MeshStandardMaterial;
    expect(material.map).toBeTruthy();
    // In Node the image is a placeholder that records which file it came from.
    expect(((material.map as Texture).image as { src: string }).src).toMatch(/^blob:/);
  });

  it('warns about a texture that was not dropped, and still loads', async () => {
    const { json, bin } = await toGltfWithBin(redBox(), 'box.bin');
    json.images = [{ uri: 'missing.png' }];
    json.textures = [{ source: 0 }];
    json.materials[0].pbrMetallicRoughness.baseColorTexture = { index: 0 };
    const model = await parseModel([file('box.gltf', JSON.stringify(json)), file('box.bin', bin)]);
    expect(model.warnings).toEqual(['box.gltf: texture missing.png not found; drop it together with the model']);
    expect(model.stats.triangles).toBe(12);
  });

  it('reads a GLB misnamed .gltf from its content, with a warning', async () => {
    const model = await parseModel([file('actually-binary.gltf', await toGlb(redBox()))]);
    expect(model.format).toBe('glb');
    expect(model.warnings[0]).toMatch(/^actually-binary\.gltf: content is GLB/);
  });

  it('picks the model file out of a drop regardless of order', async () => {
    const { json, bin } = await toGltfWithBin(redBox(), 'box.bin');
    const model = await parseModel([file('box.bin', bin), file('readme.txt', 'hello'), file('box.gltf', JSON.stringify(json))]);
    expect(model.fileName).toBe('box.gltf');
  });
});

describe('parseModel: OBJ', () => {
  it('loads an OBJ without .mtl with the default material', async () => {
    const model = await parseModel([file('box.obj', toObj(redBox()))]);
    expect(model.format).toBe('obj');
    expect(model.stats.triangles).toBe(12);
    const material = meshes(model.object)[0]!.material as MeshStandardMaterial;
    expect(material).toBeInstanceOf(MeshStandardMaterial);
    expect(material.name).not.toBe('');
  });

  it('uses the .mtl dropped with it, and its texture', async () => {
    const obj = `mtllib box.mtl\n${toObj(redBox()).replace(/^o /m, 'usemtl Paint\no ')}`;
    const mtl = 'newmtl Paint\nKd 0.0 0.0 1.0\nmap_Kd paint.png\n';
    const model = await parseModel([file('box.obj', obj), file('box.mtl', mtl), file('paint.png', solidPng(2, 2, [0, 0, 255]))]);
    expect(model.warnings).toEqual([]);
    const material = meshes(model.object)[0]!.material as MeshStandardMaterial & { map: Texture };
    expect(material.name).toBe('Paint');
    expect(colorHex(material)).toBe(0x0000ff);
    expect(material.map).toBeTruthy();
  });

  it('warns when the .mtl it names was not dropped', async () => {
    const model = await parseModel([file('box.obj', `mtllib gone.mtl\n${toObj(redBox())}`)]);
    expect(model.warnings).toEqual(['box.obj: gone.mtl not found; using a default material']);
  });
});

describe('parseModel: FBX', () => {
  it('loads an ASCII FBX 7.4 cube with its material and translation', async () => {
    const model = await parseModel([file('cube.fbx', asciiFbxCube(1, [3, 0, 0]))]);
    expect(model.format).toBe('fbx');
    expect(model.stats.triangles).toBe(12); // 6 quads, triangulated
    expectBounds(worldBounds(model.object), [2, -1, -1], [4, 1, 1]);
    expect(colorHex(meshes(model.object)[0]!.material)).toBe(0xcc3333);
  });
});

describe('parseModel: STL and PLY', () => {
  for (const binary of [true, false]) {
    it(`loads a ${binary ? 'binary' : 'ASCII'} STL with the default material`, async () => {
      const model = await parseModel([file('box.stl', toStl(transformedScene(), binary))]);
      expect(model.format).toBe('stl');
      expect(model.stats.triangles).toBe(24);
      expectBounds(worldBounds(model.object), [2, -2, -1], [6, 2, 1]);
      expect(meshes(model.object)[0]!.material).toBeInstanceOf(MeshStandardMaterial);
    });

    it(`loads a ${binary ? 'binary' : 'ASCII'} PLY and keeps its vertex colours`, async () => {
      const model = await parseModel([file('tri.ply', toPly(colouredTriangle(), binary))]);
      expect(model.format).toBe('ply');
      expect(model.stats.triangles).toBe(1);
      const mesh = meshes(model.object)[0]!;
      expect((mesh.material as MeshStandardMaterial).vertexColors).toBe(true);
      const color = mesh.geometry.getAttribute('color');
      expect([color.getX(1), color.getY(1), color.getZ(1)].map((c) => Math.round(c))).toEqual([0, 1, 0]);
      expect(mesh.geometry.getAttribute('normal')).toBeTruthy();
    });
  }

  it('does not mind upper-case extensions', async () => {
    const model = await parseModel([file('BOX.STL', toStl(redBox(), true))]);
    expect(model.format).toBe('stl');
    expect(new Box3().setFromObject(model.object).getSize(new Vector3()).toArray()).toEqual([2, 2, 2]);
  });

  it('accepts bytes of a text format from any ArrayBuffer', async () => {
    expect((await parseModel([{ name: 'a.obj', data: bytesOf('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n') }])).stats.triangles).toBe(1);
  });
});
