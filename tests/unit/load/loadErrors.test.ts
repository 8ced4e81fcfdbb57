// parseModel's failures: every one a LoadError whose message names the file and the problem.
import { describe, expect, it } from 'vitest';
import { LoadError, parseModel, type ModelFile } from '../../../web/src/load/loadModel.ts';
import { bytesOf, file, randomBytes, redBox, toGlb, toGltfWithBin } from '../../fixtures/testModels.ts';

async function failure(files: ModelFile[]): Promise<LoadError> {
  try {
    await parseModel(files);
  } catch (error) {
    expect(error).toBeInstanceOf(LoadError);
    return error as LoadError;
  }
  throw new Error('parseModel did not fail');
}

/** A GLB with its JSON chunk replaced by `json` (padded to 4 bytes as the format requires). */
function glbWithJson(json: string): ArrayBuffer {
  const bytes = new TextEncoder().encode(json.padEnd(Math.ceil(json.length / 4) * 4, ' '));
  const out = new DataView(new ArrayBuffer(20 + bytes.length));
  out.setUint32(0, 0x46546c67, true);
  out.setUint32(4, 2, true);
  out.setUint32(8, out.byteLength, true);
  out.setUint32(12, bytes.length, true);
  out.setUint32(16, 0x4e4f534a, true);
  new Uint8Array(out.buffer, 20).set(bytes);
  return out.buffer;
}

const EXTENSIONS = ['glb', 'gltf', 'obj', 'fbx', 'stl', 'ply'];

describe('parseModel errors', () => {
  for (const ext of EXTENSIONS) {
    it(`an empty .${ext}`, async () => {
      expect((await failure([file(`empty.${ext}`, new ArrayBuffer(0))])).message).toBe(`empty.${ext}: file is empty`);
    });

    it(`random bytes named .${ext}`, async () => {
      for (const size of [7, 100, 5000]) {
        const error = await failure([file(`noise.${ext}`, randomBytes(size, size))]);
        expect(error.fileName).toBe(`noise.${ext}`);
        expect(error.message).toMatch(new RegExp(`^noise\\.${ext}: (not a valid|no faces found|could not be read)`));
      }
    });
  }

  it('an unsupported extension', async () => {
    expect((await failure([file('x.abc', randomBytes(64))])).message).toBe(
      'x.abc: unsupported format; use OBJ, GLB/glTF, FBX, STL or PLY',
    );
  });

  it('nothing at all', async () => {
    expect((await failure([])).message).toBe('(no file): nothing to load');
  });

  it('a truncated GLB', async () => {
    const glb = await toGlb(redBox());
    for (const keep of [10, 40, glb.byteLength - 16]) {
      expect((await failure([file('x.glb', glb.slice(0, keep))])).message).toMatch(/^x\.glb: not a valid glTF \(truncated/);
    }
  });

  it('a GLB with a bad JSON chunk', async () => {
    expect((await failure([file('x.glb', glbWithJson('{"asset": {"version": "2.0"'))])).message).toBe(
      'x.glb: not a valid glTF (bad JSON chunk)',
    );
  });

  it('a .gltf that is not JSON, or not glTF 2', async () => {
    expect((await failure([file('x.gltf', '{ "asset": ')])).message).toBe('x.gltf: not a valid glTF (bad JSON)');
    expect((await failure([file('x.gltf', '{ "asset": { "version": "1.0" } }')])).message).toBe(
      'x.gltf: glTF 1.0 is not supported; convert it to glTF 2.0',
    );
  });

  it('a .gltf whose .bin was not dropped', async () => {
    const { json } = await toGltfWithBin(redBox(), 'box.bin');
    expect((await failure([file('box.gltf', JSON.stringify(json))])).message).toBe(
      'box.gltf: needs box.bin; drop it together with the .gltf',
    );
  });

  it('a Draco-compressed glTF', async () => {
    const json = { asset: { version: '2.0' }, extensionsUsed: ['KHR_draco_mesh_compression'], extensionsRequired: ['KHR_draco_mesh_compression'] };
    expect((await failure([file('d.glb', glbWithJson(JSON.stringify(json)))])).message).toMatch(/^d\.glb: uses Draco compression/);
  });

  it('a glTF with no meshes', async () => {
    const json = { asset: { version: '2.0' }, scenes: [{ nodes: [0] }], nodes: [{ name: 'empty' }], scene: 0 };
    expect((await failure([file('e.glb', glbWithJson(JSON.stringify(json)))])).message).toBe('e.glb: no faces found');
  });

  it('an OBJ with vertices but no faces', async () => {
    expect((await failure([file('model.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\n')])).message).toBe('model.obj: no faces found');
  });

  it('a PLY point cloud', async () => {
    const ply = 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n';
    expect((await failure([file('cloud.ply', ply)])).message).toBe('cloud.ply: no faces found (a point cloud has no surface to rig)');
  });

  it('a binary STL shorter than its triangle count says', async () => {
    const stl = new DataView(new ArrayBuffer(84 + 50));
    stl.setUint32(80, 2, true);
    expect((await failure([file('short.stl', stl.buffer)])).message).toBe(
      'short.stl: not a valid STL (header says 2 triangles, 184 bytes; file has 134)',
    );
  });

  it('a binary PLY cut short', async () => {
    const header = 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n';
    const bytes = new Uint8Array([...new Uint8Array(bytesOf(header)), 0, 0, 0, 0, 0, 0]);
    expect((await failure([file('cut.ply', bytes.buffer)])).message).toMatch(/^cut\.ply: not a valid PLY/);
  });
});
