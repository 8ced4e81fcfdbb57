// Textures through exportGlb in Node, where no canvas can re-encode images: the original image
// bytes are embedded (captured at load by installNodeExportPolyfills), otherwise the texture is
// dropped with a warning; the export never fails for a texture.
import { MeshStandardMaterial, Texture, type Mesh, type Object3D } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { buildSkinnedObject } from '../../../web/src/export/buildSkinnedObject.ts';
import { exportGlb } from '../../../web/src/export/exportGlb.ts';
import { installNodeExportPolyfills } from '../../../web/src/export/nodeExportPolyfills.ts';
import { formatIssues, validateGlb } from '../../../web/src/export/validateGlb.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { file, redBox, solidPng, toGltfWithBin, toObj } from '../../fixtures/testModels.ts';
import { chainRig, cylinderModel } from './exportFixtures.ts';

beforeAll(() => installNodeExportPolyfills());

interface Glb {
  json: Record<string, any>;
  bin: Uint8Array;
}

function readGlb(glb: ArrayBuffer): Glb {
  const view = new DataView(glb);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, jsonLength)));
  const binLength = view.getUint32(20 + jsonLength, true);
  return { json, bin: new Uint8Array(glb, 28 + jsonLength, binLength) };
}

/** Whether image `image` of the GLB holds exactly `bytes` (GLTFExporter pads views to 4 bytes). */
function holdsBytes({ json, bin }: Glb, image: number, bytes: ArrayBuffer): boolean {
  const view = json.bufferViews[json.images[image].bufferView];
  const stored = Buffer.from(bin.subarray(view.byteOffset ?? 0, (view.byteOffset ?? 0) + view.byteLength));
  const padding = stored.subarray(bytes.byteLength);
  return stored.subarray(0, bytes.byteLength).equals(Buffer.from(bytes)) && padding.length < 4 && padding.every((b) => b === 0);
}

async function rigAndExport(object: Object3D): Promise<{ glb: ArrayBuffer; warnings: string[] }> {
  const { group } = buildSkinnedObject(object, chainRig(object, { joints: 3, k: 2 }), { extracted: extractMesh(object) });
  const warnings: string[] = [];
  const glb = await exportGlb(group, { warnings });
  const report = await validateGlb(glb);
  expect(report.errors, formatIssues(report.messages)).toBe(0);
  return { glb, warnings };
}

describe('exportGlb textures in Node', () => {
  it('embeds the original image of a glTF texture byte for byte', async () => {
    const png = solidPng(4, 4, [0, 200, 0]);
    const { json, bin } = await toGltfWithBin(redBox(), 'box.bin');
    json.images = [{ uri: 'skin.png' }];
    json.textures = [{ source: 0 }];
    json.materials[0].pbrMetallicRoughness.baseColorTexture = { index: 0 };
    const model = await parseModel([file('box.gltf', JSON.stringify(json)), file('box.bin', bin), file('skin.png', png)]);

    const { glb, warnings } = await rigAndExport(model.object);
    expect(warnings).toEqual([]);
    const out = readGlb(glb);
    expect(out.json.images).toEqual([expect.objectContaining({ mimeType: 'image/png' })]);
    expect(out.json.materials[0].pbrMetallicRoughness.baseColorTexture.index).toBe(0);
    expect(out.json.materials[0].pbrMetallicRoughness.baseColorTexture.extensions).toBeUndefined();
    expect(holdsBytes(out, 0, png)).toBe(true);
  });

  it("flips an OBJ texture (three's flipY) with KHR_texture_transform instead of re-encoding it", async () => {
    const obj = `mtllib box.mtl\n${toObj(redBox()).replace(/^o /m, 'usemtl Paint\no ')}`;
    const mtl = 'newmtl Paint\nKd 1 1 1\nmap_Kd paint.png\n';
    const png = solidPng(2, 2, [0, 0, 255]);
    const model = await parseModel([file('box.obj', obj), file('box.mtl', mtl), file('paint.png', png)]);

    const { glb, warnings } = await rigAndExport(model.object);
    expect(warnings).toEqual([]);
    const out = readGlb(glb);
    const texture = out.json.materials[0].pbrMetallicRoughness.baseColorTexture;
    expect(texture.extensions.KHR_texture_transform).toEqual({ offset: [0, 1], scale: [1, -1] });
    expect(out.json.extensionsUsed).toContain('KHR_texture_transform');
    expect(holdsBytes(out, 0, png)).toBe(true);
    // The model's own texture is untouched.
    const material = (model.object.getObjectByProperty('isMesh', true) as Mesh).material as MeshStandardMaterial;
    expect(material.map!.flipY).toBe(true);
  });

  it('drops textures it cannot write, with a warning, and still writes a valid file', async () => {
    const source = cylinderModel();
    const mesh = source.children[0] as Mesh;
    const placeholder = { width: 8, height: 8 }; // an image whose file is unknown
    mesh.material = new MeshStandardMaterial({
      name: 'painted',
      map: new Texture(placeholder as unknown as HTMLImageElement),
      metalnessMap: new Texture(placeholder as unknown as HTMLImageElement),
      roughnessMap: new Texture({ width: 8, height: 8 } as unknown as HTMLImageElement),
    });
    const { glb, warnings } = await rigAndExport(source);
    expect(warnings).toEqual([
      'painted: separate metalness and roughness maps dropped (packing them needs a browser)',
      "painted: map dropped (its image cannot be re-encoded outside a browser and its original file is not known)",
    ]);
    const out = readGlb(glb);
    expect(out.json.images).toBeUndefined();
    expect(out.json.materials[0].name).toBe('painted');
    expect((mesh.material as MeshStandardMaterial).map).toBeTruthy();
  });
});
