// The batch form's inputs, without rigging: which files of a directory are models, where each one's
// output goes, its side files, --shard, the choice between the batch and the single-file form,
// and the exit code of a batch's lines.
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { isBatchRig, parseShard } from '../../../web/src/cli/batchCommand';
import { listBatchInputs, shardOf } from '../../../web/src/cli/batchInputs';
import { batchExitCode, type BatchLine, type BatchStatus } from '../../../web/src/cli/batchLine';
import { readModelFiles } from '../../../web/src/cli/modelFiles';
import { mentionedSideFiles } from '../../../web/src/cli/sideFiles';
import type { ModelFile } from '../../../web/src/load/loadModel';

function tree(files: Record<string, string>): string {
  const root = mkdtempSync(join(tmpdir(), 'rignet-batch-in-'));
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(join(root, path, '..'), { recursive: true });
    writeFileSync(join(root, path), text);
  }
  return root;
}

const file = (name: string, text: string): ModelFile => ({ name, data: new TextEncoder().encode(text).buffer as ArrayBuffer });

describe('listBatchInputs', () => {
  it('takes the model formats of a directory tree; side files, dot files, other files and the output directory are no models', async () => {
    const root = tree({
      'a.glb': 'glTF', 'b.obj': 'mtllib b.mtl', 'b.mtl': 'map_Kd tex/b.png', 'tex/b.png': '', 'notes.txt': '', 'rig.bin': '',
      '.hidden.glb': '', '._a.glb': '', 'sub/c.gltf': '{}', 'sub/c.bin': '', 'sub/textures/c.png': '', 'sub/d.PLY': 'ply',
      'out/old.glb': 'glTF',
    });
    const out = join(root, 'out');
    const inputs = await listBatchInputs([root], out, '.glb');
    expect(inputs.map((i) => i.file)).toEqual(['a.glb', 'b.obj', 'sub/c.gltf', 'sub/d.PLY'].map((p) => join(root, p)));
    expect(inputs.map((i) => i.output)).toEqual(['a.glb', 'b.glb', 'sub/c.glb', 'sub/d.glb'].map((p) => join(out, p)));
    // A folder without models (tex/, sub/textures/) lends its side files to the folder above.
    expect(inputs[1]!.sideFiles.sort()).toEqual(['b.mtl', 'rig.bin', 'tex/b.png'].map((p) => join(root, p)));
    expect(inputs[2]!.sideFiles.sort()).toEqual(['sub/c.bin', 'sub/textures/c.png'].map((p) => join(root, p)));
  });

  it('names files given one by one by their base name; side files given are candidates for each; one entry per file', async () => {
    const root = tree({ 'x/m.gltf': '{}', 'y/n.obj': '', 'y/n.mtl': '', 'z/extra.bin': '' });
    const inputs = await listBatchInputs([join(root, 'x/m.gltf'), join(root, 'y/n.obj'), join(root, 'z/extra.bin'), join(root, 'x')], '/o', '.vrm');
    expect(inputs.map((i) => [i.file, i.output])).toEqual([[join(root, 'x/m.gltf'), '/o/m.vrm'], [join(root, 'y/n.obj'), '/o/n.vrm']]);
    expect(inputs[1]!.sideFiles).toEqual([join(root, 'y/n.mtl'), join(root, 'z/extra.bin')]);
  });

  it('keeps the extension where two models would share an output, and refuses what would overwrite', async () => {
    const root = tree({ 'k.obj': '', 'k.fbx': '', 'l.stl': '', 'a/s.glb': '', 'b/s.glb': '' });
    const inputs = await listBatchInputs([join(root, 'k.obj'), join(root, 'k.fbx'), join(root, 'l.stl')], '/o', '.glb');
    expect(inputs.map((i) => i.output)).toEqual(['/o/k.fbx.glb', '/o/k.obj.glb', '/o/l.glb']);
    await expect(listBatchInputs([join(root, 'a'), join(root, 'b')], '/o', '.glb')).rejects.toThrow(/would both be written to \/o\/s\.glb\.glb/);
    await expect(listBatchInputs([root], root, '.glb')).rejects.toThrow(/is the input directory/);
    await expect(listBatchInputs([join(root, 'a/s.glb')], join(root, 'a'), '.glb')).rejects.toThrow(/overwritten by its own rig/);
    await expect(listBatchInputs([join(root, 'nope')], '/o', '.glb')).rejects.toThrow('rig: ' + join(root, 'nope') + ': no such file or directory');
  });
});

describe('--shard', () => {
  it('takes every N-th file from the I-th, and the shards of N cover the list once', () => {
    const files = ['f0', 'f1', 'f2', 'f3', 'f4'];
    expect(shardOf(files, parseShard('0/2')!)).toEqual(['f0', 'f2', 'f4']);
    expect(shardOf(files, parseShard('1/2')!)).toEqual(['f1', 'f3']);
    expect(shardOf(files, parseShard('0/1')!)).toEqual(files);
    expect(shardOf(files, parseShard('6/8')!)).toEqual([]);
    const three = [0, 1, 2].flatMap((i) => shardOf(files, { index: i, count: 3 }));
    expect(three.sort()).toEqual(files);
  });

  it.each(['2/2', '1', '-1/2', '0/0', '/4', 'a/b'])('refuses %j', (text) => {
    expect(() => parseShard(text)).toThrow(/--shard must be I\/N with 0 <= I < N/);
  });
});

describe('the batch form or the single-file one', () => {
  const dir = tree({ 'm.glb': '' });
  it.each([
    [{ out: 'x.glb' }, [join(dir, 'm.glb')], false],
    [{ out: 'x.glb' }, [], false],
    [{ out: 'new-dir' }, [join(dir, 'm.glb')], false], // the single form's "--out must end in .glb", as before
    [{ out: 'new-dir/' }, [join(dir, 'm.glb')], true],
    [{ out: dir }, [join(dir, 'm.glb')], true],
    [{ out: 'o' }, [dir], true],
    [{ out: 'x.glb', jobs: '2' }, [join(dir, 'm.glb')], true],
    [{ out: 'x.glb', force: true }, [], true],
  ])('%j %j: batch %s', (values, positionals, batch) => {
    expect(isBatchRig({ values, positionals })).toBe(batch);
  });
});

describe('mentionedSideFiles', () => {
  const root = tree({ 'c.bin': 'BIN', 'my tex.png': 'PNG', 'other.png': '', 'm.mtl': 'newmtl a\nmap_Kd Maps\\Skin.PNG\n', 'Maps/skin.png': 'SKIN', 'unused.mtl': '' });
  const all = ['c.bin', 'my tex.png', 'other.png', 'm.mtl', 'Maps/skin.png', 'unused.mtl'].map((p) => join(root, p));
  const names = (files: ModelFile[]) => files.map((f) => f.name).sort();

  it('gives a glTF the files its URIs name, plain or encoded', async () => {
    const gltf = file('c.gltf', JSON.stringify({ buffers: [{ uri: 'c.bin' }], images: [{ uri: 'my%20tex.png' }] }));
    expect(names(await mentionedSideFiles(gltf, all, readModelFiles))).toEqual(['c.bin', 'my tex.png']);
  });

  it("gives an OBJ its .mtl and the .mtl's textures (any case, any slash)", async () => {
    expect(names(await mentionedSideFiles(file('m.obj', 'mtllib m.mtl\nv 0 0 0\n'), all, readModelFiles))).toEqual(['m.mtl', 'skin.png']);
  });

  it('gives a model that names nothing nothing, and reads nothing without candidates', async () => {
    expect(await mentionedSideFiles(file('a.stl', 'solid a'), all, readModelFiles)).toEqual([]);
    expect(await mentionedSideFiles(file('a.gltf', '"c.bin"'), [], () => { throw new Error('read'); })).toEqual([]);
  });
});

describe('batchExitCode', () => {
  const lines = (...s: BatchStatus[]) => s.map((status) => ({ status }) as BatchLine);
  it('is 0 when every file was rigged (now or before), 1 when any failed, else 2 when any was refused', () => {
    expect(batchExitCode(lines())).toBe(0);
    expect(batchExitCode(lines('ok', 'skipped'))).toBe(0);
    expect(batchExitCode(lines('ok', 'refused', 'skipped'))).toBe(2);
    expect(batchExitCode(lines('refused', 'failed', 'ok'))).toBe(1);
  });
});
