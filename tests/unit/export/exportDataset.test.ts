// readSkeleton, rig_info and the GLB round trip on real rigs: the RigNet data set's GLBs, a
// Quaternius character and the app's humanoid sample. Skipped where the data is absent.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { Vector3, type Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import type { RigResult } from '../../../web/src/base/types.ts';
import { buildSkinnedObject } from '../../../web/src/export/buildSkinnedObject.ts';
import { exportGlb } from '../../../web/src/export/exportGlb.ts';
import { formatRigInfo, parseRigInfo } from '../../../web/src/export/rigInfo.ts';
import { formatIssues, validateGlb } from '../../../web/src/export/validateGlb.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { readSkeleton, type SkeletonReading } from '../../../web/src/load/readSkeleton.ts';
import { dataPath, needsData } from '../../fixtures/sharedData.ts';
import { maxDifference } from './exportFixtures.ts';

const DATASET = dataPath('rignet-v1', 'glb');
const QUATERNIUS = dataPath('quaternius-cc0', 'Alien.glb');
const SAMPLE = 'web/public/samples/humanoid';
const datasetFiles = existsSync(DATASET) ? readdirSync(DATASET).filter((f) => f.endsWith('.glb')).sort().slice(0, 3) : [];

async function load(path: string): Promise<Object3D> {
  const b = readFileSync(path);
  const model = await parseModel([{ name: path.split('/').pop()!, data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }]);
  return model.object;
}

function skinJointCount(path: string): number {
  const b = readFileSync(path);
  const json = JSON.parse(b.subarray(20, 20 + b.readUInt32LE(12)).toString());
  return json.skins[0].joints.length;
}

function expectWellFormed(read: SkeletonReading, vertexCount: number): void {
  const { skeleton, influences } = read;
  expect([...skeleton.parents].filter((p) => p === -1)).toHaveLength(1);
  expect(skeleton.parents[skeleton.root]).toBe(-1);
  expect(new Set(skeleton.names).size).toBe(skeleton.names.length);
  expect(skeleton.joints.every(Number.isFinite)).toBe(true);
  expect(influences.weights.length).toBe(vertexCount * influences.k);
  for (let v = 0; v < vertexCount; v++) {
    let sum = 0;
    for (let s = 0; s < influences.k; s++) {
      const w = influences.weights[v * influences.k + s]!;
      if (s > 0) expect(w).toBeLessThanOrEqual(influences.weights[v * influences.k + s - 1]!);
      sum += w;
    }
    expect(Math.abs(sum - 1)).toBeLessThan(1e-5);
  }
}

/** The rig read from a model, as if the pipeline had produced it (no repair). */
function asRigResult(object: Object3D, read: SkeletonReading): RigResult {
  const merged = extractMesh(object);
  const vertexCount = merged.positions.length / 3;
  return {
    mesh: merged,
    vertexMap: Int32Array.from({ length: vertexCount }, (_, v) => v),
    skeleton: read.skeleton,
    influences: read.influences,
    seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 },
    warnings: [], findings: [],
  };
}

describe.skipIf(datasetFiles.length === 0)(`real rigs from the RigNet data set (${needsData('rignet-v1/glb')})`, () => {
  it.each(datasetFiles)('readSkeleton %s: one root, every skin joint, rest joints where the bones stand, weights summing to 1', async (name) => {
    const object = await load(`${DATASET}/${name}`);
    const read = readSkeleton(object);
    expect(read.warnings).toEqual([]);
    expect(read.skeleton.names).toHaveLength(skinJointCount(`${DATASET}/${name}`));
    expectWellFormed(read, extractMesh(object).positions.length / 3);
    // The data set is saved in its rest pose, so inverse bind matrices and bone nodes agree.
    read.bones.forEach((bone, j) => {
      expect(bone.getWorldPosition(new Vector3()).distanceTo(new Vector3().fromArray(read.skeleton.joints, 3 * j))).toBeLessThan(1e-5);
    });
  });

  it('round-trips a data-set rig through rig_info text', async () => {
    const read = readSkeleton(await load(`${DATASET}/${datasetFiles[0]}`));
    const back = parseRigInfo(formatRigInfo(read.skeleton, read.influences));
    expect(back.skeleton.names).toEqual(read.skeleton.names);
    expect(back.skeleton.parents).toEqual(read.skeleton.parents);
    expect(back.skeleton.root).toBe(read.skeleton.root);
    expect(maxDifference(back.skeleton.joints, read.skeleton.joints)).toBeLessThan(1e-6);
    expect(back.influences.k).toBeLessThanOrEqual(read.influences.k);
    const vertexCount = read.influences.weights.length / read.influences.k;
    expect(back.influences.weights.length / back.influences.k).toBe(vertexCount);
    for (let v = 0; v < vertexCount; v++) {
      for (let s = 0; s < back.influences.k; s++) {
        expect(back.influences.joints[v * back.influences.k + s]).toBe(read.influences.weights[v * read.influences.k + s]! > 0 ? read.influences.joints[v * read.influences.k + s] : 0);
        expect(Math.abs(back.influences.weights[v * back.influences.k + s]! - read.influences.weights[v * read.influences.k + s]!)).toBeLessThan(2e-6);
      }
    }
  });

  it('re-rigs a data-set model into a valid GLB that reads back the same', async () => {
    const object = await load(`${DATASET}/${datasetFiles[1]}`);
    const read = readSkeleton(object);
    const { group } = buildSkinnedObject(object, asRigResult(object, read), { extracted: extractMesh(object) });
    const glb = await exportGlb(group);
    const report = await validateGlb(glb);
    expect(report.errors, formatIssues(report.messages)).toBe(0);
    const again = readSkeleton((await new GLTFLoader().parseAsync(glb, '')).scene);
    expect(again.skeleton.names).toEqual([read.skeleton.names[read.skeleton.root], ...read.skeleton.names.filter((_, j) => j !== read.skeleton.root)]);
    again.skeleton.names.forEach((n, i) => {
      const j = read.skeleton.names.indexOf(n);
      expect(new Vector3().fromArray(again.skeleton.joints, 3 * i).distanceTo(new Vector3().fromArray(read.skeleton.joints, 3 * j))).toBeLessThan(1e-5);
    });
  });
});

describe.skipIf(!existsSync(QUATERNIUS))(`a game character with materials (${needsData('quaternius-cc0/Alien.glb')})`, () => {
  it('keeps its materials and up to 8 influences through a valid GLB', async () => {
    const object = await load(QUATERNIUS);
    const read = readSkeleton(object);
    expectWellFormed(read, extractMesh(object).positions.length / 3);
    expect(read.influences.k).toBeGreaterThan(4);
    const { group, meshes } = buildSkinnedObject(object, asRigResult(object, read), { extracted: extractMesh(object) });
    const glb = await exportGlb(group, { influences: 8 });
    const report = await validateGlb(glb);
    expect(report.errors, formatIssues(report.messages)).toBe(0);
    const scene = (await new GLTFLoader().parseAsync(glb, '')).scene;
    const sourceMaterials = new Set<string>();
    object.traverse((n) => (n as { isMesh?: boolean }).isMesh && [(n as any).material].flat().forEach((m: any) => sourceMaterials.add(m.name)));
    const backMaterials = new Set<string>();
    scene.traverse((n) => (n as { isMesh?: boolean }).isMesh && [(n as any).material].flat().forEach((m: any) => backMaterials.add(m.name)));
    expect(backMaterials).toEqual(sourceMaterials);
    expect(meshes.length).toBeGreaterThan(0);
    const again = readSkeleton(scene);
    expect(again.influences.k).toBe(read.influences.k);
  });
});

describe.skipIf(!existsSync(`${SAMPLE}.glb`) || !existsSync(`${SAMPLE}_rig.txt`))('the humanoid sample', () => {
  it('has a rig_info file that matches its GLB skin', async () => {
    const read = readSkeleton(await load(`${SAMPLE}.glb`));
    const info = parseRigInfo(readFileSync(`${SAMPLE}_rig.txt`, 'utf8'));
    expect([...info.skeleton.names].sort()).toEqual([...read.skeleton.names].sort());
    info.skeleton.names.forEach((n, j) => {
      const i = read.skeleton.names.indexOf(n);
      expect(new Vector3().fromArray(info.skeleton.joints, 3 * j).distanceTo(new Vector3().fromArray(read.skeleton.joints, 3 * i))).toBeLessThan(1e-5);
      const p = info.skeleton.parents[j]!;
      expect(p < 0 ? null : info.skeleton.names[p]).toBe(read.skeleton.parents[i]! < 0 ? null : read.skeleton.names[read.skeleton.parents[i]!]);
    });
    expect(info.influences.weights.length / info.influences.k).toBe(read.influences.weights.length / read.influences.k);
  });
});
