// Model files that name files outside the drop (https://, //host, file:///, ../../, absolute
// paths): parseModel serves each name from the dropped files or from an empty data: URL, and
// every URL that reaches fetch or an image is blob: or data:. A .gltf whose geometry is in an
// outside buffer fails, naming it, before anything is fetched. The browser side (the built app,
// its workers, the CSP) is tests/e2e/noEgress.test.ts.
import { ImageLoader, type Material, type Mesh, type Object3D, type Texture } from 'three';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import type { TriangleMesh } from '../../../web/src/base/types.ts';
import { parseModel, type ModelFile } from '../../../web/src/load/loadModel.ts';
import { OUTSIDE_URIS, fbxFile, gltfFile, objDrop, tinyPng, type DroppedFile } from '../../fixtures/externalReferences.ts';

// A unit cube: 8 corners, 12 triangles.
const CUBE: TriangleMesh = {
  positions: Float32Array.from([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]),
  faces: Int32Array.from([0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3]),
};

const asModelFiles = (files: DroppedFile[]): ModelFile[] => files.map((f) => ({ name: f.name, data: f.data.slice().buffer }));

/** The material slots that hold a texture, over the whole model. */
function textureSlots(object: Object3D): string[] {
  const slots: string[] = [];
  object.traverse((node) => {
    const material = (node as Mesh).material as Material | undefined;
    if (!material || Array.isArray(material)) return;
    for (const [slot, value] of Object.entries(material)) if ((value as Texture | null)?.isTexture) slots.push(slot);
  });
  return slots;
}
const skinPng: DroppedFile = { name: 'skin.png', data: tinyPng() };

describe('names outside the drop are never requested', () => {
  const requested: string[] = [];
  const realLoad = ImageLoader.prototype.load;

  beforeEach(() => {
    requested.length = 0;
    const realFetch = globalThis.fetch;
    vi.spyOn(globalThis, 'fetch').mockImplementation((input, init) => {
      requested.push(input instanceof Request ? input.url : String(input));
      return realFetch(input, init);
    });
    // In Node an image "loads" as a placeholder whose src is the URL it would have been read from.
    ImageLoader.prototype.load = function (...args: Parameters<typeof realLoad>) {
      const image = realLoad.apply(this, args);
      requested.push(image.src);
      return image;
    };
  });

  afterEach(() => {
    vi.restoreAllMocks();
    ImageLoader.prototype.load = realLoad;
  });

  const onlyLocal = () => expect(requested.filter((url) => !/^(blob|data):/.test(url))).toEqual([]);

  it('a .gltf with outside images loads, the dropped skin.png standing in for .../skin.png', async () => {
    const model = await parseModel(asModelFiles([gltfFile('images.gltf', CUBE, { imageUris: OUTSIDE_URIS }), skinPng]));
    expect(model.stats.triangles).toBe(12);
    onlyLocal();
    expect(requested.filter((url) => url.startsWith('blob:'))).toHaveLength(1);
    expect(model.warnings).toEqual(OUTSIDE_URIS.slice(1).map((uri) => `images.gltf: texture ${uri} not found; drop it together with the model`));
    // The textures of names not dropped are taken off the material (three would draw them black).
    expect(textureSlots(model.object)).toEqual(['map']);
  });

  it.each(['https://example.com/geometry.bin', 'file:///etc/passwd', '../../etc/passwd'])('a .gltf whose buffer is %s fails, naming it, and fetches nothing', async (uri) => {
    await expect(parseModel(asModelFiles([gltfFile('buffer.gltf', CUBE, { bufferUri: uri })]))).rejects.toThrow(
      `buffer.gltf: needs ${uri}; drop it together with the .gltf`,
    );
    expect(requested).toEqual([]);
  });

  it('an OBJ naming its .mtl by web address uses the dropped skin.mtl, whose outside maps are not requested', async () => {
    const model = await parseModel(asModelFiles(objDrop('body.obj', CUBE)));
    expect(model.stats.triangles).toBe(12);
    onlyLocal();
    expect(requested.filter((url) => url.startsWith('blob:'))).toHaveLength(1); // skin.png
    expect(model.warnings).toEqual([
      'body.obj: https://example.com/materials/library.mtl not found; using a default material',
      'body.obj: normal.png not found; drop it together with the model',
      'body.obj: passwd not found; drop it together with the model',
    ]);
    expect(textureSlots(model.object)).toEqual(['map']);
  });

  it.each([...OUTSIDE_URIS, 'C:\\Users\\artist\\textures\\skin.png', '/home/artist/textures/skin.png'])('an FBX with the texture %s requests nothing outside the drop', async (path) => {
    const model = await parseModel(asModelFiles([fbxFile('body.fbx', CUBE, path), skinPng]));
    expect(model.stats.triangles).toBe(12);
    onlyLocal();
    expect(requested).toHaveLength(1);
    // Only a path ending in skin.png finds the dropped file; any other texture is taken off.
    const found = path.endsWith('skin.png');
    expect(textureSlots(model.object)).toEqual(found ? ['map'] : []);
    expect(model.warnings).toEqual(found ? [] : [`body.fbx: ${path.split('/').pop()} not found; drop it together with the model`]);
  });
});
