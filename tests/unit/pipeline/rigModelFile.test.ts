// The pipeline in one call (web/src/pipeline/): a file's bytes -> opened model -> rig (a pluggable
// Rigger) -> rigged object -> GLB. The file's own rig stands in for the networks where they are not
// the point; the network rigger runs only when models/onnx is present.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { nodeEnvironment } from '../../../web/src/pipeline/nodeEnvironment.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel, type ModelFile } from '../../../web/src/load/loadModel.ts';
import { readSkeleton } from '../../../web/src/load/readSkeleton.ts';
import { fileRig } from '../../../web/src/pipeline/fileRig.ts';
import { openModel } from '../../../web/src/pipeline/openModel.ts';
import { networkRigger, type Rigger } from '../../../web/src/pipeline/rigger.ts';
import { glbWriter, rigModelFile } from '../../../web/src/pipeline/rigModelFile.ts';

const root = new URL('../../../', import.meta.url);
const haveModels = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(fileURLToPath(new URL(`models/onnx/${n}.onnx`, root))));

function humanoidFiles(): ModelFile[] {
  const b = readFileSync(fileURLToPath(new URL('web/public/samples/humanoid.glb', root)));
  return [{ name: 'humanoid.glb', data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }];
}

const ownRig: Rigger = async (opened) => fileRig(opened);

describe('openModel', () => {
  it('parses the files and merges the model welded by position, as every caller rigs it', async () => {
    const opened = await openModel(humanoidFiles());
    expect(opened.model.fileName).toBe('humanoid.glb');
    const welded = extractMesh(opened.model.object, { weld: 'all' });
    expect(opened.mesh.positions).toEqual(welded.positions);
    expect(opened.mesh.faces).toEqual(welded.faces);
    expect(opened.mesh.faces).toBeInstanceOf(Int32Array);
  });
});

describe('rigModelFile', () => {
  it('writes the rigged GLB of the rig the Rigger returns, the rig\'s warnings first', async () => {
    const progress: string[] = [];
    const rigger: Rigger = async (opened, onProgress) => {
      onProgress?.('skinning', 1);
      const r = fileRig(opened);
      r.warnings.push('a note from the rigger');
      return r;
    };
    const r = await rigModelFile(humanoidFiles(), rigger, { onProgress: (stage) => progress.push(stage) });
    expect(progress).toEqual(['skinning']);
    expect(new TextDecoder().decode(new Uint8Array(r.bytes, 0, 4))).toBe('glTF');
    expect(r.warnings[0]).toBe('a note from the rigger');
    expect(r.rigged.bones).toHaveLength(r.result.skeleton.parents.length);
    const back = readSkeleton((await parseModel([{ name: 'rigged.glb', data: r.bytes }])).object);
    expect(back.skeleton.names).toEqual(r.result.skeleton.names);
  });

  it('reads the files with the given parser and writes with the given writer', async () => {
    const parsed: string[] = [];
    const r = await rigModelFile(humanoidFiles(), ownRig, {
      parse: async (files) => {
        parsed.push(...files.map((f) => f.name));
        return parseModel(files);
      },
      write: async (opened, result) => {
        const glb = await glbWriter({ influences: 8 })(opened, result);
        return { ...glb, bytes: glb.bytes.slice(0, 12), warnings: ['written by hand'] };
      },
    });
    expect(parsed).toEqual(['humanoid.glb']);
    expect(r.bytes.byteLength).toBe(12);
    expect(r.warnings).toEqual([...r.result.warnings, 'written by hand']);
  });

  it.skipIf(!haveModels)('with the network rigger in this thread: the load\'s warnings lead the rig\'s (needs models/onnx)', async () => {
    const r = await rigModelFile(humanoidFiles(), networkRigger(nodeEnvironment), {
      parse: async (files) => {
        const model = await parseModel(files);
        model.warnings.push('humanoid.glb: a load note');
        return model;
      },
    });
    expect(r.result.warnings[0]).toBe('humanoid.glb: a load note');
    expect(r.result.skeleton.parents.length).toBeGreaterThanOrEqual(5);
    expect(r.bytes.byteLength).toBeGreaterThan(1000);
  }, 60_000);
});
